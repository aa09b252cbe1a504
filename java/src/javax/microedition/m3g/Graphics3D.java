package javax.microedition.m3g;

import java.util.Hashtable;

/**
 * The renderer: a singleton that binds a target, then draws a World (retained
 * mode), a Node or a submesh (immediate mode) into it (semantics.md section 7).
 *
 * A thin peer of the native m3g_graphics3d context, created on first use on
 * the backend named by the system property {@code org.openm3g.backend}
 * ({@code osmesa} or {@code egl}; absent or {@code default}: the library's
 * default). When that backend cannot start, every call that needs the
 * context throws IllegalStateException with the reason.
 *
 * Targets: an {@link Image2D} (mutable, RGB or RGBA), or an object of a
 * class with an adapter registered with org.openm3g.embed.Targets (a VM's
 * lcdui Graphics; on a desktop JVM java.awt.image.BufferedImage of
 * TYPE_INT_ARGB, TYPE_INT_RGB or TYPE_USHORT_565_RGB). Rendering goes into
 * the clip rectangle of the translated Graphics; the viewport starts as that
 * clip and is relative to the translated origin (docs/EMBEDDING.md).
 * Anything else gives IllegalArgumentException. The only state held here is what the
 * spec makes this class hold: the bound platform image, for getTarget; all
 * other state and every check live in the native core.
 */
public class Graphics3D {

    /** Rendering hint: smooth polygon edges, where the renderer can. */
    public static final int ANTIALIAS = 2;
    /** Rendering hint: dither colors on targets of few bits per color, where the renderer can. */
    public static final int DITHER = 4;
    /** Rendering hint: render with full color precision even on a target of fewer bits. */
    public static final int TRUE_COLOR = 8;
    /**
     * Rendering hint: the application draws every pixel itself, so the target's previous
     * contents need not be read in when binding.
     */
    public static final int OVERWRITE = 16;

    private static final String BACKEND_PROPERTY = "org.openm3g.backend";

    private static Graphics3D instance;

    /** The JNI-side context (m3g_graphics3d and its pixel buffer); 0 until created. */
    private long context;
    /** Why the context could not be created (a backend that cannot start), or null. */
    private RuntimeException failure;
    /** The bound platform image (not an Image2D: the core reports that one), or null. */
    private Object platformTarget;
    /** Its adapter's unlock (org.openm3g.embed.TargetAdapter), run at release. */
    private Runnable platformUnlock;

    private Graphics3D() {
    }

    /**
     * The one renderer of the application; it is made on the first call.
     *
     * @return the renderer
     */
    public static final Graphics3D getInstance() {
        synchronized (Graphics3D.class) {
            if (instance == null) {
                instance = new Graphics3D();
            }
            return instance;
        }
    }

    /**
     * The keys of semantics.md 7.5: Boolean support* values, Integer max* and
     * num* values; and the vendor key {@code org.openm3g.backend}, the String
     * naming the backend the renderer runs on ({@code egl} or {@code osmesa};
     * absent when no backend can start).
     *
     * @return a new table of the renderer's capabilities and limits, by name
     */
    public static final Hashtable getProperties() {
        int[] p = new int[Native.GRAPHICS3D_PROPERTY_COUNT];
        Native.graphics3dGetProperties(p);
        Hashtable h = new Hashtable();
        h.put("supportAntialiasing", bool(p[0]));
        h.put("supportTrueColor", bool(p[1]));
        h.put("supportDithering", bool(p[2]));
        h.put("supportMipmapping", bool(p[3]));
        h.put("supportPerspectiveCorrection", bool(p[4]));
        h.put("supportLocalCameraLighting", bool(p[5]));
        h.put("maxLights", new Integer(p[6]));
        h.put("maxViewportWidth", new Integer(p[7]));
        h.put("maxViewportHeight", new Integer(p[8]));
        h.put("maxViewportDimension", new Integer(p[9]));
        h.put("maxTextureDimension", new Integer(p[10]));
        h.put("maxSpriteCropDimension", new Integer(p[11]));
        h.put("maxTransformsPerVertex", new Integer(p[12]));
        h.put("numTextureUnits", new Integer(p[13]));
        String backend = getInstance().backendName();
        if (backend != null) {
            h.put(BACKEND_PROPERTY, backend);
        }
        return h;
    }

