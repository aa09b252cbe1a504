package m3gtest;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotNull;
import static org.junit.Assert.assertTrue;
import static org.junit.Assert.fail;

import java.io.BufferedReader;
import java.io.File;
import java.io.FileInputStream;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.Loader;
import javax.microedition.m3g.MorphingMesh;
import javax.microedition.m3g.Node;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.World;
import org.junit.Test;
import org.junit.runner.RunWith;
import org.junit.runners.Parameterized;
import org.junit.runners.Parameterized.Parameters;

/**
 * Issue 13: every animated glTF test file, imported through Loader.load(String) and
 * sampled through the Java API (world.animate(ms), then the node's
 * getTranslation / getOrientation / getScale via world.find(i + 1), or the
 * MorphingMesh's weights), matches three.js r187's samples of the same file
 * (tests/data/gltf/reference/*.csv, an independent runtime) at every row; and so does
 * the import written to .m3g by m3g-convert (the writer) and loaded again.
 *
 * <p>Tolerances, per row and component (|ours - three.js| <= tol):
 * <ul>
 * <li>Time: M3G animates at integer milliseconds, so the sample time t s is
 * taken at round(1000 t) ms (off by at most 0.5 ms), and the importer rounds
 * every key time to a millisecond (each off by at most 0.5 ms). Inside a key
 * interval [t0, t1] at fraction s, the value then moves by at most
 * slope * (|dt| + (1 - s)|d0| + s|d1|) <= slope * 1 ms. The slope is read
 * from the reference itself, over its consecutive rows around the row (pairs
 * j, j + 1 for j = i-2 .. i+1, which also cover a sample that the rounding
 * moves past a neighbouring key): rows sit at every key, the 1/2 and 3/4
 * points of each interval and on a 1/24 s grid, so each pair lies inside
 * one key interval. For LINEAR values the pair's |dv/dt| is the interval's
 * exact slope. For a SLERP rotation the quaternion turns at a constant
 * angular speed w = 2 asin(|q1 - q0| / 2) / (t1 - t0) inside an interval,
 * and no component changes faster than |dq/dt| = w: w bounds every
 * component. STEP channels get no time term: their keys sit on whole
 * milliseconds (0 s and 1 s) and no row lies within 1 ms of a key but the key's
 * own, which both runtimes hold alike.</li>
 * <li>Floats: both runtimes keep keys as float32 (three.js in Float32Arrays);
 * a few float operations on a value v err by a few ulp (1.2e-7 |v| each):
 * 2e-5 * max(1, |v|) covers them with a wide margin and nothing more.</li>
 * <li>CUBICSPLINE: M3G's SPLINE cannot hold glTF's tangents, so the importer
 * resamples the cubic into LINEAR keys until the error is below its stated
 * bound (docs/GLTF.md): that bound is added.</li>
 * <li>Rotations are compared as unit quaternions up to sign (q and -q are one
 * rotation; getOrientation gives an angle and a unit axis). A reference quaternion is
 * normalised first: glTF requires unit rotations, but SimpleSkin's keys are written
 * as (0, 0, 0.707, 0.707), a rounded 1/sqrt(2) of norm 0.99985, which three.js keeps
 * as it is (its samples at the keys read 0.707); the rotation they stand for is
 * q / |q|.</li>
 * </ul>
 */
@RunWith(Parameterized.class)
public class GltfAnimationTest {

    /**
     * docs/GLTF.md: the importer resamples CUBICSPLINE until its error is below 1e-3
     * times the channel's value extent (at least 1); the one cubic file's channel spans
     * 0..1.
     */
    static final double CUBIC_RESAMPLE_BOUND = 1e-3;

    enum Kind { LINEAR, STEP, CUBIC }

    /** reference CSV, glTF resource, the samplers' interpolation (read from the file). */
    static final Object[][] FILES = {
        {"AnimatedMorphCube", "/gltf/khronos/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf",
         Kind.LINEAR},
        {"AnimatedTriangle", "/gltf/khronos/AnimatedTriangle/AnimatedTriangle.gltf", Kind.LINEAR},
        {"BoxAnimated", "/gltf/khronos/BoxAnimated/BoxAnimated.gltf", Kind.LINEAR},
        {"RiggedSimple", "/gltf/khronos/RiggedSimple/RiggedSimple.gltf", Kind.LINEAR},
        {"SimpleMorph", "/gltf/khronos/SimpleMorph/glTF/SimpleMorph.gltf", Kind.LINEAR},
        {"SimpleSkin", "/gltf/khronos/SimpleSkin/bevy-embedded/SimpleSkin.gltf", Kind.LINEAR},
        {"assimp_animation_interpolation_cubic",
         "/gltf/assimp-fixtures/animation_interpolation_cubic.gltf", Kind.CUBIC},
        {"assimp_animation_interpolation_linear",
         "/gltf/assimp-fixtures/animation_interpolation_linear.gltf", Kind.LINEAR},
        {"assimp_animation_interpolation_step",
         "/gltf/assimp-fixtures/animation_interpolation_step.gltf", Kind.STEP},
    };

