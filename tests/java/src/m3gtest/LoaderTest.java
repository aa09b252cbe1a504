package m3gtest;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertFalse;
import static org.junit.Assert.assertNotNull;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;
import static org.junit.Assert.fail;

import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.Hashtable;
import java.util.List;
import java.util.zip.Adler32;
import javax.microedition.m3g.Appearance;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.Image2D;
import javax.microedition.m3g.Loader;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.Texture2D;
import javax.microedition.m3g.VertexArray;
import org.openm3g.embed.ResourceOpener;
import org.openm3g.embed.Resources;
import org.junit.Test;

/**
 * semantics.md section 8: Loader from bytes and from names, errors, user parameters; where
 * names are opened (org.openm3g.embed.Resources: the context class loader, the VM's hook,
 * file: URIs behind a switch) and bytes with a base name or a resolver.
 */
public class LoaderTest {

    /** tests/data/m3g. */
    static File dataDir() {
        return new File(TestFiles.dataRoot(), "m3g");
    }

    static byte[] read(File f) throws IOException {
        return TestFiles.read(f);
    }

    /* ---- a tiny writer for hand-made files ---- */
    static final class W {
        final ByteArrayOutputStream b = new ByteArrayOutputStream();
        W u8(int x) { b.write(x & 0xFF); return this; }
        W u32(int x) { return u8(x).u8(x >> 8).u8(x >> 16).u8(x >> 24); }
        W raw(byte[] d) { b.write(d, 0, d.length); return this; }
        byte[] bytes() { return b.toByteArray(); }
    }

    static byte[] object(int type, byte[] data) {
        return new W().u8(type).u32(data.length).raw(data).bytes();
    }

    static byte[] section(byte[] objs) {
        W w = new W().u8(0).u32(objs.length + 13).u32(objs.length).raw(objs);
        Adler32 a = new Adler32();
        a.update(w.bytes());
        return w.u32((int) a.getValue()).bytes();
    }

    static byte[] header(int total) {
        return object(0, new W().u8(1).u8(0).u8(0).u32(total).u32(0).u8('t').u8(0).bytes());
    }

    static byte[] file(byte[] objs) {
        byte[] ident = {(byte) 0xAB, 0x4A, 0x53, 0x52, 0x31, 0x38, 0x34, (byte) 0xBB,
                        0x0D, 0x0A, 0x1A, 0x0A};
        byte[] body = section(objs);
        int total = ident.length + section(header(0)).length + body.length;
        return new W().raw(ident).raw(section(header(total))).raw(body).bytes();
    }

    /** A Group: Object3D (user id, no tracks, the given parameters), no transforms. */
    static byte[] group(int userId, int[] paramIds, byte[][] params) {
        W w = new W().u32(userId).u32(0).u32(paramIds.length);
        for (int i = 0; i < paramIds.length; i++) {
            w.u32(paramIds[i]).u32(params[i].length).raw(params[i]);
        }
        w.u8(0).u8(0).u8(1).u8(1).u8(255).u32(-1).u8(0).u32(0);
        return object(9, w.bytes());
    }

    @Test
    public void loadsBytesWithUserParameters() throws IOException {
        byte[] f = file(group(42, new int[] {7, 9}, new byte[][] {{1, 2, 3}, {}}));
        Object3D[] roots = Loader.load(f, 0);
        assertEquals(1, roots.length);
        assertTrue(roots[0] instanceof Group);
        assertEquals(42, roots[0].getUserID());
        Hashtable<?, ?> t = (Hashtable<?, ?>) roots[0].getUserObject();
        assertEquals(2, t.size());
        byte[] p = (byte[]) t.get(Integer.valueOf(7));
        assertEquals(3, p.length);
        assertEquals(3, p[2]);
        assertEquals(0, ((byte[]) t.get(Integer.valueOf(9))).length);

        /* the same data behind an offset */
        byte[] shifted = new byte[f.length + 5];
        System.arraycopy(f, 0, shifted, 5, f.length);
        assertEquals(42, Loader.load(shifted, 5)[0].getUserID());
        /* no parameters: no user object */
        assertNull(Loader.load(file(group(1, new int[0], new byte[0][])), 0)[0].getUserObject());
    }

    @Test
    public void duplicateParameterIdIsAnIOException() {
        expectIO(file(group(1, new int[] {3, 3}, new byte[][] {{1}, {2}})));
    }

