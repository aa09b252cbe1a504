package m3gtest;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotNull;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import java.lang.ref.WeakReference;
import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Node;
import javax.microedition.m3g.World;
import org.junit.Test;

/** The same native object always comes back as the same Java object. */
public class IdentityTest {

    @Test
    public void returnedObjectsAreTheSameJavaObjects() {
        World w = new World();
        Group g = new Group();
        w.addChild(g);
        assertSame(w, g.getParent());
        assertSame(g, w.getChild(0));
        assertSame(g, w.getChild(0));
        assertTrue(g.getParent() instanceof World);

        KeyframeSequence ks = new KeyframeSequence(1, 3, KeyframeSequence.LINEAR);
        AnimationController c = new AnimationController();
        AnimationTrack t = new AnimationTrack(ks, AnimationTrack.TRANSLATION);
        t.setController(c);
        g.addAnimationTrack(t);
        assertSame(c, t.getController());
        assertSame(ks, t.getKeyframeSequence());
        assertSame(t, g.getAnimationTrack(0));
        g.setUserID(9);
        assertSame(g, w.find(9));
    }

    /** A child whose only Java reference is dropped; the native object lives on in the parent. */
    private static WeakReference<Group> addForgottenChild(Group parent, Object user) {
        Group child = new Group();
        child.setUserID(4242);
        child.setUserObject(user);
        child.setTranslation(1, 2, 3);
        parent.addChild(child);
        return new WeakReference<Group>(child);
    }

    @Test
    public void userObjectAndIdSurviveACollectedPeer() throws Exception {
        Group parent = new Group();
        Object user = new Object();
        WeakReference<Group> ref = addForgottenChild(parent, user);
        Check.collect(ref);

        Node again = parent.getChild(0);
        assertNotNull(again);
        assertTrue("a new peer of the right class", again instanceof Group);
        assertEquals(4242, again.getUserID());
        assertSame(user, again.getUserObject());
        Check.near("state kept", new float[] {1, 2, 3}, Check.translation(again));
        assertSame(parent, again.getParent());
        assertSame("and the new peer is stable", again, parent.getChild(0));
    }

    private static void setForgottenUserObject(Group g) {
        g.setUserObject(new StringBuilder("only the native side holds me"));
    }

    @Test
    public void theNativeSideKeepsTheUserObjectAlive() throws Exception {
        Group g = new Group();
        setForgottenUserObject(g);
        WeakReference<Group> probe = new WeakReference<Group>(new Group());
        Check.collect(probe); // at least one full GC has run
        assertEquals("only the native side holds me", g.getUserObject().toString());
    }

    private static WeakReference<AnimationController> forgottenController(AnimationTrack t) {
        AnimationController c = new AnimationController();
        c.setUserID(31);
        c.setWeight(0.5f);
        t.setController(c);
        return new WeakReference<AnimationController>(c);
    }

    @Test
    public void collectedControllerAndSequenceComeBack() throws Exception {
        AnimationTrack t = new AnimationTrack(new KeyframeSequence(2, 3, KeyframeSequence.LINEAR),
                                              AnimationTrack.TRANSLATION);
        WeakReference<AnimationController> ref = forgottenController(t);
        Check.collect(ref);
        AnimationController c = t.getController();
        assertEquals(31, c.getUserID());
        Check.near("weight", 0.5, c.getWeight());
        assertSame(c, t.getController());
        KeyframeSequence ks = t.getKeyframeSequence();
        assertEquals(2, ks.getKeyframeCount());
        assertSame(ks, t.getKeyframeSequence());
    }

    @Test
    public void manyCollectionsAndRecreations() throws Exception {
        // Alternate dropping and re-fetching peers: each cycle must hand back a
        // working peer (the old peer's release must not clobber the new one).
        Group parent = new Group();
        Object user = new Object();
        addForgottenChild(parent, user);
        for (int i = 0; i < 5; i++) {
            WeakReference<Node> ref = new WeakReference<Node>(parent.getChild(0));
            Check.collect(ref);
        }
        Node n = parent.getChild(0);
        assertSame(user, n.getUserObject());
        assertEquals(4242, n.getUserID());
    }
}
