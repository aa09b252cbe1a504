package m3gtest;

import static org.junit.Assert.assertArrayEquals;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotNull;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;
import static org.junit.Assert.fail;

import java.io.ByteArrayInputStream;
import java.io.File;
import java.io.FileInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Hashtable;
import java.util.List;
import java.util.Map;
import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.Loader;
import javax.microedition.m3g.MorphingMesh;
import javax.microedition.m3g.Node;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.World;
import org.openm3g.embed.ResourceOpener;
import org.openm3g.embed.Resources;
import org.junit.Test;

/**
 * Issue 13, the Java side of glTF import (an extension to JSR 184): Loader.load(String) of
 * a .gltf/.glb name, with its buffers and images beside it through the same opener as a
 * .m3g file's references; Loader.load(byte[], int) of GLB bytes; names as user parameter 0
 * in the Hashtable a .m3g file's parameters give; identity (node i is find(i + 1),
 * animation k the controllers with user ID -(k + 1), only the first active); and the error
 * paths, each an IOException with the importer's message.
 */
public class GltfImportTest {

    static final String MORPH_CUBE = "/gltf/khronos/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf";
    static final String SIMPLE_MORPH = "/gltf/khronos/SimpleMorph/glTF/SimpleMorph.gltf";
    static final String TRIANGLE = "/gltf/khronos/AnimatedTriangle/AnimatedTriangle.gltf";
    static final String PRIMITIVES = "/gltf/khronos/MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf";
    static final String BOX = "/gltf/khronos/BoxAnimated/BoxAnimated.gltf";

    /** Every .gltf under tests/data/gltf, as a resource name. */
    static List<String> allFiles() {
        List<String> out = new ArrayList<String>();
        collect(new File(GltfData.dataDir(), "gltf"), "/gltf", out);
        assertTrue("test files", out.size() >= 10);
        return out;
    }

    private static void collect(File dir, String name, List<String> out) {
        File[] list = dir.listFiles();
        Arrays.sort(list);
        for (File f : list) {
            if (f.isDirectory()) {
                collect(f, name + "/" + f.getName(), out);
            } else if (f.getName().endsWith(".gltf")) {
                out.add(name + "/" + f.getName());
            }
        }
    }

    @Test
    public void everyTestFileImportsAsAWorldFirst() throws Exception {
        for (String r : allFiles()) {
            Object3D[] roots = GltfData.load(r);
            World w = GltfData.world(roots);
            /* glTF node 0 is a Node with user ID 1, and it is in the World */
            Object3D n0 = w.find(1);
            assertTrue(r + ": node 0", n0 instanceof Node);
            assertEquals(r, 1, n0.getUserID());
            /* the importer adds a camera when the file has none: an import always renders */
            assertNotNull(r + ": active camera", w.getActiveCamera());
        }
    }

    @Test
    public void namesAreUserParameterZeroAsForAM3gFile() throws Exception {
        /* MorphPrimitivesTest names node 0 "ルートパート" and node 1 "mesh" */
        World w = GltfData.world(GltfData.load(PRIMITIVES));
        Hashtable<?, ?> t = (Hashtable<?, ?>) w.find(1).getUserObject();
        assertNotNull("node 0 has a name", t);
        assertArrayEquals("\u30eb\u30fc\u30c8\u30d1\u30fc\u30c8".getBytes(StandardCharsets.UTF_8),
                          (byte[]) t.get(Integer.valueOf(0)));
        assertEquals("mesh", GltfData.name(w.find(2)));
        /* AnimatedMorphCube: node "AnimatedMorphCube", animation "Square" */
        Object3D[] cube = GltfData.load(MORPH_CUBE);
        assertEquals("AnimatedMorphCube", GltfData.name(GltfData.world(cube).find(1)));
        Map<Integer, List<AnimationController>> c = GltfData.controllers(cube);
        assertEquals(1, c.size());
        for (AnimationController ac : c.get(Integer.valueOf(0))) {
            assertEquals(-1, ac.getUserID());
            assertEquals("Square", GltfData.name(ac));
        }
    }

    @Test
    public void theFirstAnimationIsActiveTheOthersHaveWeightZero() throws Exception {
        /* BoxAnimated (this revision) has two animations */
        Map<Integer, List<AnimationController>> c = GltfData.controllers(GltfData.load(BOX));
        assertEquals(new HashSet<Integer>(Arrays.asList(0, 1)), c.keySet());
        for (AnimationController ac : c.get(Integer.valueOf(0))) {
            assertEquals(1f, ac.getWeight(), 0f);
            assertEquals(1f, ac.getSpeed(), 0f);
        }
        for (AnimationController ac : c.get(Integer.valueOf(1))) {
            assertEquals(0f, ac.getWeight(), 0f);
        }
    }