    @Test
    public void badDataIsAnIOException() {
        byte[] good = file(group(1, new int[0], new byte[0][]));
        byte[] bad = good.clone();
        bad[0] = 0;
        expectIO(bad);
        bad = good.clone();
        bad[bad.length - 1] ^= 1; // checksum
        expectIO(bad);
        expectIO(new byte[] {1, 2, 3});
        for (int n = 1; n < good.length; n++) {
            byte[] cut = new byte[n];
            System.arraycopy(good, 0, cut, 0, n);
            expectIO(cut);
        }
    }

    static void expectIO(byte[] data) {
        try {
            Loader.load(data, 0);
            fail("IOException expected");
        } catch (IOException e) {
            assertNotNull(e.getMessage());
        }
    }

    @Test
    public void nullAndOffsets() throws IOException {
        try {
            Loader.load((byte[]) null, 0);
            fail("NPE expected");
        } catch (NullPointerException e) {
            // expected
        }
        try {
            Loader.load((String) null);
            fail("NPE expected");
        } catch (NullPointerException e) {
            // expected
        }
        byte[] f = file(group(1, new int[0], new byte[0][]));
        for (int off : new int[] {-1, f.length, f.length + 10}) {
            try {
                Loader.load(f, off);
                fail("IOOBE expected for " + off);
            } catch (IndexOutOfBoundsException e) {
                // expected
            }
        }
    }

    /** The test resources folder (tests/java/resources). */
    static File resDir() {
        return new File(System.getProperty("m3g.api")).getParentFile();
    }

    static void expectIOContaining(String name, String... parts) {
        try {
            Loader.load(name);
            fail(name + " loaded");
        } catch (IOException e) {
            for (String p : parts) {
                assertTrue(e.getMessage(), e.getMessage().contains(p));
            }
        }
    }

    @Test
    public void aPlainNameIsNeverAHostPath() throws IOException {
        File f = new File(dataDir(), "m3x_quad.m3g");
        assertTrue(f.isFile());
        Resources.setHostFilesAllowed(true);
        try {
            /* an absolute host path is a resource name: not found, every place named */
            expectIOContaining(f.getAbsolutePath(), f.getAbsolutePath(), "not found",
                               "context class loader", "class loader of m3g.jar",
                               "host file system (file: URIs only)");
            /* as a file: URI with the switch on it loads */
            Object3D[] roots = Loader.load(f.toURI().toString());
            assertEquals(1, roots.length);
            assertTrue(roots[0] instanceof VertexArray);
            expectIOContaining(new File(dataDir(), "no-such-file.m3g").toURI().toString(),
                               "no-such-file.m3g", "not found");
        } finally {
            Resources.setHostFilesAllowed(false);
        }
        /* from bytes too: the same content, new objects */
        Object3D[] again = Loader.load(read(f), 0);
        assertEquals(1, again.length);
        assertTrue(again[0] instanceof VertexArray);
    }

    @Test
    public void fileUrisAreRefusedByDefault() throws IOException {
        assertFalse("host files are off unless -Dorg.openm3g.hostFiles=true",
                    Resources.isHostFilesAllowed());
        String uri = new File(dataDir(), "m3x_quad.m3g").toURI().toString();
        expectIOContaining(uri, uri, "not the host file system (off", "org.openm3g.hostFiles");
        /* a file: URI's external references are file: URIs beside it */
        File scene = new File(resDir(), "m3gtest/res/scene.m3g");
        Resources.setHostFilesAllowed(true);
        try {
            Object3D[] roots = Loader.load(scene.toURI().toString());
            assertEquals(2, roots.length);
            assertEquals(4, ((Image2D) roots[0]).getWidth());
        } finally {
            Resources.setHostFilesAllowed(false);
        }
    }

    /** A folder "dir" with scene.m3g, tex.png and sub/inner.m3g of the test resources. */
    static File copyScene(File dir) throws IOException {
        File src = new File(resDir(), "m3gtest/res");
        for (String n : new String[] {"scene.m3g", "tex.png", "sub/inner.m3g"}) {
            File to = new File(dir, n);
            to.getParentFile().mkdirs();
            FileOutputStream out = new FileOutputStream(to);
            try {
                out.write(read(new File(src, n)));
            } finally {
                out.close();
            }
        }
        return dir;
    }

