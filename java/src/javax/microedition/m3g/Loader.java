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
     * (Class.getResourceAsStream). A resource's external references are read
     * as resources too, relative to the folder of the file that holds them:
     * "/res/x.m3g" referencing "tex.png" reads "/res/tex.png" (the native
     * loader joins and normalises each URI and refuses any that leaves the
     * top resource's folder; see include/m3g/loader.h).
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
        return Native.loaderLoadBytes(data, 0, name.substring(0, name.lastIndexOf('/') + 1));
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
        return Native.loaderLoadBytes(data, offset, null);
    }

    /**
     * Called back by the native loader (native/jni/loader_jni.c) for each
     * external reference of a resource load: the bytes of the resource
     * {@code path} (the resource's folder joined to the normalised URI), or
     * null when there is none (that reference then fails the load). An
     * exception is caught by the native side and fails the load with its text.
     */
    static byte[] readResource(String path) throws IOException {
        InputStream in = Loader.class.getResourceAsStream(path);
        if (in == null) {
            return null;
        }
        try {
            return readAll(in);
        } finally {
            in.close();
        }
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