    @Parameters(name = "{0}")
    public static Collection<Object[]> files() {
        return Arrays.asList(FILES);
    }

    private final String csv;
    private final String resource;
    private final Kind kind;

    public GltfAnimationTest(String csv, String resource, Kind kind) {
        this.csv = csv;
        this.resource = resource;
        this.kind = kind;
    }

    /** One row of a reference file. */
    static final class Row {
        String animation;
        int node;
        String path;
        double t;
        double[] v;
        int line;
    }

    static List<Row> readCsv(File f) throws IOException {
        List<Row> rows = new ArrayList<Row>();
        BufferedReader r = new BufferedReader(new InputStreamReader(new FileInputStream(f),
                                                                    StandardCharsets.UTF_8));
        try {
            String header = r.readLine();
            assertTrue(header, header.startsWith("animation,channel_node,node_name,path,t,v0"));
            String s;
            int line = 1;
            while ((s = r.readLine()) != null) {
                line++;
                if (s.isEmpty()) {
                    continue;
                }
                List<String> cells = splitCsv(s);
                Row row = new Row();
                row.line = line;
                row.animation = cells.get(0);
                row.node = Integer.parseInt(cells.get(1));
                row.path = cells.get(3);
                row.t = Double.parseDouble(cells.get(4));
                List<Double> v = new ArrayList<Double>();
                for (int i = 5; i < cells.size(); i++) {
                    if (!cells.get(i).isEmpty()) {
                        v.add(Double.valueOf(cells.get(i)));
                    }
                }
                row.v = new double[v.size()];
                for (int i = 0; i < row.v.length; i++) {
                    row.v[i] = v.get(i).doubleValue();
                }
                if (row.path.equals("rotation")) {
                    double n = Math.sqrt(dot(row.v, row.v));
                    assertTrue("line " + line + ": a rotation of norm " + n,
                               Math.abs(n - 1) < 1e-3);
                    for (int i = 0; i < row.v.length; i++) {
                        row.v[i] /= n;
                    }
                }
                rows.add(row);
            }
        } finally {
            r.close();
        }
        assertTrue(f + " has rows", rows.size() > 10);
        return rows;
    }

