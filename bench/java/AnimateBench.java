/*
 * AnimateBench - World.animate() from Java, through javax.microedition.m3g
 * and JNI, on the same clip as bench/bench_animate.c (bench/m3g_bench_clip.c;
 * the value generation below mirrors it operation for operation, so the
 * floats are the same bit for bit).
 *
 * Prints ns per World.animate() call and per track for N = 16, 64, 256, 1024
 * joints, per kind, for the forward and random time tables, then the cost of
 * a trivial JNI crossing (Object3D.getUserID, AnimationController.getWeight)
 * and of animate() on an empty World (crossing + entry overhead).
 *
 * Usage: java -cp m3g.jar:AnimateBench.jar AnimateBench [--quick]
 *        [--cell-ms=MS] [--runs=N]
 * A measurement, not a test: exits non-zero only when the engine throws.
 */
import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.World;

public final class AnimateBench {
    // Constants of bench/m3g_bench_clip.h.
    static final int KEYS = 121;
    static final int KEY_RATE = 30;
    static final int DURATION = 4000;
    static final int CHAIN = 8;
    static final int SEED = 0x2545F491;
    static final int TIMES_SEED = 0x9E3779B9;
    static final int TABLE_LENGTH = 960;
    static final int SAME_TIME = 1234;
    static final int FORWARD_PHASE = 7;

    static final String[] KIND_NAMES = {"step", "linear", "spline", "slerp", "squad"};
    static final String[] TABLE_NAMES = {"forward", "random", "same"};
    static final int[] JOINTS = {16, 64, 256, 1024};

    static boolean quick = false;
    static double cellMs = 250.0;
    static int runs = 11;
    static long sink;

    // PRNG: xorshift32, as in m3g_bench_clip.h.
    static int rng;

    static int next() {
        int x = rng;
        x ^= x << 13;
        x ^= x >>> 17;
        x ^= x << 5;
        rng = x;
        return x;
    }

    static float rand01() {
        return (float) (next() >>> 8) * (1.0f / 16777216.0f);
    }

    static float randSigned() {
        return rand01() * 2.0f - 1.0f;
    }

    static int keyTime(int i) {
        return (i * 1000 + KEY_RATE / 2) / KEY_RATE;
    }

    static void walk(float[] v, int n, float centre, float halfRange, float step) {
        for (int c = 0; c < n; c++)
            v[c] = centre + halfRange * randSigned();
        for (int k = 1; k < KEYS; k++)
            for (int c = 0; c < n; c++)
                v[k * n + c] = v[(k - 1) * n + c] + step * randSigned();
        for (int c = 0; c < n; c++) {
            float e = v[(KEYS - 1) * n + c] - v[c];
            for (int k = 1; k < KEYS - 1; k++)
                v[k * n + c] -= e * (float) k / (float) (KEYS - 1);
            v[(KEYS - 1) * n + c] = v[c];
        }
    }

    static void normalize4(float[] q, int o) {
        float len = (float) Math.sqrt(q[o] * q[o] + q[o + 1] * q[o + 1] + q[o + 2] * q[o + 2]
                + q[o + 3] * q[o + 3]);
        if (len < 1e-6f) {
            q[o] = q[o + 1] = q[o + 2] = 0.0f;
            q[o + 3] = 1.0f;
            return;
        }
        float inv = 1.0f / len;
        for (int c = 0; c < 4; c++)
            q[o + c] *= inv;
    }

    static void genOrientation(float[] v) {
        float[] p = new float[4];
        for (;;) {
            float l2 = 0.0f;
            for (int c = 0; c < 4; c++) {
                p[c] = randSigned();
                l2 += p[c] * p[c];
            }
            if (l2 >= 0.0625f && l2 <= 1.0f)
                break;
        }
        normalize4(p, 0);
        System.arraycopy(p, 0, v, 0, 4);
        for (int k = 1; k < KEYS; k++)
            for (int c = 0; c < 4; c++)
                v[k * 4 + c] = v[(k - 1) * 4 + c] + 0.05f * randSigned();
        for (int c = 0; c < 4; c++) {
            float e = v[(KEYS - 1) * 4 + c] - v[c];
            for (int k = 1; k < KEYS - 1; k++)
                v[k * 4 + c] -= e * (float) k / (float) (KEYS - 1);
            v[(KEYS - 1) * 4 + c] = v[c];
        }
        for (int k = 1; k < KEYS - 1; k++)
            normalize4(v, k * 4);
    }

