package m3gtest;

import static m3gtest.Check.expect;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;

import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.World;
import org.junit.Test;

/** semantics.md section 2. */
public class AnimationTrackTest {

    private static KeyframeSequence ks(int components) {
        return new KeyframeSequence(1, components,
                                    components == 4 ? KeyframeSequence.SLERP
                                                    : KeyframeSequence.LINEAR);
    }

    @Test
    public void constants() {
        String[] names = {"ALPHA", "AMBIENT_COLOR", "COLOR", "CROP", "DENSITY", "DIFFUSE_COLOR",
                          "EMISSIVE_COLOR", "FAR_DISTANCE", "FIELD_OF_VIEW", "INTENSITY",
                          "MORPH_WEIGHTS", "NEAR_DISTANCE", "ORIENTATION", "PICKABILITY",
                          "SCALE", "SHININESS", "SPECULAR_COLOR", "SPOT_ANGLE",
                          "SPOT_EXPONENT", "TRANSLATION", "VISIBILITY"};
        for (int i = 0; i < names.length; i++) {
            try {
                assertEquals(names[i], 256 + i,
                             AnimationTrack.class.getField(names[i]).getInt(null));
            } catch (ReflectiveOperationException e) {
                throw new AssertionError(names[i] + " missing", e);
            }
        }
    }

    @Test
    public void accessors() {
        KeyframeSequence seq = ks(3);
        AnimationTrack t = new AnimationTrack(seq, AnimationTrack.TRANSLATION);
        assertSame(seq, t.getKeyframeSequence());
        assertEquals(AnimationTrack.TRANSLATION, t.getTargetProperty());
        assertNull("no controller by default", t.getController());
        AnimationController c = new AnimationController();
        t.setController(c);
        assertSame(c, t.getController());
        t.setController(null);
        assertNull(t.getController());
    }

    @Test
    public void constructorExceptions() {
        expect(NullPointerException.class, () -> new AnimationTrack(null,
                                                                    AnimationTrack.TRANSLATION));
        expect(IllegalArgumentException.class, () -> new AnimationTrack(ks(1), 255));
        expect(IllegalArgumentException.class, () -> new AnimationTrack(ks(1), 277));
    }

    @Test
    public void componentCountsPerProperty() {
        // Section 2.1 table: the accepted component counts.
        int[][] ok = {
            {AnimationTrack.ALPHA, 1}, {AnimationTrack.AMBIENT_COLOR, 3},
            {AnimationTrack.COLOR, 3}, {AnimationTrack.CROP, 2}, {AnimationTrack.CROP, 4},
            {AnimationTrack.DENSITY, 1}, {AnimationTrack.DIFFUSE_COLOR, 3},
            {AnimationTrack.EMISSIVE_COLOR, 3}, {AnimationTrack.FAR_DISTANCE, 1},
            {AnimationTrack.FIELD_OF_VIEW, 1}, {AnimationTrack.INTENSITY, 1},
            {AnimationTrack.MORPH_WEIGHTS, 1}, {AnimationTrack.MORPH_WEIGHTS, 7},
            {AnimationTrack.NEAR_DISTANCE, 1}, {AnimationTrack.ORIENTATION, 4},
            {AnimationTrack.PICKABILITY, 1}, {AnimationTrack.SCALE, 1},
            {AnimationTrack.SCALE, 3}, {AnimationTrack.SHININESS, 1},
            {AnimationTrack.SPECULAR_COLOR, 3}, {AnimationTrack.SPOT_ANGLE, 1},
            {AnimationTrack.SPOT_EXPONENT, 1}, {AnimationTrack.TRANSLATION, 3},
            {AnimationTrack.VISIBILITY, 1}};
        for (int[] p : ok) {
            KeyframeSequence seq = new KeyframeSequence(1, p[1], KeyframeSequence.LINEAR);
            assertEquals(p[0], new AnimationTrack(seq, p[0]).getTargetProperty());
        }
        int[][] bad = {
            {AnimationTrack.ALPHA, 3}, {AnimationTrack.COLOR, 4}, {AnimationTrack.CROP, 3},
            {AnimationTrack.CROP, 1}, {AnimationTrack.ORIENTATION, 3},
            {AnimationTrack.SCALE, 2}, {AnimationTrack.SCALE, 4},
            {AnimationTrack.TRANSLATION, 2}, {AnimationTrack.TRANSLATION, 4},
            {AnimationTrack.VISIBILITY, 2}, {AnimationTrack.DIFFUSE_COLOR, 1}};
        for (final int[] p : bad) {
            final KeyframeSequence seq = new KeyframeSequence(1, p[1], KeyframeSequence.LINEAR);
            expect(IllegalArgumentException.class, () -> new AnimationTrack(seq, p[0]));
        }
    }

