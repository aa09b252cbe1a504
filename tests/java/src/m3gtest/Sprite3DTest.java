package m3gtest;

import static m3gtest.CameraTest.animateTo;
import static m3gtest.Check.expect;
import static org.junit.Assert.assertArrayEquals;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertFalse;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Appearance;
import javax.microedition.m3g.Fog;
import javax.microedition.m3g.Image2D;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.Sprite3D;
import javax.microedition.m3g.World;
import org.junit.Test;

/** Sprite3D (include/m3g/sprite3d.h; semantics.md 2.2 CROP, 4, 6.3). */
public class Sprite3DTest {

    static int[] crop(Sprite3D s) {
        return new int[] {s.getCropX(), s.getCropY(), s.getCropWidth(), s.getCropHeight()};
    }

    @Test
    public void constructor() {
        final Image2D img = new Image2D(Image2D.RGBA, 8, 4);
        final Appearance app = new Appearance();
        expect(NullPointerException.class, () -> new Sprite3D(true, null, app));
        Sprite3D s = new Sprite3D(true, img, app);
        assertTrue(s.isScaled());
        assertSame(img, s.getImage());
        assertSame(app, s.getAppearance());
        assertArrayEquals(new int[] {0, 0, 8, 4}, crop(s));
        Sprite3D u = new Sprite3D(false, img, null);
        assertFalse(u.isScaled());
        assertNull(u.getAppearance());
    }

    @Test
    public void setImageResetsCrop() {
        final Sprite3D s = new Sprite3D(false, new Image2D(Image2D.RGB, 8, 4), null);
        s.setCrop(1, 2, -3, 4);
        expect(NullPointerException.class, () -> s.setImage(null));
        assertArrayEquals(new int[] {1, 2, -3, 4}, crop(s));
        Image2D b = new Image2D(Image2D.LUMINANCE, 16, 32);
        s.setImage(b);
        assertSame(b, s.getImage());
        assertArrayEquals(new int[] {0, 0, 16, 32}, crop(s));
    }

    @Test
    public void setAppearance() {
        Sprite3D s = new Sprite3D(true, new Image2D(Image2D.RGB, 2, 2), null);
        Appearance a = new Appearance();
        s.setAppearance(a);
        assertSame(a, s.getAppearance());
        s.setAppearance(null);
        assertNull(s.getAppearance());
    }

    @Test
    public void cropLimits() {
        final Sprite3D s = new Sprite3D(true, new Image2D(Image2D.RGB, 2, 2), null);
        s.setCrop(-100, 200000, 4096, -4096);
        assertArrayEquals(new int[] {-100, 200000, 4096, -4096}, crop(s));
        expect(IllegalArgumentException.class, () -> s.setCrop(0, 0, 4097, 1));
        expect(IllegalArgumentException.class, () -> s.setCrop(0, 0, 1, -4097));
        assertArrayEquals(new int[] {-100, 200000, 4096, -4096}, crop(s));
        s.setCrop(3, 4, 0, 0);
        assertArrayEquals(new int[] {3, 4, 0, 0}, crop(s));
    }

    @Test
    public void references() {
        Image2D img = new Image2D(Image2D.RGB, 2, 2);
        Appearance app = new Appearance();
        Sprite3D s = new Sprite3D(true, img, app);
        Object3D[] refs = new Object3D[2];
        assertEquals(2, s.getReferences(refs));
        assertSame(img, refs[0]);
        assertSame(app, refs[1]);
        s.setAppearance(null);
        assertEquals(1, s.getReferences(null));
        img.setUserID(3);
        assertSame(img, s.find(3));
    }

    @Test
    public void animatedCrop() {
        Sprite3D s = new Sprite3D(true, new Image2D(Image2D.RGB, 8, 4), null);
        s.setCrop(0, 0, -5, 6);
        // 1.5 -> 2, -2.5 -> -3 (half away from zero); the size stays
        assertEquals(Integer.MAX_VALUE, animateTo(s, AnimationTrack.CROP, 1.5f, -2.5f));
        assertArrayEquals(new int[] {2, -3, -5, 6}, crop(s));
        // 10.5 -> 11, 3.49 -> 3, -7.5 -> -8, 7.5 -> 8
        animateTo(s, AnimationTrack.CROP, 10.5f, 3.49f, -7.5f, 7.5f);
        assertArrayEquals(new int[] {11, 3, -8, 8}, crop(s));
        // sizes clamped to +-4096 (maxTextureDimension)
        animateTo(s, AnimationTrack.CROP, 0, 0, 5000.2f, -4999.7f);
        assertArrayEquals(new int[] {0, 0, 4096, -4096}, crop(s));
    }

    @Test
    public void animateFollowsTheAppearance() {
        Fog fog = new Fog();
        Appearance app = new Appearance();
        app.setFog(fog);
        Sprite3D s = new Sprite3D(true, new Image2D(Image2D.RGB, 2, 2), app);
        World w = new World();
        w.addChild(s);
        KeyframeSequence seq = new KeyframeSequence(1, 3, KeyframeSequence.STEP);
        seq.setKeyframe(0, 0, new float[] {1, 0, 0});
        AnimationTrack t = new AnimationTrack(seq, AnimationTrack.COLOR);
        t.setController(new AnimationController());
        fog.addAnimationTrack(t);
        w.animate(0);
        assertEquals(0x00FF0000, fog.getColor());
        fog.setColor(0);
        s.setAppearance(null);
        w.animate(0);
        assertEquals(0, fog.getColor());
    }

    @Test
    public void duplicateShares() {
        Image2D img = new Image2D(Image2D.RGB, 8, 4);
        Appearance app = new Appearance();
        Sprite3D s = new Sprite3D(false, img, app);
        s.setCrop(1, 2, -3, 4);
        Sprite3D d = (Sprite3D) s.duplicate();
        assertFalse(d.isScaled());
        assertSame(img, d.getImage());
        assertSame(app, d.getAppearance());
        assertArrayEquals(new int[] {1, 2, -3, 4}, crop(d));
    }
}
