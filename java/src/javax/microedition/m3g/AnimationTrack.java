package javax.microedition.m3g;

/** Binds a KeyframeSequence and an AnimationController to one animatable property. */
public class AnimationTrack extends Object3D {

    /**
     * Alpha, 1 component: a Node's alpha factor, a Background's or a VertexBuffer's default
     * color alpha, a Material's diffuse alpha.
     */
    public static final int ALPHA = 256;
    /** A Material's ambient color, 3 components (RGB in [0, 1]). */
    public static final int AMBIENT_COLOR = 257;
    /**
     * RGB color, 3 components: of a Light, a Background, a Fog, a Texture2D's blend color or a
     * VertexBuffer's default color.
     */
    public static final int COLOR = 258;
    /**
     * The crop rectangle of a Background or Sprite3D: 2 components (x, y) or 4 (x, y, width,
     * height).
     */
    public static final int CROP = 259;
    /** A Fog's density, 1 component (negative values become 0). */
    public static final int DENSITY = 260;
    /** A Material's diffuse color, 3 components (the alpha is {@link #ALPHA}). */
    public static final int DIFFUSE_COLOR = 261;
    /** A Material's emissive color, 3 components. */
    public static final int EMISSIVE_COLOR = 262;
    /** The far distance of a Camera or a linear Fog, 1 component. */
    public static final int FAR_DISTANCE = 263;
    /** A Camera's field of view (degrees) or parallel height, 1 component. */
    public static final int FIELD_OF_VIEW = 264;
    /** A Light's intensity, 1 component. */
    public static final int INTENSITY = 265;
    /** A MorphingMesh's target weights, one component per morph target. */
    public static final int MORPH_WEIGHTS = 266;
    /** The near distance of a Camera or a linear Fog, 1 component. */
    public static final int NEAR_DISTANCE = 267;
    /**
     * A Transformable's orientation, 4 components (a quaternion x, y, z, w; normalized after
     * blending).
     */
    public static final int ORIENTATION = 268;
    /** A Node's picking flag, 1 component: enabled when the value is 0.5 or more. */
    public static final int PICKABILITY = 269;
    /** A Transformable's scale, 1 component (uniform) or 3. */
    public static final int SCALE = 270;
    /** A Material's shininess, 1 component (clamped to [0, 128]). */
    public static final int SHININESS = 271;
    /** A Material's specular color, 3 components. */
    public static final int SPECULAR_COLOR = 272;
    /** A Light's spot cone angle in degrees, 1 component (clamped to [0, 90]). */
    public static final int SPOT_ANGLE = 273;
    /** A Light's spot exponent, 1 component (clamped to [0, 128]). */
    public static final int SPOT_EXPONENT = 274;
    /** A Transformable's translation, 3 components. */
    public static final int TRANSLATION = 275;
    /** A Node's rendering flag, 1 component: enabled when the value is 0.5 or more. */
    public static final int VISIBILITY = 276;

    /**
     * Creates a track that animates {@code property} of the objects it is added to with the
     * values of {@code sequence}; it has no controller until {@link #setController} is called.
     *
     * @param sequence the keyframes; its component count must suit the property
     * @param property one of the property constants of this class
     * @throws NullPointerException if {@code sequence} is null
     * @throws IllegalArgumentException if {@code property} is not one of the constants, or
     *         the sequence's component count is not valid for it
     */
    public AnimationTrack(KeyframeSequence sequence, int property) {
        super(Native.animationTrackCreate(sequence, property), true);
    }

    AnimationTrack(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The controller that maps world time to this track's sequence time.
     *
     * @return the controller, or null when none is set
     */
    public AnimationController getController() {
        return Native.animationTrackGetController(this);
    }

    /**
     * The keyframe sequence given at construction.
     *
     * @return the sequence, never null
     */
    public KeyframeSequence getKeyframeSequence() {
        return Native.animationTrackGetKeyframeSequence(this);
    }

    /**
     * The property this track animates.
     *
     * @return one of the property constants of this class
     */
    public int getTargetProperty() {
        return Native.animationTrackGetTargetProperty(this);
    }

    /**
     * Sets the controller that drives this track; with none the track has no effect.
     *
     * @param controller the controller, or null to detach the current one
     */
    public void setController(AnimationController controller) {
        Native.animationTrackSetController(this, controller);
    }
}
