package m3gtest;

import static m3gtest.Check.expect;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertFalse;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Material;
import javax.microedition.m3g.Object3D;
import org.junit.Test;

/** Material: semantics.md 2.1 and 2.2 (colors clamped, x255, rounded half away from zero). */
public class MaterialTest {

    private static AnimationTrack constant(Object3D target, int property, float... value) {
        KeyframeSequence ks = new KeyframeSequence(1, value.length, KeyframeSequence.STEP);
        ks.setKeyframe(0, 0, value);
        AnimationTrack t = new AnimationTrack(ks, property);
        t.setController(new AnimationController());
        target.addAnimationTrack(t);
        return t;
    }

    @Test
    public void constants() {
        assertEquals(1024, Material.AMBIENT);
        assertEquals(2048, Material.DIFFUSE);
        assertEquals(4096, Material.EMISSIVE);
        assertEquals(8192, Material.SPECULAR);
    }

    @Test
    public void defaults() {
        Material m = new Material();
        assertEquals(0x00333333, m.getColor(Material.AMBIENT));
        assertEquals(0xFFCCCCCC, m.getColor(Material.DIFFUSE));
        assertEquals(0, m.getColor(Material.EMISSIVE));
        assertEquals(0, m.getColor(Material.SPECULAR));
        assertEquals(0f, m.getShininess(), 0f);
        assertFalse(m.isVertexColorTrackingEnabled());
    }

    @Test
    public void colors() {
        Material m = new Material();
        m.setColor(Material.AMBIENT | Material.SPECULAR, 0x80102030);
        assertEquals("alpha ignored", 0x00102030, m.getColor(Material.AMBIENT));
        assertEquals(0x00102030, m.getColor(Material.SPECULAR));
        assertEquals(0xFFCCCCCC, m.getColor(Material.DIFFUSE));
        m.setColor(Material.DIFFUSE, 0x7F405060);
        assertEquals("diffuse keeps alpha", 0x7F405060, m.getColor(Material.DIFFUSE));
        m.setColor(Material.EMISSIVE, 0xFFFFFFFF);
        assertEquals(0x00FFFFFF, m.getColor(Material.EMISSIVE));
    }

    @Test
    public void shininessAndTracking() {
        Material m = new Material();
        m.setShininess(128f);
        assertEquals(128f, m.getShininess(), 0f);
        m.setShininess(12.5f);
        assertEquals(12.5f, m.getShininess(), 0f);
        m.setVertexColorTrackingEnable(true);
        assertTrue(m.isVertexColorTrackingEnabled());
    }

    @Test
    public void exceptions() {
        final Material m = new Material();
        expect(IllegalArgumentException.class, () -> m.setColor(0, 0));
        expect(IllegalArgumentException.class, () -> m.setColor(Material.DIFFUSE | 1, 0));
        expect(IllegalArgumentException.class, () -> m.setColor(16384, 0));
        expect(IllegalArgumentException.class,
               () -> m.getColor(Material.AMBIENT | Material.DIFFUSE));
        expect(IllegalArgumentException.class, () -> m.getColor(0));
        expect(IllegalArgumentException.class, () -> m.setShininess(-0.5f));
        expect(IllegalArgumentException.class, () -> m.setShininess(128.5f));
        assertEquals(0xFFCCCCCC, m.getColor(Material.DIFFUSE));
        assertEquals(0f, m.getShininess(), 0f);
    }

    @Test
    public void animatedColors() {
        Material m = new Material();
        m.setColor(Material.DIFFUSE, 0x40AABBCC);
        // AMBIENT (0.2, 0.5, 1) -> (51, 127.5 -> 128, 255) = 0x3380FF
        constant(m, AnimationTrack.AMBIENT_COLOR, 0.2f, 0.5f, 1f);
        // DIFFUSE (2, -1, 0.6) -> clamp (1, 0, 0.6) -> (255, 0, 153) = 0xFF0099; alpha 0x40 kept
        constant(m, AnimationTrack.DIFFUSE_COLOR, 2f, -1f, 0.6f);
        // EMISSIVE (0.01, 0.001, 0.21) -> (2.55 -> 3, 0.255 -> 0, 53.55 -> 54) = 0x030036
        constant(m, AnimationTrack.EMISSIVE_COLOR, 0.01f, 0.001f, 0.21f);
        // SPECULAR (1, 1, 1) -> 0xFFFFFF
        constant(m, AnimationTrack.SPECULAR_COLOR, 1f, 1f, 1f);
        assertEquals(Integer.MAX_VALUE, m.animate(0));
        assertEquals(0x003380FF, m.getColor(Material.AMBIENT));
        assertEquals(0x40FF0099, m.getColor(Material.DIFFUSE));
        assertEquals(0x00030036, m.getColor(Material.EMISSIVE));
        assertEquals(0x00FFFFFF, m.getColor(Material.SPECULAR));
    }

    @Test
    public void animatedAlphaKeepsDiffuseRgb() {
        Material m = new Material();
        // 0.6 x 255 = 153 = 0x99 over the default diffuse RGB 0xCCCCCC
        constant(m, AnimationTrack.ALPHA, 0.6f);
        m.animate(0);
        assertEquals(0x99CCCCCC, m.getColor(Material.DIFFUSE));
    }

    @Test
    public void animatedShininessIsClamped() {
        Material m = new Material();
        AnimationTrack t = constant(m, AnimationTrack.SHININESS, 300f);
        m.animate(0);
        assertEquals(128f, m.getShininess(), 0f);
        m.removeAnimationTrack(t);
        constant(m, AnimationTrack.SHININESS, -2f);
        m.animate(0);
        assertEquals(0f, m.getShininess(), 0f);
    }

    @Test
    public void refusesOtherProperties() {
        final Material m = new Material();
        final AnimationTrack color = new AnimationTrack(
            new KeyframeSequence(1, 3, KeyframeSequence.STEP), AnimationTrack.COLOR);
        final AnimationTrack translation = new AnimationTrack(
            new KeyframeSequence(1, 3, KeyframeSequence.STEP), AnimationTrack.TRANSLATION);
        expect(IllegalArgumentException.class, () -> m.addAnimationTrack(color));
        expect(IllegalArgumentException.class, () -> m.addAnimationTrack(translation));
    }

    @Test
    public void duplicateAndReferences() {
        Material m = new Material();
        m.setColor(Material.SPECULAR, 0x00123456);
        m.setShininess(7f);
        AnimationTrack t = constant(m, AnimationTrack.SHININESS, 9f);
        Object3D[] refs = new Object3D[1];
        assertEquals(1, m.getReferences(refs));
        assertSame(t, refs[0]);
        Material c = (Material) m.duplicate();
        assertEquals(0x00123456, c.getColor(Material.SPECULAR));
        assertEquals(7f, c.getShininess(), 0f);
        assertSame("tracks are shared", t, c.getAnimationTrack(0));
        c.animate(0);
        assertEquals(9f, c.getShininess(), 0f);
        assertEquals(7f, m.getShininess(), 0f);
    }
}
