package m3gtest;

import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;

import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.KeyframeSequence;
import org.junit.Test;

/**
 * semantics.md section 9: the reference implementation's worked values,
 * through the Java API. Unless stated: a Group's TRANSLATION x, one default
 * controller, world time = sequence time.
 */
public class WorkedValuesTest {

    private static AnimationTrack attach(Group g, KeyframeSequence ks, int property,
                                         AnimationController c) {
        AnimationTrack t = new AnimationTrack(ks, property);
        t.setController(c);
        g.addAnimationTrack(t);
        return t;
    }

    private static Group translated(KeyframeSequence ks) {
        Group g = new Group();
        attach(g, ks, AnimationTrack.TRANSLATION, new AnimationController());
        return g;
    }

    private static Group oriented(KeyframeSequence ks) {
        Group g = new Group();
        attach(g, ks, AnimationTrack.ORIENTATION, new AnimationController());
        return g;
    }

    /** 3-component keys with value (x, 0, 0). */
    private static KeyframeSequence xKeys(int interpolation, int[] times, float[] xs) {
        KeyframeSequence ks = new KeyframeSequence(times.length, 3, interpolation);
        for (int i = 0; i < times.length; i++) {
            ks.setKeyframe(i, times[i], new float[] {xs[i], 0, 0});
        }
        return ks;
    }

    private static float x(Group g, int time) {
        g.animate(time);
        return Check.translation(g)[0];
    }

    private static void row(String what, Group g, int[] times, double[] expected) {
        for (int i = 0; i < times.length; i++) {
            near(what + " at t=" + times[i], expected[i], x(g, times[i]));
        }
    }

    @Test
    public void linearLoopCoincidentKeys() {
        KeyframeSequence ks = new KeyframeSequence(4, 3, KeyframeSequence.LINEAR);
        ks.setKeyframe(0, 0, new float[] {0, 0, 0});
        ks.setKeyframe(1, 50, new float[] {10, 0, 0});
        ks.setKeyframe(2, 50, new float[] {20, 0, 0});
        ks.setKeyframe(3, 80, new float[] {0, 5, 0});
        ks.setDuration(100);
        ks.setRepeatMode(KeyframeSequence.LOOP);
        Group g = translated(ks);
        int[] t = {0, 25, 49, 50, 51, 65, 80, 90, 99, 100, 125, -10};
        float[][] v = {{0, 0, 0}, {5, 0, 0}, {9.8f, 0, 0}, {20, 0, 0},
                       {19.3333f, 0.166667f, 0}, {10, 2.5f, 0}, {0, 5, 0}, {0, 2.5f, 0},
                       {0, 0.25f, 0}, {0, 0, 0}, {5, 0, 0}, {0, 2.5f, 0}};
        for (int i = 0; i < t.length; i++) {
            g.animate(t[i]);
            near("t=" + t[i], v[i], Check.translation(g));
        }
    }

    @Test
    public void linearLoopWrapSegment() {
        KeyframeSequence ks = xKeys(KeyframeSequence.LINEAR, new int[] {0, 100, 200},
                                    new float[] {0, 1, 3});
        ks.setDuration(1000);
        ks.setRepeatMode(KeyframeSequence.LOOP);
        row("wrap segment", translated(ks), new int[] {-50, 0, 50, 150, 200, 250, 1000},
            new double[] {0.1875, 0, 0.5, 2, 3, 2.8125, 0});
    }

    private static KeyframeSequence splineKeys(int mode) {
        KeyframeSequence ks = xKeys(KeyframeSequence.SPLINE, new int[] {0, 20, 60},
                                    new float[] {0, 10, 0});
        ks.setDuration(100);
        ks.setRepeatMode(mode);
        return ks;
    }

    private static final int[] SPLINE_T = {0, 5, 10, 20, 40, 60, 80, 95};
    private static final double[] SPLINE_CONSTANT = {0, 1.5625, 5, 10, 5, 0, 0, 0};
    private static final double[] SPLINE_LOOP =
        {0, 2.03125, 5.41667, 10, 5.625, 0, -1.45833, -0.70638};

    @Test
    public void splineConstant() {
        row("SPLINE CONSTANT", translated(splineKeys(KeyframeSequence.CONSTANT)), SPLINE_T,
            SPLINE_CONSTANT);
    }

    @Test
    public void splineLoop() {
        row("SPLINE LOOP", translated(splineKeys(KeyframeSequence.LOOP)), SPLINE_T,
            SPLINE_LOOP);
    }

    @Test
    public void splineRecomputesTangentsWhenTheRepeatModeChanges() {
        // The reference core keeps stale CONSTANT tangents here; section 9 asks
        // for the LOOP row either way.
        KeyframeSequence ks = splineKeys(KeyframeSequence.CONSTANT);
        Group g = translated(ks);
        near("CONSTANT first", SPLINE_CONSTANT[1], x(g, 5));
        ks.setRepeatMode(KeyframeSequence.LOOP);
        row("after switching to LOOP", g, SPLINE_T, SPLINE_LOOP);
    }

    private static KeyframeSequence wrappedRange(int mode) {
        KeyframeSequence ks = xKeys(KeyframeSequence.LINEAR, new int[] {30, 40, 45, 10},
                                    new float[] {0, 1, 99, 3});
        ks.setDuration(50);
        ks.setValidRange(3, 1);
        ks.setRepeatMode(mode);
        return ks;
    }

