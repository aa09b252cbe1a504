package javax.microedition.m3g;

/**
 * The hook between the public package and its host, written against CLDC 1.1
 * only. On a desktop JVM the optional package org.openm3g.desktop, found by
 * name, loads the JNI library (its NativeLoader does so when initialised). An
 * embedded VM that links the native core into itself has no such package,
 * and nothing is loaded.
 */
final class Platform {

    private Platform() {
    }

    static void loadLibrary() {
        try {
            Class.forName("org.openm3g.desktop.NativeLoader");
        } catch (ClassNotFoundException e) {
            // natives are built into the VM
        }
    }
}
