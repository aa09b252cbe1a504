package javax.microedition.m3g;

/** Binds a KeyframeSequence and an AnimationController to one animatable property. */
public class AnimationTrack extends Object3D {

    public static final int ALPHA = 256;
    public static final int AMBIENT_COLOR = 257;
    public static final int COLOR = 258;
    public static final int CROP = 259;
    public static final int DENSITY = 260;
    public static final int DIFFUSE_COLOR = 261;
    public static final int EMISSIVE_COLOR = 262;
    public static final int FAR_DISTANCE = 263;
    public static final int FIELD_OF_VIEW = 264;
    public static final int INTENSITY = 265;
    public static final int MORPH_WEIGHTS = 266;
    public static final int NEAR_DISTANCE = 267;
    public static final int ORIENTATION = 268;
    public static final int PICKABILITY = 269;
    public static final int SCALE = 270;
    public static final int SHININESS = 271;
    public static final int SPECULAR_COLOR = 272;
    public static final int SPOT_ANGLE = 273;
    public static final int SPOT_EXPONENT = 274;
    public static final int TRANSLATION = 275;
    public static final int VISIBILITY = 276;

    public AnimationTrack(KeyframeSequence sequence, int property) {
        super(Native.animationTrackCreate(sequence, property), true);
    }

    AnimationTrack(long handle, boolean created) {
        super(handle, created);
    }

    public AnimationController getController() {
        return Native.animationTrackGetController(this);
    }

    public KeyframeSequence getKeyframeSequence() {
        return Native.animationTrackGetKeyframeSequence(this);
    }

    public int getTargetProperty() {
        return Native.animationTrackGetTargetProperty(this);
    }

    public void setController(AnimationController controller) {
        Native.animationTrackSetController(this, controller);
    }
}
