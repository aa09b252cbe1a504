import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Node;
import javax.microedition.m3g.World;

/**
 * Builds a small animated scene through the public M3G API and prints, for
 * world times 0, 100, ..., 1000, each node's translation, orientation and
 * scale and the value animate() returned.
 *
 * Scene: World > body > {arm, head}.
 *  - body TRANSLATION: two LINEAR tracks blended (a weighted sum). "stride"
 *    (weight 0.75, always active) loops a square path; "drift" (weight 0.25)
 *    pushes along -z but is active only in [300, 800).
 *  - arm ORIENTATION: SLERP 0 -> 90 -> 180 degrees about z, driven by "clock".
 *  - head SCALE: SPLINE, looping, uniform 3-component scale, driven by "clock".
 */
public final class AnimationDemo {

    private AnimationDemo() {
    }

    private static KeyframeSequence sequence(int keys, int comps, int interp, int duration,
                                             int repeat) {
        KeyframeSequence ks = new KeyframeSequence(keys, comps, interp);
        ks.setDuration(duration);
        ks.setRepeatMode(repeat);
        return ks;
    }

    private static void track(Node target, KeyframeSequence ks, int property,
                              AnimationController c) {
        AnimationTrack t = new AnimationTrack(ks, property);
        t.setController(c);
        target.addAnimationTrack(t);
    }

    private static float[] quat(float degrees) {
        double h = Math.toRadians(degrees) / 2;
        return new float[] {0, 0, (float) Math.sin(h), (float) Math.cos(h)};
    }

    public static void main(String[] args) {
        World world = new World();
        Group body = new Group();
        Group arm = new Group();
        Group head = new Group();
        body.setUserID(1);
        arm.setUserID(2);
        head.setUserID(3);
        world.addChild(body);
        body.addChild(arm);
        body.addChild(head);

        AnimationController clock = new AnimationController(); // weight 1, speed 1
        AnimationController stride = new AnimationController();
        stride.setWeight(0.75f);
        AnimationController drift = new AnimationController();
        drift.setWeight(0.25f);
        drift.setActiveInterval(300, 800);

        KeyframeSequence square = sequence(4, 3, KeyframeSequence.LINEAR, 1000,
                                           KeyframeSequence.LOOP);
        square.setKeyframe(0, 0, new float[] {0, 0, 0});
        square.setKeyframe(1, 250, new float[] {4, 0, 0});
        square.setKeyframe(2, 500, new float[] {4, 4, 0});
        square.setKeyframe(3, 750, new float[] {0, 4, 0});
        track(body, square, AnimationTrack.TRANSLATION, stride);

        KeyframeSequence push = sequence(2, 3, KeyframeSequence.LINEAR, 1000,
                                         KeyframeSequence.CONSTANT);
        push.setKeyframe(0, 0, new float[] {0, 0, 0});
        push.setKeyframe(1, 1000, new float[] {0, 0, -20});
        track(body, push, AnimationTrack.TRANSLATION, drift);

        KeyframeSequence turn = sequence(3, 4, KeyframeSequence.SLERP, 1000,
                                         KeyframeSequence.CONSTANT);
        turn.setKeyframe(0, 0, quat(0));
        turn.setKeyframe(1, 500, quat(90));
        turn.setKeyframe(2, 1000, quat(180));
        track(arm, turn, AnimationTrack.ORIENTATION, clock);

        KeyframeSequence pulse = sequence(3, 3, KeyframeSequence.SPLINE, 1000,
                                          KeyframeSequence.LOOP);
        pulse.setKeyframe(0, 0, new float[] {1, 1, 1});
        pulse.setKeyframe(1, 400, new float[] {2, 2, 2});
        pulse.setKeyframe(2, 700, new float[] {0.5f, 0.5f, 0.5f});
        track(head, pulse, AnimationTrack.SCALE, clock);

        Node[] nodes = {body, arm, head};
        String[] names = {"body", "arm", "head"};
        float[] t = new float[3];
        float[] o = new float[4];
        float[] s = new float[3];
        for (int time = 0; time <= 1000; time += 100) {
            int validity = world.animate(time);
            System.out.println("t=" + time + " animate=" + validity);
            for (int i = 0; i < nodes.length; i++) {
                nodes[i].getTranslation(t);
                nodes[i].getOrientation(o);
                nodes[i].getScale(s);
                System.out.println(String.format(java.util.Locale.ROOT,
                    "  %-4s translation (%.4f, %.4f, %.4f) orientation %.4f deg about "
                        + "(%.4f, %.4f, %.4f) scale (%.4f, %.4f, %.4f)",
                    names[i], t[0], t[1], t[2], o[0], o[1], o[2], o[3], s[0], s[1], s[2]));
            }
        }
    }
}
