package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;

import javax.microedition.m3g.Group;
import javax.microedition.m3g.Transform;
import org.junit.Test;

/** semantics.md section 5.1 (through Group, the concrete Transformable we have). */
public class TransformableTest {

    private static float[] apply(Transform t, float... v) {
        float[] out = v.clone();
        t.transform(out);
        return out;
    }

    private static float[] matrix(Transform t) {
        float[] m = new float[16];
        t.get(m);
        return m;
    }

    @Test
    public void defaults() {
        Group g = new Group();
        near("translation", new float[] {0, 0, 0}, Check.translation(g));
        near("scale", new float[] {1, 1, 1}, Check.scale(g));
        near("orientation", new float[] {0, 0, 0, 1}, Check.orientation(g));
        Transform t = new Transform();
        t.postTranslate(5, 5, 5);
        g.getTransform(t);
        near("M", matrix(new Transform()), matrix(t));
        t.postTranslate(5, 5, 5);
        g.getCompositeTransform(t);
        near("composite", matrix(new Transform()), matrix(t));
    }

    @Test
    public void translationAndScale() {
        Group g = new Group();
        g.setTranslation(1, 2, 3);
        g.translate(1, 1, -1); // adds
        near("translation", new float[] {2, 3, 2}, Check.translation(g));
        g.setScale(2, 3, 4);
        g.scale(2, 2, 0.5f); // multiplies
        near("scale", new float[] {4, 6, 2}, Check.scale(g));
        float[] longer = new float[5];
        g.getScale(longer); // longer arrays are fine
        near("first 3", new float[] {4, 6, 2}, new float[] {longer[0], longer[1], longer[2]});
    }

    @Test
    public void orientation() {
        Group g = new Group();
        g.setOrientation(90, 0, 0, 2); // the axis is normalised
        near("90 about z", new float[] {90, 0, 0, 1}, Check.orientation(g));
        g.postRotate(90, 0, 0, 1);
        near("180 about z", new float[] {180, 0, 0, 1}, Check.orientation(g));
        g.setOrientation(0, 0, 0, 0); // angle 0 needs no axis
        near("identity", new float[] {0, 0, 0, 1}, Check.orientation(g));
    }

    @Test
    public void postRotateVersusPreRotate() {
        // post: R <- Rz Rx, so Rx acts first; pre: R <- Rx Rz.
        Group post = new Group();
        post.setOrientation(90, 0, 0, 1);
        post.postRotate(90, 1, 0, 0);
        Transform t = new Transform();
        post.getCompositeTransform(t);
        near("Rz Rx (0,1,0)", new float[] {0, 0, 1, 0}, apply(t, 0, 1, 0, 0));

        Group pre = new Group();
        pre.setOrientation(90, 0, 0, 1);
        pre.preRotate(90, 1, 0, 0);
        pre.getCompositeTransform(t);
        near("Rx Rz (0,1,0)", new float[] {-1, 0, 0, 0}, apply(t, 0, 1, 0, 0));
    }

    @Test
    public void compositeIsTRSM() {
        Group g = new Group();
        g.setTranslation(1, 2, 3);
        g.setScale(2, 2, 2);
        g.setOrientation(90, 0, 0, 1);
        Transform m = new Transform();
        m.postTranslate(1, 0, 0);
        g.setTransform(m);
        Transform c = new Transform();
        g.getCompositeTransform(c);
        // M (0,0,0) = (1,0,0); S -> (2,0,0); R -> (0,2,0); T -> (1,4,3).
        near("T R S M p", new float[] {1, 4, 3, 1}, apply(c, 0, 0, 0, 1));
        Transform back = new Transform();
        g.getTransform(back);
        near("getTransform", matrix(m), matrix(back));
        g.setTransform(null); // resets M
        g.getTransform(back);
        near("reset", matrix(new Transform()), matrix(back));
    }

    @Test
    public void exceptions() {
        final Group g = new Group();
        expect(IllegalArgumentException.class, () -> g.setOrientation(10, 0, 0, 0));
        expect(IllegalArgumentException.class, () -> g.postRotate(10, 0, 0, 0));
        expect(IllegalArgumentException.class, () -> g.preRotate(10, 0, 0, 0));
        expect(NullPointerException.class, () -> g.getTranslation(null));
        expect(IllegalArgumentException.class, () -> g.getTranslation(new float[2]));
        expect(NullPointerException.class, () -> g.getScale(null));
        expect(IllegalArgumentException.class, () -> g.getScale(new float[2]));
        expect(NullPointerException.class, () -> g.getOrientation(null));
        expect(IllegalArgumentException.class, () -> g.getOrientation(new float[3]));
        expect(NullPointerException.class, () -> g.getTransform(null));
        expect(NullPointerException.class, () -> g.getCompositeTransform(null));
        // A Node's M must keep the bottom row (0 0 0 1).
        final Transform projective = new Transform();
        projective.set(new float[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1});
        expect(IllegalArgumentException.class, () -> g.setTransform(projective));
        near("orientation unchanged", new float[] {0, 0, 0, 1}, Check.orientation(g));
    }
}