    /** The backend of the context (created now if need be), or null when it cannot start. */
    private synchronized String backendName() {
        try {
            return Native.graphics3dGetBackend(ctx());
        } catch (RuntimeException e) {
            // IllegalStateException (not a CLDC 1.1 class to name here): the
            // calls that need the context report why
            return null;
        }
    }

    private static Boolean bool(int v) {
        return v != 0 ? Boolean.TRUE : Boolean.FALSE;
    }

    /*
     * Lock order: this object's monitor (target binding, context creation)
     * is taken before Native's, never the other way round (no native calls
     * back into Graphics3D).
     */

    /** The native context, created on first use; IllegalStateException when it cannot be. */
    private synchronized long ctx() {
        if (context != 0) {
            return context;
        }
        if (failure != null) {
            // The backend is unknown, not built in or cannot start here: that
            // does not change, so the first failure is the answer.
            throw failure;
        }
        try {
            context = Native.graphics3dCreate(System.getProperty(BACKEND_PROPERTY));
        } catch (RuntimeException e) {
            failure = e;
            throw e;
        }
        return context;
    }

    // Targets -----------------------------------------------------------------

    /**
     * Binds a target with a depth buffer and no hints: {@code bindTarget(target, true, 0)}.
     *
     * @param target an Image2D or a platform target (see the class comment)
     * @throws NullPointerException if {@code target} is null
     * @throws IllegalStateException if a target is already bound
     * @throws IllegalArgumentException if {@code target} cannot be drawn into
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public void bindTarget(Object target) {
        bindTarget(target, true, 0);
    }

    /**
     * Makes {@code target} the surface drawn into until {@link #releaseTarget}; the viewport
     * becomes the whole target (for a platform Graphics, its clip rectangle). Hints the
     * renderer lacks are ignored.
     *
     * @param target a mutable RGB or RGBA Image2D, or a platform target
     * @param depthBuffer whether depth testing uses a depth buffer
     * @param hints a bitwise OR of {@link #ANTIALIAS}, {@link #DITHER}, {@link #TRUE_COLOR}
     *        and {@link #OVERWRITE}, or 0
     * @throws NullPointerException if {@code target} is null
     * @throws IllegalStateException if a target is already bound
     * @throws IllegalArgumentException if {@code target} is not an Image2D or a platform target
     *         with an adapter, is an immutable or non-RGB(A) Image2D, is larger than the maximum
     *         viewport, or {@code hints} has another bit set
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public synchronized void bindTarget(Object target, boolean depthBuffer, int hints) {
        long c = ctx();
        if (target == null || target instanceof Image2D) {
            // The core checks null, an existing target, hints, mutability, format, size.
            Native.graphics3dBindImage(c, (Image2D) target, depthBuffer, hints);
            return;
        }
        Object[] pixels = Platform.pixelTarget(target);
        if (pixels == null) {
            // IllegalStateException when a target is bound (that check comes
            // first), else IllegalArgumentException.
            Native.graphics3dRefuseTarget(c);
            return;
        }
        // pixels: {Object array, int[] geometry, Runnable unlock}; the adapter
        // is unlocked once: at release, or now when the bind fails
        Runnable unlock = (Runnable) pixels[2];
        boolean bound = false;
        try {
            Native.graphics3dBindPixels(c, pixels[0], (int[]) pixels[1], depthBuffer, hints);
            bound = true;
        } finally {
            if (!bound) {
                unlock.run();
            }
        }
        platformTarget = target;
        platformUnlock = unlock;
    }

    /**
     * Finishes drawing and writes the result to the bound target, then unbinds it; does
     * nothing when no target is bound.
     */
    public synchronized void releaseTarget() {
        if (context == 0) {
            return; // no context: nothing can be bound
        }
        Runnable unlock = platformUnlock;
        platformTarget = null; // released even when the write-back fails
        platformUnlock = null;
        try {
            Native.graphics3dReleaseTarget(context);
        } finally {
            if (unlock != null) {
                unlock.run(); // after the pixels are written back
            }
        }
    }

