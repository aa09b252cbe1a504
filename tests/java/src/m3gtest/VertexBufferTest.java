package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotSame;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.VertexArray;
import javax.microedition.m3g.VertexBuffer;
import org.junit.Test;

/** VertexBuffer (api.txt; semantics 2.1, 2.2: default COLOR/ALPHA as (byte)(255 clamp(x) + 0.5)). */
public class VertexBufferTest {

    static void hold(Object3D target, int property, float[] value) {
        KeyframeSequence ks = new KeyframeSequence(1, value.length, KeyframeSequence.STEP);
        ks.setKeyframe(0, 0, value);
        AnimationTrack t = new AnimationTrack(ks, property);
        t.setController(new AnimationController());
        target.addAnimationTrack(t);
    }

    @Test
    public void defaults() {
        VertexBuffer vb = new VertexBuffer();
        assertEquals(0, vb.getVertexCount());
        assertEquals(0xFFFFFFFF, vb.getDefaultColor());
        float[] sb = {-9, -9, -9, -9};
        assertNull(vb.getPositions(sb));
        assertEquals("no positions: untouched", -9f, sb[0], 0f);
        assertNull(vb.getNormals());
        assertNull(vb.getColors());
        assertNull(vb.getTexCoords(0, null));
        assertNull(vb.getTexCoords(1, sb));
        assertEquals(0, vb.getReferences(null));
    }

    @Test
    public void positions() {
        VertexBuffer vb = new VertexBuffer();
        VertexArray p = new VertexArray(5, 3, 2);
        vb.setPositions(p, 0.5f, new float[] {1.5f, -2, 3.25f});
        assertEquals(5, vb.getVertexCount());
        float[] sb = new float[5];
        sb[4] = 42;
        assertSame(p, vb.getPositions(sb));
        near("scale, bias", new float[] {0.5f, 1.5f, -2, 3.25f, 42}, sb);
        assertSame(p, vb.getPositions(null));
        vb.setPositions(p, 2, null);
        vb.getPositions(sb);
        near("null bias = 0", new float[] {2, 0, 0, 0, 42}, sb);
        vb.setPositions(null, 1, null);
        assertNull(vb.getPositions(null));
        assertEquals(0, vb.getVertexCount());
    }

    @Test
    public void positionsExceptions() {
        final VertexBuffer vb = new VertexBuffer();
        final VertexArray ok = new VertexArray(2, 3, 1);
        expect(IllegalArgumentException.class,
               () -> vb.setPositions(new VertexArray(2, 2, 1), 1, null));
        expect(IllegalArgumentException.class,
               () -> vb.setPositions(new VertexArray(2, 4, 2), 1, null));
        expect(IllegalArgumentException.class, () -> vb.setPositions(ok, 1, new float[2]));
        vb.setPositions(ok, 1, null);
        expect(IllegalArgumentException.class, () -> vb.getPositions(new float[3]));
    }

    @Test
    public void normalsAndColors() {
        final VertexBuffer vb = new VertexBuffer();
        VertexArray n = new VertexArray(2, 3, 2);
        vb.setNormals(n);
        assertSame(n, vb.getNormals());
        expect(IllegalArgumentException.class, () -> vb.setNormals(new VertexArray(2, 2, 1)));
        expect(IllegalArgumentException.class, () -> vb.setNormals(new VertexArray(2, 4, 1)));
        VertexArray rgb = new VertexArray(2, 3, 1);
        VertexArray rgba = new VertexArray(2, 4, 1);
        vb.setColors(rgb);
        assertSame(rgb, vb.getColors());
        vb.setColors(rgba);
        assertSame(rgba, vb.getColors());
        expect(IllegalArgumentException.class, () -> vb.setColors(new VertexArray(2, 3, 2)));
        expect(IllegalArgumentException.class, () -> vb.setColors(new VertexArray(2, 2, 1)));
        vb.setColors(null);
        assertNull(vb.getColors());
        vb.setNormals(null);
        assertNull(vb.getNormals());
    }

    @Test
    public void texCoords() {
        final VertexBuffer vb = new VertexBuffer();
        VertexArray t2 = new VertexArray(3, 2, 2);
        VertexArray t3 = new VertexArray(3, 3, 1);
        vb.setTexCoords(0, t2, 2, new float[] {0.25f, 0.5f});
        vb.setTexCoords(1, t3, 4, new float[] {0.25f, 0.5f, 0.75f});
        float[] sb = {-9, -9, -9, -9};
        assertSame(t2, vb.getTexCoords(0, sb));
        near("2 components", new float[] {2, 0.25f, 0.5f, -9}, sb);
        assertSame(t3, vb.getTexCoords(1, sb));
        near("3 components", new float[] {4, 0.25f, 0.5f, 0.75f}, sb);
        vb.setTexCoords(1, t3, 1, null);
        vb.getTexCoords(1, sb);
        near("null bias", new float[] {1, 0, 0, 0}, sb);
        expect(IllegalArgumentException.class, () -> vb.getTexCoords(1, new float[3]));
        expect(IllegalArgumentException.class, () -> vb.getTexCoords(0, new float[2]));
        expect(IndexOutOfBoundsException.class, () -> vb.setTexCoords(2, t2, 1, null));
        expect(IndexOutOfBoundsException.class, () -> vb.setTexCoords(-1, t2, 1, null));
        expect(IndexOutOfBoundsException.class, () -> vb.getTexCoords(2, null));
        expect(IndexOutOfBoundsException.class, () -> vb.getTexCoords(-1, null));
        expect(IllegalArgumentException.class,
               () -> vb.setTexCoords(0, new VertexArray(3, 4, 1), 1, null));
        expect(IllegalArgumentException.class, () -> vb.setTexCoords(1, t3, 1, new float[2]));
        vb.setTexCoords(0, null, 1, null);
        assertNull(vb.getTexCoords(0, sb));
    }

