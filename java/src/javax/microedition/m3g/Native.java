package javax.microedition.m3g;

/**
 * Every JNI entry point of the package. All methods but the Transform ones
 * are static synchronized, so this class's monitor is the one lock that
 * serialises every native call that touches native state, from every thread
 * (the C core does no locking of its own). The Transform natives touch none
 * (see below) and take no lock.
 *
 * Receivers are passed as the Java peer, never as a raw handle: the peer then
 * stays reachable for the duration of the call, so the reclaimer cannot free
 * the native object underneath it.
 *
 * Transform matrices travel as the Transform's internal float[16] (the C
 * struct's column-major layout); null stands for a null Transform.
 */
final class Native {

    static {
        Platform.loadLibrary();
    }

    private Native() {
    }

    // Peer life cycle (m3g_jni_peer.c) ------------------------------------
    /** Takes the peer's own reference to handle and records peer as its Java peer; returns a token. */
    static synchronized native long bindPeer(long handle, Object3D peer);
    /** Undoes bindPeer (called once the peer is collected). */
    static synchronized native void releasePeer(long handle, long peerRef);
    /** Drops a creation reference. */
    static synchronized native void unref(long handle);

    // Native memory (m3g_jni_memory.c) -----------------------------------------
    // What the core's allocator holds, in bytes, per-block overhead included.
    // A binding that cannot count returns 0 from both: the Reclaimer then
    // reclaims by peer count only.
    /** Bytes the core holds now (the Reclaimer's trigger). */
    static synchronized native long nativeBytesLive();
    /** Bytes the core has ever been given (for tests and diagnostics). */
    static synchronized native long nativeBytesAllocated();

    // Object3D ---------------------------------------------------------------
    static synchronized native void object3dAddAnimationTrack(Object3D o, AnimationTrack t);
    static synchronized native void object3dRemoveAnimationTrack(Object3D o, AnimationTrack t);
    static synchronized native int object3dGetAnimationTrackCount(Object3D o);
    static synchronized native AnimationTrack object3dGetAnimationTrack(Object3D o, int index);
    static synchronized native int object3dAnimate(Object3D o, int worldTime);
    static synchronized native Object3D object3dDuplicate(Object3D o);
    static synchronized native Object3D object3dFind(Object3D o, int userID);
    static synchronized native int object3dGetReferences(Object3D o, Object3D[] refs);
    static synchronized native int object3dGetUserID(Object3D o);
    static synchronized native void object3dSetUserID(Object3D o, int id);
    static synchronized native Object object3dGetUserObject(Object3D o);
    static synchronized native void object3dSetUserObject(Object3D o, Object user);

    // Transform (operates on the Transform's float[16]) ----------------------
    // Not synchronized: a Transform is a plain value (its float[16] lives in
    // Java and no native object ever keeps a pointer to it; the natives that
    // read one copy it in under the lock). These calls copy the matrix onto
    // the C stack, run the core's pure matrix math and copy it back, and
    // allocate nothing (transform(float[]) works in stack-sized chunks), so
    // they share no state with other threads. transform(VertexArray, ...)
    // reads a VertexArray and stays below, under the lock.
    static native void transformSetIdentity(float[] m);
    static native void transformSet(float[] m, float[] src);
    static native void transformSetMatrix(float[] m, float[] rowMajor);
    static native void transformGet(float[] m, float[] rowMajor);
    static native void transformInvert(float[] m);
    static native void transformTranspose(float[] m);
    static native void transformPostMultiply(float[] m, float[] b);
    static native void transformPostScale(float[] m, float sx, float sy, float sz);
    static native void transformPostTranslate(float[] m, float tx, float ty, float tz);
    static native void transformPostRotate(float[] m, float angle, float ax, float ay,
                                           float az);
    static native void transformPostRotateQuat(float[] m, float qx, float qy, float qz,
                                               float qw);
    static native void transformTransform(float[] m, float[] v);

