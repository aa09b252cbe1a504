package m3gtest;

import static org.junit.Assert.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.IOException;
import java.io.InputStream;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Hashtable;
import java.util.List;
import java.util.Map;
import java.util.Set;
import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.Loader;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.World;

/**
 * The glTF test files (tests/data/gltf, copied from the shared real data
 * with their notices) as the Java tests reach them: as class-path
 * resources ("/gltf/khronos/..."), through a class loader over tests/data
 * set as the thread's context class loader (the way Loader.load(String)
 * finds a MIDlet's resources); a GLB container packed from them (the data
 * has no .glb file); the objects an import holds.
 */
final class GltfData {

    private GltfData() {
    }

    /** tests/data. */
    static File dataDir() {
        return TestFiles.dataRoot();
    }

    static File file(String resource) {
        return new File(dataDir(), resource.substring(1));
    }

    static byte[] read(File f) throws IOException {
        return TestFiles.read(f);
    }

    static byte[] readAll(InputStream in) throws IOException {
        return TestFiles.readAll(in);
    }

    /** Runs body with tests/data as the context class loader: "/gltf/..." are resources. */
    interface Body<T> {
        T run() throws Exception;
    }

    static <T> T withDataResources(Body<T> body) throws Exception {
        URLClassLoader data = new URLClassLoader(new URL[] {dataDir().toURI().toURL()}, null);
        Thread t = Thread.currentThread();
        ClassLoader before = t.getContextClassLoader();
        t.setContextClassLoader(data);
        try {
            return body.run();
        } finally {
            t.setContextClassLoader(before);
            data.close();
        }
    }

    /** Loader.load(resource) with tests/data on the context class loader. */
    static Object3D[] load(final String resource) throws Exception {
        return withDataResources(new Body<Object3D[]>() {
            public Object3D[] run() throws Exception {
                return Loader.load(resource);
            }
        });
    }

    static World world(Object3D[] roots) {
        assertTrue("roots", roots.length > 0);
        assertTrue("the World comes first, got " + roots[0], roots[0] instanceof World);
        return (World) roots[0];
    }

    /*
     * GLB (glTF 2.0 spec, "Binary glTF Layout"): a 12-byte header (magic
     * "glTF", version 2, total length), a JSON chunk padded with spaces to 4
     * bytes, an optional BIN chunk padded with zeros; little-endian uint32s.
     */
    static byte[] glb(String json, byte[] bin) {
        byte[] j = json.getBytes(StandardCharsets.UTF_8);
        int jpad = (4 - j.length % 4) % 4;
        int bpad = bin == null ? 0 : (4 - bin.length % 4) % 4;
        int total = 12 + 8 + j.length + jpad + (bin == null ? 0 : 8 + bin.length + bpad);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        u32(out, 0x46546C67); // "glTF"
        u32(out, 2);
        u32(out, total);
        u32(out, j.length + jpad);
        u32(out, 0x4E4F534A); // "JSON"
        out.write(j, 0, j.length);
        for (int i = 0; i < jpad; i++) {
            out.write(' ');
        }
        if (bin != null) {
            u32(out, bin.length + bpad);
            u32(out, 0x004E4942); // "BIN\0"
            out.write(bin, 0, bin.length);
            for (int i = 0; i < bpad; i++) {
                out.write(0);
            }
        }
        return out.toByteArray();
    }

    private static void u32(ByteArrayOutputStream out, int v) {
        out.write(v);
        out.write(v >>> 8);
        out.write(v >>> 16);
        out.write(v >>> 24);
    }

    static String text(File f) throws IOException {
        return new String(read(f), StandardCharsets.UTF_8);
    }

    /** s with `what` replaced by `with`, which must occur exactly once. */
    static String replaceOnce(String s, String what, String with) {
        int at = s.indexOf(what);
        assertTrue("\"" + what + "\" in the file", at >= 0 && s.indexOf(what, at + 1) < 0);
        return s.substring(0, at) + with + s.substring(at + what.length());
    }

    /**
     * AnimatedMorphCube as a GLB with its one buffer in the BIN chunk: the
     * JSON as it is with the buffer's "uri" dropped (a GLB buffer 0 without
     * a uri is the BIN chunk).
     */
    static byte[] animatedMorphCubeGlb() throws IOException {
        File dir = file("/gltf/khronos/AnimatedMorphCube/glTF");
        String json = replaceOnce(text(new File(dir, "AnimatedMorphCube.gltf")),
                                  "\"uri\": \"AnimatedMorphCube.bin\",", "");
        return glb(json, read(new File(dir, "AnimatedMorphCube.bin")));
    }

    /** Every object reachable from the roots (getReferences), each once. */
    static List<Object3D> reachable(Object3D[] roots) {
        List<Object3D> all = new ArrayList<Object3D>();
        Set<Object3D> seen = new HashSet<Object3D>();
        List<Object3D> todo = new ArrayList<Object3D>();
        for (Object3D r : roots) {
            todo.add(r);
        }
        while (!todo.isEmpty()) {
            Object3D o = todo.remove(todo.size() - 1);
            if (!seen.add(o)) {
                continue;
            }
            all.add(o);
            Object3D[] refs = new Object3D[o.getReferences(null)];
            o.getReferences(refs);
            for (Object3D r : refs) {
                todo.add(r);
            }
        }
        return all;
    }

    /** User parameter 0 (the glTF name) as text, or null when there is none. */
    static String name(Object3D o) {
        Object u = o.getUserObject();
        if (!(u instanceof Hashtable)) {
            return null;
        }
        Object v = ((Hashtable<?, ?>) u).get(Integer.valueOf(0));
        return v instanceof byte[] ? new String((byte[]) v, StandardCharsets.UTF_8) : null;
    }

    /** glTF animation k -> its controllers (user ID -(k + 1)), over everything reachable. */
    static Map<Integer, List<AnimationController>> controllers(Object3D[] roots) {
        Map<Integer, List<AnimationController>> m = new HashMap<Integer, List<AnimationController>>();
        for (Object3D o : reachable(roots)) {
            if (o instanceof AnimationController && o.getUserID() < 0) {
                Integer k = Integer.valueOf(-o.getUserID() - 1);
                List<AnimationController> l = m.get(k);
                if (l == null) {
                    m.put(k, l = new ArrayList<AnimationController>());
                }
                l.add((AnimationController) o);
            }
        }
        return m;
    }
}