    /** RFC 4180 cells ("..." may hold commas and "" for a quote). */
    static List<String> splitCsv(String s) {
        List<String> cells = new ArrayList<String>();
        StringBuilder cur = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (quoted) {
                if (c == '"' && i + 1 < s.length() && s.charAt(i + 1) == '"') {
                    cur.append('"');
                    i++;
                } else if (c == '"') {
                    quoted = false;
                } else {
                    cur.append(c);
                }
            } else if (c == '"') {
                quoted = true;
            } else if (c == ',') {
                cells.add(cur.toString());
                cur.setLength(0);
            } else {
                cur.append(c);
            }
        }
        cells.add(cur.toString());
        return cells;
    }

    /** getOrientation's angle (degrees) and axis as a unit quaternion (x, y, z, w). */
    static double[] quaternion(float[] angleAxis) {
        double a = Math.toRadians(angleAxis[0]);
        double x = angleAxis[1], y = angleAxis[2], z = angleAxis[3];
        double len = Math.sqrt(x * x + y * y + z * z);
        if (len == 0 || a == 0) {
            return new double[] {0, 0, 0, 1};
        }
        double s = Math.sin(a / 2) / len;
        return new double[] {x * s, y * s, z * s, Math.cos(a / 2)};
    }

    static double dot(double[] a, double[] b) {
        double d = 0;
        for (int i = 0; i < a.length; i++) {
            d += a[i] * b[i];
        }
        return d;
    }

    /** b, or -b when b is the other sign of a's rotation (quaternions only). */
    static double[] align(double[] a, double[] b, boolean rotation) {
        if (!rotation || dot(a, b) >= 0) {
            return b;
        }
        double[] n = new double[b.length];
        for (int i = 0; i < b.length; i++) {
            n[i] = -b[i];
        }
        return n;
    }

    /** The sampled value of a row's channel, after world.animate. */
    static double[] sample(World world, Row row) {
        Object3D o = world.find(row.node + 1);
        assertNotNull("glTF node " + row.node + " is world.find(" + (row.node + 1) + ")", o);
        assertTrue("glTF node " + row.node + " is a Node: " + o, o instanceof Node);
        Node n = (Node) o;
        float[] f;
        if (row.path.equals("translation")) {
            n.getTranslation(f = new float[3]);
            return toDouble(f);
        }
        if (row.path.equals("scale")) {
            n.getScale(f = new float[3]);
            return toDouble(f);
        }
        if (row.path.equals("rotation")) {
            n.getOrientation(f = new float[4]);
            return quaternion(f);
        }
        assertEquals("path", "weights", row.path);
        /* the node is the MorphingMesh, or a Group of one per primitive (docs/GLTF.md),
         * all of which must carry the weights */
        List<MorphingMesh> meshes = new ArrayList<MorphingMesh>();
        if (n instanceof MorphingMesh) {
            meshes.add((MorphingMesh) n);
        } else if (n instanceof Group) {
            Group g = (Group) n;
            for (int i = 0; i < g.getChildCount(); i++) {
                if (g.getChild(i) instanceof MorphingMesh) {
                    meshes.add((MorphingMesh) g.getChild(i));
                }
            }
        }
        assertTrue("glTF node " + row.node + " has MorphingMeshes: " + n, !meshes.isEmpty());
        double[] first = null;
        for (MorphingMesh m : meshes) {
            assertEquals("morph targets of node " + row.node, row.v.length,
                         m.getMorphTargetCount());
            m.getWeights(f = new float[row.v.length]);
            double[] w = toDouble(f);
            if (first == null) {
                first = w;
            } else {
                assertTrue("every primitive of node " + row.node + " has the node's weights",
                           Arrays.equals(first, w));
            }
        }
        return first;
    }

    static double[] toDouble(float[] f) {
        double[] d = new double[f.length];
        for (int i = 0; i < f.length; i++) {
            d[i] = f[i];
        }
        return d;
    }

    /** glTF animation index of a reference row: by the controller's name, or three.js's
     *  "animation_K" for an animation without one. */
    static int animationIndex(Map<Integer, List<AnimationController>> ctrls, String name) {
        for (Map.Entry<Integer, List<AnimationController>> e : ctrls.entrySet()) {
            String n = GltfData.name(e.getValue().get(0));
            int k = e.getKey().intValue();
            if (name.equals(n) || ((n == null || n.isEmpty()) && name.equals("animation_" + k))) {
                return k;
            }
        }
        fail("no controller for the animation \"" + name + "\"; have " + ctrls.keySet());
        return -1;
    }

    /**
     * Compares every row with its sample; returns the number of rows checked.
     * label says which import (glTF or round trip) in a failure.
     */
    int compare(Object3D[] roots, List<Row> rows, String label) {
        World world = GltfData.world(roots);
        Map<Integer, List<AnimationController>> ctrls = GltfData.controllers(roots);
        assertTrue(label + ": controllers", !ctrls.isEmpty());

        /* rows of one channel, in time order, for the slope around each row */
        Map<String, List<Row>> channels = new LinkedHashMap<String, List<Row>>();
        for (Row r : rows) {
            String key = r.animation + "/" + r.node + "/" + r.path;
            List<Row> l = channels.get(key);
            if (l == null) {
                channels.put(key, l = new ArrayList<Row>());
            }
            l.add(r);
        }
        StringBuilder failures = new StringBuilder();
        int bad = 0, checked = 0;
        double worst = 0;
        for (List<Row> ch : channels.values()) {
            ch.sort(new Comparator<Row>() {
                public int compare(Row a, Row b) {
                    return Double.compare(a.t, b.t);
                }
            });
            Row r0 = ch.get(0);
            boolean rotation = r0.path.equals("rotation");
            int k = animationIndex(ctrls, r0.animation);
            for (Map.Entry<Integer, List<AnimationController>> e : ctrls.entrySet()) {
                for (AnimationController c : e.getValue()) {
                    c.setWeight(e.getKey().intValue() == k ? 1f : 0f);
                }
            }
            for (int i = 0; i < ch.size(); i++) {
                Row r = ch.get(i);
                int ms = (int) Math.round(r.t * 1000);
                world.animate(ms);
                double[] got = sample(world, r);
                assertEquals(label + " line " + r.line + ": components", r.v.length, got.length);
                got = align(r.v, got, rotation);
                double[] slope = slopes(ch, i, rotation);
                for (int c = 0; c < r.v.length; c++) {
                    double tol = 2e-5 * Math.max(1, Math.abs(r.v[c]));
                    if (kind != Kind.STEP) {
                        tol += slope[c] * 1e-3;
                    }
                    if (kind == Kind.CUBIC) {
                        tol += CUBIC_RESAMPLE_BOUND;
                    }
                    double err = Math.abs(got[c] - r.v[c]);
                    worst = Math.max(worst, err / tol);
                    if (!(err <= tol)) {
                        if (bad++ < 12) {
                            failures.append(String.format(
                                "%n  %s line %d: %s node %d %s t=%s s (%d ms) v%d: three.js %.7g, "
                                    + "ours %.7g, |diff| %.3g > tol %.3g",
                                label, r.line, r.animation, r.node, r.path, r.t, ms, c, r.v[c],
                                got[c], err, tol));
                        }
                    }
                }
                checked++;
            }
        }
        if (bad > 0) {
            fail(bad + " of " + checked + " rows' components outside the tolerance:" + failures);
        }
        System.out.printf("%s %s: %d rows match three.js, worst |diff|/tol %.3f%n", csv, label,
                          checked, worst);
        return checked;
    }

    /**
     * Per component, the largest rate of change over the consecutive
     * reference rows around row i (pairs (j, j + 1) for j in i-2 .. i+1):
     * |dv/dt| of each component, or for a rotation the quaternion's angular
     * speed 2 asin(|q1 - q0| / 2) / dt (signs aligned first), which bounds
     * every component's rate along the SLERP arc.
     */
    static double[] slopes(List<Row> ch, int i, boolean rotation) {
        double[] s = new double[ch.get(i).v.length];
        for (int j = Math.max(0, i - 2); j <= Math.min(ch.size() - 2, i + 1); j++) {
            Row a = ch.get(j), b = ch.get(j + 1);
            double dt = b.t - a.t;
            if (dt <= 0) {
                continue;
            }
            double[] bv = align(a.v, b.v, rotation);
            double chord = 0;
            for (int c = 0; c < s.length; c++) {
                chord += (bv[c] - a.v[c]) * (bv[c] - a.v[c]);
            }
            double w = 2 * Math.asin(Math.min(1, Math.sqrt(chord) / 2)) / dt;
            for (int c = 0; c < s.length; c++) {
                s[c] = Math.max(s[c], rotation ? w : Math.abs(bv[c] - a.v[c]) / dt);
            }
        }
        return s;
    }

    List<Row> reference() throws IOException {
        return readCsv(new File(GltfData.dataDir(), "gltf/reference/" + csv + ".csv"));
    }

    @Test
    public void importMatchesThreeJs() throws Exception {
        List<Row> rows = reference();
        assertEquals(rows.size(), compare(GltfData.load(resource), rows, "import"));
    }

    /** m3g-convert IN OUT.m3g (the tool, built beside the tests: property m3g.convert). */
    static byte[] convert(File in, String... extra) throws Exception {
        String tool = System.getProperty("m3g.convert");
        assertNotNull("m3g.convert property (the m3g-convert tool)", tool);
        File out = File.createTempFile("gltf", ".m3g");
        try {
            List<String> cmd = new ArrayList<String>(Arrays.asList(tool, in.getPath(),
                                                                   out.getPath()));
            cmd.addAll(Arrays.asList(extra));
            Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
            byte[] said = GltfData.readAll(p.getInputStream());
            int rc = p.waitFor();
            assertEquals(cmd + ":\n" + new String(said, StandardCharsets.UTF_8), 0, rc);
            return Files.readAllBytes(out.toPath());
        } finally {
            out.delete();
        }
    }

    @Test
    public void roundTripThroughM3gMatchesThreeJs() throws Exception {
        List<Row> rows = reference();
        byte[] m3g = convert(GltfData.file(resource));
        Object3D[] roots = Loader.load(m3g, 0);
        assertEquals(rows.size(), compare(roots, rows, "round trip"));
        /* the names came along as user parameter 0, as the import gave them */
        Object3D[] imported = GltfData.load(resource);
        World a = GltfData.world(imported), b = GltfData.world(roots);
        for (int i = 1; a.find(i) != null; i++) {
            assertNotNull("node " + (i - 1) + " after the round trip", b.find(i));
            assertEquals("name of node " + (i - 1), GltfData.name(a.find(i)),
                         GltfData.name(b.find(i)));
        }
    }
}