    // Transformable ----------------------------------------------------------
    static synchronized native void transformableSetOrientation(Transformable t, float angle,
                                                                float ax, float ay, float az);
    static synchronized native void transformablePostRotate(Transformable t, float angle, float ax,
                                                            float ay, float az);
    static synchronized native void transformablePreRotate(Transformable t, float angle, float ax,
                                                           float ay, float az);
    static synchronized native void transformableGetOrientation(Transformable t, float[] out);
    static synchronized native void transformableSetScale(Transformable t, float sx, float sy,
                                                          float sz);
    static synchronized native void transformableScale(Transformable t, float sx, float sy,
                                                       float sz);
    static synchronized native void transformableGetScale(Transformable t, float[] out);
    static synchronized native void transformableSetTranslation(Transformable t, float tx,
                                                                float ty, float tz);
    static synchronized native void transformableTranslate(Transformable t, float tx, float ty,
                                                           float tz);
    static synchronized native void transformableGetTranslation(Transformable t, float[] out);
    static synchronized native void transformableSetTransform(Transformable t, float[] m);
    static synchronized native void transformableGetTransform(Transformable t, float[] m);
    static synchronized native void transformableGetCompositeTransform(Transformable t, float[] m);

    // Node -------------------------------------------------------------------
    static synchronized native void nodeSetAlphaFactor(Node n, float alpha);
    static synchronized native float nodeGetAlphaFactor(Node n);
    static synchronized native void nodeSetRenderingEnable(Node n, boolean enable);
    static synchronized native boolean nodeIsRenderingEnabled(Node n);
    static synchronized native void nodeSetPickingEnable(Node n, boolean enable);
    static synchronized native boolean nodeIsPickingEnabled(Node n);
    static synchronized native void nodeSetScope(Node n, int scope);
    static synchronized native int nodeGetScope(Node n);
    static synchronized native Node nodeGetParent(Node n);
    static synchronized native boolean nodeGetTransformTo(Node n, Node target, float[] m);

    // Group ------------------------------------------------------------------
    static synchronized native long groupCreate();
    static synchronized native void groupAddChild(Group g, Node child);
    static synchronized native void groupRemoveChild(Group g, Node child);
    static synchronized native int groupGetChildCount(Group g);
    static synchronized native Node groupGetChild(Group g, int index);

    // World ------------------------------------------------------------------
    static synchronized native long worldCreate();

    // KeyframeSequence -------------------------------------------------------
    static synchronized native long keyframeSequenceCreate(int keyframes, int components,
                                                           int interpolation);
    static synchronized native int keyframeSequenceGetComponentCount(KeyframeSequence k);
    static synchronized native int keyframeSequenceGetKeyframeCount(KeyframeSequence k);
    static synchronized native int keyframeSequenceGetInterpolationType(KeyframeSequence k);
    static synchronized native void keyframeSequenceSetKeyframe(KeyframeSequence k, int index,
                                                                int time, float[] value);
    static synchronized native int keyframeSequenceGetKeyframe(KeyframeSequence k, int index,
                                                               float[] value);
    static synchronized native void keyframeSequenceSetValidRange(KeyframeSequence k, int first,
                                                                  int last);
    static synchronized native int keyframeSequenceGetValidRangeFirst(KeyframeSequence k);
    static synchronized native int keyframeSequenceGetValidRangeLast(KeyframeSequence k);
    static synchronized native void keyframeSequenceSetDuration(KeyframeSequence k, int duration);
    static synchronized native int keyframeSequenceGetDuration(KeyframeSequence k);
    static synchronized native void keyframeSequenceSetRepeatMode(KeyframeSequence k, int mode);
    static synchronized native int keyframeSequenceGetRepeatMode(KeyframeSequence k);

    // AnimationController ----------------------------------------------------
    static synchronized native long animationControllerCreate();
    static synchronized native void animationControllerSetActiveInterval(AnimationController c,
                                                                         int start, int end);
    static synchronized native int animationControllerGetActiveIntervalStart(
        AnimationController c);
    static synchronized native int animationControllerGetActiveIntervalEnd(AnimationController c);
    static synchronized native void animationControllerSetWeight(AnimationController c,
                                                                 float weight);
    static synchronized native float animationControllerGetWeight(AnimationController c);
    static synchronized native void animationControllerSetSpeed(AnimationController c, float speed,
                                                                int worldTime);
    static synchronized native float animationControllerGetSpeed(AnimationController c);
    static synchronized native void animationControllerSetPosition(AnimationController c,
                                                                   float sequenceTime,
                                                                   int worldTime);
    static synchronized native float animationControllerGetPosition(AnimationController c,
                                                                    int worldTime);
    static synchronized native int animationControllerGetRefWorldTime(AnimationController c);

