package m3gtest;

import static m3gtest.Check.expect;
import static org.junit.Assert.assertNull;
import static org.junit.Assert.assertSame;

import javax.microedition.m3g.Background;
import javax.microedition.m3g.Camera;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.World;
import org.junit.Test;

/** World.setActiveCamera / setBackground (semantics.md 5.5). */
public class WorldCameraTest {

    @Test
    public void activeCamera() {
        final World w = new World();
        assertNull(w.getActiveCamera());
        expect(NullPointerException.class, () -> w.setActiveCamera(null));
        Camera c = new Camera();
        w.setActiveCamera(c);
        assertSame(c, w.getActiveCamera());
        Camera d = new Camera();
        w.addChild(d);
        w.setActiveCamera(d);
        assertSame(d, w.getActiveCamera());
        expect(NullPointerException.class, () -> w.setActiveCamera(null));
        assertSame(d, w.getActiveCamera()); // unchanged
    }

    @Test
    public void background() {
        World w = new World();
        assertNull(w.getBackground());
        Background b = new Background();
        w.setBackground(b);
        assertSame(b, w.getBackground());
        w.setBackground(null);
        assertNull(w.getBackground());
    }

    @Test
    public void referencesAndDuplicate() {
        World w = new World();
        Camera c = new Camera();
        Background b = new Background();
        w.addChild(c);
        w.setActiveCamera(c);
        w.setBackground(b);
        Object3D[] refs = new Object3D[3];
        w.getReferences(refs);
        assertSame(c, refs[0]); // the child
        assertSame(c, refs[1]); // the active camera
        assertSame(b, refs[2]);
        World copy = (World) w.duplicate();
        assertSame(b, copy.getBackground());
    }

    @Test
    public void activeCameraKeptAliveByTheWorld() throws Exception {
        World w = new World();
        w.setActiveCamera(new Camera());
        System.gc();
        Camera c = w.getActiveCamera();
        c.setPerspective(60, 1, 1, 2);
        assertSame(c, w.getActiveCamera());
    }
}