    /**
     * The bound target.
     *
     * @return the object passed to bindTarget, or null when none is bound
     */
    public synchronized Object getTarget() {
        if (context == 0) {
            return null;
        }
        if (platformTarget != null) {
            return platformTarget;
        }
        return Native.graphics3dGetTargetImage(context);
    }

    /**
     * Whether the current target was bound with a depth buffer.
     *
     * @return the depth buffer flag
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public boolean isDepthBufferEnabled() {
        return Native.graphics3dIsDepthBufferEnabled(ctx());
    }

    /**
     * The hints the current target was bound with.
     *
     * @return the hint bits
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public int getHints() {
        return Native.graphics3dGetHints(ctx());
    }

    // Viewport and depth range ----------------------------------------------------

    /**
     * Sets the rectangle of the target drawn into, relative to the target's origin.
     *
     * @param x the left edge in pixels
     * @param y the top edge in pixels
     * @param width the width, 1 to maxViewportDimension
     * @param height the height, 1 to maxViewportDimension
     * @throws IllegalArgumentException if {@code width} or {@code height} is out of that range
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public void setViewport(int x, int y, int width, int height) {
        Native.graphics3dSetViewport(ctx(), x, y, width, height);
    }

    /**
     * The viewport's left edge, relative to the target.
     *
     * @return the x in pixels
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public int getViewportX() {
        return Native.graphics3dGetViewport(ctx(), 0);
    }

    /**
     * The viewport's top edge, relative to the target.
     *
     * @return the y in pixels
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public int getViewportY() {
        return Native.graphics3dGetViewport(ctx(), 1);
    }

    /**
     * The viewport's width.
     *
     * @return the width in pixels
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public int getViewportWidth() {
        return Native.graphics3dGetViewport(ctx(), 2);
    }

    /**
     * The viewport's height.
     *
     * @return the height in pixels
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public int getViewportHeight() {
        return Native.graphics3dGetViewport(ctx(), 3);
    }

    /**
     * Sets the depth values the near and far planes map to (near above far is allowed).
     *
     * @param near the near plane's depth, in [0, 1]
     * @param far the far plane's depth, in [0, 1]
     * @throws IllegalArgumentException if a value is outside [0, 1]
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public void setDepthRange(float near, float far) {
        Native.graphics3dSetDepthRange(ctx(), near, far);
    }

    /**
     * The depth value the near plane maps to.
     *
     * @return the near end of the depth range, in [0, 1]
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public float getDepthRangeNear() {
        return Native.graphics3dGetDepthRange(ctx(), false);
    }

    /**
     * The depth value the far plane maps to.
     *
     * @return the far end of the depth range, in [0, 1]
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public float getDepthRangeFar() {
        return Native.graphics3dGetDepthRange(ctx(), true);
    }

    // Camera and lights -------------------------------------------------------------

    /**
     * Sets the camera of immediate-mode rendering.
     *
     * @param camera the camera, or null for none
     * @param transform the camera-to-world transform, or null for the identity
     * @throws ArithmeticException if {@code transform} cannot be inverted
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public void setCamera(Camera camera, Transform transform) {
        Native.graphics3dSetCamera(ctx(), camera, Transform.matrixOf(transform));
    }

    /**
     * The camera set for immediate mode, and its transform.
     *
     * @param transform receives the camera-to-world transform, or null
     * @return the camera, or null when none is set
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public Camera getCamera(Transform transform) {
        return Native.graphics3dGetCamera(ctx(), Transform.matrixOf(transform));
    }

    /**
     * Adds a light for immediate-mode rendering; each mesh is lit by the first lights (up to
     * maxLights) whose scope shares a bit with its own.
     *
     * @param light the light
     * @param transform the light-to-world transform, or null for the identity
     * @return the new light's index
     * @throws NullPointerException if {@code light} is null
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public int addLight(Light light, Transform transform) {
        return Native.graphics3dAddLight(ctx(), light, Transform.matrixOf(transform));
    }

    /**
     * Replaces an immediate-mode light.
     *
     * @param index the light's index
     * @param light the light, or null to leave the slot empty
     * @param transform the light-to-world transform, or null for the identity
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, getLightCount())
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public void setLight(int index, Light light, Transform transform) {
        Native.graphics3dSetLight(ctx(), index, light, Transform.matrixOf(transform));
    }

    /**
     * One of the immediate-mode lights, and its transform.
     *
     * @param index the light's index
     * @param transform receives the light-to-world transform, or null
     * @return the light, or null where none is set
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, getLightCount())
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public Light getLight(int index, Transform transform) {
        return Native.graphics3dGetLight(ctx(), index, Transform.matrixOf(transform));
    }

    /**
     * The number of immediate-mode light slots.
     *
     * @return the light count
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public int getLightCount() {
        return Native.graphics3dGetLightCount(ctx());
    }

    /**
     * Removes every immediate-mode light.
     * @throws IllegalStateException if no rendering backend can start (see the class comment)
     */
    public void resetLights() {
        Native.graphics3dResetLights(ctx());
    }