    static void addTrack(Group joint, int property, int interpolation, float[] values, int comps,
            AnimationController ctl) {
        KeyframeSequence ks = new KeyframeSequence(KEYS, comps, interpolation);
        float[] key = new float[comps];
        for (int k = 0; k < KEYS; k++) {
            System.arraycopy(values, k * comps, key, 0, comps);
            ks.setKeyframe(k, keyTime(k), key);
        }
        ks.setDuration(DURATION);
        ks.setRepeatMode(KeyframeSequence.LOOP);
        AnimationTrack t = new AnimationTrack(ks, property);
        t.setController(ctl);
        joint.addAnimationTrack(t);
    }

    static final class Clip {
        World world;
        AnimationController controller;
        int tracks;
    }

    /* m3g_bench_clip_config_for_kind + m3g_bench_clip_create_ex, one controller. */
    static Clip buildClip(int joints, int kind) {
        boolean trs = kind <= 2;
        int posInterp = kind == 0 ? KeyframeSequence.STEP
                : kind == 1 ? KeyframeSequence.LINEAR : KeyframeSequence.SPLINE;
        int rotInterp = kind == 0 ? KeyframeSequence.STEP
                : (kind == 1 || kind == 3) ? KeyframeSequence.SLERP : KeyframeSequence.SQUAD;
        Clip clip = new Clip();
        clip.world = new World();
        clip.controller = new AnimationController();
        Group[] g = new Group[joints];
        float[] values = new float[KEYS * 4];
        rng = SEED;
        for (int j = 0; j < joints; j++) {
            Group joint = new Group();
            joint.setUserID(j + 1);
            int chain = j / CHAIN, pos = j % CHAIN;
            if (pos > 0)
                g[j - 1].addChild(joint);
            else if (chain == 0)
                clip.world.addChild(joint);
            else
                g[((chain - 1) / 2) * CHAIN + CHAIN - 1].addChild(joint);
            g[j] = joint;
            if (trs) {
                walk(values, 3, 0.0f, 1.0f, 0.05f);
                addTrack(joint, AnimationTrack.TRANSLATION, posInterp, values, 3, clip.controller);
            }
            genOrientation(values);
            addTrack(joint, AnimationTrack.ORIENTATION, rotInterp, values, 4, clip.controller);
            if (trs) {
                walk(values, 3, 1.0f, 0.2f, 0.02f);
                addTrack(joint, AnimationTrack.SCALE, posInterp, values, 3, clip.controller);
            }
        }
        clip.tracks = joints * (trs ? 3 : 1);
        return clip;
    }

    static int[] timeTable(int table) {
        int[] t = new int[TABLE_LENGTH];
        int span = (TABLE_LENGTH * 1000 + 30) / 60;
        rng = TIMES_SEED;
        for (int k = 0; k < TABLE_LENGTH; k++) {
            if (table == 0)
                t[k] = FORWARD_PHASE + (k * 1000 + 30) / 60;
            else if (table == 1)
                t[k] = (int) ((next() & 0xFFFFFFFFL) % span);
            else
                t[k] = SAME_TIME;
        }
        return t;
    }

    static double median(double[] v) {
        double[] s = v.clone();
        java.util.Arrays.sort(s);
        int n = s.length;
        return (n % 2) == 1 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
    }

    static int pos;

    /* Median ns per World.animate() call over `runs` runs. */
    static double timeAnimate(World w, int[] times) {
        long warmBudget = (long) (cellMs * 0.15e6);
        long t0 = System.nanoTime(), t1 = t0;
        long calls = 0;
        long vsum = 0;
        do {
            vsum += w.animate(times[pos]);
            if (++pos == times.length)
                pos = 0;
            calls++;
            t1 = System.nanoTime();
        } while (!quick && calls < times.length && t1 - t0 < warmBudget);
        double est = Math.max(1.0, (double) (t1 - t0) / calls);
        long perRun = quick ? 3 : Math.max(1, (long) (cellMs * 1e6 / runs / est));
        double[] ns = new double[runs];
        for (int r = 0; r < runs; r++) {
            long s = System.nanoTime();
            for (long i = 0; i < perRun; i++) {
                vsum += w.animate(times[pos]);
                if (++pos == times.length)
                    pos = 0;
            }
            ns[r] = (double) (System.nanoTime() - s) / perRun;
        }
        sink += vsum;
        double best = ns[0];
        for (double x : ns)
            best = Math.min(best, x);
        lastBest = best;
        return median(ns);
    }

    static double lastBest;

    interface Call {
        long run(long n);
    }

    static double timeCalls(Call c) {
        long n = quick ? 100 : 1000;
        // Warm-up (JIT) and calibration.
        long t0 = System.nanoTime();
        sink += c.run(n);
        while (!quick && System.nanoTime() - t0 < (long) (cellMs * 0.15e6)) {
            n *= 2;
            t0 = System.nanoTime();
            sink += c.run(n);
        }
        double est = Math.max(0.5, (double) (System.nanoTime() - t0) / n);
        long perRun = quick ? 100 : Math.max(1, (long) (cellMs * 1e6 / runs / est));
        double[] ns = new double[runs];
        for (int r = 0; r < runs; r++) {
            long s = System.nanoTime();
            sink += c.run(perRun);
            ns[r] = (double) (System.nanoTime() - s) / perRun;
        }
        return median(ns);
    }

