package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;

import javax.microedition.m3g.Transform;
import org.junit.Test;

/** semantics.md section 5.2: row-major get/set, column vectors, post-multiplication. */
public class TransformTest {

    private static final float[] IDENTITY = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

    private static float[] get(Transform t) {
        float[] m = new float[16];
        t.get(m);
        return m;
    }

    private static float[] apply(Transform t, float... v) {
        float[] out = v.clone();
        t.transform(out);
        return out;
    }

    @Test
    public void identityByDefault() {
        near("default", IDENTITY, get(new Transform()));
        Transform t = new Transform();
        t.postTranslate(1, 2, 3);
        t.setIdentity();
        near("setIdentity", IDENTITY, get(t));
    }

    @Test
    public void setAndGetAreRowMajor() {
        float[] m = new float[16];
        for (int i = 0; i < 16; i++) {
            m[i] = i + 1;
        }
        Transform t = new Transform();
        t.set(m);
        near("round trip", m, get(t));
        float[] big = new float[20];
        t.get(big); // longer arrays are fine
        // Element (row r, column c) is index 4r + c: a translation lives in column 3.
        t.set(new float[] {1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1});
        near("M v", new float[] {5, 6, 7, 1}, apply(t, 0, 0, 0, 1));
    }

    @Test
    public void copies() {
        Transform a = new Transform();
        a.postScale(2, 3, 4);
        Transform b = new Transform(a);
        near("copy constructor", get(a), get(b));
        a.setIdentity();
        near("independent copy", new float[] {2, 3, 4, 1}, apply(b, 1, 1, 1, 1));
        Transform c = new Transform();
        c.set(b);
        near("set(Transform)", get(b), get(c));
    }

    @Test
    public void postOperations() {
        Transform t = new Transform();
        t.postTranslate(1, 2, 3);
        near("postTranslate",
             new float[] {1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1}, get(t));
        t.postScale(2, 2, 2); // T * S: scale first, then translate
        near("T S v", new float[] {3, 4, 5, 1}, apply(t, 1, 1, 1, 1));

        Transform r = new Transform();
        r.postRotate(90, 0, 0, 1);
        near("Rz(90)", new float[] {0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, get(r));
        Transform q = new Transform();
        q.postRotateQuat(0, 0, 2, 2); // normalised first: 90 degrees about z
        near("quaternion", get(r), get(q));
        Transform axis = new Transform();
        axis.postRotate(90, 0, 0, 5); // the axis is normalised too
        near("unnormalised axis", get(r), get(axis));

        Transform a = new Transform();
        a.postTranslate(1, 0, 0);
        Transform b = new Transform();
        b.postScale(2, 2, 2);
        a.postMultiply(b); // this = this * b
        near("A B v", new float[] {3, 0, 0, 1}, apply(a, 1, 0, 0, 1));
        a.postMultiply(a); // aliasing
        near("(A B)(A B) v", new float[] {7, 0, 0, 1}, apply(a, 1, 0, 0, 1));
    }

    @Test
    public void invertAndTranspose() {
        Transform t = new Transform();
        t.postTranslate(1, 2, 3);
        t.postScale(2, 4, 8);
        Transform inv = new Transform(t);
        inv.invert();
        near("inverse", new float[] {1, 1, 1, 1}, apply(inv, 3, 6, 11, 1));
        Transform tr = new Transform();
        tr.set(new float[] {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
        tr.transpose();
        near("transpose", new float[] {1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16},
             get(tr));
    }

    @Test
    public void transformManyVectors() {
        Transform t = new Transform();
        t.postTranslate(1, 0, 0);
        float[] v = new float[4 * 3000]; // more than one chunk inside the glue
        for (int i = 0; i < 3000; i++) {
            v[4 * i] = i;
            v[4 * i + 3] = 1;
        }
        t.transform(v);
        for (int i = 0; i < 3000; i++) {
            Check.near("x of vector " + i, i + 1, v[4 * i]);
        }
        t.transform(new float[0]);
    }

    @Test
    public void exceptions() {
        final Transform t = new Transform();
        expect(NullPointerException.class, () -> t.get(null));
        expect(IllegalArgumentException.class, () -> t.get(new float[15]));
        expect(NullPointerException.class, () -> t.set((float[]) null));
        expect(IllegalArgumentException.class, () -> t.set(new float[15]));
        expect(NullPointerException.class, () -> t.set((Transform) null));
        expect(NullPointerException.class, () -> new Transform(null));
        expect(NullPointerException.class, () -> t.postMultiply(null));
        expect(NullPointerException.class, () -> t.transform(null));
        expect(IllegalArgumentException.class, () -> t.transform(new float[5]));
        expect(IllegalArgumentException.class, () -> t.transform(new float[3]));
        expect(IllegalArgumentException.class, () -> t.postRotate(30, 0, 0, 0));
        t.postRotate(0, 0, 0, 0); // angle 0: no axis needed
        expect(IllegalArgumentException.class, () -> t.postRotateQuat(0, 0, 0, 0));
        near("unchanged by the refusals", IDENTITY, get(t));

        final Transform singular = new Transform();
        singular.postScale(0, 1, 1);
        expect(ArithmeticException.class, () -> singular.invert());
    }
}
