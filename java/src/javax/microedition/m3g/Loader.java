package javax.microedition.m3g;

import java.io.IOException;
import java.io.InputStream;

/**
 * Loads .m3g files and PNG images (semantics.md section 8). The whole load is
 * done by the native loader; any error in the data, in a referenced file or a
 * reference loop is one IOException.
 */
public class Loader {

    private Loader() {
    }

    /**
     * Loads the file named {@code name}: a path on the file system (external
     * references resolve beside it), or else a resource of the application
     * (Class.getResourceAsStream), whose external references cannot be
     * resolved.
     */
    public static Object3D[] load(String name) throws IOException {
        if (name == null) {
            throw new NullPointerException("name is null");
        }
        IOException fileError;
        try {
            return Native.loaderLoadFile(name);
        } catch (IOException e) {
            fileError = e;
        }
        InputStream in = Loader.class.getResourceAsStream(name);
        if (in == null) {
            throw fileError;
        }
        byte[] data;
        try {
            data = readAll(in);
        } finally {
            in.close();
        }
        return Native.loaderLoadBytes(data, 0);
    }

    /** Loads from {@code data[offset..]}. */
    public static Object3D[] load(byte[] data, int offset) throws IOException {
        if (data == null) {
            throw new NullPointerException("data is null");
        }
        if (offset < 0 || offset >= data.length) {
            // StringBuffer, not string concatenation (StringBuilder is not in CLDC 1.1)
            throw new IndexOutOfBoundsException(new StringBuffer("offset ").append(offset)
                .append(" is outside the ").append(data.length).append(" bytes of data")
                .toString());
        }
        return Native.loaderLoadBytes(data, offset);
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
