package m3gtest;

import static m3gtest.Check.expect;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertTrue;

import java.awt.image.BufferedImage;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Appearance;
import javax.microedition.m3g.Background;
import javax.microedition.m3g.Graphics3D;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.Image2D;
import javax.microedition.m3g.IndexBuffer;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Mesh;
import javax.microedition.m3g.MorphingMesh;
import javax.microedition.m3g.SkinnedMesh;
import javax.microedition.m3g.Texture2D;
import javax.microedition.m3g.TriangleStripArray;
import javax.microedition.m3g.VertexArray;
import javax.microedition.m3g.VertexBuffer;
import javax.microedition.m3g.World;
import org.junit.Test;

/**
 * The exception rows of docs/EXCEPTIONS.md that no per-class test pins (the
 * table names the test of every other row). Check.expect fails on any other
 * exception class, a subclass included.
 */
public class ExceptionsTest {

    // ---- rows whose type changed (issue 9) -----------------------------------------------

    @Test
    public void appearanceLayerIsAnIndexRange() {
        // Spec: setLayer throws IndexOutOfBoundsException outside [-63, 63].
        final Appearance a = new Appearance();
        a.setLayer(-7);
        expect(IndexOutOfBoundsException.class, () -> a.setLayer(Integer.MIN_VALUE));
        expect(IndexOutOfBoundsException.class, () -> a.setLayer(Integer.MAX_VALUE));
        expect(IndexOutOfBoundsException.class, () -> a.setLayer(-64));
        expect(IndexOutOfBoundsException.class, () -> a.setLayer(64));
        assertEquals("a refused layer changes nothing", -7, a.getLayer());
    }

    @Test
    public void triangleStripIndexRangesAreIndexErrors() {
        // Spec: a negative index, or one above 65535, is IndexOutOfBoundsException ...
        expect(IndexOutOfBoundsException.class,
               () -> new TriangleStripArray(Integer.MIN_VALUE, new int[] {3}));
        expect(IndexOutOfBoundsException.class,
               () -> new TriangleStripArray(Integer.MAX_VALUE, new int[] {3}));
        // one strip of 3 from 65533 ends at 65535 (fine), from 65534 at 65536
        assertEquals(3, new TriangleStripArray(65533, new int[] {3}).getIndexCount());
        expect(IndexOutOfBoundsException.class,
               () -> new TriangleStripArray(65534, new int[] {3}));
        expect(IndexOutOfBoundsException.class,
               () -> new TriangleStripArray(new int[] {0, 1, Integer.MIN_VALUE}, new int[] {3}));
        expect(IndexOutOfBoundsException.class,
               () -> new TriangleStripArray(new int[] {Integer.MAX_VALUE, 1, 2}, new int[] {3}));
        // ... while the lengths stay IllegalArgumentException, even with a bad index too.
        expect(IllegalArgumentException.class,
               () -> new TriangleStripArray(-1, new int[] {2}));
        expect(IllegalArgumentException.class,
               () -> new TriangleStripArray(-1, new int[0]));
        expect(IllegalArgumentException.class,
               () -> new TriangleStripArray(new int[] {0, -1, 2}, new int[] {4}));
        expect(IllegalArgumentException.class,
               () -> new TriangleStripArray(new int[] {0, -1, 2}, new int[] {3, 2}));
    }

    @Test
    public void clearWithAMismatchedBackgroundIsABadArgument() {
        // RI m3gClear: a background image whose format is not the target's is
        // INVALID_VALUE (IllegalArgumentException); no target stays a state error.
        Graphics3D g = Graphics3D.getInstance();
        g.releaseTarget();
        final Background rgba = new Background();
        rgba.setImage(new Image2D(Image2D.RGBA, 2, 2));
        final Background rgb = new Background();
        rgb.setImage(new Image2D(Image2D.RGB, 2, 2));
        expect(IllegalStateException.class, () -> g.clear(rgba));
        try {
            g.bindTarget(new Image2D(Image2D.RGB, 4, 4));
            IllegalArgumentException e =
                expect(IllegalArgumentException.class, () -> g.clear(rgba));
            assertTrue(e.getMessage(), e.getMessage().contains("format does not match"));
            g.clear(rgb); // the matching format is fine
        } finally {
            g.releaseTarget();
        }
        try {
            g.bindTarget(new Image2D(Image2D.RGBA, 4, 4));
            expect(IllegalArgumentException.class, () -> g.clear(rgb));
            g.clear(rgba);
        } finally {
            g.releaseTarget();
        }
        try {
            // a pixel target takes either of the two
            g.bindTarget(new BufferedImage(4, 4, BufferedImage.TYPE_INT_ARGB));
            g.clear(rgb);
            g.clear(rgba);
        } finally {
            g.releaseTarget();
        }
    }

