package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertArrayEquals;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotSame;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;

import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.Transform;
import javax.microedition.m3g.VertexArray;
import org.junit.Test;

/** VertexArray (api.txt) and Transform.transform(VertexArray, float[], boolean) (semantics 5.2). */
public class VertexArrayTest {

    @Test
    public void construction() {
        VertexArray a = new VertexArray(3, 2, 1);
        assertEquals(3, a.getVertexCount());
        assertEquals(2, a.getComponentCount());
        assertEquals(1, a.getComponentType());
        byte[] b = {9, 9, 9, 9, 9, 9};
        a.get(0, 3, b);
        assertArrayEquals("all zero at first", new byte[6], b);
        VertexArray big = new VertexArray(65535, 4, 2);
        assertEquals(65535, big.getVertexCount());
        assertEquals(4, big.getComponentCount());
        assertEquals(2, big.getComponentType());
    }

    @Test
    public void constructorExceptions() {
        expect(IllegalArgumentException.class, () -> new VertexArray(0, 3, 1));
        expect(IllegalArgumentException.class, () -> new VertexArray(65536, 3, 1));
        expect(IllegalArgumentException.class, () -> new VertexArray(1, 1, 1));
        expect(IllegalArgumentException.class, () -> new VertexArray(1, 5, 1));
        expect(IllegalArgumentException.class, () -> new VertexArray(1, 3, 0));
        expect(IllegalArgumentException.class, () -> new VertexArray(1, 3, 3));
    }

    @Test
    public void setAndGetBytes() {
        VertexArray a = new VertexArray(4, 3, 1);
        a.set(1, 2, new byte[] {1, -2, 3, 127, -128, 0, 55}); // the 7th is extra
        byte[] all = new byte[12];
        a.get(0, 4, all);
        assertArrayEquals(new byte[] {0, 0, 0, 1, -2, 3, 127, -128, 0, 0, 0, 0}, all);
        byte[] part = {9, 9, 9, 9};
        a.get(2, 1, part);
        assertArrayEquals("past the range untouched", new byte[] {127, -128, 0, 9}, part);
    }

    @Test
    public void setAndGetShorts() {
        VertexArray a = new VertexArray(2, 2, 2);
        a.set(0, 2, new short[] {-32768, 32767, -1, 1});
        short[] got = new short[4];
        a.get(0, 2, got);
        assertArrayEquals(new short[] {-32768, 32767, -1, 1}, got);
    }

    @Test
    public void setAndGetExceptions() {
        final VertexArray s = new VertexArray(3, 2, 2);
        final VertexArray b = new VertexArray(3, 2, 1);
        final short[] sv = new short[6];
        final byte[] bv = new byte[6];
        expect(NullPointerException.class, () -> s.set(0, 1, (short[]) null));
        expect(NullPointerException.class, () -> s.get(0, 1, (short[]) null));
        expect(NullPointerException.class, () -> b.set(0, 1, (byte[]) null));
        expect(NullPointerException.class, () -> b.get(0, 1, (byte[]) null));
        // The wrong component size for the call (the spec lead's engine: IllegalStateException).
        expect(IllegalStateException.class, () -> s.set(0, 1, bv));
        expect(IllegalStateException.class, () -> s.get(0, 1, bv));
        expect(IllegalStateException.class, () -> b.set(0, 1, sv));
        expect(IllegalStateException.class, () -> b.get(0, 1, sv));
        expect(IllegalArgumentException.class, () -> s.set(0, -1, sv));
        expect(IndexOutOfBoundsException.class, () -> s.set(-1, 1, sv));
        expect(IndexOutOfBoundsException.class, () -> s.set(2, 2, sv));
        expect(IndexOutOfBoundsException.class, () -> s.get(3, 1, sv));
        expect(IndexOutOfBoundsException.class, () -> b.get(1, 3, bv));
        expect(IllegalArgumentException.class, () -> s.set(0, 2, new short[3]));
        expect(IllegalArgumentException.class, () -> b.get(0, 3, new byte[5]));
        s.set(3, 0, new short[0]); // an empty range at the end is fine
    }

