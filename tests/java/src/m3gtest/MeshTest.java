package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertFalse;
import static org.junit.Assert.assertNotSame;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;

import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Appearance;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.IndexBuffer;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Material;
import javax.microedition.m3g.Mesh;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.TriangleStripArray;
import javax.microedition.m3g.VertexArray;
import javax.microedition.m3g.VertexBuffer;
import org.junit.Test;

/** Mesh (api.txt; semantics 2.1 Node properties only, 4 VertexBuffer then each Appearance). */
public class MeshTest {

    static VertexBuffer vertices() {
        VertexArray p = new VertexArray(4, 3, 2);
        p.set(0, 4, new short[] {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
        VertexBuffer vb = new VertexBuffer();
        vb.setPositions(p, 1, null);
        return vb;
    }

    static TriangleStripArray strip(int first) {
        return new TriangleStripArray(first, new int[] {3});
    }

    @Test
    public void oneSubmesh() {
        VertexBuffer vb = vertices();
        TriangleStripArray ib = strip(0);
        Appearance ap = new Appearance();
        Mesh m = new Mesh(vb, ib, ap);
        assertEquals(1, m.getSubmeshCount());
        assertSame(vb, m.getVertexBuffer());
        assertSame(ib, m.getIndexBuffer(0));
        assertSame(ap, m.getAppearance(0));
        assertNull(m.getParent());
        assertEquals(-1, m.getScope());
        Mesh bare = new Mesh(vb, ib, null);
        assertNull(bare.getAppearance(0));
    }

    @Test
    public void severalSubmeshes() {
        VertexBuffer vb = vertices();
        IndexBuffer[] ibs = {strip(0), strip(1)};
        Appearance a = new Appearance();
        Mesh m = new Mesh(vb, ibs, new Appearance[] {null, a, a}); // the 3rd is ignored
        assertEquals(2, m.getSubmeshCount());
        assertSame(ibs[1], m.getIndexBuffer(1));
        assertNull(m.getAppearance(0));
        assertSame(a, m.getAppearance(1));
        Mesh none = new Mesh(vb, ibs, null);
        assertNull(none.getAppearance(1));
    }

    @Test
    public void constructorExceptions() {
        final VertexBuffer vb = vertices();
        final TriangleStripArray ib = strip(0);
        final Appearance a = new Appearance();
        expect(NullPointerException.class, () -> new Mesh(null, ib, a));
        expect(NullPointerException.class, () -> new Mesh(vb, (IndexBuffer) null, a));
        expect(NullPointerException.class, () -> new Mesh(vb, (IndexBuffer[]) null, null));
        expect(NullPointerException.class,
               () -> new Mesh(vb, new IndexBuffer[] {ib, null}, new Appearance[2]));
        expect(IllegalArgumentException.class,
               () -> new Mesh(vb, new IndexBuffer[0], new Appearance[0]));
        expect(IllegalArgumentException.class,
               () -> new Mesh(vb, new IndexBuffer[] {ib, ib}, new Appearance[] {a}));
    }

    @Test
    public void appearances() {
        final Mesh m = new Mesh(vertices(), new IndexBuffer[] {strip(0), strip(1)}, null);
        Appearance a = new Appearance();
        m.setAppearance(1, a);
        assertSame(a, m.getAppearance(1));
        assertNull(m.getAppearance(0));
        m.setAppearance(1, null);
        assertNull(m.getAppearance(1));
        expect(IndexOutOfBoundsException.class, () -> m.getAppearance(2));
        expect(IndexOutOfBoundsException.class, () -> m.getAppearance(-1));
        expect(IndexOutOfBoundsException.class, () -> m.setAppearance(2, null));
        expect(IndexOutOfBoundsException.class, () -> m.setAppearance(-1, null));
        expect(IndexOutOfBoundsException.class, () -> m.getIndexBuffer(2));
        expect(IndexOutOfBoundsException.class, () -> m.getIndexBuffer(-1));
    }

    @Test
    public void referencesAndFind() {
        VertexBuffer vb = vertices();
        TriangleStripArray i0 = strip(0), i1 = strip(1);
        Appearance a = new Appearance();
        Mesh m = new Mesh(vb, new IndexBuffer[] {i0, i1}, new Appearance[] {null, a});
        Object3D[] refs = new Object3D[4];
        assertEquals(4, m.getReferences(refs));
        assertSame(vb, refs[0]);
        assertSame(i0, refs[1]);
        assertSame(i1, refs[2]);
        assertSame(a, refs[3]);
        a.setUserID(3);
        vb.getPositions(null).setUserID(4);
        assertSame(a, m.find(3));
        assertSame(vb.getPositions(null), m.find(4));
    }

    @Test
    public void duplicateSharesTheParts() {
        VertexBuffer vb = vertices();
        Appearance a = new Appearance();
        Mesh m = new Mesh(vb, strip(0), a);
        Group parent = new Group();
        parent.addChild(m);
        m.setTranslation(1, 2, 3);
        Mesh c = (Mesh) m.duplicate();
        assertNotSame(m, c);
        assertNull(c.getParent());
        assertSame(vb, c.getVertexBuffer());
        assertSame(a, c.getAppearance(0));
        near("translation", new float[] {1, 2, 3}, Check.translation(c));
        c.setAppearance(0, null);
        assertSame(a, m.getAppearance(0));
    }

    @Test
    public void nodePropertiesOnly() {
        final Mesh m = new Mesh(vertices(), strip(0), null);
        VertexBufferTest.hold(m, AnimationTrack.TRANSLATION, new float[] {1, 2, 3});
        VertexBufferTest.hold(m, AnimationTrack.VISIBILITY, new float[] {0.4f});
        m.animate(0);
        near("translation", new float[] {1, 2, 3}, Check.translation(m));
        assertFalse(m.isRenderingEnabled());
        final AnimationTrack color = new AnimationTrack(
            new KeyframeSequence(1, 3, KeyframeSequence.STEP), AnimationTrack.COLOR);
        expect(IllegalArgumentException.class, () -> m.addAnimationTrack(color));
        final AnimationTrack morph = new AnimationTrack(
            new KeyframeSequence(1, 1, KeyframeSequence.STEP), AnimationTrack.MORPH_WEIGHTS);
        expect(IllegalArgumentException.class, () -> m.addAnimationTrack(morph));
    }

    @Test
    public void animateFollowsVertexBufferThenAppearances() {
        VertexBuffer vb = vertices();
        Appearance a0 = new Appearance(), a1 = new Appearance();
        Material m0 = new Material(), m1 = new Material();
        a0.setMaterial(m0);
        a1.setMaterial(m1);
        Mesh mesh = new Mesh(vb, new IndexBuffer[] {strip(0), strip(1)}, new Appearance[] {a0, a1});
        Group root = new Group();
        root.addChild(mesh);
        VertexBufferTest.hold(vb, AnimationTrack.COLOR, new float[] {1, 0, 0});
        VertexBufferTest.hold(m0, AnimationTrack.SHININESS, new float[] {200}); // clamped to 128
        VertexBufferTest.hold(m1, AnimationTrack.SHININESS, new float[] {7});
        root.animate(0);
        assertEquals(0xFFFF0000, vb.getDefaultColor());
        assertEquals(128f, m0.getShininess(), 0f);
        assertEquals(7f, m1.getShininess(), 0f);
    }

    @Test
    public void setAppearanceChangesWhatAnimateReaches() {
        Mesh mesh = new Mesh(vertices(), strip(0), null);
        Appearance a = new Appearance();
        Material mat = new Material();
        a.setMaterial(mat);
        VertexBufferTest.hold(mat, AnimationTrack.SHININESS, new float[] {9});
        mesh.animate(0);
        assertEquals("not reached", 0f, mat.getShininess(), 0f);
        mesh.setAppearance(0, a);
        mesh.animate(0);
        assertEquals(9f, mat.getShininess(), 0f);
    }
}
