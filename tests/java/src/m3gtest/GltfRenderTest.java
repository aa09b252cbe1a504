package m3gtest;

import static org.junit.Assert.assertNotNull;
import static org.junit.Assert.assertTrue;
import static org.junit.Assert.fail;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import javax.imageio.ImageIO;
import javax.microedition.m3g.Background;
import javax.microedition.m3g.Graphics3D;
import javax.microedition.m3g.World;
import org.junit.Test;

/**
 * Issue 13: the skinned and the morphed imports render through Graphics3D, are not blank,
 * and move: the pixels change between animation times although only the joints (skin) or
 * the morph weights are animated, so the change is the deformation itself. One frame of
 * each was looked at by eye and is kept as a golden image (tests/data/golden/gltf_*.png),
 * which the same frame must match.
 *
 * <p>Golden tolerance: a pixel differs when a channel is off by more than 24 levels, and
 * at most 1% of the pixels may differ (plus a mean over all channels under 1.5 levels).
 * The frame is drawn by Mesa (llvmpipe through EGL, or OSMesa), whose versions may round
 * lighting by a level or two and place edge pixels of a triangle differently (coverage
 * rules, vertex rounding of the 16-bit positions after skinning); both touch only the
 * outline, a few hundred of the 16384 pixels here (the skinned cylinder's outline is
 * about 300). A wrong pose or morph, a missing part or wrong lighting changes more: the
 * frames 500 ms apart differ in 1,200 (cylinder) to 4,700 (cube) pixels. On this
 * machine the EGL and OSMesa frames are identical to the goldens (0 pixels differ).
 * Every frame is written to java.io.tmpdir/m3g-gltf-render/ for a look.
 */
public class GltfRenderTest {

    static final int W = 128, H = 128;

    static final String SKINNED = "/gltf/khronos/RiggedSimple/RiggedSimple.gltf";
    static final String SKINNED_SIMPLE = "/gltf/khronos/SimpleSkin/bevy-embedded/SimpleSkin.gltf";
    static final String MORPHED = "/gltf/khronos/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf";
    static final String MORPHED_SIMPLE = "/gltf/khronos/SimpleMorph/glTF/SimpleMorph.gltf";

    static File outDir() {
        File d = new File(System.getProperty("java.io.tmpdir"), "m3g-gltf-render");
        d.mkdirs();
        return d;
    }

    static BufferedImage render(World w, int ms) {
        w.animate(ms);
        BufferedImage img = new BufferedImage(W, H, BufferedImage.TYPE_INT_ARGB);
        Graphics3D g = Graphics3D.getInstance();
        g.bindTarget(img);
        try {
            g.render(w);
        } finally {
            g.releaseTarget();
        }
        return img;
    }

    static int background(World w) {
        Background b = w.getBackground();
        return b == null ? 0xFF000000 : (b.getColor() | 0xFF000000);
    }

    /** Pixels whose RGB differs from `bg`. */
    static int drawn(BufferedImage img, int bg) {
        int n = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                n += (img.getRGB(x, y) & 0xFFFFFF) != (bg & 0xFFFFFF) ? 1 : 0;
            }
        }
        return n;
    }

    static int changed(BufferedImage a, BufferedImage b) {
        int n = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                n += (a.getRGB(x, y) & 0xFFFFFF) != (b.getRGB(x, y) & 0xFFFFFF) ? 1 : 0;
            }
        }
        return n;
    }

    static String base(String resource) {
        String f = resource.substring(resource.lastIndexOf('/') + 1);
        return f.substring(0, f.lastIndexOf('.'));
    }

    /** Renders at each time: every frame drawn, each different from the one before. */
    static BufferedImage[] rendersAndMoves(String resource, int[] times) throws Exception {
        World w = GltfData.world(GltfData.load(resource));
        int bg = background(w);
        BufferedImage[] frames = new BufferedImage[times.length];
        for (int i = 0; i < times.length; i++) {
            frames[i] = render(w, times[i]);
            File out = new File(outDir(), base(resource) + "_" + times[i] + "ms.png");
            ImageIO.write(frames[i], "png", out);
            int d = drawn(frames[i], bg);
            System.out.printf("%s at %d ms: %d of %d pixels drawn -> %s%n", resource, times[i],
                              d, W * H, out);
            assertTrue(resource + " at " + times[i] + " ms is blank (" + d + " pixels drawn)",
                       d >= W * H / 100);
            if (i > 0) {
                int c = changed(frames[i - 1], frames[i]);
                System.out.printf("  %d pixels changed since %d ms%n", c, times[i - 1]);
                assertTrue(resource + ": only " + c + " pixels changed from " + times[i - 1]
                               + " to " + times[i] + " ms",
                           c >= W * H / 200);
            }
        }
        return frames;
    }

    static void matchesGolden(String resource, int ms, BufferedImage frame) throws IOException {
        String name = "gltf_" + base(resource) + "_" + ms + "ms.png";
        File golden = new File(GltfData.dataDir(), "golden/" + name);
        File actual = new File(outDir(), name);
        ImageIO.write(frame, "png", actual);
        assertTrue("no golden image " + golden + "; this frame is " + actual, golden.isFile());
        BufferedImage g = ImageIO.read(golden);
        assertNotNull(golden.toString(), g);
        assertTrue("golden size", g.getWidth() == W && g.getHeight() == H);
        int differ = 0;
        long sum = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int a = frame.getRGB(x, y), b = g.getRGB(x, y), worst = 0;
                for (int s = 0; s < 24; s += 8) {
                    int d = Math.abs(((a >> s) & 0xFF) - ((b >> s) & 0xFF));
                    sum += d;
                    worst = Math.max(worst, d);
                }
                differ += worst > 24 ? 1 : 0;
            }
        }
        double mean = sum / (3.0 * W * H);
        System.out.printf("%s at %d ms vs %s: %d pixels differ, mean channel diff %.3f%n",
                          resource, ms, golden, differ, mean);
        if (differ > W * H / 100 || mean > 1.5) {
            fail(resource + " at " + ms + " ms: " + differ + " pixels differ from " + golden
                 + " (mean " + mean + "); the frame is " + actual);
        }
    }

    @Test
    public void skinnedImportRendersAndMoves() throws Exception {
        int[] times = {0, 500, 1000, 1500, 2000};
        BufferedImage[] f = rendersAndMoves(SKINNED, times);
        matchesGolden(SKINNED, times[2], f[2]);
        rendersAndMoves(SKINNED_SIMPLE, new int[] {0, 1000, 2000, 3000});
    }

    @Test
    public void morphedImportRendersAndMoves() throws Exception {
        int[] times = {0, 1000, 2000, 3000};
        BufferedImage[] f = rendersAndMoves(MORPHED, times);
        matchesGolden(MORPHED, times[1], f[1]);
        rendersAndMoves(MORPHED_SIMPLE, new int[] {0, 1000, 2000, 3000});
    }
}
