package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;

import javax.microedition.m3g.Camera;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.Node;
import javax.microedition.m3g.World;
import org.junit.Test;

/**
 * Node alignment (include/m3g/node.h; semantics.md 5.3). Rotations by hand:
 * R_y(a) (x,y,z) = (x cos a + z sin a, y, -x sin a + z cos a).
 */
public class AlignmentTest {

    @Test
    public void defaultsAndGetterChecks() {
        final Group g = new Group();
        assertEquals(Node.NONE, g.getAlignmentTarget(Node.Z_AXIS));
        assertEquals(Node.NONE, g.getAlignmentTarget(Node.Y_AXIS));
        assertNull(g.getAlignmentReference(Node.Z_AXIS));
        assertNull(g.getAlignmentReference(Node.Y_AXIS));
        expect(IllegalArgumentException.class, () -> g.getAlignmentTarget(Node.X_AXIS));
        expect(IllegalArgumentException.class, () -> g.getAlignmentReference(Node.ORIGIN));
    }

    @Test
    public void setAlignmentAndIdentity() {
        Group n = new Group();
        Group a = new Group();
        Camera b = new Camera();
        n.setAlignment(a, Node.ORIGIN, b, Node.X_AXIS);
        assertSame(a, n.getAlignmentReference(Node.Z_AXIS));
        assertSame(b, n.getAlignmentReference(Node.Y_AXIS));
        assertEquals(Node.ORIGIN, n.getAlignmentTarget(Node.Z_AXIS));
        assertEquals(Node.X_AXIS, n.getAlignmentTarget(Node.Y_AXIS));
        n.setAlignment(a, Node.NONE, null, Node.Z_AXIS); // NONE stores no reference
        assertNull(n.getAlignmentReference(Node.Z_AXIS));
        assertNull(n.getAlignmentReference(Node.Y_AXIS));
        assertEquals(Node.Z_AXIS, n.getAlignmentTarget(Node.Y_AXIS));
        assertEquals(0, n.getReferences(null)); // not listed
    }

    @Test
    public void setAlignmentExceptions() {
        final Group n = new Group();
        final Group a = new Group();
        n.setAlignment(a, Node.ORIGIN, null, Node.NONE);
        expect(IllegalArgumentException.class, () -> n.setAlignment(a, 143, null, Node.NONE));
        expect(IllegalArgumentException.class, () -> n.setAlignment(a, Node.NONE, null, 149));
        expect(IllegalArgumentException.class, () -> n.setAlignment(n, Node.ORIGIN, null, Node.NONE));
        expect(IllegalArgumentException.class, () -> n.setAlignment(null, Node.NONE, n, Node.ORIGIN));
        expect(IllegalArgumentException.class, () -> n.setAlignment(a, Node.Y_AXIS, a, Node.Y_AXIS));
        expect(IllegalArgumentException.class,
               () -> n.setAlignment(null, Node.ORIGIN, null, Node.ORIGIN));
        assertSame(a, n.getAlignmentReference(Node.Z_AXIS)); // unchanged
        assertEquals(Node.ORIGIN, n.getAlignmentTarget(Node.Z_AXIS));
    }

    @Test
    public void alignZToOrigin() {
        World w = new World();
        Group n = new Group();
        Group r = new Group();
        w.addChild(n);
        w.addChild(r);
        r.setTranslation(5, 0, 0);
        n.setAlignment(r, Node.ORIGIN, null, Node.NONE);
        w.align(null);
        // +Z -> +X: R_y(90) (0,0,1) = (1,0,0)
        near("orientation", new float[] {90, 0, 1, 0}, Check.orientation(n));
    }

    @Test
    public void alignWithTheReferenceArgument() {
        World w = new World();
        Group n = new Group();
        Camera cam = new Camera();
        w.addChild(n);
        w.addChild(cam);
        n.setTranslation(4, 0, 0);
        cam.setTranslation(4, 0, -3); // straight down -Z from n
        n.setAlignment(null, Node.ORIGIN, null, Node.NONE);
        w.align(cam);
        // +Z -> -Z: a half turn
        near("angle", 180, Check.orientation(n)[0]);
        // null argument: the node align is called on (w's origin, at -X from n):
        // R_y(-90) (0,0,1) = (-1,0,0)
        w.align(null);
        near("orientation", new float[] {90, 0, -1, 0}, Check.orientation(n));
    }

    @Test
    public void alignYWithZ() {
        World w = new World();
        Group n = new Group();
        Group rz = new Group();
        Group ry = new Group();
        w.addChild(n);
        w.addChild(rz);
        w.addChild(ry);
        rz.setTranslation(0, 0, 5);
        ry.setTranslation(3, 0, 0);
        n.setAlignment(rz, Node.ORIGIN, ry, Node.ORIGIN);
        n.align(null);
        // Z stays; +Y -> +X about Z: R_z(-90)
        near("orientation", new float[] {90, 0, 0, -1}, Check.orientation(n));
    }

    @Test
    public void alignExceptions() {
        final World w = new World();
        final Group n = new Group();
        final Group below = new Group();
        w.addChild(n);
        n.addChild(below);
        expect(IllegalArgumentException.class, () -> n.align(new Group())); // another scene
        n.setAlignment(below, Node.ORIGIN, null, Node.NONE);
        expect(IllegalStateException.class, () -> w.align(null)); // reference below
        n.setAlignment(new Group(), Node.ORIGIN, null, Node.NONE);
        expect(IllegalStateException.class, () -> w.align(null)); // another scene
        n.setAlignment(null, Node.ORIGIN, null, Node.NONE);
        expect(IllegalStateException.class, () -> n.align(null)); // itself as the reference
        expect(IllegalStateException.class, () -> n.align(n));
        w.align(null); // w stands in: fine
    }

    @Test
    public void duplicateRemapsInsideReferences() {
        Group g = new Group();
        Group a = new Group();
        Group b = new Group();
        Group outside = new Group();
        g.addChild(a);
        g.addChild(b);
        a.setAlignment(b, Node.ORIGIN, outside, Node.Y_AXIS);
        Group copy = (Group) g.duplicate();
        Node a2 = copy.getChild(0);
        assertSame(copy.getChild(1), a2.getAlignmentReference(Node.Z_AXIS));
        assertSame(outside, a2.getAlignmentReference(Node.Y_AXIS));
        assertSame(b, a.getAlignmentReference(Node.Z_AXIS));
    }
}