    // ---- confirmed rows no per-class test pinned ----------------------------------------

    @Test
    public void nullElementsOfSubmeshArrays() {
        // Spec (Mesh family): a null element of submeshes or targets is NPE, an
        // empty array IllegalArgumentException.
        final VertexBuffer vb = MeshTest.vertices();
        final IndexBuffer ib = MeshTest.strip(0);
        final VertexBuffer[] targets = {MeshTest.vertices()};
        expect(NullPointerException.class,
               () -> new MorphingMesh(vb, targets, new IndexBuffer[] {ib, null}, null));
        expect(NullPointerException.class,
               () -> new MorphingMesh(vb, targets, (IndexBuffer[]) null, null));
        expect(IllegalArgumentException.class,
               () -> new MorphingMesh(vb, targets, new IndexBuffer[] {ib, ib},
                                      new Appearance[1]));
        expect(NullPointerException.class,
               () -> new SkinnedMesh(vb, new IndexBuffer[] {null}, null, new Group()));
        expect(IllegalArgumentException.class,
               () -> new SkinnedMesh(vb, new IndexBuffer[] {ib, ib}, new Appearance[1],
                                     new Group()));
    }

    @Test
    public void meshConstructorMessagesAreTheCoresReasons() {
        final VertexBuffer vb = MeshTest.vertices();
        final IndexBuffer ib = MeshTest.strip(0);
        final VertexBuffer[] targets = {MeshTest.vertices()};
        says(expect(NullPointerException.class, () -> new Mesh(null, ib, null)),
             "Mesh.<init>: vertices is null");
        says(expect(NullPointerException.class, () -> new Mesh(vb, (IndexBuffer[]) null, null)),
             "Mesh.<init>: submeshes is null");
        says(expect(IllegalArgumentException.class, () -> new Mesh(vb, new IndexBuffer[0], null)),
             "Mesh.<init>: submeshes is empty");
        says(expect(NullPointerException.class,
                    () -> new MorphingMesh(vb, targets, new IndexBuffer[] {ib, null}, null)),
             "MorphingMesh.<init>: a submesh is null");
        says(expect(IllegalArgumentException.class,
                    () -> new SkinnedMesh(vb, new IndexBuffer[] {ib, ib}, new Appearance[1],
                                          new Group())),
             "SkinnedMesh.<init>: appearances is shorter than submeshes");
        says(expect(NullPointerException.class, () -> new SkinnedMesh(vb, ib, null, null)),
             "SkinnedMesh.<init>: skeleton is null");
        says(expect(IllegalArgumentException.class,
                    () -> new SkinnedMesh(vb, ib, null, new World())),
             "SkinnedMesh.<init>: the skeleton is a World");
        final Group child = new Group();
        new Group().addChild(child);
        says(expect(IllegalArgumentException.class, () -> new SkinnedMesh(vb, ib, null, child)),
             "SkinnedMesh.<init>: the skeleton already has a parent");
        says(expect(NullPointerException.class,
                    () -> new MorphingMesh(vb, (VertexBuffer[]) null, ib, null)),
             "MorphingMesh.<init>: targets is null");
        says(expect(NullPointerException.class,
                    () -> new MorphingMesh(vb, new VertexBuffer[] {null}, ib, null)),
             "MorphingMesh.<init>: a target is null");
        says(expect(IllegalArgumentException.class,
                    () -> new MorphingMesh(vb, new VertexBuffer[0], ib, null)),
             "MorphingMesh.<init>: targets is empty");
    }

    @Test
    public void skinnedMeshVertexRangeOverflowIsAnIndexError() {
        // firstVertex + numVertices > 65535 must not wrap around in int.
        Group skeleton = new Group();
        final SkinnedMesh m = SkinnedMeshTest.skinned(skeleton);
        final Group b = SkinnedMeshTest.bone(skeleton);
        expect(IndexOutOfBoundsException.class,
               () -> m.addTransform(b, 1, 1, Integer.MAX_VALUE));
        expect(IndexOutOfBoundsException.class,
               () -> m.addTransform(b, 1, Integer.MAX_VALUE, 1));
        expect(IndexOutOfBoundsException.class,
               () -> m.addTransform(b, 1, Integer.MIN_VALUE, 1));
        m.addTransform(b, 1, 65534, 1); // the last vertex index, 65534: fine
    }

