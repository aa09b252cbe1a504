package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertArrayEquals;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotNull;
import static org.junit.Assert.assertNotSame;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Appearance;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.IndexBuffer;
import javax.microedition.m3g.Mesh;
import javax.microedition.m3g.Node;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.SkinnedMesh;
import javax.microedition.m3g.Transform;
import javax.microedition.m3g.TriangleStripArray;
import javax.microedition.m3g.VertexBuffer;
import javax.microedition.m3g.World;
import org.junit.Test;

/** SkinnedMesh (api.txt; semantics 6.2, 5.4 bone removal, 4 traversal). */
public class SkinnedMeshTest {

    static SkinnedMesh skinned(Group skeleton) {
        return new SkinnedMesh(MeshTest.vertices(), MeshTest.strip(0), null, skeleton);
    }

    static Group bone(Group parent) {
        Group g = new Group();
        parent.addChild(g);
        return g;
    }

    @Test
    public void theSkeletonBecomesTheOnlyChild() {
        final Group skeleton = new Group();
        SkinnedMesh m = skinned(skeleton);
        assertTrue(m instanceof Mesh);
        assertSame(skeleton, m.getSkeleton());
        assertSame(m, skeleton.getParent());
        expect(IllegalArgumentException.class, () -> new Group().addChild(skeleton));
        expect(IllegalArgumentException.class, () -> skinned(skeleton));
        SkinnedMesh multi = new SkinnedMesh(MeshTest.vertices(),
                                            new IndexBuffer[] {MeshTest.strip(0), MeshTest.strip(1)},
                                            new Appearance[] {new Appearance(), null}, new Group());
        assertEquals(2, multi.getSubmeshCount());
    }

    @Test
    public void constructorExceptions() {
        final VertexBuffer vb = MeshTest.vertices();
        final TriangleStripArray ib = MeshTest.strip(0);
        expect(NullPointerException.class, () -> new SkinnedMesh(vb, ib, null, null));
        expect(NullPointerException.class, () -> new SkinnedMesh(null, ib, null, new Group()));
        expect(NullPointerException.class,
               () -> new SkinnedMesh(vb, (IndexBuffer) null, null, new Group()));
        expect(NullPointerException.class,
               () -> new SkinnedMesh(vb, (IndexBuffer[]) null, null, new Group()));
        expect(IllegalArgumentException.class,
               () -> new SkinnedMesh(vb, new IndexBuffer[0], null, new Group()));
        final Group owned = new Group();
        new Group().addChild(owned);
        expect(IllegalArgumentException.class, () -> new SkinnedMesh(vb, ib, null, owned));
        expect(IllegalArgumentException.class, () -> new SkinnedMesh(vb, ib, null, new World()));
    }

    @Test
    public void addTransformExceptions() {
        final Group skeleton = new Group();
        final SkinnedMesh m = skinned(skeleton);
        final Group b = bone(skeleton);
        expect(NullPointerException.class, () -> m.addTransform(null, 1, 0, 1));
        expect(IllegalArgumentException.class, () -> m.addTransform(new Group(), 1, 0, 1));
        expect(IllegalArgumentException.class, () -> m.addTransform(m, 1, 0, 1));
        expect(IllegalArgumentException.class, () -> m.addTransform(b, 0, 0, 1));
        expect(IllegalArgumentException.class, () -> m.addTransform(b, 1, 0, 0));
        expect(IndexOutOfBoundsException.class, () -> m.addTransform(b, 1, -1, 1));
        expect(IndexOutOfBoundsException.class, () -> m.addTransform(b, 1, 65535, 1));
        assertEquals(0, m.getBoneVertices(b, null, null));
        m.addTransform(b, 1, 65534, 1);
        m.addTransform(skeleton, 1, 0, 1);
        assertEquals(1, m.getBoneVertices(b, null, null));
    }

    @Test
    public void boneTransformIsCapturedOnFirstUse() {
        Group skeleton = new Group();
        SkinnedMesh m = skinned(skeleton);
        Group b = bone(skeleton);
        b.setTranslation(1, 2, 3);
        m.addTransform(b, 1, 0, 1);
        b.setTranslation(5, 5, 5);
        m.addTransform(b, 1, 1, 1);
        Transform t = new Transform();
        m.getBoneTransform(b, t);
        float[] rows = new float[16];
        t.get(rows);
        // inverse of translate(1, 2, 3)
        near("B", new float[] {1, 0, 0, -1, 0, 1, 0, -2, 0, 0, 1, -3, 0, 0, 0, 1}, rows);
    }

    @Test
    public void boneTransformExceptions() {
        final Group skeleton = new Group();
        final SkinnedMesh m = skinned(skeleton);
        final Group b = bone(skeleton);
        Transform t = new Transform();
        t.postScale(2, 2, 2);
        m.getBoneTransform(b, t); // never added: unchanged
        float[] rows = new float[16];
        t.get(rows);
        near("unchanged", new float[] {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1}, rows);
        expect(NullPointerException.class, () -> m.getBoneTransform(null, new Transform()));
        expect(NullPointerException.class, () -> m.getBoneTransform(b, null));
        expect(IllegalArgumentException.class,
               () -> m.getBoneTransform(new Group(), new Transform()));
    }

