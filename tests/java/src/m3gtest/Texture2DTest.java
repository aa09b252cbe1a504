package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotSame;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.Image2D;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.Texture2D;
import javax.microedition.m3g.Transform;
import javax.microedition.m3g.Transformable;
import org.junit.Test;

/** Texture2D: semantics.md 2.1/2.2 (COLOR = blend color, Transformable properties), 5.1, 7.5. */
public class Texture2DTest {

    private static AnimationTrack constant(Object3D target, int property, float... value) {
        int interp = property == AnimationTrack.ORIENTATION ? KeyframeSequence.SLERP
                                                            : KeyframeSequence.STEP;
        KeyframeSequence ks = new KeyframeSequence(1, value.length, interp);
        ks.setKeyframe(0, 0, value);
        AnimationTrack t = new AnimationTrack(ks, property);
        t.setController(new AnimationController());
        target.addAnimationTrack(t);
        return t;
    }

    @Test
    public void constants() {
        assertEquals(208, Texture2D.FILTER_BASE_LEVEL);
        assertEquals(209, Texture2D.FILTER_LINEAR);
        assertEquals(210, Texture2D.FILTER_NEAREST);
        assertEquals(224, Texture2D.FUNC_ADD);
        assertEquals(225, Texture2D.FUNC_BLEND);
        assertEquals(226, Texture2D.FUNC_DECAL);
        assertEquals(227, Texture2D.FUNC_MODULATE);
        assertEquals(228, Texture2D.FUNC_REPLACE);
        assertEquals(240, Texture2D.WRAP_CLAMP);
        assertEquals(241, Texture2D.WRAP_REPEAT);
    }

    @Test
    public void defaults() {
        Image2D img = new Image2D(Image2D.RGB, 8, 4);
        Texture2D t = new Texture2D(img);
        assertTrue(t instanceof Transformable);
        assertSame(img, t.getImage());
        assertEquals(Texture2D.FUNC_MODULATE, t.getBlending());
        assertEquals(Texture2D.WRAP_REPEAT, t.getWrappingS());
        assertEquals(Texture2D.WRAP_REPEAT, t.getWrappingT());
        assertEquals(Texture2D.FILTER_BASE_LEVEL, t.getLevelFilter());
        assertEquals(Texture2D.FILTER_NEAREST, t.getImageFilter());
        assertEquals(0, t.getBlendColor());
        near("translation", new float[] {0, 0, 0}, Check.translation(t));
        near("scale", new float[] {1, 1, 1}, Check.scale(t));
    }

    @Test
    public void settersAndGetters() {
        Texture2D t = new Texture2D(new Image2D(Image2D.RGB, 1, 1));
        t.setBlending(Texture2D.FUNC_DECAL);
        assertEquals(Texture2D.FUNC_DECAL, t.getBlending());
        t.setWrapping(Texture2D.WRAP_CLAMP, Texture2D.WRAP_REPEAT);
        assertEquals(Texture2D.WRAP_CLAMP, t.getWrappingS());
        assertEquals(Texture2D.WRAP_REPEAT, t.getWrappingT());
        t.setFiltering(Texture2D.FILTER_LINEAR, Texture2D.FILTER_LINEAR);
        assertEquals(Texture2D.FILTER_LINEAR, t.getLevelFilter());
        assertEquals(Texture2D.FILTER_LINEAR, t.getImageFilter());
        t.setBlendColor(0xFF102030);
        assertEquals("alpha ignored", 0x00102030, t.getBlendColor());
        Image2D other = new Image2D(Image2D.LUMINANCE, 64, 2);
        t.setImage(other);
        assertSame(other, t.getImage());
    }

    @Test
    public void imageRules() {
        expect(NullPointerException.class, () -> new Texture2D(null));
        expect(IllegalArgumentException.class, () -> new Texture2D(new Image2D(Image2D.RGB, 3, 4)));
        expect(IllegalArgumentException.class, () -> new Texture2D(new Image2D(Image2D.RGB, 4, 6)));
        expect(IllegalArgumentException.class,
               () -> new Texture2D(new Image2D(Image2D.ALPHA, 8192, 1)));
        new Texture2D(new Image2D(Image2D.ALPHA, 4096, 1));
        final Image2D img = new Image2D(Image2D.RGB, 2, 2);
        final Texture2D t = new Texture2D(img);
        expect(NullPointerException.class, () -> t.setImage(null));
        expect(IllegalArgumentException.class, () -> t.setImage(new Image2D(Image2D.RGB, 5, 4)));
        assertSame(img, t.getImage());
    }

