package m3gtest;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertTrue;

import java.io.BufferedReader;
import java.io.File;
import java.io.FileReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.lang.reflect.Method;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Appearance;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Material;
import javax.microedition.m3g.Mesh;
import javax.microedition.m3g.TriangleStripArray;
import javax.microedition.m3g.VertexArray;
import javax.microedition.m3g.VertexBuffer;
import org.junit.Test;

/**
 * Native memory the Java collector cannot see stays bounded: loops that keep
 * nothing hold well under 64 MB of native memory however much they allocate
 * in total, at -Xmx64m with G1 (where the reclaimer's own records once ran
 * the Java heap out) and with the test JVM's default heap (where gigabytes of
 * dead peers' native objects once piled up between collections).
 *
 * Native bytes come from the counter of the JNI library's allocator
 * (Native.nativeBytesLive / nativeBytesAllocated, package-private, read by
 * reflection); RSS from /proc as a check on the counter.
 */
public class NativeMemoryTest {

    private static final long MB = 1L << 20;
    /** The ceiling the issue sets for the loops' live native memory. */
    private static final long LIMIT = 64 * MB;

    // ---- package-private hooks ------------------------------------------------

    private static Object call(String cls, String name) throws Exception {
        Method m = Class.forName("javax.microedition.m3g." + cls).getDeclaredMethod(name);
        m.setAccessible(true);
        return m.invoke(null);
    }

    static long nativeLive() throws Exception {
        return ((Long) call("Native", "nativeBytesLive")).longValue();
    }

    static long nativeAllocated() throws Exception {
        return ((Long) call("Native", "nativeBytesAllocated")).longValue();
    }

    static int records() throws Exception {
        return ((Integer) call("Reclaimer", "liveCount")).intValue();
    }

    static int recordCapacity() throws Exception {
        return ((Integer) call("Reclaimer", "capacity")).intValue();
    }

    static void settle() throws Exception {
        for (int i = 0; i < 5; i++) {
            System.gc();
            Thread.sleep(50);
        }
        call("Reclaimer", "scan");
    }

    /** Resident set size in bytes from /proc, or -1 where there is no /proc. */
    static long rss() {
        try (BufferedReader r = new BufferedReader(new FileReader("/proc/self/status"))) {
            String line;
            while ((line = r.readLine()) != null) {
                if (line.startsWith("VmRSS:")) {
                    return Long.parseLong(line.replaceAll("[^0-9]", "")) * 1024;
                }
            }
        } catch (IOException | NumberFormatException e) {
            return -1;
        }
        return -1;
    }

    // ---- the two loops --------------------------------------------------------

    /** 1024 vertices: a mesh of about ten kilobytes, so the loop allocates fast. */
    private static final int VERTICES = 1024;
    private static final short[] POSITIONS = new short[VERTICES * 3];
    private static final byte[] NORMALS = new byte[VERTICES * 3];

    static {
        for (int i = 0; i < VERTICES; i++) {
            POSITIONS[3 * i] = (short) (i % 2);
            POSITIONS[3 * i + 1] = (short) (i / 2);
            NORMALS[3 * i + 2] = 127;
        }
    }

    /** One step of a loop, whose objects are all dropped at the end. */
    interface Step {
        void run(int i) throws Exception;
    }

    static final Step GROUP = new Step() {
        @Override
        public void run(int i) {
            new Group();
        }
    };

    /** A small animated Mesh: created, animated once, checked, dropped. */
    static final Step MESH = new Step() {
        private final float[] got = new float[3];

        @Override
        public void run(int i) {
            VertexArray pos = new VertexArray(VERTICES, 3, 2);
            pos.set(0, VERTICES, POSITIONS);
            VertexArray nrm = new VertexArray(VERTICES, 3, 1);
            nrm.set(0, VERTICES, NORMALS);
            VertexBuffer vb = new VertexBuffer();
            vb.setPositions(pos, 1f, null);
            vb.setNormals(nrm);
            TriangleStripArray strip = new TriangleStripArray(0, new int[] {VERTICES});
            Appearance ap = new Appearance();
            ap.setMaterial(new Material());
            Mesh mesh = new Mesh(vb, strip, ap);
            KeyframeSequence ks = new KeyframeSequence(2, 3, KeyframeSequence.LINEAR);
            ks.setKeyframe(0, 0, new float[] {0, 0, 0});
            ks.setKeyframe(1, 100, new float[] {10, 20, 30});
            ks.setDuration(100);
            AnimationTrack track = new AnimationTrack(ks, AnimationTrack.TRANSLATION);
            track.setController(new AnimationController());
            mesh.addAnimationTrack(track);
            // Default controller: speed 1, reference 0, always active, so the
            // sequence time is the world time; halfway between the keys.
            mesh.animate(50);
            mesh.getTranslation(got);
            if (got[0] != 5 || got[1] != 10 || got[2] != 15) {
                throw new AssertionError("animate(50) gave " + Check.str(got));
            }
        }
    };

