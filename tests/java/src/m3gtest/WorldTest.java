package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.Group;
import javax.microedition.m3g.World;
import org.junit.Test;

/** semantics.md section 5.5 (camera and background come later). */
public class WorldTest {

    @Test
    public void defaults() {
        World w = new World();
        assertTrue(w instanceof Group);
        assertEquals(0, w.getChildCount());
        assertNull(w.getParent());
        near("alpha", 1, w.getAlphaFactor());
        assertEquals(-1, w.getScope());
        assertEquals(0, w.getUserID());
    }

    @Test
    public void worldIsARoot() {
        final World w = new World();
        Group g = new Group();
        w.addChild(g);
        assertSame(w, g.getParent());
        expect(IllegalArgumentException.class, () -> new Group().addChild(w));
        expect(IllegalArgumentException.class, () -> new World().addChild(w));
        expect(IllegalArgumentException.class, () -> g.addChild(w));
        assertNull(w.getParent());
    }
}