    // AnimationTrack ---------------------------------------------------------
    static synchronized native long animationTrackCreate(KeyframeSequence sequence, int property);
    static synchronized native void animationTrackSetController(AnimationTrack t,
                                                                AnimationController c);
    static synchronized native AnimationController animationTrackGetController(AnimationTrack t);
    static synchronized native KeyframeSequence animationTrackGetKeyframeSequence(
        AnimationTrack t);
    static synchronized native int animationTrackGetTargetProperty(AnimationTrack t);
    // Appearance, CompositingMode, PolygonMode, Material, Fog, Image2D, Texture2D,
    // Background --------------------------------------------------------------
    // Appearance
    static synchronized native long appearanceCreate();
    static synchronized native void appearanceSetLayer(Appearance o, int layer);
    static synchronized native int appearanceGetLayer(Appearance o);
    static synchronized native void appearanceSetCompositingMode(Appearance a, CompositingMode c);
    static synchronized native CompositingMode appearanceGetCompositingMode(Appearance a);
    static synchronized native void appearanceSetFog(Appearance a, Fog c);
    static synchronized native Fog appearanceGetFog(Appearance a);
    static synchronized native void appearanceSetPolygonMode(Appearance a, PolygonMode c);
    static synchronized native PolygonMode appearanceGetPolygonMode(Appearance a);
    static synchronized native void appearanceSetMaterial(Appearance a, Material c);
    static synchronized native Material appearanceGetMaterial(Appearance a);
    static synchronized native void appearanceSetTexture(Appearance a, int unit, Texture2D t);
    static synchronized native Texture2D appearanceGetTexture(Appearance a, int unit);
    // CompositingMode
    static synchronized native long compositingModeCreate();
    static synchronized native void compositingModeSetBlending(CompositingMode o, int mode);
    static synchronized native int compositingModeGetBlending(CompositingMode o);
    static synchronized native void compositingModeSetAlphaThreshold(CompositingMode o,
                                                                     float threshold);
    static synchronized native float compositingModeGetAlphaThreshold(CompositingMode o);
    static synchronized native void compositingModeSetDepthOffset(CompositingMode o, float factor,
                                                                  float units);
    static synchronized native float compositingModeGetDepthOffsetFactor(CompositingMode o);
    static synchronized native float compositingModeGetDepthOffsetUnits(CompositingMode o);
    static synchronized native void compositingModeSetDepthTestEnable(CompositingMode o,
                                                                      boolean enable);
    static synchronized native boolean compositingModeIsDepthTestEnabled(CompositingMode o);
    static synchronized native void compositingModeSetDepthWriteEnable(CompositingMode o,
                                                                       boolean enable);
    static synchronized native boolean compositingModeIsDepthWriteEnabled(CompositingMode o);
    static synchronized native void compositingModeSetColorWriteEnable(CompositingMode o,
                                                                       boolean enable);
    static synchronized native boolean compositingModeIsColorWriteEnabled(CompositingMode o);
    static synchronized native void compositingModeSetAlphaWriteEnable(CompositingMode o,
                                                                       boolean enable);
    static synchronized native boolean compositingModeIsAlphaWriteEnabled(CompositingMode o);
    // PolygonMode
    static synchronized native long polygonModeCreate();
    static synchronized native void polygonModeSetCulling(PolygonMode o, int mode);
    static synchronized native int polygonModeGetCulling(PolygonMode o);
    static synchronized native void polygonModeSetShading(PolygonMode o, int mode);
    static synchronized native int polygonModeGetShading(PolygonMode o);
    static synchronized native void polygonModeSetWinding(PolygonMode o, int mode);
    static synchronized native int polygonModeGetWinding(PolygonMode o);
    static synchronized native void polygonModeSetTwoSidedLightingEnable(PolygonMode o,
                                                                         boolean enable);
    static synchronized native boolean polygonModeIsTwoSidedLightingEnabled(PolygonMode o);
    static synchronized native void polygonModeSetLocalCameraLightingEnable(PolygonMode o,
                                                                            boolean enable);
    static synchronized native boolean polygonModeIsLocalCameraLightingEnabled(PolygonMode o);
    static synchronized native void polygonModeSetPerspectiveCorrectionEnable(PolygonMode o,
                                                                              boolean enable);
    static synchronized native boolean polygonModeIsPerspectiveCorrectionEnabled(
        PolygonMode o);
    // Material
    static synchronized native long materialCreate();
    static synchronized native void materialSetColor(Material o, int target, int argb);
    static synchronized native int materialGetColor(Material o, int target);
    static synchronized native void materialSetShininess(Material o, float shininess);
    static synchronized native float materialGetShininess(Material o);
    static synchronized native void materialSetVertexColorTrackingEnable(Material o,
                                                                         boolean enable);
    static synchronized native boolean materialIsVertexColorTrackingEnabled(Material o);
    // Fog
    static synchronized native long fogCreate();
    static synchronized native void fogSetMode(Fog o, int mode);
    static synchronized native int fogGetMode(Fog o);
    static synchronized native void fogSetDensity(Fog o, float density);
    static synchronized native float fogGetDensity(Fog o);
    static synchronized native void fogSetLinear(Fog o, float nearDistance, float farDistance);
    static synchronized native float fogGetNearDistance(Fog o);
    static synchronized native float fogGetFarDistance(Fog o);
    static synchronized native void fogSetColor(Fog o, int rgb);
    static synchronized native int fogGetColor(Fog o);
    // Image2D
    static synchronized native long image2dCreate(int format, int width, int height);
    static synchronized native long image2dCreateFromPixels(int format, int width, int height,
                                                            byte[] pixels);
    /** An immutable image from argb[offset + y * stride + x] (width x height);
     *  opaque: the top byte is not alpha (read as 0xFF). */
    static synchronized native long image2dCreateFromArgb(int format, int width, int height,
                                                          int[] argb, int offset, int stride,
                                                          boolean opaque);
    static synchronized native long image2dCreateFromPalette(int format, int width, int height,
                                                             byte[] palette, byte[] indices);
    static synchronized native void image2dSet(Image2D i, int x, int y, int width, int height,
                                               byte[] pixels);
    static synchronized native int image2dGetFormat(Image2D o);
    static synchronized native int image2dGetWidth(Image2D o);
    static synchronized native int image2dGetHeight(Image2D o);
    static synchronized native boolean image2dIsMutable(Image2D o);
    // Texture2D
    static synchronized native long texture2dCreate(Image2D image);
    static synchronized native void texture2dSetImage(Texture2D t, Image2D image);
    static synchronized native Image2D texture2dGetImage(Texture2D t);
    static synchronized native void texture2dSetBlending(Texture2D o, int func);
    static synchronized native int texture2dGetBlending(Texture2D o);
    static synchronized native void texture2dSetWrapping(Texture2D o, int wrapS, int wrapT);
    static synchronized native int texture2dGetWrappingS(Texture2D o);
    static synchronized native int texture2dGetWrappingT(Texture2D o);
    static synchronized native void texture2dSetFiltering(Texture2D o, int levelFilter,
                                                          int imageFilter);
    static synchronized native int texture2dGetLevelFilter(Texture2D o);
    static synchronized native int texture2dGetImageFilter(Texture2D o);
    static synchronized native void texture2dSetBlendColor(Texture2D o, int rgb);
    static synchronized native int texture2dGetBlendColor(Texture2D o);
    // Background
    static synchronized native long backgroundCreate();
    static synchronized native void backgroundSetColor(Background o, int argb);
    static synchronized native int backgroundGetColor(Background o);
    static synchronized native void backgroundSetImage(Background b, Image2D image);
    static synchronized native Image2D backgroundGetImage(Background b);
    static synchronized native void backgroundSetImageMode(Background o, int modeX, int modeY);
    static synchronized native int backgroundGetImageModeX(Background o);
    static synchronized native int backgroundGetImageModeY(Background o);
    static synchronized native void backgroundSetCrop(Background o, int x, int y, int width,
                                                      int height);
    static synchronized native int backgroundGetCropX(Background o);
    static synchronized native int backgroundGetCropY(Background o);
    static synchronized native int backgroundGetCropWidth(Background o);
    static synchronized native int backgroundGetCropHeight(Background o);
    static synchronized native void backgroundSetColorClearEnable(Background o, boolean enable);
    static synchronized native boolean backgroundIsColorClearEnabled(Background o);
    static synchronized native void backgroundSetDepthClearEnable(Background o, boolean enable);
    static synchronized native boolean backgroundIsDepthClearEnabled(Background o);
    // (end of appearance section)