    /**
     * Runs step n times; returns {peak live native bytes (sampled every 64
     * steps), native bytes allocated by the loop, RSS after the first tenth,
     * peak RSS (sampled every 1024 steps)}.
     */
    static long[] loop(Step step, int n) throws Exception {
        long allocatedBefore = nativeAllocated();
        long peak = 0;
        long rssBase = -1;
        long rssPeak = -1;
        for (int i = 0; i < n; i++) {
            step.run(i);
            if ((i & 63) == 0) {
                peak = Math.max(peak, nativeLive());
            }
            if ((i & 1023) == 0) {
                long r = rss();
                if (i >= n / 10) {
                    rssBase = rssBase < 0 ? r : rssBase;
                    rssPeak = Math.max(rssPeak, r);
                }
            }
        }
        return new long[] {peak, nativeAllocated() - allocatedBefore, rssBase, rssPeak};
    }

    /** The child JVM: args {"group"|"mesh", steps}; prints the loop's figures. */
    public static void main(String[] args) throws Exception {
        Step step = args[0].equals("mesh") ? MESH : GROUP;
        long[] r = loop(step, Integer.parseInt(args[1]));
        System.out.println("RESULT " + r[0] + " " + r[1] + " " + r[2] + " " + r[3]);
    }

    // ---- tests ----------------------------------------------------------------

    /** Runs main in a JVM of 64 MB heap with G1; returns its figures. */
    private static long[] child(String loop, int steps) throws Exception {
        String java = System.getProperty("java.home") + File.separator + "bin" + File.separator
                      + "java";
        List<String> cmd = new ArrayList<String>();
        cmd.add(java);
        cmd.add("-Xmx64m");
        cmd.add("-XX:+UseG1GC");
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add(NativeMemoryTest.class.getName());
        cmd.add(loop);
        cmd.add(Integer.toString(steps));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        StringBuilder out = new StringBuilder();
        InputStream in = p.getInputStream();
        BufferedReader r = new BufferedReader(new InputStreamReader(in, "UTF-8"));
        String line;
        String result = null;
        while ((line = r.readLine()) != null) {
            out.append(line).append('\n');
            if (line.startsWith("RESULT ")) {
                result = line;
            }
        }
        assertTrue("child did not finish", p.waitFor(120, TimeUnit.SECONDS));
        assertEquals("child JVM (" + loop + ") failed:\n" + out, 0, p.exitValue());
        assertTrue("no OutOfMemoryError:\n" + out, out.indexOf("OutOfMemoryError") < 0);
        assertTrue("child printed no result:\n" + out, result != null);
        String[] f = result.split(" ");
        return new long[] {Long.parseLong(f[1]), Long.parseLong(f[2]), Long.parseLong(f[3]),
                           Long.parseLong(f[4])};
    }

    private static void checkBounded(String what, long[] r, long minAllocated) {
        String figures = what + ": peak live native " + r[0] / MB + " MB, allocated "
                         + r[1] / MB + " MB, RSS " + r[2] / MB + " -> " + r[3] / MB + " MB";
        System.out.println(figures);
        assertTrue("the loop allocated enough to matter: " + figures, r[1] >= minAllocated);
        assertTrue("live native memory stayed under 64 MB: " + figures, r[0] < LIMIT);
        if (r[2] > 0 && r[3] > 0) {
            // After the first tenth the Java heap has had room to settle;
            // RSS may still grow by the rest of the 64 MB heap, not by gigabytes.
            assertTrue("RSS stayed flat: " + figures, r[3] - r[2] < LIMIT);
        }
    }

