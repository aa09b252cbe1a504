package javax.microedition.m3g;

import java.io.IOException;
import java.io.InputStream;
import java.util.Hashtable;

/**
 * Loads .m3g files and PNG images (semantics.md section 8), and, as an
 * extension to JSR 184, glTF 2.0 assets. The whole load is done natively
 * (the .m3g loader, or the glTF importer of include/m3g/gltf.h); any error in
 * the data, in a referenced file or a reference loop is one IOException.
 *
 * <p><b>glTF 2.0 (an extension to JSR 184).</b> A name that ends in
 * {@code .gltf} or {@code .glb} (any case), and any data that starts with the
 * GLB magic {@code "glTF"} or is JSON (its first byte after blanks is
 * <code>'{'</code>, which no .m3g file or PNG image starts with), is imported
 * as glTF 2.0 instead (see
 * docs/GLTF.md for the mapping): the roots are the imported World first;
 * glTF node i is the Node with user ID i + 1 ({@code world.find(i + 1)}),
 * glTF animation k the AnimationController(s) with user ID -(k + 1), the
 * first animation active (weight 1) and the others at weight 0. Each
 * imported Node and controller carries its glTF name as user parameter 0,
 * so {@code getUserObject()} is a Hashtable mapping Integer 0 to the name's
 * UTF-8 bytes, exactly as for a .m3g file's user parameters. External
 * buffers and images of a .gltf are read beside it through the same opener
 * and with the same rules as a .m3g file's external references (relative
 * URIs that stay inside the file's folder; {@code data:} URIs are read from
 * the file itself). A glTF error (malformed JSON, a truncated GLB, an
 * accessor out of range, a missing buffer, ...) is an IOException with the
 * importer's message naming the glTF object ("accessors[3]: ..."); a library
 * built without the importer throws an IOException saying that glTF import
 * is not built in.
 */
public class Loader {

    private Loader() {
    }

    /**
     * Loads the resource or URI {@code name}. A name with a scheme
     * ("file:/x.m3g") is a URI; any other is a resource name, absolute from
     * the root ("models/a.m3g" is "/models/a.m3g"); a name is never a host
     * path. It is opened, with each of its external references, through the
     * org.openm3g.embed.Resources opener: the VM's hook, or by default the
     * calling thread's context class loader, m3g.jar's class loader, and the
     * host file system for file: URIs only where the embedding allows it
     * (see docs/EMBEDDING.md); without that package, by
     * Class.getResourceAsStream. A reference resolves beside the file that
     * holds it: "/res/x.m3g" referencing "tex.png" reads "/res/tex.png" (the
     * native loader joins and normalises each URI and refuses any that
     * leaves the top file's folder; see include/m3g/loader.h). A name
     * nobody opens is an IOException naming every place tried.
     *
     * @param name a resource name or a URI
     * @return the root objects of the file (those no other loaded object
     *         references), or the single immutable Image2D of a PNG image
     * @throws NullPointerException if {@code name} is null
     * @throws IOException if the name cannot be opened, or the data, a referenced
     *         file or the references between them are not valid (a loop included)
     */
    public static Object3D[] load(String name) throws IOException {
        if (name == null) {
            throw new NullPointerException("name is null");
        }
        String path = resourcePath(name);
        Hashtable opener = Platform.resources();
        byte[] data = readResource(opener, path);
        if (data.length == 0) {
            throw new IOException(new StringBuffer(path).append(": the resource is empty")
                                  .toString());
        }
        return Native.loaderLoadBytes(data, 0, folderOf(path), opener, isGltf(path, data, 0));
    }

    /**
     * glTF, not .m3g: a name ending in .gltf or .glb, GLB bytes (magic
     * "glTF"), or JSON (the first byte after blanks and a UTF-8 byte order
     * mark is '{'; a .m3g file starts with 0xAB, a PNG image with 0x89).
     */
    private static boolean isGltf(String name, byte[] data, int offset) {
        if (name != null) {
            String n = name.toLowerCase();
            if (n.endsWith(".gltf") || n.endsWith(".glb")) {
                return true;
            }
        }
        int i = offset;
        if (data.length - i >= 4 && data[i] == 'g' && data[i + 1] == 'l' && data[i + 2] == 'T'
            && data[i + 3] == 'F') {
            return true;
        }
        if (data.length - i >= 3 && data[i] == (byte) 0xEF && data[i + 1] == (byte) 0xBB
            && data[i + 2] == (byte) 0xBF) {
            i += 3;
        }
        while (i < data.length && (data[i] == ' ' || data[i] == '\t' || data[i] == '\n'
                                   || data[i] == '\r')) {
            i++;
        }
        return i < data.length && data[i] == '{';
    }

