package m3gtest;

import static m3gtest.Check.expect;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertFalse;
import static org.junit.Assert.assertNotSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.PolygonMode;
import org.junit.Test;

/** PolygonMode: semantics.md 2.1 (not animatable) and 8.4 (fields, constants). */
public class PolygonModeTest {

    @Test
    public void constants() {
        assertEquals(160, PolygonMode.CULL_BACK);
        assertEquals(161, PolygonMode.CULL_FRONT);
        assertEquals(162, PolygonMode.CULL_NONE);
        assertEquals(164, PolygonMode.SHADE_FLAT);
        assertEquals(165, PolygonMode.SHADE_SMOOTH);
        assertEquals(168, PolygonMode.WINDING_CCW);
        assertEquals(169, PolygonMode.WINDING_CW);
    }

    @Test
    public void defaults() {
        PolygonMode pm = new PolygonMode();
        assertEquals(PolygonMode.CULL_BACK, pm.getCulling());
        assertEquals(PolygonMode.SHADE_SMOOTH, pm.getShading());
        assertEquals(PolygonMode.WINDING_CCW, pm.getWinding());
        assertFalse(pm.isTwoSidedLightingEnabled());
        assertFalse(pm.isLocalCameraLightingEnabled());
        assertFalse(pm.isPerspectiveCorrectionEnabled());
    }

    @Test
    public void settersAndGetters() {
        PolygonMode pm = new PolygonMode();
        pm.setCulling(PolygonMode.CULL_NONE);
        assertEquals(PolygonMode.CULL_NONE, pm.getCulling());
        pm.setCulling(PolygonMode.CULL_FRONT);
        assertEquals(PolygonMode.CULL_FRONT, pm.getCulling());
        pm.setShading(PolygonMode.SHADE_FLAT);
        assertEquals(PolygonMode.SHADE_FLAT, pm.getShading());
        pm.setWinding(PolygonMode.WINDING_CW);
        assertEquals(PolygonMode.WINDING_CW, pm.getWinding());
        pm.setTwoSidedLightingEnable(true);
        assertTrue(pm.isTwoSidedLightingEnabled());
        assertFalse(pm.isLocalCameraLightingEnabled());
        pm.setLocalCameraLightingEnable(true);
        assertTrue(pm.isLocalCameraLightingEnabled());
        assertFalse(pm.isPerspectiveCorrectionEnabled());
        pm.setPerspectiveCorrectionEnable(true);
        assertTrue(pm.isPerspectiveCorrectionEnabled());
        pm.setTwoSidedLightingEnable(false);
        assertFalse(pm.isTwoSidedLightingEnabled());
    }

    @Test
    public void exceptions() {
        final PolygonMode pm = new PolygonMode();
        expect(IllegalArgumentException.class, () -> pm.setCulling(163));
        expect(IllegalArgumentException.class, () -> pm.setCulling(PolygonMode.SHADE_FLAT));
        expect(IllegalArgumentException.class, () -> pm.setShading(166));
        expect(IllegalArgumentException.class, () -> pm.setShading(PolygonMode.CULL_BACK));
        expect(IllegalArgumentException.class, () -> pm.setWinding(170));
        expect(IllegalArgumentException.class, () -> pm.setWinding(167));
        assertEquals(PolygonMode.CULL_BACK, pm.getCulling());
        assertEquals(PolygonMode.SHADE_SMOOTH, pm.getShading());
        assertEquals(PolygonMode.WINDING_CCW, pm.getWinding());
    }

    @Test
    public void notAnimatable() {
        final PolygonMode pm = new PolygonMode();
        final AnimationTrack t = new AnimationTrack(
            new KeyframeSequence(1, 3, KeyframeSequence.STEP), AnimationTrack.COLOR);
        expect(IllegalArgumentException.class, () -> pm.addAnimationTrack(t));
    }

    @Test
    public void duplicateCopiesValues() {
        PolygonMode pm = new PolygonMode();
        pm.setCulling(PolygonMode.CULL_NONE);
        pm.setWinding(PolygonMode.WINDING_CW);
        pm.setPerspectiveCorrectionEnable(true);
        PolygonMode c = (PolygonMode) pm.duplicate();
        assertNotSame(pm, c);
        assertEquals(PolygonMode.CULL_NONE, c.getCulling());
        assertEquals(PolygonMode.SHADE_SMOOTH, c.getShading());
        assertEquals(PolygonMode.WINDING_CW, c.getWinding());
        assertTrue(c.isPerspectiveCorrectionEnabled());
        assertFalse(c.isTwoSidedLightingEnabled());
        c.setCulling(PolygonMode.CULL_BACK);
        assertEquals(PolygonMode.CULL_NONE, pm.getCulling());
    }
}