    private static final int[] WRAP_T = {0, 5, 10, 20, 30, 35, 40, 45, 49, 55};

    @Test
    public void wrapAroundValidRangeConstant() {
        row("wrapped range CONSTANT", translated(wrappedRange(KeyframeSequence.CONSTANT)),
            WRAP_T, new double[] {3, 3, 3, 1.5, 0, 0.5, 1, 1, 1, 1});
    }

    @Test
    public void wrapAroundValidRangeLoop() {
        row("wrapped range LOOP", translated(wrappedRange(KeyframeSequence.LOOP)), WRAP_T,
            new double[] {2, 2.5, 3, 1.5, 0, 0.5, 1, 1.5, 1.9, 2.5});
    }

    @Test
    public void slerpTakesTheLongWay() {
        KeyframeSequence ks = new KeyframeSequence(2, 4, KeyframeSequence.SLERP);
        ks.setKeyframe(0, 0, new float[] {0, 0, 0, 1});
        ks.setKeyframe(1, 100, new float[] {0, 0, -0.7071068f, -0.7071068f});
        ks.setDuration(100);
        Group g = oriented(ks);
        int[] t = {25, 50, 75, 100};
        double[] angle = {67.5, 135, 202.5, 270};
        for (int i = 0; i < t.length; i++) {
            g.animate(t[i]);
            near("t=" + t[i], new float[] {(float) angle[i], 0, 0, -1}, Check.orientation(g));
        }
    }

    @Test
    public void squad() {
        KeyframeSequence ks = new KeyframeSequence(3, 4, KeyframeSequence.SQUAD);
        ks.setKeyframe(0, 0, Check.quat(0, 0, 0, 1));
        ks.setKeyframe(1, 10, Check.quat(90, 0, 0, 1));
        ks.setKeyframe(2, 40, Check.quat(180, 0, 0, 1));
        ks.setDuration(40);
        Group g = oriented(ks);
        int[] t = {5, 10, 20, 25, 30, 40};
        double[] angle = {39.375, 90, 133.3333, 151.875, 166.6667, 180};
        for (int i = 0; i < t.length; i++) {
            g.animate(t[i]);
            near("t=" + t[i], new float[] {(float) angle[i], 0, 0, 1}, Check.orientation(g));
        }
    }

    private static KeyframeSequence oneKey(int interpolation, float... value) {
        KeyframeSequence ks = new KeyframeSequence(1, value.length, interpolation);
        ks.setKeyframe(0, 0, value);
        return ks;
    }

    @Test
    public void blendingTranslation() {
        Group g = new Group();
        AnimationController half = new AnimationController();
        half.setWeight(0.5f);
        AnimationController quarter = new AnimationController();
        quarter.setWeight(0.25f);
        attach(g, oneKey(KeyframeSequence.STEP, 2, 0, 0), AnimationTrack.TRANSLATION, half);
        attach(g, oneKey(KeyframeSequence.STEP, 0, 4, 0), AnimationTrack.TRANSLATION, quarter);
        assertEquals("nothing will change", Integer.MAX_VALUE, g.animate(0));
        near("weighted sum, no division", new float[] {1, 1, 0}, Check.translation(g));
    }

    @Test
    public void blendingOrientation() {
        Group g = new Group();
        AnimationController a = new AnimationController();
        a.setWeight(0.5f);
        AnimationController b = new AnimationController();
        b.setWeight(0.5f);
        attach(g, oneKey(KeyframeSequence.SLERP, Check.quat(0, 0, 0, 1)),
               AnimationTrack.ORIENTATION, a);
        attach(g, oneKey(KeyframeSequence.SLERP, Check.quat(180, 0, 0, 1)),
               AnimationTrack.ORIENTATION, b);
        g.animate(0);
        near("normalised blend", new float[] {90, 0, 0, 1}, Check.orientation(g));
    }

    private static Group tenUnitsInTenMs(AnimationController c) {
        KeyframeSequence ks = xKeys(KeyframeSequence.LINEAR, new int[] {0, 10},
                                    new float[] {0, 10});
        ks.setDuration(10);
        Group g = new Group();
        attach(g, ks, AnimationTrack.TRANSLATION, c);
        return g;
    }

    @Test
    public void controllerSpeedRoundsHalfAwayFromZero() {
        AnimationController c = new AnimationController();
        c.setSpeed(0.5f, 0);
        row("speed 0.5", tenUnitsInTenMs(c), new int[] {0, 1, 2, 3, 4, 5, 6},
            new double[] {0, 1, 1, 2, 2, 3, 3});
    }

    @Test
    public void activeIntervalNotYetActive() {
        AnimationController c = new AnimationController();
        c.setActiveInterval(100, 200);
        Group g = tenUnitsInTenMs(c);
        g.setTranslation(7, 8, 9);
        assertEquals("time until the controller becomes active", 50, g.animate(50));
        near("untouched", new float[] {7, 8, 9}, Check.translation(g));
    }

    @Test
    public void emptyActiveIntervalIsAlwaysActive() {
        AnimationController c = new AnimationController();
        c.setActiveInterval(30, 30);
        Group g = tenUnitsInTenMs(c);
        near("active before", 5, x(g, 5));
        near("active after (CONSTANT end)", 10, x(g, 500));
    }
}