    @Test
    public void vertexBufferTexCoordComponentCount() {
        // Texture coordinates take 2 or 3 components; a 1-component array cannot
        // even be built (VertexArray needs 2..4), so 4 is the refused case.
        final VertexBuffer vb = new VertexBuffer();
        expect(IllegalArgumentException.class,
               () -> vb.setTexCoords(0, new VertexArray(2, 4, 2), 1, null));
        expect(IndexOutOfBoundsException.class,
               () -> vb.setTexCoords(Integer.MIN_VALUE, new VertexArray(2, 2, 1), 1, null));
        expect(IndexOutOfBoundsException.class,
               () -> vb.getTexCoords(Integer.MAX_VALUE, new float[3]));
        // An out-of-range index wins over a bad array.
        expect(IndexOutOfBoundsException.class,
               () -> vb.setTexCoords(2, new VertexArray(2, 4, 2), 1, null));
    }

    @Test
    public void vertexArrayNullBeatsAnEmptyRange() {
        // values == null is NPE even when no vertex would be touched.
        final VertexArray va = new VertexArray(2, 3, 1);
        expect(NullPointerException.class, () -> va.set(0, 0, (byte[]) null));
        expect(NullPointerException.class, () -> va.get(0, 0, (byte[]) null));
        expect(IndexOutOfBoundsException.class, () -> va.set(Integer.MAX_VALUE, 1, new byte[3]));
    }

    @Test
    public void getKeyframeTakesNullForTheTimeOnly() {
        // semantics 1.2: value == null is allowed; only the time is returned.
        KeyframeSequence ks = new KeyframeSequence(2, 1, KeyframeSequence.LINEAR);
        ks.setKeyframe(1, 7, new float[] {1});
        assertEquals(7, ks.getKeyframe(1, null));
    }

    // ---- messages: "Class.method: " and the core's reason (m3g_reasons.h) -------------------

    @Test
    public void pixelTargetMessagesAreTheCoresReasons() {
        // Graphics3D.bindTarget(Graphics): the core says why (m3g_reasons.h's
        // TARGET_* rows), written out here from the table.
        final Graphics3D g = Graphics3D.getInstance();
        g.releaseTarget();
        final BufferedImage surface = new BufferedImage(8, 8, BufferedImage.TYPE_INT_ARGB);
        says(expect(IllegalArgumentException.class, () -> g.bindTarget(surface, true, 1)),
             "Graphics3D.bindTarget: hints has bits other than ANTIALIAS, DITHER, TRUE_COLOR "
                 + "and OVERWRITE");
        final BufferedImage wide = new BufferedImage(4097, 1, BufferedImage.TYPE_INT_ARGB);
        says(expect(IllegalArgumentException.class, () -> g.bindTarget(wide)),
             "Graphics3D.bindTarget: the clip rectangle, clipped to the target, is larger than "
                 + "the maximum viewport");
        try {
            g.bindTarget(surface);
            says(expect(IllegalStateException.class, () -> g.bindTarget(surface)),
                 "Graphics3D.bindTarget: a target is already bound");
        } finally {
            g.releaseTarget();
        }
    }

    @Test
    public void renderWorldMessagesAreTheCoresReasons() {
        final Graphics3D g = Graphics3D.getInstance();
        g.releaseTarget();
        final World w = new World();
        says(expect(IllegalStateException.class, () -> g.render(w)),
             "Graphics3D.render: no target is bound");
        try {
            g.bindTarget(new BufferedImage(4, 4, BufferedImage.TYPE_INT_ARGB));
            says(expect(IllegalStateException.class, () -> g.render(w)),
                 "Graphics3D.render: the World has no active camera");
        } finally {
            g.releaseTarget();
        }
    }

    private static void says(Throwable e, String expected) {
        assertEquals(expected, e.getMessage());
    }