    @Test
    public void notAnimatable() {
        final VertexArray a = new VertexArray(1, 3, 1);
        final AnimationTrack t = new AnimationTrack(
            new KeyframeSequence(1, 3, KeyframeSequence.STEP), AnimationTrack.COLOR);
        expect(IllegalArgumentException.class, () -> a.addAnimationTrack(t));
        final AnimationTrack alpha = new AnimationTrack(
            new KeyframeSequence(1, 1, KeyframeSequence.STEP), AnimationTrack.ALPHA);
        expect(IllegalArgumentException.class, () -> a.addAnimationTrack(alpha));
    }

    @Test
    public void duplicateCopiesTheData() {
        VertexArray a = new VertexArray(2, 3, 2);
        a.set(0, 2, new short[] {1, 2, 3, -4, -5, -6});
        a.setUserID(12);
        VertexArray c = (VertexArray) a.duplicate();
        assertNotSame(a, c);
        assertEquals(12, c.getUserID());
        assertEquals(2, c.getVertexCount());
        a.set(0, 1, new short[] {0, 0, 0});
        short[] got = new short[6];
        c.get(0, 2, got);
        assertArrayEquals(new short[] {1, 2, 3, -4, -5, -6}, got);
        assertEquals(0, a.getReferences(null));
        a.setUserID(5);
        assertSame(a, a.find(5));
        assertNull(a.find(6));
        Object3D[] none = new Object3D[0];
        assertEquals(0, a.getReferences(none));
    }

    @Test
    public void transformWithAndWithoutW() {
        // [2 0 0 10; 0 3 0 20; 0 0 4 30; 0 0 0 1]
        Transform t = new Transform();
        t.set(new float[] {2, 0, 0, 10, 0, 3, 0, 20, 0, 0, 4, 30, 0, 0, 0, 1});
        VertexArray a = new VertexArray(2, 3, 2);
        a.set(0, 2, new short[] {1, 2, 3, -1, 0, 5});
        float[] out = new float[9];
        out[8] = -7;
        t.transform(a, out, true);
        // (1,2,3,1) -> (12, 26, 42, 1); (-1,0,5,1) -> (8, 20, 50, 1)
        near("W", new float[] {12, 26, 42, 1, 8, 20, 50, 1, -7}, out);
        t.transform(a, out, false);
        // (x,y,z,0): no translation: (2, 6, 12, 0), (-2, 0, 20, 0)
        near("no W", new float[] {2, 6, 12, 0, -2, 0, 20, 0, -7}, out);
    }

    @Test
    public void transformTwoComponentsUsesZeroZ() {
        // [1 2 3 4; 5 6 7 8; 9 10 11 12; 13 14 15 16] times (1, -1, 0, 1):
        // 1-2+4 = 3, 5-6+8 = 7, 9-10+12 = 11, 13-14+16 = 15
        Transform t = new Transform();
        t.set(new float[] {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
        VertexArray a = new VertexArray(1, 2, 1);
        a.set(0, 1, new byte[] {1, -1});
        float[] out = new float[4];
        t.transform(a, out, true);
        near("2 components", new float[] {3, 7, 11, 15}, out);
    }

    @Test
    public void transformExceptions() {
        final Transform t = new Transform();
        final VertexArray a = new VertexArray(2, 3, 1);
        expect(NullPointerException.class, () -> t.transform((VertexArray) null, new float[8], true));
        expect(NullPointerException.class, () -> t.transform(a, null, true));
        final float[] shortOut = {9, 9, 9, 9, 9, 9, 9};
        expect(IllegalArgumentException.class, () -> t.transform(a, shortOut, true));
        assertEquals(9f, shortOut[0], 0f);
        expect(IllegalArgumentException.class,
               () -> t.transform(new VertexArray(1, 4, 2), new float[4], false));
    }
}