    @Test
    public void boneVertices() {
        final Group skeleton = new Group();
        final SkinnedMesh m = skinned(skeleton);
        final Group a = bone(skeleton), b = bone(skeleton);
        // a: 1 on 2..5; b: 3 on 4..6; a +1 on 5 -> v4: a 1/4, b 3/4; v5: a 2/5, b 3/5
        m.addTransform(a, 1, 2, 4);
        m.addTransform(b, 3, 4, 3);
        m.addTransform(a, 1, 5, 1);
        int[] idx = new int[5];
        float[] w = new float[5];
        assertEquals(4, m.getBoneVertices(a, idx, w));
        assertArrayEquals(new int[] {2, 3, 4, 5, 0}, idx);
        near("a", new float[] {1, 1, 0.25f, 0.4f, 0}, w);
        assertEquals(3, m.getBoneVertices(b, idx, w));
        near("b", new float[] {0.75f, 0.6f, 1}, new float[] {w[0], w[1], w[2]});
        assertEquals(4, m.getBoneVertices(a, null, w));
        assertEquals(4, m.getBoneVertices(a, idx, null));
        expect(IllegalArgumentException.class, () -> m.getBoneVertices(a, new int[3], new float[4]));
        expect(IllegalArgumentException.class, () -> m.getBoneVertices(a, new int[4], new float[3]));
        expect(IllegalArgumentException.class, () -> m.getBoneVertices(new Group(), null, null));
        expect(NullPointerException.class, () -> m.getBoneVertices(null, idx, w));
    }

    @Test
    public void bonesCannotBeRemoved() {
        final Group skeleton = new Group();
        SkinnedMesh m = skinned(skeleton);
        final Group arm = bone(skeleton);
        final Group hand = bone(arm);
        Group loose = bone(skeleton);
        m.addTransform(hand, 1, 0, 1);
        expect(IllegalArgumentException.class, () -> arm.removeChild(hand));
        expect(IllegalArgumentException.class, () -> skeleton.removeChild(arm));
        assertSame(arm, hand.getParent());
        skeleton.removeChild(loose);
        assertNull(loose.getParent());
    }

    @Test
    public void referencesEndWithTheSkeleton() {
        Group skeleton = new Group();
        SkinnedMesh m = skinned(skeleton);
        Object3D[] refs = new Object3D[3];
        assertEquals(3, m.getReferences(refs));
        assertSame(m.getVertexBuffer(), refs[0]);
        assertSame(m.getIndexBuffer(0), refs[1]);
        assertSame(skeleton, refs[2]);
        Group b = bone(skeleton);
        b.setUserID(42);
        assertSame(b, m.find(42));
    }

    @Test
    public void animateReachesTheSkeleton() {
        Group skeleton = new Group();
        SkinnedMesh m = skinned(skeleton);
        Group b = bone(skeleton);
        VertexBufferTest.hold(b, AnimationTrack.TRANSLATION, new float[] {4, 5, 6});
        VertexBufferTest.hold(m, AnimationTrack.SCALE, new float[] {2});
        VertexBufferTest.hold(m.getVertexBuffer(), AnimationTrack.ALPHA, new float[] {0});
        Group root = new Group();
        root.addChild(m);
        root.animate(0);
        near("bone", new float[] {4, 5, 6}, Check.translation(b));
        near("mesh", new float[] {2, 2, 2}, Check.scale(m));
        assertEquals(0, m.getVertexBuffer().getDefaultColor() >>> 24);
    }

    @Test
    public void duplicateHasItsOwnSkeleton() {
        final Group skeleton = new Group();
        SkinnedMesh m = skinned(skeleton);
        Group arm = bone(skeleton);
        final Group hand = bone(arm);
        hand.setUserID(7);
        hand.setTranslation(10, 0, 0);
        m.addTransform(hand, 1, 1, 1);
        final SkinnedMesh c = (SkinnedMesh) m.duplicate();
        assertNotSame(skeleton, c.getSkeleton());
        assertSame(c, c.getSkeleton().getParent());
        assertSame(m.getVertexBuffer(), c.getVertexBuffer());
        final Node chand = (Node) c.getSkeleton().find(7);
        assertNotNull(chand);
        assertNotSame(hand, chand);
        assertEquals(1, c.getBoneVertices(chand, null, null));
        Transform t = new Transform();
        c.getBoneTransform(chand, t);
        float[] rows = new float[16];
        t.get(rows);
        near("copied B", new float[] {1, 0, 0, -10, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, rows);
        expect(IllegalArgumentException.class, () -> c.getBoneVertices(hand, null, null));
        expect(IllegalArgumentException.class, () -> ((Group) chand.getParent()).removeChild(chand));
    }
}
