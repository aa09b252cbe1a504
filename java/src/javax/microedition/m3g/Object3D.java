package javax.microedition.m3g;

/**
 * Base class of every scene object: a thin peer of a native m3g_object.
 *
 * Life cycle: the peer owns one counted reference to its native object,
 * released after the peer is collected. The native object's peer slot points
 * back (weakly) at this peer, so native code returning the object hands back
 * this very instance for as long as it is reachable.
 */
public abstract class Object3D {

    /** The native m3g_object; read by the JNI glue. Never changes after construction. */
    long handle;

    /**
     * @param handle  native object
     * @param created true when the caller holds a creation reference that this
     *                constructor must drop (public constructors); false when the
     *                JNI glue wraps an existing object (it keeps its own reference
     *                for the duration of the call)
     */
    Object3D(long handle, boolean created) {
        try {
            long peerRef = Native.bindPeer(handle, this);
            boolean tracked = false;
            try {
                Reclaimer.track(this, handle, peerRef);
                tracked = true;
            } finally {
                if (!tracked) {
                    Native.releasePeer(handle, peerRef);
                }
            }
        } finally {
            if (created) {
                Native.unref(handle);
            }
        }
        // Set only once bound: a peer whose construction failed has no handle,
        // and the glue refuses (IllegalStateException) to use it.
        this.handle = handle;
        if (created) {
            // Only on the application's own allocations: the JNI glue wraps
            // objects while it holds borrowed pointers, and must not have
            // other objects freed underneath it.
            Reclaimer.reclaim();
        }
    }

    public void addAnimationTrack(AnimationTrack animationTrack) {
        Native.object3dAddAnimationTrack(this, animationTrack);
    }

    public final int animate(int time) {
        return Native.object3dAnimate(this, time);
    }

    public final Object3D duplicate() {
        return Native.object3dDuplicate(this);
    }

    public Object3D find(int userID) {
        return Native.object3dFind(this, userID);
    }

    public AnimationTrack getAnimationTrack(int index) {
        return Native.object3dGetAnimationTrack(this, index);
    }

    public int getAnimationTrackCount() {
        return Native.object3dGetAnimationTrackCount(this);
    }

    public int getReferences(Object3D[] references) {
        return Native.object3dGetReferences(this, references);
    }

    public int getUserID() {
        return Native.object3dGetUserID(this);
    }

    public Object getUserObject() {
        return Native.object3dGetUserObject(this);
    }

    public void removeAnimationTrack(AnimationTrack animationTrack) {
        Native.object3dRemoveAnimationTrack(this, animationTrack);
    }

    public void setUserID(int userID) {
        Native.object3dSetUserID(this, userID);
    }

    public void setUserObject(Object userObject) {
        Native.object3dSetUserObject(this, userObject);
    }
}
