package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotSame;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Camera;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Node;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.Transform;
import org.junit.Test;

/** Camera (include/m3g/camera.h; semantics.md 2.2). Matrices: gluPerspective / glOrtho by hand. */
public class CameraTest {

    static float[] rows(Camera c) {
        Transform t = new Transform();
        c.getProjection(t);
        float[] m = new float[16];
        t.get(m);
        return m;
    }

    static float[] params(Camera c) {
        float[] p = {-7, -7, -7, -7};
        c.getProjection(p);
        return p;
    }

    /** Drives property of o to v with a one-key STEP track at time 0, then removes the track. */
    static int animateTo(Object3D o, int property, float... v) {
        KeyframeSequence s = new KeyframeSequence(1, v.length, KeyframeSequence.STEP);
        s.setKeyframe(0, 0, v);
        AnimationTrack t = new AnimationTrack(s, property);
        t.setController(new AnimationController());
        o.addAnimationTrack(t);
        int validity = o.animate(0);
        o.removeAnimationTrack(t);
        return validity;
    }

    @Test
    public void constants() {
        assertEquals(48, Camera.GENERIC);
        assertEquals(49, Camera.PARALLEL);
        assertEquals(50, Camera.PERSPECTIVE);
    }

    @Test
    public void defaultIsGenericIdentity() {
        Camera c = new Camera();
        assertTrue(c instanceof Node);
        assertEquals(Camera.GENERIC, c.getProjection((Transform) null));
        near("identity", new float[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, rows(c));
        near("params untouched", new float[] {-7, -7, -7, -7}, params(c));
        assertEquals(Camera.GENERIC, c.getProjection((float[]) null));
    }

    @Test
    public void perspective() {
        Camera c = new Camera();
        c.setPerspective(60, 2, 1, 11);
        assertEquals(Camera.PERSPECTIVE, c.getProjection((float[]) null));
        near("params", new float[] {60, 2, 1, 11}, params(c));
        // f = cot 30 = 1.7320508, f/2 = 0.8660254; 12/-10 = -1.2; 22/-10 = -2.2
        near("matrix", new float[] {0.8660254f, 0, 0, 0, 0, 1.7320508f, 0, 0,
                                    0, 0, -1.2f, -2.2f, 0, 0, -1, 0}, rows(c));
        assertEquals(Camera.PERSPECTIVE, c.getProjection(new Transform()));
    }

    @Test
    public void perspectiveExceptions() {
        final Camera c = new Camera();
        c.setPerspective(45, 1.5f, 0.5f, 100);
        expect(IllegalArgumentException.class, () -> c.setPerspective(0, 1, 1, 2));
        expect(IllegalArgumentException.class, () -> c.setPerspective(180, 1, 1, 2));
        expect(IllegalArgumentException.class, () -> c.setPerspective(-1, 1, 1, 2));
        expect(IllegalArgumentException.class, () -> c.setPerspective(60, 0, 1, 2));
        expect(IllegalArgumentException.class, () -> c.setPerspective(60, 1, 0, 2));
        expect(IllegalArgumentException.class, () -> c.setPerspective(60, 1, 1, -2));
        expect(IllegalArgumentException.class, () -> c.setPerspective(Float.NaN, 1, 1, 2));
        near("unchanged", new float[] {45, 1.5f, 0.5f, 100}, params(c));
    }

    @Test
    public void nearEqualsFarHasNoMatrix() {
        final Camera c = new Camera();
        c.setPerspective(60, 1, 5, 5);
        expect(ArithmeticException.class, () -> c.getProjection(new Transform()));
        assertEquals(Camera.PERSPECTIVE, c.getProjection((Transform) null));
        c.setParallel(2, 1, 3, 3);
        expect(ArithmeticException.class, () -> c.getProjection(new Transform()));
        near("params", new float[] {2, 1, 3, 3}, params(c));
    }

    @Test
    public void parallel() {
        final Camera c = new Camera();
        c.setParallel(4, 2, -1, 3);
        assertEquals(Camera.PARALLEL, c.getProjection((float[]) null));
        near("params", new float[] {4, 2, -1, 3}, params(c));
        // 2/(2*4) = 0.25; 2/4 = 0.5; -2/4 = -0.5; -(3-1)/4 = -0.5
        near("matrix", new float[] {0.25f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, -0.5f, -0.5f, 0, 0, 0, 1},
             rows(c));
        expect(IllegalArgumentException.class, () -> c.setParallel(0, 1, 0, 1));
        expect(IllegalArgumentException.class, () -> c.setParallel(1, -1, 0, 1));
        near("unchanged", new float[] {4, 2, -1, 3}, params(c));
    }

    @Test
    public void generic() {
        final Camera c = new Camera();
        expect(NullPointerException.class, () -> c.setGeneric(null));
        Transform t = new Transform();
        t.set(new float[] {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
        c.setPerspective(60, 1, 1, 2);
        c.setGeneric(t);
        assertEquals(Camera.GENERIC, c.getProjection((float[]) null));
        t.setIdentity(); // a copy was taken
        near("matrix", new float[] {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}, rows(c));
        near("params untouched", new float[] {-7, -7, -7, -7}, params(c));
    }

    @Test
    public void paramsArrayChecks() {
        final Camera c = new Camera();
        c.setParallel(1, 1, 0, 1);
        expect(IllegalArgumentException.class, () -> c.getProjection(new float[3]));
        final Camera g = new Camera();
        expect(IllegalArgumentException.class, () -> g.getProjection(new float[0]));
        float[] longer = {9, 9, 9, 9, 9};
        assertEquals(Camera.PARALLEL, c.getProjection(longer));
        near("extra untouched", new float[] {1, 1, 0, 1, 9}, longer);
    }

    @Test
    public void animatedClamping() {
        Camera c = new Camera();
        c.setPerspective(60, 1, 1, 10);
        assertEquals(Integer.MAX_VALUE, animateTo(c, AnimationTrack.FIELD_OF_VIEW, 200));
        near("fov clamped to 180", 180, params(c)[0]);
        animateTo(c, AnimationTrack.FIELD_OF_VIEW, 90);
        near("cot 45 = 1", 1, rows(c)[5]);
        animateTo(c, AnimationTrack.NEAR_DISTANCE, -3);
        animateTo(c, AnimationTrack.FAR_DISTANCE, 4);
        near("near clamped to 0", new float[] {90, 1, 0, 4}, params(c));
        // (4 + 0) / (0 - 4) = -1
        near("rebuilt", -1, rows(c)[10]);
        Camera p = new Camera();
        p.setParallel(2, 1, 1, 3);
        animateTo(p, AnimationTrack.FIELD_OF_VIEW, 500);
        animateTo(p, AnimationTrack.NEAR_DISTANCE, -3);
        near("parallel: no upper clamp, near not clamped", new float[] {500, 1, -3, 3}, params(p));
        animateTo(p, AnimationTrack.FIELD_OF_VIEW, -1);
        near("height clamped to 0", 0, params(p)[0]);
    }

    @Test
    public void animatableProperties() {
        final Camera c = new Camera();
        final KeyframeSequence one = new KeyframeSequence(1, 1, KeyframeSequence.STEP);
        c.addAnimationTrack(new AnimationTrack(one, AnimationTrack.FIELD_OF_VIEW));
        c.addAnimationTrack(new AnimationTrack(one, AnimationTrack.NEAR_DISTANCE));
        c.addAnimationTrack(new AnimationTrack(one, AnimationTrack.FAR_DISTANCE));
        c.addAnimationTrack(new AnimationTrack(one, AnimationTrack.ALPHA));
        expect(IllegalArgumentException.class,
               () -> c.addAnimationTrack(new AnimationTrack(one, AnimationTrack.INTENSITY)));
        assertEquals(4, c.getReferences(null));
    }

    @Test
    public void duplicateAndIdentity() {
        Camera c = new Camera();
        c.setPerspective(50, 1.25f, 2, 20);
        Group g = new Group();
        g.addChild(c);
        assertSame(c, g.getChild(0));
        Camera d = (Camera) c.duplicate();
        assertNotSame(c, d);
        near("params copied", new float[] {50, 1.25f, 2, 20}, params(d));
        d.setParallel(1, 1, 0, 1);
        assertEquals(Camera.PERSPECTIVE, c.getProjection((float[]) null));
        assertEquals(0, c.getReferences(null));
    }
}
