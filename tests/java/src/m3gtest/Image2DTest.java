package m3gtest;

import static m3gtest.Check.expect;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertFalse;
import static org.junit.Assert.assertNotSame;
import static org.junit.Assert.assertSame;
import static org.junit.Assert.assertTrue;

import javax.microedition.m3g.AnimationTrack;
import java.awt.image.BufferedImage;
import javax.microedition.m3g.Background;
import javax.microedition.m3g.Graphics3D;
import javax.microedition.m3g.Image2D;
import javax.microedition.m3g.KeyframeSequence;
import org.junit.Test;

/** Image2D: formats, mutable and immutable constructors, set(), errors (semantics.md 8.4). */
public class Image2DTest {

    @Test
    public void constants() {
        assertEquals(96, Image2D.ALPHA);
        assertEquals(97, Image2D.LUMINANCE);
        assertEquals(98, Image2D.LUMINANCE_ALPHA);
        assertEquals(99, Image2D.RGB);
        assertEquals(100, Image2D.RGBA);
    }

    @Test
    public void mutable() {
        Image2D img = new Image2D(Image2D.RGBA, 16, 8);
        assertEquals(Image2D.RGBA, img.getFormat());
        assertEquals(16, img.getWidth());
        assertEquals(8, img.getHeight());
        assertTrue(img.isMutable());
        img.set(0, 0, 2, 2, new byte[16]);
        img.set(15, 7, 1, 1, new byte[] {1, 2, 3, 4, 5}); // extra bytes ignored
    }

    @Test
    public void immutable() {
        Image2D img = new Image2D(Image2D.LUMINANCE, 3, 2, new byte[] {1, 2, 3, 4, 5, 6});
        assertEquals(Image2D.LUMINANCE, img.getFormat());
        assertEquals(3, img.getWidth());
        assertEquals(2, img.getHeight());
        assertFalse(img.isMutable());
        final Image2D im = img;
        expect(IllegalStateException.class, () -> im.set(0, 0, 1, 1, new byte[1]));
    }

    @Test
    public void paletted() {
        // image (indices) first, then the palette: 3 RGB entries
        Image2D img = new Image2D(Image2D.RGB, 2, 2, new byte[] {0, 1, 2, 1},
                                  new byte[] {1, 2, 3, 4, 5, 6, 7, 8, 9});
        assertEquals(Image2D.RGB, img.getFormat());
        assertEquals(2, img.getWidth());
        assertFalse(img.isMutable());
        // index 0xFF (255) is fine with a full palette of 256 ALPHA entries
        new Image2D(Image2D.ALPHA, 1, 1, new byte[] {(byte) 0xFF}, new byte[256]);
    }

    @Test
    public void constructorExceptions() {
        expect(IllegalArgumentException.class, () -> new Image2D(95, 4, 4));
        expect(IllegalArgumentException.class, () -> new Image2D(Image2D.RGB, 0, 4));
        expect(IllegalArgumentException.class, () -> new Image2D(Image2D.RGB, 4, -1));
        expect(IllegalArgumentException.class, () -> new Image2D(Image2D.RGBA, 65536, 32768));
        expect(NullPointerException.class, () -> new Image2D(Image2D.RGB, 2, 2, (byte[]) null));
        // 2 x 2 x 3 = 12 bytes needed
        expect(IllegalArgumentException.class, () -> new Image2D(Image2D.RGB, 2, 2, new byte[11]));
        expect(IllegalArgumentException.class, () -> new Image2D(101, 2, 2, new byte[16]));
        expect(NullPointerException.class,
               () -> new Image2D(Image2D.RGB, 1, 1, null, new byte[3]));
        expect(NullPointerException.class,
               () -> new Image2D(Image2D.RGB, 1, 1, new byte[1], null));
        // a palette of 4 bytes is not a whole number of RGB entries
        expect(IllegalArgumentException.class,
               () -> new Image2D(Image2D.RGB, 1, 1, new byte[1], new byte[4]));
        // index 1 with a single palette entry
        expect(IllegalArgumentException.class,
               () -> new Image2D(Image2D.RGB, 1, 1, new byte[] {1}, new byte[3]));
        // too few indices
        expect(IllegalArgumentException.class,
               () -> new Image2D(Image2D.RGB, 2, 1, new byte[1], new byte[3]));
    }

    @Test
    public void platformImageErrors() {
        expect(NullPointerException.class, () -> new Image2D(Image2D.RGB, (Object) null));
        expect(IllegalArgumentException.class, () -> new Image2D(Image2D.RGB, new Object()));
        expect(IllegalArgumentException.class, () -> new Image2D(Image2D.RGB, "image.png"));
        expect(IllegalArgumentException.class,
               () -> new Image2D(Image2D.RGB, new BufferedImage(2, 2, BufferedImage.TYPE_BYTE_GRAY)));
        BufferedImage ok = new BufferedImage(2, 2, BufferedImage.TYPE_INT_ARGB);
        expect(IllegalArgumentException.class, () -> new Image2D(12345, ok)); // bad format
    }