    @Test
    public void glbBytesLoadWithTheirBinChunk() throws Exception {
        byte[] glb = GltfData.animatedMorphCubeGlb();
        Object3D[] roots = Loader.load(glb, 0);
        World w = GltfData.world(roots);
        Object3D n = w.find(1);
        assertTrue("the morphed cube: " + n, n instanceof MorphingMesh);
        assertEquals(2, ((MorphingMesh) n).getMorphTargetCount());
        assertEquals("AnimatedMorphCube", GltfData.name(n));
        /* behind an offset too */
        byte[] shifted = new byte[glb.length + 7];
        System.arraycopy(glb, 0, shifted, 7, glb.length);
        assertEquals("AnimatedMorphCube", GltfData.name(GltfData.world(Loader.load(shifted, 7))
                                                               .find(1)));
        /* a JSON-only GLB whose buffers are data: URIs */
        byte[] tri = GltfData.glb(GltfData.text(GltfData.file(TRIANGLE)), null);
        assertTrue(GltfData.world(Loader.load(tri, 0)).find(1) instanceof Node);
    }

    /** Serves in-memory files under "/mem/", recording each name asked. */
    static final class MemOpener implements ResourceOpener {
        final Map<String, byte[]> files = new HashMap<String, byte[]>();
        final List<String> asked = new ArrayList<String>();

        MemOpener put(String name, byte[] data) {
            files.put(name, data);
            return this;
        }

        MemOpener put(String name, File f) throws IOException {
            return put(name, GltfData.read(f));
        }

        @Override
        public InputStream open(String name) {
            asked.add(name);
            byte[] d = files.get(name);
            return d == null ? null : new ByteArrayInputStream(d);
        }

        @Override
        public String toString() {
            return "the test's in-memory files";
        }
    }

    static Object3D[] loadWith(ResourceOpener o, String name) throws IOException {
        Resources.setOpener(o);
        try {
            return Loader.load(name);
        } finally {
            Resources.setOpener(null);
        }
    }

    static IOException expectIO(ResourceOpener o, String name) {
        try {
            loadWith(o, name);
        } catch (IOException e) {
            assertNotNull(name, e.getMessage());
            return e;
        }
        fail(name + " loaded");
        return null;
    }

    @Test
    public void buffersAreReadBesideTheFileThroughTheOpener() throws Exception {
        File dir = GltfData.file(SIMPLE_MORPH).getParentFile();
        MemOpener vm = new MemOpener()
            .put("/mem/m/SimpleMorph.gltf", new File(dir, "SimpleMorph.gltf"))
            .put("/mem/m/simpleMorphGeometry.bin", new File(dir, "simpleMorphGeometry.bin"))
            .put("/mem/m/simpleMorphAnimation.bin", new File(dir, "simpleMorphAnimation.bin"));
        Object3D[] roots = loadWith(vm, "/mem/m/SimpleMorph.gltf");
        assertTrue(GltfData.world(roots).find(1) instanceof Node);
        assertEquals("the file first", "/mem/m/SimpleMorph.gltf", vm.asked.get(0));
        assertEquals(new HashSet<String>(Arrays.asList("/mem/m/SimpleMorph.gltf",
                                                       "/mem/m/simpleMorphGeometry.bin",
                                                       "/mem/m/simpleMorphAnimation.bin")),
                     new HashSet<String>(vm.asked));
        /* a .glb name served by the hook */
        MemOpener glb = new MemOpener().put("/mem/cube.glb", GltfData.animatedMorphCubeGlb());
        assertEquals("AnimatedMorphCube",
                     GltfData.name(GltfData.world(loadWith(glb, "mem/cube.glb")).find(1)));
        /* JSON bytes the VM read itself, with their base name: buffers beside it */
        final byte[] json = GltfData.read(GltfData.file(SIMPLE_MORPH));
        Object3D[] again = GltfData.withDataResources(new GltfData.Body<Object3D[]>() {
            public Object3D[] run() throws Exception {
                return Resources.load(json, 0, SIMPLE_MORPH);
            }
        });
        assertTrue(GltfData.world(again).find(1) instanceof Node);
        /* or with a resolver, which gets the relative URIs */
        final List<String> uris = new ArrayList<String>();
        Resources.load(json, 0, new ResourceOpener() {
            public InputStream open(String name) throws IOException {
                uris.add(name);
                return new FileInputStream(new File(dir, name));
            }
        });
        assertEquals(new HashSet<String>(Arrays.asList("simpleMorphGeometry.bin",
                                                       "simpleMorphAnimation.bin")),
                     new HashSet<String>(uris));
    }