    @Test
    public void namesResolveThroughTheContextClassLoader() throws Exception {
        File root = Files.createTempDirectory("m3gctx").toFile();
        copyScene(new File(root, "ctx"));
        URLClassLoader midlet = new URLClassLoader(new URL[] {root.toURI().toURL()}, null);
        Thread t = Thread.currentThread();
        ClassLoader before = t.getContextClassLoader();
        t.setContextClassLoader(midlet);
        try {
            Object3D[] roots = Loader.load("/ctx/scene.m3g");
            assertEquals(2, roots.length);
            Appearance ap = (Appearance) roots[1];
            assertSame(roots[0], ap.getTexture(0).getImage()); /* the reference beside it */
            /* a name without '/' is absolute too */
            assertEquals(2, Loader.load("ctx/scene.m3g").length);
        } finally {
            t.setContextClassLoader(before);
            midlet.close();
        }
        /* not on any loader now: every place named */
        expectIOContaining("/ctx/scene.m3g", "/ctx/scene.m3g: not found",
                           "the context class loader of thread \"" + t.getName() + "\"",
                           "the class loader of m3g.jar", "not the host file system");
    }

    /** Serves files of a folder under "/vm/", recording each name asked. */
    static class VmOpener implements ResourceOpener {
        final File dir;
        final List<String> asked = new ArrayList<String>();
        VmOpener(File dir) { this.dir = dir; }
        @Override
        public InputStream open(String name) throws IOException {
            asked.add(name);
            if (name.equals("/vm/broken.m3g")) {
                throw new IOException("the VM's storage failed");
            }
            if (!name.startsWith("/vm/")) {
                return null;
            }
            File f = new File(dir, name.substring(4));
            return f.isFile() ? new FileInputStream(f) : null;
        }
        @Override
        public String toString() { return "the VM's MIDlet suite store"; }
    }

    @Test
    public void theVmsHookOpensNamesAndReferences() throws Exception {
        VmOpener vm = new VmOpener(copyScene(Files.createTempDirectory("m3gvm").toFile()));
        Resources.setOpener(vm);
        try {
            assertSame(vm, Resources.getOpener());
            Object3D[] roots = Loader.load("/vm/scene.m3g");
            assertEquals(2, roots.length);
            /* the top file, then its references beside it, each normalised name once */
            assertEquals("/vm/scene.m3g", vm.asked.get(0));
            assertEquals(new HashSet<String>(Arrays.asList("/vm/scene.m3g", "/vm/tex.png",
                                                           "/vm/sub/inner.m3g")),
                         new HashSet<String>(vm.asked));
            assertEquals(3, vm.asked.size());
            /* the hook replaces the defaults: a resource on the class path is not found */
            expectIOContaining("/m3gtest/res/scene.m3g",
                               "/m3gtest/res/scene.m3g: not found; tried the VM's MIDlet suite store");
            expectIOContaining("/vm/broken.m3g", "the VM's storage failed");
            /* a reference the hook cannot open names it and the place */
            Resources.setOpener(new VmOpener(new File(resDir(), "m3gtest/res")));
            expectIOContaining("/vm/missing.m3g", "/vm/nothere.png: not found",
                               "the VM's MIDlet suite store");
        } finally {
            Resources.setOpener(null);
        }
        assertTrue(Resources.getOpener() != vm);
        assertEquals(2, Loader.load("/m3gtest/res/scene.m3g").length);
    }

