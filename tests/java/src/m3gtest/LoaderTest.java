package m3gtest;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotNull;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;
import static org.junit.Assert.fail;

import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.FileInputStream;
import java.io.IOException;
import java.util.Hashtable;
import java.util.zip.Adler32;
import javax.microedition.m3g.Appearance;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.Image2D;
import javax.microedition.m3g.Loader;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.Texture2D;
import javax.microedition.m3g.VertexArray;
import org.junit.Test;

/** semantics.md section 8: Loader from bytes and from a path, errors, user parameters. */
public class LoaderTest {

    /** tests/data/m3g, found from the m3g.api property (tests/java/resources/api.txt). */
    static File dataDir() {
        String api = System.getProperty("m3g.api");
        assertNotNull("m3g.api property", api);
        return new File(new File(api).getParentFile().getParentFile().getParentFile(),
                        "data/m3g");
    }

    static byte[] read(File f) throws IOException {
        FileInputStream in = new FileInputStream(f);
        try {
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            byte[] buf = new byte[4096];
            int n;
            while ((n = in.read(buf)) > 0) {
                out.write(buf, 0, n);
            }
            return out.toByteArray();
        } finally {
            in.close();
        }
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

    @Test
    public void loadsFromAPath() throws IOException {
        Object3D[] roots = Loader.load(new File(dataDir(), "m3x_quad.m3g").getPath());
        assertEquals(1, roots.length);
        assertTrue(roots[0] instanceof VertexArray);
        /* from bytes too: the same content, new objects */
        Object3D[] again = Loader.load(read(new File(dataDir(), "m3x_quad.m3g")), 0);
        assertEquals(1, again.length);
        assertTrue(again[0] instanceof VertexArray);
        assertTrue(again[0] != roots[0]);
        try {
            Loader.load(new File(dataDir(), "no-such-file.m3g").getPath());
            fail("IOException expected");
        } catch (IOException e) {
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