    /** A URI (it has a scheme) as it is, any other name absolute from the root. */
    private static String resourcePath(String name) {
        return name.startsWith("/") || hasScheme(name) ? name
               : new StringBuffer("/").append(name).toString();
    }

    /** "/a/b.m3g" -> "/a/", "file:x.m3g" -> "file:": what references resolve beside. */
    private static String folderOf(String path) {
        int slash = path.lastIndexOf('/');
        return path.substring(0, slash >= 0 ? slash + 1 : path.indexOf(':') + 1);
    }

    /** RFC 3986: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":" */
    private static boolean hasScheme(String name) {
        int colon = name.indexOf(':');
        if (colon < 1) {
            return false;
        }
        for (int i = 0; i < colon; i++) {
            char c = name.charAt(i);
            boolean alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
            if (!alpha && (i == 0 || !((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.'))) {
                return false;
            }
        }
        return true;
    }

    /**
     * Loads from {@code data[offset..]}: a .m3g file, a PNG image, or (the
     * glTF extension, see above) GLB bytes, recognised by their magic
     * "glTF", or glTF JSON. External references (and a glTF's external
     * buffers and images) fail the load, unless the call comes from
     * org.openm3g.embed.Resources.load(data, offset, baseName or resolver),
     * the embedding extension that resolves them.
     *
     * @param data the bytes
     * @param offset where the file starts in {@code data}
     * @return the root objects of the file (those no other loaded object
     *         references), or the single immutable Image2D of a PNG image
     * @throws NullPointerException if {@code data} is null
     * @throws IndexOutOfBoundsException if {@code offset} is outside [0, data.length)
     * @throws IOException if the data is not a valid file, or it has external
     *         references that nothing resolves
     */
    public static Object3D[] load(byte[] data, int offset) throws IOException {
        Object[] resolver = Platform.pendingResolver(); // taken even when the arguments are bad
        if (data == null) {
            throw new NullPointerException("data is null");
        }
        if (offset < 0 || offset >= data.length) {
            // StringBuffer, not string concatenation (StringBuilder is not in CLDC 1.1)
            throw new IndexOutOfBoundsException(new StringBuffer("offset ").append(offset)
                .append(" is outside the ").append(data.length).append(" bytes of data")
                .toString());
        }
        if (resolver == null) {
            return Native.loaderLoadBytes(data, offset, null, null, isGltf(null, data, offset));
        }
        // {opener, base name}: references beside the base name, or (no name)
        // handed to the opener as the normalised URIs they are
        String base = (String) resolver[1];
        return Native.loaderLoadBytes(data, offset, base == null ? "" : folderOf(resourcePath(base)),
                                      (Hashtable) resolver[0], isGltf(base, data, offset));
    }

    /**
     * The bytes of {@code path} from {@code opener} (see Platform.resources),
     * or from Class.getResourceAsStream when there is none. Also called back
     * by the native loader (native/jni/loader_jni.c) for each external
     * reference, with the folder of the top file joined to the normalised
     * URI; its IOException fails the load and its text is kept in the
     * load's message.
     */
    static byte[] readResource(Hashtable opener, String path) throws IOException {
        if (opener == null) {
            InputStream in = path.startsWith("/") ? Loader.class.getResourceAsStream(path) : null;
            if (in == null) {
                throw new IOException(new StringBuffer(path)
                    .append(": not found; tried Class.getResourceAsStream (m3g's own class path)")
                    .toString());
            }
            try {
                return readAll(in);
            } finally {
                in.close();
            }
        }
        Object r = opener.get(path);
        if (r instanceof InputStream) {
            InputStream in = (InputStream) r;
            try {
                return readAll(in);
            } finally {
                in.close();
            }
        }
        if (r instanceof IOException) {
            throw (IOException) r;
        }
        throw new IOException(new StringBuffer(path).append(": the resource opener gave nothing")
                              .toString());
    }

    private static byte[] readAll(InputStream in) throws IOException {
        byte[] buf = new byte[8192];
        int n = 0;
        for (;;) {
            if (n == buf.length) {
                byte[] bigger = new byte[buf.length * 2];
                System.arraycopy(buf, 0, bigger, 0, n);
                buf = bigger;
            }
            int r = in.read(buf, n, buf.length - n);
            if (r < 0) {
                break;
            }
            n += r;
        }
        byte[] out = new byte[n];
        System.arraycopy(buf, 0, out, 0, n);
        return out;
    }
}
