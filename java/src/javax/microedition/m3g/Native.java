package javax.microedition.m3g;

/**
 * Every JNI entry point of the package. All methods are static synchronized,
 * so this class's monitor is the one lock that serialises every native call
 * from every thread (the C core does no locking of its own).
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
    static synchronized native void transformSetIdentity(float[] m);
    static synchronized native void transformSet(float[] m, float[] src);
    static synchronized native void transformSetMatrix(float[] m, float[] rowMajor);
    static synchronized native void transformGet(float[] m, float[] rowMajor);
    static synchronized native void transformInvert(float[] m);
    static synchronized native void transformTranspose(float[] m);
    static synchronized native void transformPostMultiply(float[] m, float[] b);
    static synchronized native void transformPostScale(float[] m, float sx, float sy, float sz);
    static synchronized native void transformPostTranslate(float[] m, float tx, float ty, float tz);
    static synchronized native void transformPostRotate(float[] m, float angle, float ax, float ay,
                                                        float az);
    static synchronized native void transformPostRotateQuat(float[] m, float qx, float qy, float qz,
                                                            float qw);
    static synchronized native void transformTransform(float[] m, float[] v);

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
    // (end of appearance section)

    // VertexArray, VertexBuffer, IndexBuffer, TriangleStripArray, Mesh,
    // SkinnedMesh, MorphingMesh -------------------------------------------------
    // (end of geometry section)

    // Camera, Light, Sprite3D, Node alignment, picking, RayIntersection ----------
    // (end of nodes section)
}