    @Test
    public void messagesAreTheCoresReasons() {
        final Group g = new Group();
        final KeyframeSequence k1 = new KeyframeSequence(1, 1, KeyframeSequence.LINEAR);
        final KeyframeSequence k3 = new KeyframeSequence(1, 3, KeyframeSequence.LINEAR);
        final AnimationTrack scale1 = new AnimationTrack(k1, AnimationTrack.SCALE);
        // DENSITY is Fog's property, not a Group's.
        says(expect(IllegalArgumentException.class,
                    () -> g.addAnimationTrack(new AnimationTrack(k1, AnimationTrack.DENSITY))),
             "Object3D.addAnimationTrack: the track's target property is not animatable on "
                 + "this object");
        g.addAnimationTrack(scale1);
        says(expect(IllegalArgumentException.class, () -> g.addAnimationTrack(scale1)),
             "Object3D.addAnimationTrack: the track is already attached to this object");
        says(expect(IllegalArgumentException.class,
                    () -> g.addAnimationTrack(new AnimationTrack(k3, AnimationTrack.SCALE))),
             "Object3D.addAnimationTrack: another track of this object on the same property "
                 + "has a different component count");
        says(expect(IndexOutOfBoundsException.class, () -> g.getAnimationTrack(1)),
             "Object3D.getAnimationTrack: index is outside [0, getAnimationTrackCount())");

        says(expect(IllegalArgumentException.class,
                    () -> new KeyframeSequence(1, 3, KeyframeSequence.SLERP)),
             "KeyframeSequence.<init>: SLERP and SQUAD need numComponents 4");
        says(expect(IllegalArgumentException.class, () -> k3.setKeyframe(0, -1, new float[3])),
             "KeyframeSequence.setKeyframe: time < 0");
        says(expect(IllegalArgumentException.class, () -> k3.setKeyframe(0, 0, new float[2])),
             "KeyframeSequence.setKeyframe: value is shorter than getComponentCount()");
        says(expect(IndexOutOfBoundsException.class, () -> k3.setValidRange(0, 1)),
             "KeyframeSequence.setValidRange: first or last is outside [0, getKeyframeCount())");

        says(expect(IllegalArgumentException.class,
                    () -> new TriangleStripArray(0, new int[] {3, 2})),
             "TriangleStripArray.<init>: an element of stripLengths is < 3");
        says(expect(IndexOutOfBoundsException.class,
                    () -> new TriangleStripArray(new int[] {0, 1, 65536}, new int[] {3})),
             "TriangleStripArray.<init>: a used element of indices is outside 0..65535");

        final VertexArray bytes = new VertexArray(2, 3, 1);
        says(expect(IllegalStateException.class, () -> bytes.set(0, 1, new short[3])),
             "VertexArray.set: the array's component size is not the one of this call (1 for "
                 + "byte[], 2 for short[])");
        says(expect(IllegalArgumentException.class, () -> new VertexArray(1, 5, 1)),
             "VertexArray.<init>: numComponents is outside 2..4");
        final VertexBuffer vb = new VertexBuffer();
        vb.setPositions(new VertexArray(2, 3, 2), 1, null);
        says(expect(IllegalArgumentException.class, () -> vb.setNormals(new VertexArray(3, 3, 1))),
             "VertexBuffer.setNormals: the array's vertex count differs from the other arrays "
                 + "of this buffer");
        says(expect(IllegalArgumentException.class, () -> vb.setColors(new VertexArray(2, 3, 2))),
             "VertexBuffer.setColors: colors must have 3 or 4 components of 1 byte");

        says(expect(IllegalArgumentException.class, () -> new Image2D(Image2D.RGB, 0, 4)),
             "Image2D.<init>: width or height < 1");
        says(expect(IllegalArgumentException.class,
                    () -> new Image2D(Image2D.RGB, 2, 2, new byte[11])),
             "Image2D.<init>: image is shorter than width * height * bytes per pixel");
        says(expect(IllegalStateException.class,
                    () -> new Image2D(Image2D.RGB, 2, 2, new byte[12]).set(0, 0, 1, 1,
                                                                          new byte[3])),
             "Image2D.set: the image is immutable");
        says(expect(IllegalArgumentException.class,
                    () -> new Texture2D(new Image2D(Image2D.RGB, 3, 4))),
             "Texture2D.<init>: the image's width and height must be powers of two up to "
                 + "maxTextureDimension");
        final Texture2D t = new Texture2D(new Image2D(Image2D.RGB, 4, 4));
        says(expect(IllegalArgumentException.class, () -> t.setWrapping(Texture2D.WRAP_CLAMP, 0)),
             "Texture2D.setWrapping: a wrapping mode is neither WRAP_CLAMP nor WRAP_REPEAT");
    }
}
