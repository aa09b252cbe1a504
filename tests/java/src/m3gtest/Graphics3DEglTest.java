package m3gtest;

import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.Graphics3D;
import org.junit.Assume;
import org.junit.BeforeClass;

/**
 * Every Graphics3DTest case again on the EGL backend (-Dorg.openm3g.backend=egl,
 * set before the first use of Graphics3D in this JVM: each test class runs
 * in a JVM of its own). Flat colours are exact on both backends. Skipped when
 * the library was built without EGL.
 */
public class Graphics3DEglTest extends Graphics3DTest {

    @BeforeClass
    public static void useEgl() {
        System.setProperty("org.openm3g.backend", "egl");
        try {
            Graphics3D.getInstance().getHints();
        } catch (IllegalStateException e) {
            String m = String.valueOf(e.getMessage());
            Assume.assumeFalse("EGL backend not built in: " + m, m.contains("not built"));
            throw e;
        }
        assertTrue(true);
    }
}
