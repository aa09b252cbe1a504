package m3gtest;

import static m3gtest.Check.expect;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;

import javax.microedition.m3g.Group;
import javax.microedition.m3g.World;
import org.junit.Test;

/** semantics.md section 5.4. */
public class GroupTest {

    @Test
    public void children() {
        Group g = new Group();
        assertEquals(0, g.getChildCount());
        Group a = new Group();
        Group b = new Group();
        g.addChild(a);
        g.addChild(b);
        assertEquals(2, g.getChildCount());
        assertSame(a, g.getChild(0));
        assertSame(b, g.getChild(1));
        assertSame(g, a.getParent());
        g.addChild(a); // re-adding an existing child does nothing
        assertEquals(2, g.getChildCount());
        g.removeChild(a);
        assertEquals(1, g.getChildCount());
        assertSame(b, g.getChild(0));
        assertNull(a.getParent());
        Group other = new Group();
        other.addChild(a); // free again
        assertSame(other, a.getParent());
    }

    @Test
    public void removeIgnoresNullAndStrangers() {
        Group g = new Group();
        Group a = new Group();
        g.addChild(a);
        g.removeChild(null);
        g.removeChild(new Group());
        Group elsewhere = new Group();
        new Group().addChild(elsewhere);
        g.removeChild(elsewhere);
        assertEquals(1, g.getChildCount());
    }

    @Test
    public void addChildExceptions() {
        final Group g = new Group();
        expect(NullPointerException.class, () -> g.addChild(null));
        expect(IllegalArgumentException.class, () -> g.addChild(g));
        final Group owned = new Group();
        new Group().addChild(owned);
        expect(IllegalArgumentException.class, () -> g.addChild(owned));
        final Group child = new Group();
        final Group grandChild = new Group();
        g.addChild(child);
        child.addChild(grandChild);
        expect(IllegalArgumentException.class, () -> grandChild.addChild(g));
        expect(IllegalArgumentException.class, () -> child.addChild(g));
        expect(IllegalArgumentException.class, () -> g.addChild(new World()));
        assertEquals(1, g.getChildCount());
    }

    @Test
    public void getChildIndexChecks() {
        final Group g = new Group();
        expect(IndexOutOfBoundsException.class, () -> g.getChild(0));
        g.addChild(new Group());
        expect(IndexOutOfBoundsException.class, () -> g.getChild(1));
        expect(IndexOutOfBoundsException.class, () -> g.getChild(-1));
    }
}
