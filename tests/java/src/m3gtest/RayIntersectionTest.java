package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNull;

import javax.microedition.m3g.RayIntersection;
import org.junit.Test;

/** RayIntersection defaults and argument checks (include/m3g/ray_intersection.h). */
public class RayIntersectionTest {

    @Test
    public void defaults() {
        RayIntersection ri = new RayIntersection();
        assertNull(ri.getIntersected());
        near("distance", 0, ri.getDistance());
        assertEquals(0, ri.getSubmeshIndex());
        near("normal x", 0, ri.getNormalX());
        near("normal y", 0, ri.getNormalY());
        near("normal z", 1, ri.getNormalZ());
        float[] ray = {9, 9, 9, 9, 9, 9, 9};
        ri.getRay(ray);
        near("ray", new float[] {0, 0, 0, 0, 0, 1, 9}, ray);
        for (int i = 0; i < 2; i++) {
            near("s", 0, ri.getTextureS(i));
            near("t", 0, ri.getTextureT(i));
        }
    }

    @Test
    public void exceptions() {
        final RayIntersection ri = new RayIntersection();
        expect(IndexOutOfBoundsException.class, () -> ri.getTextureS(-1));
        expect(IndexOutOfBoundsException.class, () -> ri.getTextureS(2));
        expect(IndexOutOfBoundsException.class, () -> ri.getTextureT(2));
        expect(IndexOutOfBoundsException.class, () -> ri.getTextureT(-5));
        expect(NullPointerException.class, () -> ri.getRay(null));
        final float[] shortRay = {9, 9, 9, 9, 9};
        expect(IllegalArgumentException.class, () -> ri.getRay(shortRay));
        near("untouched", new float[] {9, 9, 9, 9, 9}, shortRay);
    }
}
