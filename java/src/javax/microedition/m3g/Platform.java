package javax.microedition.m3g;

import java.util.Hashtable;

/**
 * The hook between the public package and its host, written against CLDC 1.1
 * only. On a desktop JVM the optional package org.openm3g.desktop, found by
 * name, loads the JNI library (its NativeLoader does so when initialised) and
 * adapts platform images for Graphics3D.bindTarget (its TargetAdapter). An
 * embedded VM that links the native core into itself has no such package:
 * nothing is loaded, and only Image2D targets are accepted.
 */
final class Platform {

    /** Where the desktop package adapts platform images (see pixelTarget). */
    private static final String TARGET_ADAPTER = "org.openm3g.desktop.TargetAdapter";

    private static Hashtable targetAdapter;
    private static boolean targetAdapterLooked;

    private Platform() {
    }

    static void loadLibrary() {
        try {
            Class.forName("org.openm3g.desktop.NativeLoader");
        } catch (ClassNotFoundException e) {
            // natives are built into the VM
        }
    }

    /**
     * The 32-bit ARGB pixels of a platform image, as
     * {int[] argb, Integer offset, Integer stride, Integer width, Integer height,
     * Boolean hasAlpha} (pixel (x, y) at argb[offset + y * stride + x], row 0 at
     * the top; hasAlpha false: the top byte is not alpha), or null when target is
     * no image the platform can render into or read (Image2D(int, Object)).
     *
     * The adapter is a class of the desktop package, found by name. The public
     * package may only name CLDC 1.1 classes, so the adapter is seen as a
     * read-only Hashtable: get(image) gives the description above, or null.
     * Writing into argb must update the image (no copy-back step).
     */
    static Object[] pixelTarget(Object target) {
        Hashtable adapter;
        synchronized (Platform.class) {
            if (!targetAdapterLooked) {
                targetAdapterLooked = true;
                try {
                    Object a = Class.forName(TARGET_ADAPTER).newInstance();
                    if (a instanceof Hashtable) {
                        targetAdapter = (Hashtable) a;
                    }
                } catch (ClassNotFoundException e) {
                    // no desktop package: Image2D targets only
                } catch (InstantiationException e) {
                    // not usable: Image2D targets only
                } catch (IllegalAccessException e) {
                    // not usable: Image2D targets only
                }
            }
            adapter = targetAdapter;
        }
        if (adapter == null || target == null) {
            return null;
        }
        Object d = adapter.get(target);
        if (!(d instanceof Object[])) {
            return null;
        }
        Object[] desc = (Object[]) d;
        if (desc.length != 6 || !(desc[0] instanceof int[]) || !(desc[5] instanceof Boolean)) {
            return null;
        }
        for (int i = 1; i < 5; i++) {
            if (!(desc[i] instanceof Integer)) {
                return null;
            }
        }
        return desc;
    }
}
