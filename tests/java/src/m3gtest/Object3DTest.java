package m3gtest;

import static m3gtest.Check.expect;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotSame;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import java.util.Arrays;
import java.util.HashSet;
import java.util.Set;
import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.World;
import org.junit.Test;

/** Object3D: user ID and object, find, getReferences, duplicate. */
public class Object3DTest {

    @Test
    public void userIdAndUserObject() {
        Object3D[] objs = {new Group(), new World(), new AnimationController(),
                           new KeyframeSequence(1, 1, KeyframeSequence.STEP),
                           new AnimationTrack(new KeyframeSequence(1, 1, KeyframeSequence.STEP),
                                              AnimationTrack.ALPHA)};
        for (Object3D o : objs) {
            assertEquals(0, o.getUserID());
            assertNull(o.getUserObject());
            o.setUserID(-12345);
            assertEquals(-12345, o.getUserID());
            Object user = new StringBuilder("mine");
            o.setUserObject(user);
            assertSame(user, o.getUserObject());
            o.setUserObject("other");
            assertEquals("other", o.getUserObject());
            o.setUserObject(null);
            assertNull(o.getUserObject());
        }
    }

    @Test
    public void find() {
        World w = new World();
        Group a = new Group();
        Group b = new Group();
        w.addChild(a);
        a.addChild(b);
        KeyframeSequence ks = new KeyframeSequence(1, 3, KeyframeSequence.LINEAR);
        AnimationController c = new AnimationController();
        AnimationTrack t = new AnimationTrack(ks, AnimationTrack.TRANSLATION);
        t.setController(c);
        b.addAnimationTrack(t);
        w.setUserID(1);
        a.setUserID(2);
        b.setUserID(3);
        t.setUserID(4);
        ks.setUserID(5);
        c.setUserID(6);
        assertSame(w, w.find(1));
        assertSame(a, w.find(2));
        assertSame(b, w.find(3));
        assertSame(t, w.find(4));
        assertSame(ks, w.find(5));
        assertSame(c, w.find(6));
        assertNull(w.find(7));
        assertNull("find does not go up", b.find(1));
    }

    @Test
    public void getReferences() {
        Group g = new Group();
        Group c1 = new Group();
        Group c2 = new Group();
        g.addChild(c1);
        g.addChild(c2);
        KeyframeSequence ks = new KeyframeSequence(1, 3, KeyframeSequence.LINEAR);
        AnimationTrack t = new AnimationTrack(ks, AnimationTrack.TRANSLATION);
        AnimationController ctl = new AnimationController();
        t.setController(ctl);
        g.addAnimationTrack(t);

        assertEquals(3, g.getReferences(null));
        Object3D[] refs = new Object3D[5];
        assertEquals(3, g.getReferences(refs));
        assertSame("tracks first", t, refs[0]);
        assertEquals(new HashSet<Object3D>(Arrays.asList(c1, c2)),
                     new HashSet<Object3D>(Arrays.asList(refs[1], refs[2])));

        Object3D[] trackRefs = new Object3D[2];
        assertEquals(2, t.getReferences(trackRefs));
        Set<Object3D> expected = new HashSet<Object3D>(Arrays.<Object3D>asList(ks, ctl));
        assertEquals(expected, new HashSet<Object3D>(Arrays.asList(trackRefs)));

        assertEquals(0, ks.getReferences(new Object3D[0]));
        assertEquals(0, c1.getReferences(null));
    }

    @Test
    public void getReferencesWithAShortArray() {
        final Group g = new Group();
        g.addChild(new Group());
        g.addChild(new Group());
        // m3g_object_get_references: capacity < count is an invalid value.
        expect(IllegalArgumentException.class, () -> g.getReferences(new Object3D[1]));
    }

    @Test
    public void getReferencesStoresIntoANarrowArrayType() {
        final Group g = new Group();
        g.addChild(new Group());
        Group[] groups = new Group[1];
        assertEquals(1, g.getReferences(groups));
        assertSame(g.getChild(0), groups[0]);
        g.addAnimationTrack(new AnimationTrack(new KeyframeSequence(1, 3,
                                                                    KeyframeSequence.LINEAR),
                                               AnimationTrack.TRANSLATION));
        // A track does not fit a Group[]: Java's own ArrayStoreException, no crash.
        expect(ArrayStoreException.class, () -> g.getReferences(new Group[2]));
    }

    @Test
    public void duplicate() {
        Group g = new Group();
        Group child = new Group();
        g.addChild(child);
        g.setUserID(77);
        Object user = new Object();
        g.setUserObject(user);
        g.setTranslation(1, 2, 3);
        AnimationTrack t = new AnimationTrack(new KeyframeSequence(1, 3,
                                                                   KeyframeSequence.LINEAR),
                                              AnimationTrack.TRANSLATION);
        g.addAnimationTrack(t);
        World w = new World();
        w.addChild(g);

        Object3D d = g.duplicate();
        assertNotSame(g, d);
        assertTrue(d instanceof Group);
        Group dg = (Group) d;
        assertEquals(77, dg.getUserID());
        assertSame(user, dg.getUserObject());
        assertNull("a duplicated node has no parent", dg.getParent());
        assertEquals(1, dg.getChildCount());
        assertNotSame("children are duplicated", child, dg.getChild(0));
        assertSame(dg, dg.getChild(0).getParent());
        assertEquals(1, dg.getAnimationTrackCount());
        Check.near("translation", new float[] {1, 2, 3}, Check.translation(dg));
        assertSame("the original is untouched", w, g.getParent());

        Object3D dw = new World().duplicate();
        assertTrue(dw instanceof World);
        assertTrue(new AnimationController().duplicate() instanceof AnimationController);
        assertTrue(t.duplicate() instanceof AnimationTrack);
        assertTrue(new KeyframeSequence(2, 2, KeyframeSequence.STEP).duplicate()
                   instanceof KeyframeSequence);
    }

    @Test
    public void animateWithNothingToAnimate() {
        assertEquals(Integer.MAX_VALUE, new Group().animate(0));
        assertEquals(Integer.MAX_VALUE, new KeyframeSequence(1, 1, KeyframeSequence.STEP)
                                            .animate(100));
    }
}