    @Test
    public void bytesWithABaseNameOrAResolverKeepTheirReferences() throws IOException {
        byte[] scene = read(new File(resDir(), "m3gtest/res/scene.m3g"));
        /* with a base name: beside it, through the current opener */
        Object3D[] roots = Resources.load(scene, 0, "/m3gtest/res/scene.m3g");
        assertEquals(2, roots.length);
        assertEquals(4, ((Image2D) roots[0]).getWidth());
        /* the same bytes behind an offset */
        byte[] shifted = new byte[scene.length + 3];
        System.arraycopy(scene, 0, shifted, 3, scene.length);
        assertEquals(2, Resources.load(shifted, 3, "/m3gtest/res/scene.m3g").length);
        /* a base name in another folder: tex.png is not there */
        try {
            Resources.load(scene, 0, "/m3gtest/scene.m3g");
            fail("references resolved in the wrong folder");
        } catch (IOException e) {
            assertTrue(e.getMessage(), e.getMessage().contains("/m3gtest/tex.png"));
        }
        /* with a resolver: it gets each normalised relative URI */
        VmOpener vm = new VmOpener(new File(resDir(), "m3gtest/res")) {
            @Override
            public InputStream open(String name) throws IOException {
                asked.add(name);
                return new FileInputStream(new File(dir, name));
            }
        };
        assertEquals(2, Resources.load(scene, 0, vm).length);
        assertEquals(new HashSet<String>(Arrays.asList("tex.png", "sub/inner.m3g")),
                     new HashSet<String>(vm.asked));
        /* and plain Loader.load(bytes) after them still has no resolver */
        try {
            Loader.load(scene, 0);
            fail("bytes with external references loaded");
        } catch (IOException e) {
            // expected
        }
        /* bad arguments leave nothing behind for the next load */
        try {
            Resources.load(scene, -1, "/m3gtest/res/scene.m3g");
            fail("IOOBE expected");
        } catch (IndexOutOfBoundsException e) {
            // expected
        }
        try {
            Loader.load(scene, 0);
            fail("bytes with external references loaded");
        } catch (IOException e) {
            // expected
        }
        try {
            Resources.load(scene, 0, (String) null);
            fail("NPE expected");
        } catch (NullPointerException e) {
            // expected
        }
        try {
            Resources.load(scene, 0, (ResourceOpener) null);
            fail("NPE expected");
        } catch (NullPointerException e) {
            // expected
        }
    }

    @Test
    public void peersKeepTheirIdentity() throws IOException {
        /* 2: child, 3: parent of 2 */
        byte[] child = group(5, new int[0], new byte[0][]);
        W parent = new W().u32(6).u32(0).u32(0).u8(0).u8(0).u8(1).u8(1).u8(255).u32(-1).u8(0)
                          .u32(1).u32(2);
        byte[] objs = new W().raw(child).raw(object(9, parent.bytes())).bytes();
        Object3D[] roots = Loader.load(file(objs), 0);
        assertEquals(1, roots.length);
        Group g = (Group) roots[0];
        assertEquals(6, g.getUserID());
        assertSame(g.getChild(0), g.getChild(0));
        assertSame(g, g.getChild(0).getParent());
    }

    /*
     * Resources in tests/java/resources/m3gtest/res (on the test classpath):
     * scene.m3g references tex.png and sub/inner.m3g (a Texture2D of
     * "../tex.png", the same resource) and holds an Appearance of that
     * texture; missing.m3g references nothere.png; escape.m3g references
     * "../LoaderTest.class", outside its folder.
     */

    @Test
    public void resourceReferencesResolveAsResourcesBesideTheFile() throws IOException {
        Object3D[] roots = Loader.load("/m3gtest/res/scene.m3g");
        assertEquals(2, roots.length);
        Image2D img = (Image2D) roots[0];
        assertEquals(4, img.getWidth());
        assertEquals(4, img.getHeight());
        Appearance ap = (Appearance) roots[1];
        assertEquals(1, ap.getUserID());
        Texture2D tex = ap.getTexture(0);
        assertEquals(2, tex.getUserID());
        /* "tex.png" and sub/inner.m3g's "../tex.png" are one resource, read once */
        assertSame(img, tex.getImage());
        /* the nested file loaded on its own is the top file: its "../tex.png"
         * would leave the top folder (res/sub/), which is refused */
        try {
            Loader.load("/m3gtest/res/sub/inner.m3g");
            fail("a reference above the top resource's folder loaded");
        } catch (IOException e) {
            assertTrue(e.getMessage(), e.getMessage().indexOf("climbs above") >= 0);
        }
    }

    @Test
    public void missingOrEscapingResourceReferenceIsAnIOException() {
        try {
            Loader.load("/m3gtest/res/missing.m3g");
            fail("missing reference loaded");
        } catch (IOException e) {
            assertTrue(e.getMessage(), e.getMessage().indexOf("nothere.png") >= 0);
        }
        try {
            Loader.load("/m3gtest/res/escape.m3g");
            fail("a reference above the resource's folder loaded");
        } catch (IOException e) {
            assertTrue(e.getMessage(), e.getMessage().indexOf("../LoaderTest.class") >= 0);
        }
        /* from bytes there is no folder and no resolver */
        try {
            Loader.load(read(new File(new File(System.getProperty("m3g.api")).getParentFile(),
                                      "m3gtest/res/scene.m3g")), 0);
            fail("bytes with external references loaded");
        } catch (IOException e) {
            // expected
        }
    }
}