    // VertexArray, VertexBuffer, IndexBuffer, TriangleStripArray, Mesh,
    // SkinnedMesh, MorphingMesh -------------------------------------------------
    // VertexArray
    static synchronized native long vertexArrayCreate(int numVertices, int numComponents,
                                                      int componentSize);
    static synchronized native int vertexArrayGetVertexCount(VertexArray a);
    static synchronized native int vertexArrayGetComponentCount(VertexArray a);
    static synchronized native int vertexArrayGetComponentType(VertexArray a);
    static synchronized native void vertexArraySetBytes(VertexArray a, int first, int count,
                                                        byte[] values);
    static synchronized native void vertexArraySetShorts(VertexArray a, int first, int count,
                                                         short[] values);
    static synchronized native void vertexArrayGetBytes(VertexArray a, int first, int count,
                                                        byte[] values);
    static synchronized native void vertexArrayGetShorts(VertexArray a, int first, int count,
                                                         short[] values);
    /** Transform.transform(VertexArray, float[], boolean) on the Transform's float[16]. */
    static synchronized native void transformTransformVertexArray(float[] m, VertexArray in,
                                                                  float[] out, boolean w);
    // VertexBuffer
    static synchronized native long vertexBufferCreate();
    static synchronized native int vertexBufferGetVertexCount(VertexBuffer b);
    static synchronized native void vertexBufferSetPositions(VertexBuffer b, VertexArray a,
                                                             float scale, float[] bias);
    static synchronized native VertexArray vertexBufferGetPositions(VertexBuffer b,
                                                                    float[] scaleBias);
    static synchronized native void vertexBufferSetNormals(VertexBuffer b, VertexArray a);
    static synchronized native VertexArray vertexBufferGetNormals(VertexBuffer b);
    static synchronized native void vertexBufferSetColors(VertexBuffer b, VertexArray a);
    static synchronized native VertexArray vertexBufferGetColors(VertexBuffer b);
    static synchronized native void vertexBufferSetTexCoords(VertexBuffer b, int unit,
                                                             VertexArray a, float scale,
                                                             float[] bias);
    static synchronized native VertexArray vertexBufferGetTexCoords(VertexBuffer b, int unit,
                                                                    float[] scaleBias);
    static synchronized native void vertexBufferSetDefaultColor(VertexBuffer b, int argb);
    static synchronized native int vertexBufferGetDefaultColor(VertexBuffer b);
    // IndexBuffer, TriangleStripArray
    static synchronized native int indexBufferGetIndexCount(IndexBuffer b);
    static synchronized native void indexBufferGetIndices(IndexBuffer b, int[] indices);
    static synchronized native long triangleStripArrayCreateImplicit(int firstIndex,
                                                                     int[] stripLengths);
    static synchronized native long triangleStripArrayCreateExplicit(int[] indices,
                                                                     int[] stripLengths);
    // Mesh
    static synchronized native long meshCreate(VertexBuffer vertices, IndexBuffer[] submeshes,
                                               Appearance[] appearances);
    static synchronized native int meshGetSubmeshCount(Mesh m);
    static synchronized native VertexBuffer meshGetVertexBuffer(Mesh m);
    static synchronized native IndexBuffer meshGetIndexBuffer(Mesh m, int index);
    static synchronized native Appearance meshGetAppearance(Mesh m, int index);
    static synchronized native void meshSetAppearance(Mesh m, int index, Appearance a);
    // SkinnedMesh
    static synchronized native long skinnedMeshCreate(VertexBuffer vertices,
                                                      IndexBuffer[] submeshes,
                                                      Appearance[] appearances, Group skeleton);
    static synchronized native Group skinnedMeshGetSkeleton(SkinnedMesh m);
    static synchronized native void skinnedMeshAddTransform(SkinnedMesh m, Node bone, int weight,
                                                            int firstVertex, int numVertices);
    static synchronized native void skinnedMeshGetBoneTransform(SkinnedMesh m, Node bone,
                                                                float[] transform);
    static synchronized native int skinnedMeshGetBoneVertices(SkinnedMesh m, Node bone,
                                                              int[] indices, float[] weights);
    // MorphingMesh
    static synchronized native long morphingMeshCreate(VertexBuffer base, VertexBuffer[] targets,
                                                       IndexBuffer[] submeshes,
                                                       Appearance[] appearances);
    static synchronized native int morphingMeshGetMorphTargetCount(MorphingMesh m);
    static synchronized native VertexBuffer morphingMeshGetMorphTarget(MorphingMesh m, int index);
    static synchronized native void morphingMeshSetWeights(MorphingMesh m, float[] weights);
    static synchronized native void morphingMeshGetWeights(MorphingMesh m, float[] weights);
    // (end of geometry section)