    // Drawing -------------------------------------------------------------------------

    /**
     * Clears the viewport of the bound target with a background's color, image and enables.
     *
     * @param background the background, or null to clear color to 0x00000000 and depth to far
     * @throws IllegalStateException if no target is bound
     * @throws IllegalArgumentException if the background's image format differs from the target's
     */
    public void clear(Background background) {
        Native.graphics3dClear(ctx(), background);
    }

    /**
     * Draws a world in retained mode: clears with its background, then draws its enabled
     * nodes in the active camera's scope, lit by the world's enabled lights. Camera and light
     * transforms are taken from the scene graph.
     *
     * @param world the world
     * @throws NullPointerException if {@code world} is null
     * @throws IllegalStateException if no target is bound, the world has no active camera or
     *         the camera is not in the world, or the background's image format differs from
     *         the target's
     */
    public void render(World world) {
        Native.graphics3dRenderWorld(ctx(), world);
    }

    /**
     * Draws a Mesh, a Sprite3D or a Group (with its descendants) in immediate mode, with the
     * camera and lights set on this renderer. The node's own and its ancestors' transforms are
     * ignored: {@code transform} places it in the world.
     *
     * @param node a Mesh, Sprite3D or Group
     * @param transform the node-to-world transform, or null for the identity
     * @throws NullPointerException if {@code node} is null
     * @throws IllegalArgumentException if {@code node} is of another class
     * @throws IllegalStateException if no target is bound or no camera is set
     */
    public void render(Node node, Transform transform) {
        Native.graphics3dRenderNode(ctx(), node, Transform.matrixOf(transform));
    }

    /**
     * Draws one submesh in immediate mode with scope -1:
     * {@code render(vertices, triangles, appearance, transform, -1)}.
     *
     * @param vertices the vertices
     * @param triangles the triangles
     * @param appearance the appearance
     * @param transform the model-to-world transform, or null for the identity
     * @throws NullPointerException if {@code vertices}, {@code triangles} or {@code appearance}
     *         is null
     * @throws IllegalStateException if no target is bound, no camera is set, the vertices have
     *         no positions, or an index is past the last vertex
     */
    public void render(VertexBuffer vertices, IndexBuffer triangles, Appearance appearance,
                       Transform transform) {
        render(vertices, triangles, appearance, transform, -1);
    }

    /**
     * Draws one submesh in immediate mode, with the camera and lights set on this renderer;
     * nothing is drawn when {@code scope} shares no bit with the camera's scope.
     *
     * @param vertices the vertices
     * @param triangles the triangles
     * @param appearance the appearance
     * @param transform the model-to-world transform, or null for the identity
     * @param scope the scope of the submesh (lights are those whose scope shares a bit)
     * @throws NullPointerException if {@code vertices}, {@code triangles} or {@code appearance}
     *         is null
     * @throws IllegalStateException if no target is bound, no camera is set, the vertices have
     *         no positions, or an index is past the last vertex
     */
    public void render(VertexBuffer vertices, IndexBuffer triangles, Appearance appearance,
                       Transform transform, int scope) {
        Native.graphics3dRenderVertices(ctx(), vertices, triangles, appearance,
                                        Transform.matrixOf(transform), scope);
    }
}
