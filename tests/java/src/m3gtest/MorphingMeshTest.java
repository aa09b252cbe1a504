package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotSame;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Appearance;
import javax.microedition.m3g.IndexBuffer;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Mesh;
import javax.microedition.m3g.MorphingMesh;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.TriangleStripArray;
import javax.microedition.m3g.VertexBuffer;
import org.junit.Test;

/** MorphingMesh (api.txt; semantics 6.1, 2.2 MORPH_WEIGHTS, 4: targets not animated). */
public class MorphingMeshTest {

    static MorphingMesh morphing(VertexBuffer base, VertexBuffer[] targets) {
        return new MorphingMesh(base, targets, MeshTest.strip(0), null);
    }

    static float[] weights(MorphingMesh m) {
        float[] w = new float[m.getMorphTargetCount()];
        m.getWeights(w);
        return w;
    }

    @Test
    public void construction() {
        VertexBuffer base = MeshTest.vertices();
        VertexBuffer[] ts = {MeshTest.vertices(), MeshTest.vertices(), MeshTest.vertices()};
        MorphingMesh m = morphing(base, ts);
        assertTrue(m instanceof Mesh);
        assertEquals(3, m.getMorphTargetCount());
        assertSame(ts[1], m.getMorphTarget(1));
        assertSame(base, m.getVertexBuffer());
        near("default weights", new float[] {0, 0, 0}, weights(m));
        MorphingMesh multi = new MorphingMesh(base, ts, new IndexBuffer[] {MeshTest.strip(0),
                                                                         MeshTest.strip(1)},
                                              new Appearance[] {null, new Appearance()});
        assertEquals(2, multi.getSubmeshCount());
    }

    @Test
    public void constructorExceptions() {
        final VertexBuffer base = MeshTest.vertices();
        final TriangleStripArray ib = MeshTest.strip(0);
        final VertexBuffer[] ok = {MeshTest.vertices()};
        expect(NullPointerException.class, () -> new MorphingMesh(base, null, ib, null));
        expect(NullPointerException.class,
               () -> new MorphingMesh(base, new VertexBuffer[] {ok[0], null}, ib, null));
        expect(NullPointerException.class, () -> new MorphingMesh(null, ok, ib, null));
        expect(NullPointerException.class,
               () -> new MorphingMesh(base, ok, (IndexBuffer) null, null));
        expect(IllegalArgumentException.class,
               () -> new MorphingMesh(base, new VertexBuffer[0], ib, null));
        expect(IllegalArgumentException.class,
               () -> new MorphingMesh(base, ok, new IndexBuffer[0], new Appearance[0]));
        expect(IllegalArgumentException.class,
               () -> new MorphingMesh(base, ok, new IndexBuffer[] {ib, ib},
                                      new Appearance[] {null}));
    }

    @Test
    public void targetAndWeightExceptions() {
        final MorphingMesh m = morphing(MeshTest.vertices(),
                                        new VertexBuffer[] {MeshTest.vertices(), MeshTest.vertices()});
        expect(IndexOutOfBoundsException.class, () -> m.getMorphTarget(2));
        expect(IndexOutOfBoundsException.class, () -> m.getMorphTarget(-1));
        expect(NullPointerException.class, () -> m.setWeights(null));
        expect(NullPointerException.class, () -> m.getWeights(null));
        expect(IllegalArgumentException.class, () -> m.setWeights(new float[1]));
        expect(IllegalArgumentException.class, () -> m.getWeights(new float[1]));
        m.setWeights(new float[] {0.5f, -2, 99}); // the 3rd is ignored
        near("weights", new float[] {0.5f, -2}, weights(m));
        float[] longer = {9, 9, 9};
        m.getWeights(longer);
        near("past the count untouched", new float[] {0.5f, -2, 9}, longer);
    }

    @Test
    public void referencesDuplicateAndFind() {
        VertexBuffer base = MeshTest.vertices();
        VertexBuffer t0 = MeshTest.vertices(), t1 = MeshTest.vertices();
        MorphingMesh m = morphing(base, new VertexBuffer[] {t0, t1});
        Object3D[] refs = new Object3D[4];
        assertEquals(4, m.getReferences(refs));
        assertSame(base, refs[0]);
        assertSame(m.getIndexBuffer(0), refs[1]);
        assertSame(t0, refs[2]);
        assertSame(t1, refs[3]);
        t1.setUserID(5);
        assertSame(t1, m.find(5));
        m.setWeights(new float[] {0.25f, 0.75f});
        MorphingMesh c = (MorphingMesh) m.duplicate();
        assertNotSame(m, c);
        assertSame(t1, c.getMorphTarget(1));
        near("copied weights", new float[] {0.25f, 0.75f}, weights(c));
        c.setWeights(new float[] {0, 0});
        near("independent", new float[] {0.25f, 0.75f}, weights(m));
    }

    @Test
    public void morphWeightsAnimation() {
        MorphingMesh m = morphing(MeshTest.vertices(), new VertexBuffer[] {
            MeshTest.vertices(), MeshTest.vertices(), MeshTest.vertices()});
        m.setWeights(new float[] {7, 7, 7});
        // A shorter value: (0.25, 0.75), then 0.
        VertexBufferTest.hold(m, AnimationTrack.MORPH_WEIGHTS, new float[] {0.25f, 0.75f});
        assertEquals(Integer.MAX_VALUE, m.animate(0));
        near("weights", new float[] {0.25f, 0.75f, 0}, weights(m));
    }

    @Test
    public void morphWeightsBlendWithoutClamping() {
        // Two LINEAR tracks at t = 50 of [0, 100]: (0 -> 2, 0 -> 0) and (0 -> -4, 0 -> 6)
        // give (1, 0) + (-2, 3) = (-1, 3).
        MorphingMesh m = morphing(MeshTest.vertices(),
                                  new VertexBuffer[] {MeshTest.vertices(), MeshTest.vertices()});
        float[][] ends = {{2, 0}, {-4, 6}};
        for (float[] end : ends) {
            KeyframeSequence ks = new KeyframeSequence(2, 2, KeyframeSequence.LINEAR);
            ks.setKeyframe(0, 0, new float[] {0, 0});
            ks.setKeyframe(1, 100, end);
            ks.setDuration(100);
            AnimationTrack t = new AnimationTrack(ks, AnimationTrack.MORPH_WEIGHTS);
            t.setController(new AnimationController());
            m.addAnimationTrack(t);
        }
        m.animate(50);
        near("blend", new float[] {-1, 3}, weights(m));
    }

    @Test
    public void targetsAreNotAnimated() {
        VertexBuffer base = MeshTest.vertices(), t0 = MeshTest.vertices();
        base.setDefaultColor(0);
        t0.setDefaultColor(0);
        MorphingMesh m = morphing(base, new VertexBuffer[] {t0});
        VertexBufferTest.hold(base, AnimationTrack.ALPHA, new float[] {1});
        VertexBufferTest.hold(t0, AnimationTrack.ALPHA, new float[] {1});
        m.animate(0);
        assertEquals(0xFF000000, base.getDefaultColor());
        assertEquals(0, t0.getDefaultColor());
        final AnimationTrack color = new AnimationTrack(
            new KeyframeSequence(1, 3, KeyframeSequence.STEP), AnimationTrack.COLOR);
        expect(IllegalArgumentException.class, () -> m.addAnimationTrack(color));
    }
}
