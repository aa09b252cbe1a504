package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;

import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Fog;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Object3D;
import org.junit.Test;

/** Fog: semantics.md 2.1 and 2.2 (COLOR clamped/rounded, DENSITY >= 0, distances as they come). */
public class FogTest {

    private static AnimationTrack constant(Object3D target, int property, float... value) {
        KeyframeSequence ks = new KeyframeSequence(1, value.length, KeyframeSequence.STEP);
        ks.setKeyframe(0, 0, value);
        AnimationTrack t = new AnimationTrack(ks, property);
        t.setController(new AnimationController());
        target.addAnimationTrack(t);
        return t;
    }

    @Test
    public void constantsAndDefaults() {
        assertEquals(80, Fog.EXPONENTIAL);
        assertEquals(81, Fog.LINEAR);
        Fog f = new Fog();
        assertEquals(Fog.LINEAR, f.getMode());
        assertEquals(1f, f.getDensity(), 0f);
        assertEquals(0f, f.getNearDistance(), 0f);
        assertEquals(1f, f.getFarDistance(), 0f);
        assertEquals(0, f.getColor());
    }

    @Test
    public void settersAndGetters() {
        Fog f = new Fog();
        f.setMode(Fog.EXPONENTIAL);
        assertEquals(Fog.EXPONENTIAL, f.getMode());
        f.setDensity(0f);
        assertEquals(0f, f.getDensity(), 0f);
        f.setDensity(3.5f);
        assertEquals(3.5f, f.getDensity(), 0f);
        f.setLinear(10f, 2f); // any near/far
        assertEquals(10f, f.getNearDistance(), 0f);
        assertEquals(2f, f.getFarDistance(), 0f);
        f.setColor(0xFF123456);
        assertEquals("alpha ignored", 0x00123456, f.getColor());
    }

    @Test
    public void exceptions() {
        final Fog f = new Fog();
        expect(IllegalArgumentException.class, () -> f.setMode(79));
        expect(IllegalArgumentException.class, () -> f.setMode(KeyframeSequence.LINEAR));
        expect(IllegalArgumentException.class, () -> f.setDensity(-0.001f));
        expect(IllegalArgumentException.class, () -> f.setDensity(Float.NaN));
        assertEquals(Fog.LINEAR, f.getMode());
        assertEquals(1f, f.getDensity(), 0f);
    }

    @Test
    public void animatedProperties() {
        Fog f = new Fog();
        // COLOR (1, 0.5, -3) -> (255, 127.5 -> 128, 0) = 0xFF8000
        constant(f, AnimationTrack.COLOR, 1f, 0.5f, -3f);
        constant(f, AnimationTrack.DENSITY, -4f); // negative -> 0
        constant(f, AnimationTrack.NEAR_DISTANCE, -5f); // not clamped
        constant(f, AnimationTrack.FAR_DISTANCE, 500f);
        assertEquals(Integer.MAX_VALUE, f.animate(0));
        assertEquals(0x00FF8000, f.getColor());
        assertEquals(0f, f.getDensity(), 0f);
        assertEquals(-5f, f.getNearDistance(), 0f);
        assertEquals(500f, f.getFarDistance(), 0f);
    }

    @Test
    public void animatedDensityInterpolates() {
        // LINEAR 0@0 -> 2@10: t = 5 -> 1, t = 10 -> 2
        Fog f = new Fog();
        KeyframeSequence ks = new KeyframeSequence(2, 1, KeyframeSequence.LINEAR);
        ks.setKeyframe(0, 0, new float[] {0f});
        ks.setKeyframe(1, 10, new float[] {2f});
        ks.setDuration(10);
        AnimationTrack t = new AnimationTrack(ks, AnimationTrack.DENSITY);
        t.setController(new AnimationController());
        f.addAnimationTrack(t);
        assertEquals(1, f.animate(5));
        near("density at 5", 1f, f.getDensity());
        f.animate(10);
        near("density at 10", 2f, f.getDensity());
    }

    @Test
    public void duplicateCopiesValues() {
        Fog f = new Fog();
        f.setMode(Fog.EXPONENTIAL);
        f.setDensity(0.5f);
        f.setLinear(3f, 4f);
        f.setColor(0x00ABCDEF);
        Fog c = (Fog) f.duplicate();
        assertEquals(Fog.EXPONENTIAL, c.getMode());
        assertEquals(0.5f, c.getDensity(), 0f);
        assertEquals(3f, c.getNearDistance(), 0f);
        assertEquals(4f, c.getFarDistance(), 0f);
        assertEquals(0x00ABCDEF, c.getColor());
        c.setColor(0);
        assertEquals(0x00ABCDEF, f.getColor());
    }
}
