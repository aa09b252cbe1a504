package org.openm3g.desktop;

import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.URISyntaxException;
import java.net.URL;
import java.security.CodeSource;

/**
 * Loads the JNI library without the user setting java.library.path:
 * <ol>
 * <li>a file next to the jar (or next to the class folder), found through the
 * CodeSource of this class;</li>
 * <li>a copy packed inside the jar under /native/&lt;folder&gt;/ (the
 * folder for this JVM is {@link NativeFolder#current()}: linux-x86_64,
 * linux-aarch64, linux-armhf, linux-armel, ...), unpacked to a temporary
 * file;</li>
 * <li>System.loadLibrary.</li>
 * </ol>
 * The system property {@code org.openm3g.library} (an absolute file name) overrides all three.
 */
public final class NativeLoader {

    /** The library's base name, as given to System.loadLibrary. */
    public static final String LIBRARY = "m3gjni";
    private static boolean loaded;

    /* javax.microedition.m3g finds this class by name (Class.forName, which
     * initialises it), so loading happens here. */
    static {
        load();
    }

    private NativeLoader() {
    }

    /**
     * The resource folder for this platform, e.g. "linux-x86_64" or
     * "linux-armhf" (see {@link NativeFolder}).
     *
     * @return the folder name
     * @throws UnsatisfiedLinkError when no folder fits this platform
     */
    public static String platform() {
        return NativeFolder.current();
    }

    /**
     * Loads libm3gjni once (later calls return at once).
     *
     * @throws UnsatisfiedLinkError when no way finds a library that loads;
     *         the message lists each place tried and why it failed
     */
    public static synchronized void load() {
        if (loaded) {
            return;
        }
        String fileName = System.mapLibraryName(LIBRARY);
        StringBuilder tried = new StringBuilder();

        String override = System.getProperty("org.openm3g.library");
        if (override != null) {
            System.load(new File(override).getAbsolutePath());
            loaded = true;
            return;
        }

        File beside = besideCodeSource(fileName);
        if (beside != null) {
            if (beside.isFile()) {
                try {
                    System.load(beside.getAbsolutePath());
                    loaded = true;
                    return;
                } catch (UnsatisfiedLinkError e) {
                    tried.append("\n  ").append(beside).append(": ").append(e.getMessage());
                }
            } else {
                tried.append("\n  ").append(beside).append(": no such file");
            }
        }

        String folder = null;
        try {
            folder = platform();
        } catch (UnsatisfiedLinkError e) {
            tried.append("\n  jar: ").append(e.getMessage());
        }
        String resource = "/native/" + folder + "/" + fileName;
        URL url = folder == null ? null : NativeLoader.class.getResource(resource);
        if (url != null) {
            try {
                File tmp = unpack(resource, fileName);
                System.load(tmp.getAbsolutePath());
                loaded = true;
                return;
            } catch (IOException e) {
                tried.append("\n  jar:").append(resource).append(": ").append(e);
            } catch (UnsatisfiedLinkError e) {
                tried.append("\n  jar:").append(resource).append(": ").append(e.getMessage());
            }
        } else if (folder != null) {
            tried.append("\n  jar:").append(resource).append(": not packed in the jar (folder ")
                 .append(folder).append(" for this JVM)");
        }

        try {
            System.loadLibrary(LIBRARY);
            loaded = true;
        } catch (UnsatisfiedLinkError e) {
            tried.append("\n  System.loadLibrary(\"").append(LIBRARY).append("\"): ")
                 .append(e.getMessage());
            UnsatisfiedLinkError err =
                new UnsatisfiedLinkError("cannot load the M3G JNI library; tried:" + tried);
            err.initCause(e);
            throw err;
        }
    }

    /* The library file in the folder holding this class's jar (or class tree root). */
    private static File besideCodeSource(String fileName) {
        try {
            CodeSource cs = NativeLoader.class.getProtectionDomain().getCodeSource();
            if (cs == null || cs.getLocation() == null) {
                return null;
            }
            URL loc = cs.getLocation();
            if (!"file".equals(loc.getProtocol())) {
                return null;
            }
            File f = new File(loc.toURI());
            File dir = f.isDirectory() ? f : f.getParentFile();
            return dir == null ? null : new File(dir, fileName);
        } catch (SecurityException e) {
            return null;
        } catch (URISyntaxException e) {
            return null;
        } catch (IllegalArgumentException e) {
            return null;
        }
    }

    private static File unpack(String resource, String fileName) throws IOException {
        InputStream in = NativeLoader.class.getResourceAsStream(resource);
        if (in == null) {
            throw new IOException("resource vanished: " + resource);
        }
        // A private temp dir per process: the file name stays the library's
        // own (some loaders care) and nothing else can swap the file.
        File dir = File.createTempFile("m3gjni", "");
        if (!dir.delete() || !dir.mkdir()) {
            in.close();
            throw new IOException("cannot create temporary folder " + dir);
        }
        dir.deleteOnExit();
        File out = new File(dir, fileName);
        out.deleteOnExit();
        OutputStream os = new FileOutputStream(out);
        try {
            byte[] buf = new byte[65536];
            int n;
            while ((n = in.read(buf)) > 0) {
                os.write(buf, 0, n);
            }
        } finally {
            try {
                os.close();
            } finally {
                in.close();
            }
        }
        return out;
    }
}