    /** About 270 native bytes per Group: 2.1 M Groups allocate over 540 MB. */
    @Test
    public void droppedGroupsAtSixtyFourMegabytesOfHeap() throws Exception {
        checkBounded("new Group() x 2.1M at -Xmx64m", child("group", 2100000), 480 * MB);
    }

    /** About ten kilobytes per mesh: 60 000 meshes allocate over 600 MB. */
    @Test
    public void droppedAnimatedMeshesAtSixtyFourMegabytesOfHeap() throws Exception {
        checkBounded("animated Mesh x 60k at -Xmx64m", child("mesh", 60000), 512 * MB);
    }

    /**
     * The glue's own blocks come from the counting allocator too: getIndices
     * of one strip of 20 002 indices copies its 20 000 triangles (60 000
     * indices, 240 000 bytes) through a native block of the glue (the core's
     * implicit strip allocates nothing to give them), which is counted and
     * released again.
     */
    @Test
    public void theGluesOwnBlocksAreCounted() throws Exception {
        TriangleStripArray strip = new TriangleStripArray(5, new int[] {20002});
        int[] out = new int[60000];
        long allocatedBefore = nativeAllocated();
        long liveBefore = nativeLive();
        strip.getIndices(out);
        long allocated = nativeAllocated() - allocatedBefore;
        assertTrue("the copy was counted: " + allocated, allocated >= 240000);
        assertTrue("and released", nativeLive() - liveBefore < 240000);
        // first triangle (5, 6, 7); the last (odd, so b and c swap): 20004, 20006, 20005
        assertEquals(5, out[0]);
        assertEquals(7, out[2]);
        assertEquals(20006, out[59998]);
        assertEquals(20005, out[59999]);
    }

    /**
     * The reclaimer's records grow with the peers that are reachable and
     * shrink back once those are dropped. Then the test JVM's own (default,
     * large) heap, where young collections are rare enough that, counting
     * peers alone, millions of dead peers (records and native objects) piled
     * up between them: dead ones never pile up.
     */
    @Test
    public void reclaimerRecordsStayBounded() throws Exception {
        settle();
        int baseRecords = records();
        int baseCapacity = recordCapacity();
        long baseLive = nativeLive();

        Group[] kept = new Group[100000];
        for (int i = 0; i < kept.length; i++) {
            kept[i] = new Group();
        }
        settle();
        // Reachable peers are never released.
        assertTrue("kept peers tracked: " + records(), records() >= baseRecords + kept.length);
        assertTrue("capacity holds them", recordCapacity() >= kept.length);
        long perGroup = (nativeLive() - baseLive) / kept.length;
        assertTrue("a Group costs native memory: " + perGroup, perGroup > 0);
        kept = null;
        settle();
        // Released, and the arrays shrink: at most twice the records, or the minimum of 64.
        assertTrue("records released: " + records(), records() - baseRecords < 100);
        assertTrue("capacity shrank: " + recordCapacity(),
                   recordCapacity() <= Math.max(64, 4 * Math.max(records(), baseCapacity)));
        assertTrue("native memory returned",
                   nativeLive() - baseLive < 100 * perGroup + MB);

        // Dropped peers: the byte budget (16 MB, Reclaimer.MIN_BUDGET) forces a
        // collection and a scan at least every 16 MB / perGroup peers, so the
        // records never exceed that many plus those already there; with
        // doubling, the arrays stay below four times it.
        long budgetPeers = (16 * MB) / perGroup;
        final int[] max = new int[2];
        long[] r = loop(new Step() {
            @Override
            public void run(int i) throws Exception {
                new Group();
                if ((i & 255) == 0) {
                    max[0] = Math.max(max[0], records());
                    max[1] = Math.max(max[1], recordCapacity());
                }
            }
        }, 1000000);
        checkBounded("new Group() x 1M, default heap", r, 200 * MB);
        int maxRecords = max[0];
        int maxCapacity = max[1];
        String figures = "records <= " + maxRecords + ", capacity <= " + maxCapacity
                         + ", budget " + budgetPeers + " peers";
        System.out.println(figures);
        assertTrue(figures, maxRecords <= budgetPeers + 2 * baseCapacity + 1024);
        assertTrue(figures, maxCapacity <= 4 * (budgetPeers + baseCapacity + 1024));
    }
}