    /** Clears a 2x2 ARGB BufferedImage with a Background showing img (1:1, no scaling). */
    private static int[] shown(Image2D img) {
        BufferedImage target = new BufferedImage(2, 2, BufferedImage.TYPE_INT_ARGB);
        Background bg = new Background();
        bg.setImage(img);
        Graphics3D g = Graphics3D.getInstance();
        g.bindTarget(target, true, Graphics3D.OVERWRITE);
        try {
            g.clear(bg);
        } finally {
            g.releaseTarget();
        }
        return target.getRGB(0, 0, 2, 2, null, 0, 2);
    }

    @Test
    public void platformImageFromABufferedImage() {
        int[] argb = {0x80FF0000, 0xFF00FF00, 0xFF0000FF, 0x40FFFFFF};
        BufferedImage src = new BufferedImage(2, 2, BufferedImage.TYPE_INT_ARGB);
        src.setRGB(0, 0, 2, 2, argb, 0, 2);
        Image2D img = new Image2D(Image2D.RGBA, src);
        assertEquals(Image2D.RGBA, img.getFormat());
        assertEquals(2, img.getWidth());
        assertEquals(2, img.getHeight());
        assertFalse(img.isMutable());
        // the pixels, seen through a Background drawn 1:1 into an ARGB target
        int[] got = shown(img);
        for (int i = 0; i < 4; i++) {
            assertEquals("pixel " + i, argb[i], got[i]);
        }
        // a sub-image: its own origin and the parent's stride
        BufferedImage big = new BufferedImage(4, 3, BufferedImage.TYPE_INT_ARGB);
        big.setRGB(1, 1, 2, 2, argb, 0, 2);
        got = shown(new Image2D(Image2D.RGBA, big.getSubimage(1, 1, 2, 2)));
        for (int i = 0; i < 4; i++) {
            assertEquals("sub-image pixel " + i, argb[i], got[i]);
        }
        // RGB drops alpha: every pixel comes out opaque
        got = shown(new Image2D(Image2D.RGB, src));
        assertEquals(0xFFFF0000, got[0]);
        assertEquals(0xFFFFFFFF, got[3]);
    }

    @Test
    public void platformImageWithoutAlphaIsOpaque() {
        BufferedImage src = new BufferedImage(2, 2, BufferedImage.TYPE_INT_RGB);
        src.setRGB(0, 0, 2, 2, new int[] {0x123456, 0x654321, 0, 0xFFFFFF}, 0, 2);
        int[] got = shown(new Image2D(Image2D.RGBA, src));
        assertEquals(0xFF123456, got[0]);
        assertEquals(0xFF654321, got[1]);
        assertEquals(0xFF000000, got[2]);
        assertEquals(0xFFFFFFFF, got[3]);
        Image2D lum = new Image2D(Image2D.LUMINANCE, src);
        assertEquals(Image2D.LUMINANCE, lum.getFormat());
        assertEquals(2, lum.getWidth());
    }

    @Test
    public void setExceptions() {
        final Image2D img = new Image2D(Image2D.LUMINANCE_ALPHA, 4, 4);
        expect(NullPointerException.class, () -> img.set(0, 0, 1, 1, null));
        expect(IllegalArgumentException.class, () -> img.set(-1, 0, 1, 1, new byte[2]));
        expect(IllegalArgumentException.class, () -> img.set(0, -1, 1, 1, new byte[2]));
        expect(IllegalArgumentException.class, () -> img.set(0, 0, 0, 1, new byte[2]));
        expect(IllegalArgumentException.class, () -> img.set(0, 0, 1, 0, new byte[2]));
        expect(IllegalArgumentException.class, () -> img.set(3, 0, 2, 1, new byte[4]));
        expect(IllegalArgumentException.class, () -> img.set(0, 3, 1, 2, new byte[4]));
        expect(IllegalArgumentException.class,
               () -> img.set(1, 1, Integer.MAX_VALUE, 1, new byte[4]));
        // 2 x 2 pixels x 2 bytes = 8 needed
        expect(IllegalArgumentException.class, () -> img.set(0, 0, 2, 2, new byte[7]));
        img.set(0, 0, 2, 2, new byte[8]);
    }

    @Test
    public void notAnimatableAndNoReferences() {
        final Image2D img = new Image2D(Image2D.RGB, 1, 1);
        final AnimationTrack t = new AnimationTrack(
            new KeyframeSequence(1, 3, KeyframeSequence.STEP), AnimationTrack.COLOR);
        expect(IllegalArgumentException.class, () -> img.addAnimationTrack(t));
        assertEquals(0, img.getReferences(null));
        img.setUserID(3);
        assertSame(img, img.find(3));
    }

    @Test
    public void duplicate() {
        Image2D img = new Image2D(Image2D.RGB, 4, 2);
        Image2D c = (Image2D) img.duplicate();
        assertNotSame(img, c);
        assertEquals(Image2D.RGB, c.getFormat());
        assertEquals(4, c.getWidth());
        assertEquals(2, c.getHeight());
        assertTrue(c.isMutable());
        c.set(0, 0, 1, 1, new byte[3]);
        Image2D frozen = new Image2D(Image2D.ALPHA, 1, 1, new byte[] {7});
        assertFalse(((Image2D) frozen.duplicate()).isMutable());
    }

    @Test
    public void identityThroughOtherObjects() {
        Image2D img = new Image2D(Image2D.RGB, 2, 2);
        Background b = new Background();
        b.setImage(img);
        assertSame(img, b.getImage());
    }
}
