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

    /**
     * Attaches a track that animates a property of this object. Tracks are kept ordered by
     * property; tracks on one property are blended by their controllers' weights.
     *
     * @param animationTrack the track
     * @throws NullPointerException if {@code animationTrack} is null
     * @throws IllegalArgumentException if this class has no such animatable property, the
     *         track is already attached, or another attached track animates the same
     *         property with a different component count
     */
    public void addAnimationTrack(AnimationTrack animationTrack) {
        Native.object3dAddAnimationTrack(this, animationTrack);
    }

    /**
     * Applies every animation track of this object and of the objects it references (children,
     * appearances, vertex buffers, ...) at the given world time. Tracks whose controller is
     * inactive or has weight 0 do not contribute; a property no track contributes to keeps its
     * value.
     *
     * @param time the world time
     * @return how long (in world time) the animated values stay as they are now:
     *         {@code Integer.MAX_VALUE} when they will not change, a small value while they
     *         are changing
     * @throws IllegalStateException if a keyframe sequence reached is not valid (times out of
     *         order in its valid range, or after its duration)
     */
    public final int animate(int time) {
        return Native.object3dAnimate(this, time);
    }

    /**
     * Makes a copy of this object with the same property values, user ID, user object and
     * animation tracks (the tracks themselves shared). A Group's descendants and a
     * SkinnedMesh's skeleton are copied too, to any depth; other references (appearances,
     * images, vertex buffers, ...) are shared with the original. A copied node has no parent.
     *
     * @return the new object, of the same class
     */
    public final Object3D duplicate() {
        return Native.object3dDuplicate(this);
    }

    /**
     * Searches this object and everything reachable from it for an object with the given user
     * ID.
     *
     * @param userID the ID to look for
     * @return the first object found with that ID (this object when its own ID matches), or
     *         null when there is none
     * @throws OutOfMemoryError if the search runs out of memory
     */
    public Object3D find(int userID) {
        return Native.object3dFind(this, userID);
    }

    /**
     * One of the tracks attached to this object, in property order.
     *
     * @param index the track's index
     * @return the track
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, getAnimationTrackCount())
     */
    public AnimationTrack getAnimationTrack(int index) {
        return Native.object3dGetAnimationTrack(this, index);
    }

    /**
     * The number of tracks attached to this object.
     *
     * @return the track count
     */
    public int getAnimationTrackCount() {
        return Native.object3dGetAnimationTrackCount(this);
    }

    /**
     * Lists the objects this object refers to directly (children, appearance parts, images,
     * tracks, ...).
     *
     * @param references receives the objects, or null to count them only
     * @return the number of directly referenced objects
     * @throws IllegalArgumentException if {@code references} is not null and shorter than
     *         that number
     */
    public int getReferences(Object3D[] references) {
        return Native.object3dGetReferences(this, references);
    }

    /**
     * The application's identifier of this object (0 by default), searched by {@link #find}.
     *
     * @return the user ID
     */
    public int getUserID() {
        return Native.object3dGetUserID(this);
    }

    /**
     * The application's object attached to this one. The loader attaches a Hashtable of the
     * file's user parameters (Integer ID to byte[]).
     *
     * @return the user object, or null
     */
    public Object getUserObject() {
        return Native.object3dGetUserObject(this);
    }

    /**
     * Detaches a track; a null or unattached track is ignored.
     *
     * @param animationTrack the track to detach
     */
    public void removeAnimationTrack(AnimationTrack animationTrack) {
        Native.object3dRemoveAnimationTrack(this, animationTrack);
    }

    /**
     * Sets the application's identifier of this object.
     *
     * @param userID any value
     */
    public void setUserID(int userID) {
        Native.object3dSetUserID(this, userID);
    }

    /**
     * Attaches an application object to this one; it is kept as long as this object lives
     * (a {@link #duplicate} refers to the same object).
     *
     * @param userObject the object, or null to detach the current one
     */
    public void setUserObject(Object userObject) {
        Native.object3dSetUserObject(this, userObject);
    }
}