    // Camera, Light, Sprite3D, Node alignment, picking, RayIntersection ----------
    static synchronized native long cameraCreate();
    static synchronized native void cameraSetPerspective(Camera c, float fovy, float aspect,
                                                         float near, float far);
    static synchronized native void cameraSetParallel(Camera c, float height, float aspect,
                                                      float near, float far);
    static synchronized native void cameraSetGeneric(Camera c, float[] m);
    /** Fills m (may be null) with the projection matrix; returns the projection type. */
    static synchronized native int cameraGetProjectionMatrix(Camera c, float[] m);
    static synchronized native int cameraGetProjectionParams(Camera c, float[] params);

    static synchronized native long lightCreate();
    static synchronized native void lightSetMode(Light l, int mode);
    static synchronized native int lightGetMode(Light l);
    static synchronized native void lightSetColor(Light l, int rgb);
    static synchronized native int lightGetColor(Light l);
    static synchronized native void lightSetIntensity(Light l, float intensity);
    static synchronized native float lightGetIntensity(Light l);
    static synchronized native void lightSetAttenuation(Light l, float constant, float linear,
                                                        float quadratic);
    /** which: 0 constant, 1 linear, 2 quadratic. */
    static synchronized native float lightGetAttenuation(Light l, int which);
    static synchronized native void lightSetSpotAngle(Light l, float angle);
    static synchronized native float lightGetSpotAngle(Light l);
    static synchronized native void lightSetSpotExponent(Light l, float exponent);
    static synchronized native float lightGetSpotExponent(Light l);