    @Test
    public void aMissingExternalBufferIsAnIOExceptionNamingIt() throws Exception {
        File dir = GltfData.file(SIMPLE_MORPH).getParentFile();
        MemOpener vm = new MemOpener()
            .put("/mem/SimpleMorph.gltf", new File(dir, "SimpleMorph.gltf"))
            .put("/mem/simpleMorphAnimation.bin", new File(dir, "simpleMorphAnimation.bin"));
        IOException e = expectIO(vm, "/mem/SimpleMorph.gltf");
        assertTrue(e.getMessage(), e.getMessage().contains("simpleMorphGeometry.bin"));
        /* GLB bytes with an external buffer and no resolver */
        String json = GltfData.text(new File(dir, "SimpleMorph.gltf"));
        try {
            Loader.load(GltfData.glb(json, null), 0);
            fail("a GLB with an external buffer loaded without a resolver");
        } catch (IOException x) {
            assertTrue(x.getMessage(), x.getMessage().contains("simpleMorph"));
        }
    }

    @Test
    public void aBufferUriOutsideTheFolderIsRefused() throws Exception {
        File dir = GltfData.file(SIMPLE_MORPH).getParentFile();
        String json = GltfData.replaceOnce(GltfData.text(new File(dir, "SimpleMorph.gltf")),
                                           "\"simpleMorphGeometry.bin\"",
                                           "\"../simpleMorphGeometry.bin\"");
        MemOpener vm = new MemOpener()
            .put("/mem/sub/SimpleMorph.gltf", json.getBytes(StandardCharsets.UTF_8))
            .put("/mem/simpleMorphGeometry.bin", new File(dir, "simpleMorphGeometry.bin"))
            .put("/mem/sub/simpleMorphAnimation.bin", new File(dir, "simpleMorphAnimation.bin"));
        IOException e = expectIO(vm, "/mem/sub/SimpleMorph.gltf");
        assertTrue(e.getMessage(), e.getMessage().contains("../simpleMorphGeometry.bin"));
        assertTrue("the file outside was never asked for: " + vm.asked,
                   !vm.asked.contains("/mem/simpleMorphGeometry.bin"));
    }

    @Test
    public void malformedJsonIsAnIOException() throws Exception {
        String good = GltfData.text(GltfData.file(TRIANGLE));
        String[] bad = {
            "", "{", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [", "not json at all",
            good.substring(0, good.length() / 2), good.replace("\"nodes\"", "\"nodes\" \"\""),
        };
        for (String b : bad) {
            MemOpener vm = new MemOpener().put("/mem/bad.gltf", b.getBytes(StandardCharsets.UTF_8));
            IOException e = expectIO(vm, "/mem/bad.gltf");
            assertTrue(b + ": " + e.getMessage(), e.getMessage().length() > "Loader.load".length());
            /* the same JSON wrapped in a GLB, from bytes */
            try {
                Loader.load(GltfData.glb(b, null), 0);
                fail("GLB of bad JSON loaded: " + b);
            } catch (IOException x) {
                assertNotNull(x.getMessage());
            }
        }
    }

    @Test
    public void aTruncatedGlbIsAnIOException() throws Exception {
        byte[] glb = GltfData.animatedMorphCubeGlb();
        Loader.load(glb, 0); /* whole, it loads */
        /* cut after the magic at every length up to the JSON chunk, then in steps */
        for (int n = 4; n < glb.length; n += n < 64 ? 1 : 61) {
            byte[] cut = Arrays.copyOf(glb, n);
            try {
                Loader.load(cut, 0);
                fail("a GLB cut to " + n + " of " + glb.length + " bytes loaded");
            } catch (IOException e) {
                assertTrue(n + ": " + e.getMessage(), e.getMessage().length() > 12);
            }
        }
        /* the header's length says more than there is */
        byte[] longer = glb.clone();
        longer[8] = (byte) (longer[8] + 4);
        try {
            Loader.load(longer, 0);
            fail("a GLB whose length field exceeds its bytes loaded");
        } catch (IOException e) {
            assertNotNull(e.getMessage());
        }
    }

    @Test
    public void theSameObjectsComeBackAsPeers() throws Exception {
        Object3D[] roots = GltfData.load(BOX);
        World w = GltfData.world(roots);
        assertSame(w.find(1), w.find(1));
        /* glTF node 0 is one of BoxAnimated's two scene roots: it hangs in the World */
        Node n0 = (Node) w.find(1);
        assertNotNull(n0.getParent());
    }
}