    public static void main(String[] args) {
        for (String a : args) {
            if (a.equals("--quick"))
                quick = true;
            else if (a.startsWith("--cell-ms="))
                cellMs = Double.parseDouble(a.substring(10));
            else if (a.startsWith("--runs="))
                runs = Integer.parseInt(a.substring(7));
            else {
                System.err.println("usage: AnimateBench [--quick] [--cell-ms=MS] [--runs=N]");
                System.exit(2);
            }
        }
        if (quick)
            runs = 1;
        if (runs < 1 || cellMs <= 0) {
            System.err.println("bad --runs or --cell-ms");
            System.exit(2);
        }
        System.out.println("AnimateBench: World.animate(t) from Java (" + System.getProperty("java.vm.name")
                + " " + System.getProperty("java.version") + "), same clip as bench_animate;");
        System.out.printf("  median of %d runs, ~%.0f ms/cell%s%n%n", runs, cellMs,
                quick ? "  [--quick: figures are NOT meaningful]" : "");

        // Trivial crossings first, while the heap is small.
        final Group g = new Group();
        g.setUserID(42);
        final AnimationController ac = new AnimationController();
        final World empty = new World();
        double nsUserId = timeCalls(new Call() {
            public long run(long n) {
                long s = 0;
                for (long i = 0; i < n; i++)
                    s += g.getUserID();
                return s;
            }
        });
        double nsWeight = timeCalls(new Call() {
            public long run(long n) {
                float s = 0;
                for (long i = 0; i < n; i++)
                    s += ac.getWeight();
                return (long) s;
            }
        });
        double nsEmpty = timeCalls(new Call() {
            public long run(long n) {
                long s = 0;
                for (long i = 0; i < n; i++)
                    s += empty.animate((int) i & 1023);
                return s;
            }
        });
        System.out.printf("JNI crossing: Group.getUserID()              %8.1f ns/call%n", nsUserId);
        System.out.printf("JNI crossing: AnimationController.getWeight() %7.1f ns/call%n", nsWeight);
        System.out.printf("World.animate() on an empty World            %8.1f ns/call%n%n", nsEmpty);

        int[][] tables = {timeTable(0), timeTable(1)};
        System.out.printf("%6s  %-7s %-8s %6s %10s %10s %12s%n", "joints", "kind", "table", "tracks",
                "ns/track", "best", "ns/animate");
        double[] headline = new double[KIND_NAMES.length];
        double[] headlineBest = new double[KIND_NAMES.length];
        try {
            for (int n : JOINTS) {
                for (int kind = 0; kind < KIND_NAMES.length; kind++) {
                    Clip clip = buildClip(n, kind);
                    for (int t = 0; t < tables.length; t++) {
                        double ns = timeAnimate(clip.world, tables[t]);
                        System.out.printf("%6d  %-7s %-8s %6d %10.2f %10.2f %12.1f%n", n,
                                KIND_NAMES[kind], TABLE_NAMES[t], clip.tracks, ns / clip.tracks,
                                lastBest / clip.tracks, ns);
                        if (t == 0) {
                            headline[kind] = ns / clip.tracks;
                            headlineBest[kind] = lastBest / clip.tracks;
                        }
                    }
                }
            }
        } catch (RuntimeException e) {
            System.out.println("engine threw: " + e);
            e.printStackTrace(System.out);
            System.exit(1);
        }
        System.out.println();
        System.out.println("reference core ~57-73 ns/track, ozz-animation ~12 ns/track, goal <= 6 ns/track");
        System.out.println("(ratio = our ns/track / theirs: below 1 is faster)");
        for (int kind = 0; kind < KIND_NAMES.length; kind++) {
            double x = headline[kind];
            int tracks = JOINTS[JOINTS.length - 1] * (kind <= 2 ? 3 : 1);
            System.out.printf("  %-7s N=%d forward from Java: %7.2f ns/track (best run %.2f) = "
                    + "%.2f-%.2f x reference, %.2f x ozz, %.2f x goal; empty-World animate %.0f ns "
                    + "over %d tracks = %.3f ns/track%n", KIND_NAMES[kind], JOINTS[JOINTS.length - 1],
                    x, headlineBest[kind], x / 73.0, x / 57.0, x / 12.0, x / 6.0, nsEmpty, tracks,
                    nsEmpty / tracks);
        }
        if (sink == 42)
            System.out.println(); // keeps the sampled values alive
    }
}
