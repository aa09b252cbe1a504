package m3gtest;

import static m3gtest.Check.expect;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertFalse;
import static org.junit.Assert.assertNotSame;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.CompositingMode;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Object3D;
import org.junit.Test;

/** CompositingMode: semantics.md 2.1 (not animatable) and 8.4 (fields, constants). */
public class CompositingModeTest {

    @Test
    public void constants() {
        assertEquals(64, CompositingMode.ALPHA);
        assertEquals(65, CompositingMode.ALPHA_ADD);
        assertEquals(66, CompositingMode.MODULATE);
        assertEquals(67, CompositingMode.MODULATE_X2);
        assertEquals(68, CompositingMode.REPLACE);
    }

    @Test
    public void defaults() {
        CompositingMode cm = new CompositingMode();
        assertEquals(CompositingMode.REPLACE, cm.getBlending());
        assertEquals(0f, cm.getAlphaThreshold(), 0f);
        assertEquals(0f, cm.getDepthOffsetFactor(), 0f);
        assertEquals(0f, cm.getDepthOffsetUnits(), 0f);
        assertTrue(cm.isDepthTestEnabled());
        assertTrue(cm.isDepthWriteEnabled());
        assertTrue(cm.isColorWriteEnabled());
        assertTrue(cm.isAlphaWriteEnabled());
    }

    @Test
    public void settersAndGetters() {
        CompositingMode cm = new CompositingMode();
        for (int mode = 64; mode <= 68; mode++) {
            cm.setBlending(mode);
            assertEquals(mode, cm.getBlending());
        }
        cm.setAlphaThreshold(0.5f);
        assertEquals(0.5f, cm.getAlphaThreshold(), 0f);
        cm.setAlphaThreshold(1f);
        assertEquals(1f, cm.getAlphaThreshold(), 0f);
        cm.setDepthOffset(-1.5f, 8f);
        assertEquals(-1.5f, cm.getDepthOffsetFactor(), 0f);
        assertEquals(8f, cm.getDepthOffsetUnits(), 0f);
        cm.setDepthTestEnable(false);
        cm.setAlphaWriteEnable(false);
        assertFalse(cm.isDepthTestEnabled());
        assertTrue(cm.isDepthWriteEnabled());
        assertTrue(cm.isColorWriteEnabled());
        assertFalse(cm.isAlphaWriteEnabled());
        cm.setDepthWriteEnable(false);
        cm.setColorWriteEnable(false);
        assertFalse(cm.isDepthWriteEnabled());
        assertFalse(cm.isColorWriteEnabled());
        cm.setColorWriteEnable(true);
        assertTrue(cm.isColorWriteEnabled());
    }

    @Test
    public void exceptions() {
        final CompositingMode cm = new CompositingMode();
        expect(IllegalArgumentException.class, () -> cm.setBlending(63));
        expect(IllegalArgumentException.class, () -> cm.setBlending(69));
        expect(IllegalArgumentException.class, () -> cm.setAlphaThreshold(-0.01f));
        expect(IllegalArgumentException.class, () -> cm.setAlphaThreshold(1.01f));
        expect(IllegalArgumentException.class, () -> cm.setAlphaThreshold(Float.NaN));
        assertEquals(CompositingMode.REPLACE, cm.getBlending());
        assertEquals(0f, cm.getAlphaThreshold(), 0f);
    }

    @Test
    public void notAnimatable() {
        final CompositingMode cm = new CompositingMode();
        final AnimationTrack t = new AnimationTrack(
            new KeyframeSequence(1, 1, KeyframeSequence.STEP), AnimationTrack.ALPHA);
        expect(IllegalArgumentException.class, () -> cm.addAnimationTrack(t));
        assertEquals(Integer.MAX_VALUE, cm.animate(0));
    }

    @Test
    public void duplicateCopiesValues() {
        CompositingMode cm = new CompositingMode();
        cm.setBlending(CompositingMode.ALPHA_ADD);
        cm.setAlphaThreshold(0.25f);
        cm.setDepthOffset(2f, 3f);
        cm.setColorWriteEnable(false);
        cm.setUserID(42);
        Object3D d = cm.duplicate();
        assertTrue(d instanceof CompositingMode);
        assertNotSame(cm, d);
        CompositingMode c = (CompositingMode) d;
        assertEquals(CompositingMode.ALPHA_ADD, c.getBlending());
        assertEquals(0.25f, c.getAlphaThreshold(), 0f);
        assertEquals(2f, c.getDepthOffsetFactor(), 0f);
        assertEquals(3f, c.getDepthOffsetUnits(), 0f);
        assertFalse(c.isColorWriteEnabled());
        assertTrue(c.isDepthTestEnabled());
        assertEquals(42, c.getUserID());
        assertEquals(0, c.getReferences(null));
        assertSame(c, c.find(42));
    }
}