    static synchronized native long sprite3dCreate(boolean scaled, Image2D image,
                                                   Appearance appearance);
    static synchronized native boolean sprite3dIsScaled(Sprite3D s);
    static synchronized native void sprite3dSetImage(Sprite3D s, Image2D image);
    static synchronized native Image2D sprite3dGetImage(Sprite3D s);
    static synchronized native void sprite3dSetAppearance(Sprite3D s, Appearance appearance);
    static synchronized native Appearance sprite3dGetAppearance(Sprite3D s);
    static synchronized native void sprite3dSetCrop(Sprite3D s, int x, int y, int width,
                                                    int height);
    /** which: 0 x, 1 y, 2 width, 3 height. */
    static synchronized native int sprite3dGetCrop(Sprite3D s, int which);

    static synchronized native void nodeSetAlignment(Node n, Node zRef, int zTarget, Node yRef,
                                                     int yTarget);
    static synchronized native void nodeAlign(Node n, Node reference);
    static synchronized native Node nodeGetAlignmentReference(Node n, int axis);
    static synchronized native int nodeGetAlignmentTarget(Node n, int axis);

    /** The intersected node, or null for no hit; ri (may be null) is filled on a hit. */
    static synchronized native Node groupPickRay(Group g, int scope, float ox, float oy,
                                                 float oz, float dx, float dy, float dz,
                                                 float[] ri);
    static synchronized native Node groupPickCamera(Group g, int scope, float x, float y,
                                                    Camera camera, float[] ri);

    /** Length of a RayIntersection's float[] (layout in native/jni/nodes_jni.h). */
    static synchronized native int rayIntersectionSize();
    static synchronized native void rayIntersectionInit(float[] ri);
    static synchronized native float rayIntersectionGetDistance(float[] ri);
    static synchronized native int rayIntersectionGetSubmeshIndex(float[] ri);
    /** axis: 0 x, 1 y, 2 z. */
    static synchronized native float rayIntersectionGetNormal(float[] ri, int axis);
    static synchronized native float rayIntersectionGetTexture(float[] ri, int index, boolean t);
    static synchronized native void rayIntersectionGetRay(float[] ri, float[] ray);

