package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertFalse;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.Group;
import javax.microedition.m3g.Node;
import javax.microedition.m3g.Transform;
import org.junit.Test;

/** semantics.md section 5.3 (alignment has its own suite: AlignmentTest). */
public class NodeTest {

    @Test
    public void constants() {
        assertEquals(144, Node.NONE);
        assertEquals(145, Node.ORIGIN);
        assertEquals(146, Node.X_AXIS);
        assertEquals(147, Node.Y_AXIS);
        assertEquals(148, Node.Z_AXIS);
    }

    @Test
    public void defaults() {
        Group n = new Group();
        near("alpha", 1, n.getAlphaFactor());
        assertTrue(n.isRenderingEnabled());
        assertTrue(n.isPickingEnabled());
        assertEquals(-1, n.getScope());
        assertNull(n.getParent());
    }

    @Test
    public void setters() {
        Group n = new Group();
        n.setRenderingEnable(false);
        assertFalse(n.isRenderingEnabled());
        n.setPickingEnable(false);
        assertFalse(n.isPickingEnabled());
        assertTrue("independent flags", !n.isRenderingEnabled() && !n.isPickingEnabled());
        n.setRenderingEnable(true);
        assertTrue(n.isRenderingEnabled());
        n.setScope(0x5a);
        assertEquals(0x5a, n.getScope());
        n.setScope(0);
        assertEquals(0, n.getScope());
    }

    @Test
    public void alphaFactor() {
        final Group n = new Group();
        n.setAlphaFactor(0);
        near("0", 0, n.getAlphaFactor());
        n.setAlphaFactor(1);
        near("1", 1, n.getAlphaFactor());
        n.setAlphaFactor(0.3f);
        // 16-bit fixed point: round(0.3 * 65535) / 65535.
        assertEquals(Math.round(0.3 * 65535) / 65535.0, n.getAlphaFactor(), 1e-6);
        expect(IllegalArgumentException.class, () -> n.setAlphaFactor(-0.01f));
        expect(IllegalArgumentException.class, () -> n.setAlphaFactor(1.01f));
        assertEquals("unchanged", Math.round(0.3 * 65535) / 65535.0, n.getAlphaFactor(), 1e-6);
    }

    @Test
    public void getTransformTo() {
        Group root = new Group();
        Group a = new Group();
        Group b = new Group();
        root.addChild(a);
        root.addChild(b);
        a.setTranslation(1, 0, 0);
        b.setTranslation(0, 2, 0);
        Transform t = new Transform();
        assertTrue(a.getTransformTo(b, t));
        // p_b = B^-1 A p_a: a's origin is at (1, -2, 0) in b's coordinates.
        float[] p = {0, 0, 0, 1};
        t.transform(p);
        near("a -> b", new float[] {1, -2, 0, 1}, p);

        assertTrue(a.getTransformTo(a, t));
        p = new float[] {3, 4, 5, 1};
        t.transform(p);
        near("self", new float[] {3, 4, 5, 1}, p);

        assertTrue(a.getTransformTo(root, t));
        p = new float[] {0, 0, 0, 1};
        t.transform(p);
        near("a -> root", new float[] {1, 0, 0, 1}, p);
    }

    @Test
    public void getTransformToAnUnrelatedNode() {
        Group a = new Group();
        Group b = new Group();
        Transform t = new Transform();
        t.postTranslate(7, 7, 7);
        assertFalse(a.getTransformTo(b, t));
        float[] p = {0, 0, 0, 1};
        t.transform(p);
        near("left unchanged", new float[] {7, 7, 7, 1}, p);
    }

    @Test
    public void getTransformToExceptions() {
        Group root = new Group();
        final Group a = new Group();
        final Group b = new Group();
        root.addChild(a);
        root.addChild(b);
        expect(NullPointerException.class, () -> a.getTransformTo(null, new Transform()));
        expect(NullPointerException.class, () -> a.getTransformTo(b, null));
        b.setScale(0, 0, 0);
        expect(ArithmeticException.class, () -> a.getTransformTo(b, new Transform()));
    }
}