    @Test
    public void addAnimationTrackExceptions() {
        final Group g = new Group();
        expect(NullPointerException.class, () -> g.addAnimationTrack(null));
        // Properties a Group does not have.
        for (int p : new int[] {AnimationTrack.COLOR, AnimationTrack.MORPH_WEIGHTS,
                                AnimationTrack.INTENSITY, AnimationTrack.FIELD_OF_VIEW,
                                AnimationTrack.CROP}) {
            final AnimationTrack t = new AnimationTrack(
                ks(p == AnimationTrack.COLOR ? 3 : p == AnimationTrack.CROP ? 2 : 1), p);
            expect(IllegalArgumentException.class, () -> g.addAnimationTrack(t));
        }
        // Classes with no animatable properties.
        final AnimationTrack alpha = new AnimationTrack(ks(1), AnimationTrack.ALPHA);
        final Object3D[] inert = {ks(1), new AnimationController(), alpha};
        for (final Object3D o : inert) {
            expect(IllegalArgumentException.class,
                   () -> o.addAnimationTrack(new AnimationTrack(ks(1), AnimationTrack.ALPHA)));
        }
        assertEquals(0, g.getAnimationTrackCount());

        // Already attached.
        final AnimationTrack tr = new AnimationTrack(ks(3), AnimationTrack.TRANSLATION);
        g.addAnimationTrack(tr);
        expect(IllegalArgumentException.class, () -> g.addAnimationTrack(tr));
        assertEquals(1, g.getAnimationTrackCount());

        // Same property, different component count (1 and 3 component SCALE).
        g.addAnimationTrack(new AnimationTrack(ks(1), AnimationTrack.SCALE));
        final AnimationTrack scale3 = new AnimationTrack(ks(3), AnimationTrack.SCALE);
        expect(IllegalArgumentException.class, () -> g.addAnimationTrack(scale3));
        // Same property, same component count is fine (blending).
        g.addAnimationTrack(new AnimationTrack(ks(1), AnimationTrack.SCALE));
        assertEquals(3, g.getAnimationTrackCount());
    }

    @Test
    public void nodePropertiesAreAcceptedByGroupAndWorld() {
        int[][] props = {{AnimationTrack.ALPHA, 1}, {AnimationTrack.ORIENTATION, 4},
                         {AnimationTrack.PICKABILITY, 1}, {AnimationTrack.SCALE, 3},
                         {AnimationTrack.TRANSLATION, 3}, {AnimationTrack.VISIBILITY, 1}};
        for (Object3D o : new Object3D[] {new Group(), new World()}) {
            for (int[] p : props) {
                o.addAnimationTrack(new AnimationTrack(ks(p[1]), p[0]));
            }
            assertEquals(props.length, o.getAnimationTrackCount());
        }
    }

    @Test
    public void oneTrackMayTargetManyObjects() {
        AnimationTrack t = new AnimationTrack(ks(3), AnimationTrack.TRANSLATION);
        Group a = new Group();
        Group b = new Group();
        a.addAnimationTrack(t);
        b.addAnimationTrack(t);
        assertSame(t, a.getAnimationTrack(0));
        assertSame(t, b.getAnimationTrack(0));
    }

    @Test
    public void removeAndIndex() {
        final Group g = new Group();
        expect(IndexOutOfBoundsException.class, () -> g.getAnimationTrack(0));
        AnimationTrack t = new AnimationTrack(ks(3), AnimationTrack.TRANSLATION);
        g.addAnimationTrack(t);
        expect(IndexOutOfBoundsException.class, () -> g.getAnimationTrack(1));
        expect(IndexOutOfBoundsException.class, () -> g.getAnimationTrack(-1));
        g.removeAnimationTrack(null); // nothing
        g.removeAnimationTrack(new AnimationTrack(ks(3), AnimationTrack.TRANSLATION)); // nothing
        assertEquals(1, g.getAnimationTrackCount());
        g.removeAnimationTrack(t);
        assertEquals(0, g.getAnimationTrackCount());
    }

    @Test
    public void tracksAreOrderedByProperty() {
        // Section 9: TRANSLATION then ORIENTATION -> getAnimationTrack(0) is ORIENTATION.
        Group g = new Group();
        AnimationTrack tr = new AnimationTrack(ks(3), AnimationTrack.TRANSLATION);
        AnimationTrack or = new AnimationTrack(ks(4), AnimationTrack.ORIENTATION);
        AnimationTrack al = new AnimationTrack(ks(1), AnimationTrack.ALPHA);
        g.addAnimationTrack(tr);
        g.addAnimationTrack(or);
        assertSame(or, g.getAnimationTrack(0));
        assertSame(tr, g.getAnimationTrack(1));
        g.addAnimationTrack(al);
        assertSame(al, g.getAnimationTrack(0));
        assertSame(or, g.getAnimationTrack(1));
        assertSame(tr, g.getAnimationTrack(2));
    }
}