    static synchronized native void worldSetActiveCamera(World w, Camera camera);
    static synchronized native Camera worldGetActiveCamera(World w);
    static synchronized native void worldSetBackground(World w, Background background);
    static synchronized native Background worldGetBackground(World w);
    // (end of nodes section)

    // ---- Loader (native/jni/loader_jni.c) ----
    /**
     * The root objects of data[offset..]; user parameters become Hashtable user objects.
     * resourceFolder null: external references fail the load; else each one is read by
     * Loader.readResource(opener, resourceFolder + the loader's normalised URI).
     * gltf: import data as glTF 2.0 (include/m3g/gltf.h) instead, with the same resolver
     * and user parameters.
     */
    static synchronized native Object3D[] loaderLoadBytes(byte[] data, int offset,
                                                          String resourceFolder,
                                                          java.util.Hashtable opener,
                                                          boolean gltf)
            throws java.io.IOException;
    // (end of loader section)

    // ---- Graphics3D (native/jni/graphics3d_jni.c) ----
    // The first argument is the handle of the JNI-side context (m3g_graphics3d
    // plus the native copy of a bound pixel target), made by graphics3dCreate.
    // It is a raw handle, not a peer: the context belongs to the Graphics3D
    // singleton and is never freed, so it cannot go away during a call.
    /** Length of the int[] graphics3dGetProperties fills (order of Graphics3D.getProperties). */
    static final int GRAPHICS3D_PROPERTY_COUNT = 14;
    /**
     * backend: "osmesa", "egl", or null / "" / "default"; IllegalStateException
     * for another name or a backend that is not built in or cannot start.
     */
    static synchronized native long graphics3dCreate(String backend);
    static synchronized native void graphics3dGetProperties(int[] out);
    /** "osmesa" or "egl": the backend context g runs on. */
    static synchronized native String graphics3dGetBackend(long g);
    static synchronized native void graphics3dBindImage(long g, Image2D image, boolean depth,
                                                        int hints);
    /**
     * Binds a copy of the clip rectangle of pixels (int[] ARGB8888 or short[] RGB565),
     * pixel (x, y) at pixels[offset + y * stride + x], written back on release. geometry:
     * offset, stride, width, height, format, alpha, translateX, translateY, clipX, clipY,
     * clipWidth, clipHeight (org.openm3g.embed.PixelTarget).
     */
    static synchronized native void graphics3dBindPixels(long g, Object pixels, int[] geometry,
                                                         boolean depth, int hints);
    /** Always throws: IllegalStateException when a target is bound, else IllegalArgumentException. */
    static synchronized native void graphics3dRefuseTarget(long g);
    static synchronized native void graphics3dReleaseTarget(long g);
    static synchronized native Image2D graphics3dGetTargetImage(long g);
    static synchronized native boolean graphics3dIsDepthBufferEnabled(long g);
    static synchronized native int graphics3dGetHints(long g);
    static synchronized native void graphics3dSetViewport(long g, int x, int y, int width,
                                                          int height);
    /** which: 0 x, 1 y, 2 width, 3 height. */
    static synchronized native int graphics3dGetViewport(long g, int which);
    static synchronized native void graphics3dSetDepthRange(long g, float near, float far);
    static synchronized native float graphics3dGetDepthRange(long g, boolean far);
    static synchronized native void graphics3dSetCamera(long g, Camera camera, float[] m);
    static synchronized native Camera graphics3dGetCamera(long g, float[] m);
    static synchronized native int graphics3dAddLight(long g, Light light, float[] m);
    static synchronized native void graphics3dSetLight(long g, int index, Light light,
                                                       float[] m);
    static synchronized native Light graphics3dGetLight(long g, int index, float[] m);
    static synchronized native int graphics3dGetLightCount(long g);
    static synchronized native void graphics3dResetLights(long g);
    static synchronized native void graphics3dClear(long g, Background background);
    static synchronized native void graphics3dRenderWorld(long g, World world);
    static synchronized native void graphics3dRenderNode(long g, Node node, float[] m);
    static synchronized native void graphics3dRenderVertices(long g, VertexBuffer vertices,
                                                             IndexBuffer triangles,
                                                             Appearance appearance, float[] m,
                                                             int scope);
    // (end of Graphics3D section)
}