    @Test
    public void enumExceptions() {
        final Texture2D t = new Texture2D(new Image2D(Image2D.RGB, 1, 1));
        expect(IllegalArgumentException.class, () -> t.setBlending(223));
        expect(IllegalArgumentException.class, () -> t.setBlending(229));
        expect(IllegalArgumentException.class, () -> t.setWrapping(Texture2D.WRAP_CLAMP, 0));
        expect(IllegalArgumentException.class, () -> t.setWrapping(242, Texture2D.WRAP_CLAMP));
        expect(IllegalArgumentException.class,
               () -> t.setFiltering(Texture2D.FILTER_NEAREST, Texture2D.FILTER_BASE_LEVEL));
        expect(IllegalArgumentException.class, () -> t.setFiltering(207, Texture2D.FILTER_LINEAR));
        assertEquals(Texture2D.FUNC_MODULATE, t.getBlending());
        assertEquals(Texture2D.WRAP_REPEAT, t.getWrappingS());
        assertEquals(Texture2D.FILTER_NEAREST, t.getImageFilter());
    }

    @Test
    public void anyMatrixIsAccepted() {
        final Transform m = new Transform();
        m.set(new float[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5f, 0, 0, 2});
        Texture2D t = new Texture2D(new Image2D(Image2D.RGB, 1, 1));
        t.setTransform(m);
        Transform back = new Transform();
        t.getTransform(back);
        float[] v = new float[16];
        back.get(v);
        near("bottom row", new float[] {0.5f, 0, 0, 2}, Check.row(v, 3));
        expect(IllegalArgumentException.class, () -> new Group().setTransform(m));
    }

    @Test
    public void animatedProperties() {
        Texture2D t = new Texture2D(new Image2D(Image2D.RGB, 1, 1));
        // (0.5, 1, 2) -> (127.5 -> 128, 255, clamp -> 255) = 0x80FFFF
        constant(t, AnimationTrack.COLOR, 0.5f, 1f, 2f);
        constant(t, AnimationTrack.TRANSLATION, 0.25f, 0.5f, 0f);
        constant(t, AnimationTrack.SCALE, 2f);
        constant(t, AnimationTrack.ORIENTATION, Check.quat(90, 0, 0, 1));
        assertEquals(Integer.MAX_VALUE, t.animate(0));
        assertEquals(0x0080FFFF, t.getBlendColor());
        near("translation", new float[] {0.25f, 0.5f, 0}, Check.translation(t));
        near("scale", new float[] {2, 2, 2}, Check.scale(t));
        near("orientation", new float[] {90, 0, 0, 1}, Check.orientation(t));
    }

    @Test
    public void refusesNodeProperties() {
        final Texture2D t = new Texture2D(new Image2D(Image2D.RGB, 1, 1));
        final AnimationTrack alpha = new AnimationTrack(
            new KeyframeSequence(1, 1, KeyframeSequence.STEP), AnimationTrack.ALPHA);
        final AnimationTrack vis = new AnimationTrack(
            new KeyframeSequence(1, 1, KeyframeSequence.STEP), AnimationTrack.VISIBILITY);
        expect(IllegalArgumentException.class, () -> t.addAnimationTrack(alpha));
        expect(IllegalArgumentException.class, () -> t.addAnimationTrack(vis));
    }

    @Test
    public void referencesFindAndDuplicate() {
        Image2D img = new Image2D(Image2D.RGB, 2, 2);
        img.setUserID(7);
        Texture2D t = new Texture2D(img);
        t.setBlending(Texture2D.FUNC_ADD);
        t.setTranslation(1, 2, 3);
        Object3D[] refs = new Object3D[1];
        assertEquals(1, t.getReferences(refs));
        assertSame(img, refs[0]);
        assertSame(img, t.find(7));
        Texture2D c = (Texture2D) t.duplicate();
        assertNotSame(t, c);
        assertSame("the image is shared", img, c.getImage());
        assertEquals(Texture2D.FUNC_ADD, c.getBlending());
        near("translation", new float[] {1, 2, 3}, Check.translation(c));
    }
}