    @Test
    public void vertexCountRule() {
        final VertexBuffer vb = new VertexBuffer();
        final VertexArray p4 = new VertexArray(4, 3, 2);
        VertexArray p5 = new VertexArray(5, 3, 2);
        vb.setPositions(p4, 1, null);
        vb.setPositions(p5, 1, null); // replacing the only array
        assertEquals(5, vb.getVertexCount());
        expect(IllegalArgumentException.class, () -> vb.setNormals(new VertexArray(4, 3, 1)));
        vb.setColors(new VertexArray(5, 4, 1));
        expect(IllegalArgumentException.class, () -> vb.setPositions(p4, 1, null));
        assertSame(p5, vb.getPositions(null));
        vb.setPositions(null, 1, null);
        vb.setColors(null);
        assertEquals(0, vb.getVertexCount());
        vb.setNormals(new VertexArray(4, 3, 1));
        assertEquals(4, vb.getVertexCount());
    }

    @Test
    public void defaultColor() {
        VertexBuffer vb = new VertexBuffer();
        vb.setDefaultColor(0x80FF4001);
        assertEquals(0x80FF4001, vb.getDefaultColor());
        vb.setDefaultColor(0);
        assertEquals(0, vb.getDefaultColor());
    }

    @Test
    public void referencesDuplicateAndFind() {
        VertexBuffer vb = new VertexBuffer();
        VertexArray p = new VertexArray(2, 3, 2), n = new VertexArray(2, 3, 1),
                    c = new VertexArray(2, 3, 1), t1 = new VertexArray(2, 2, 1);
        vb.setTexCoords(1, t1, 1, null);
        vb.setColors(c);
        vb.setNormals(n);
        vb.setPositions(p, 3, new float[] {1, 2, 3});
        Object3D[] refs = new Object3D[4];
        assertEquals(4, vb.getReferences(refs));
        assertSame(p, refs[0]);
        assertSame(n, refs[1]);
        assertSame(c, refs[2]);
        assertSame(t1, refs[3]);
        t1.setUserID(8);
        assertSame(t1, vb.find(8));
        vb.setDefaultColor(0x11223344);
        VertexBuffer d = (VertexBuffer) vb.duplicate();
        assertNotSame(vb, d);
        assertSame(p, d.getPositions(null)); // shared, not copied
        assertSame(t1, d.getTexCoords(1, null));
        assertEquals(0x11223344, d.getDefaultColor());
        float[] sb = new float[4];
        d.getPositions(sb);
        near("copied scale/bias", new float[] {3, 1, 2, 3}, sb);
    }

    @Test
    public void animatesDefaultColorAndAlpha() {
        VertexBuffer vb = new VertexBuffer();
        vb.setDefaultColor(0);
        // COLOR (0.5, 0.2, 1.0): 128, 51 (51.5 truncated), 255; ALPHA 0.25: 64.25 -> 64
        hold(vb, AnimationTrack.COLOR, new float[] {0.5f, 0.2f, 1.0f});
        hold(vb, AnimationTrack.ALPHA, new float[] {0.25f});
        assertEquals(Integer.MAX_VALUE, vb.animate(0));
        assertEquals(0x408033FF, vb.getDefaultColor());
    }

    @Test
    public void animationClamps() {
        VertexBuffer vb = new VertexBuffer();
        // (-0.5, 1.5, 0.998) -> 0, 255, 254 (0.998 * 255 + 0.5 = 254.99); alpha 0.002 -> 1
        hold(vb, AnimationTrack.COLOR, new float[] {-0.5f, 1.5f, 0.998f});
        hold(vb, AnimationTrack.ALPHA, new float[] {0.002f});
        vb.animate(10);
        assertEquals(0x0100FFFE, vb.getDefaultColor());
    }

    @Test
    public void onlyColorAndAlphaAreAnimatable() {
        final VertexBuffer vb = new VertexBuffer();
        final AnimationTrack t = new AnimationTrack(
            new KeyframeSequence(1, 3, KeyframeSequence.STEP), AnimationTrack.TRANSLATION);
        expect(IllegalArgumentException.class, () -> vb.addAnimationTrack(t));
        final AnimationTrack m = new AnimationTrack(
            new KeyframeSequence(1, 2, KeyframeSequence.STEP), AnimationTrack.MORPH_WEIGHTS);
        expect(IllegalArgumentException.class, () -> vb.addAnimationTrack(m));
        hold(vb, AnimationTrack.COLOR, new float[] {0, 0, 0});
        assertTrue(vb.getAnimationTrackCount() == 1);
    }
}
