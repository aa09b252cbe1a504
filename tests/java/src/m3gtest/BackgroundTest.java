package m3gtest;

import static m3gtest.Check.expect;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertFalse;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Background;
import javax.microedition.m3g.Image2D;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Object3D;
import org.junit.Test;

/** Background: semantics.md 2.1/2.2 (ALPHA, COLOR, CROP) and 8.4. */
public class BackgroundTest {

    private static AnimationTrack constant(Object3D target, int property, float... value) {
        KeyframeSequence ks = new KeyframeSequence(1, value.length, KeyframeSequence.STEP);
        ks.setKeyframe(0, 0, value);
        AnimationTrack t = new AnimationTrack(ks, property);
        t.setController(new AnimationController());
        target.addAnimationTrack(t);
        return t;
    }

    private static int[] crop(Background b) {
        return new int[] {b.getCropX(), b.getCropY(), b.getCropWidth(), b.getCropHeight()};
    }

    private static void assertCrop(int[] expected, Background b) {
        assertEquals(java.util.Arrays.toString(expected), java.util.Arrays.toString(crop(b)));
    }

    @Test
    public void constantsAndDefaults() {
        assertEquals(32, Background.BORDER);
        assertEquals(33, Background.REPEAT);
        Background b = new Background();
        assertEquals(0, b.getColor());
        assertNull(b.getImage());
        assertEquals(Background.BORDER, b.getImageModeX());
        assertEquals(Background.BORDER, b.getImageModeY());
        assertCrop(new int[] {0, 0, 0, 0}, b);
        assertTrue(b.isColorClearEnabled());
        assertTrue(b.isDepthClearEnabled());
    }

    @Test
    public void settersAndGetters() {
        Background b = new Background();
        b.setColor(0x80112233);
        assertEquals(0x80112233, b.getColor());
        Image2D img = new Image2D(Image2D.RGBA, 30, 20);
        b.setCrop(1, 2, 3, 4);
        b.setImage(img);
        assertSame(img, b.getImage());
        assertCrop(new int[] {0, 0, 30, 20}, b); // reset to the image size
        b.setCrop(-5, 6, 0, 7);
        assertCrop(new int[] {-5, 6, 0, 7}, b);
        b.setImage(null);
        assertNull(b.getImage());
        assertCrop(new int[] {-5, 6, 0, 7}, b);
        b.setImageMode(Background.REPEAT, Background.BORDER);
        assertEquals(Background.REPEAT, b.getImageModeX());
        assertEquals(Background.BORDER, b.getImageModeY());
        b.setColorClearEnable(false);
        assertFalse(b.isColorClearEnabled());
        assertTrue(b.isDepthClearEnabled());
        b.setDepthClearEnable(false);
        assertFalse(b.isDepthClearEnabled());
    }

    @Test
    public void exceptions() {
        final Background b = new Background();
        expect(IllegalArgumentException.class,
               () -> b.setImage(new Image2D(Image2D.LUMINANCE, 2, 2)));
        expect(IllegalArgumentException.class, () -> b.setImage(new Image2D(Image2D.ALPHA, 2, 2)));
        expect(IllegalArgumentException.class,
               () -> b.setImage(new Image2D(Image2D.LUMINANCE_ALPHA, 2, 2)));
        expect(IllegalArgumentException.class, () -> b.setImageMode(31, Background.BORDER));
        expect(IllegalArgumentException.class, () -> b.setImageMode(Background.REPEAT, 34));
        expect(IllegalArgumentException.class, () -> b.setCrop(0, 0, -1, 1));
        expect(IllegalArgumentException.class, () -> b.setCrop(0, 0, 1, -1));
        assertNull(b.getImage());
        assertCrop(new int[] {0, 0, 0, 0}, b);
    }

    @Test
    public void animatedColorAndAlpha() {
        Background b = new Background();
        b.setColor(0x40AABBCC);
        // COLOR (0.2, 0.5, 1) -> (51, 128, 255) = 0x3380FF keeping alpha 0x40
        AnimationTrack c = constant(b, AnimationTrack.COLOR, 0.2f, 0.5f, 1f);
        b.animate(0);
        assertEquals(0x403380FF, b.getColor());
        b.removeAnimationTrack(c);
        // ALPHA 0.6 -> 153 = 0x99 keeping RGB
        constant(b, AnimationTrack.ALPHA, 0.6f);
        b.animate(0);
        assertEquals(0x993380FF, b.getColor());
    }

    @Test
    public void animatedCrop() {
        Background b = new Background();
        b.setCrop(0, 0, 10, 20);
        // 2 components: (1.5, -2.5) -> half away from zero (2, -3); size kept
        AnimationTrack two = constant(b, AnimationTrack.CROP, 1.5f, -2.5f);
        b.animate(0);
        assertCrop(new int[] {2, -3, 10, 20}, b);
        b.removeAnimationTrack(two);
        // 4 components: (0.4, -0.6, 10.5, -3) -> (0, -1, 11, clamped 0)
        constant(b, AnimationTrack.CROP, 0.4f, -0.6f, 10.5f, -3f);
        b.animate(0);
        assertCrop(new int[] {0, -1, 11, 0}, b);
    }

    @Test
    public void refusesOtherProperties() {
        final Background b = new Background();
        final AnimationTrack t = new AnimationTrack(
            new KeyframeSequence(1, 1, KeyframeSequence.STEP), AnimationTrack.DENSITY);
        expect(IllegalArgumentException.class, () -> b.addAnimationTrack(t));
    }

    @Test
    public void referencesAndDuplicate() {
        Background b = new Background();
        assertEquals(0, b.getReferences(null));
        Image2D img = new Image2D(Image2D.RGB, 4, 4);
        b.setImage(img);
        b.setColor(0x01020304);
        b.setImageMode(Background.REPEAT, Background.REPEAT);
        Object3D[] refs = new Object3D[1];
        assertEquals(1, b.getReferences(refs));
        assertSame(img, refs[0]);
        Background c = (Background) b.duplicate();
        assertSame(img, c.getImage());
        assertEquals(0x01020304, c.getColor());
        assertEquals(Background.REPEAT, c.getImageModeY());
        assertCrop(new int[] {0, 0, 4, 4}, c);
    }
}
