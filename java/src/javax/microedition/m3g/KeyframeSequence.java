package javax.microedition.m3g;

/** Keyframes (time, value vector) with an interpolation and a repeat mode. */
public class KeyframeSequence extends Object3D {

    public static final int CONSTANT = 192;
    public static final int LINEAR = 176;
    public static final int LOOP = 193;
    public static final int SLERP = 177;
    public static final int SPLINE = 178;
    public static final int SQUAD = 179;
    public static final int STEP = 180;

    public KeyframeSequence(int numKeyframes, int numComponents, int interpolation) {
        super(Native.keyframeSequenceCreate(numKeyframes, numComponents, interpolation), true);
    }

    KeyframeSequence(long handle, boolean created) {
        super(handle, created);
    }

    public int getComponentCount() {
        return Native.keyframeSequenceGetComponentCount(this);
    }

    public int getDuration() {
        return Native.keyframeSequenceGetDuration(this);
    }

    public int getInterpolationType() {
        return Native.keyframeSequenceGetInterpolationType(this);
    }

    public int getKeyframe(int index, float[] value) {
        return Native.keyframeSequenceGetKeyframe(this, index, value);
    }

    public int getKeyframeCount() {
        return Native.keyframeSequenceGetKeyframeCount(this);
    }

    public int getRepeatMode() {
        return Native.keyframeSequenceGetRepeatMode(this);
    }

    public int getValidRangeFirst() {
        return Native.keyframeSequenceGetValidRangeFirst(this);
    }

    public int getValidRangeLast() {
        return Native.keyframeSequenceGetValidRangeLast(this);
    }

    public void setDuration(int duration) {
        Native.keyframeSequenceSetDuration(this, duration);
    }

    public void setKeyframe(int index, int time, float[] value) {
        Native.keyframeSequenceSetKeyframe(this, index, time, value);
    }

    public void setRepeatMode(int mode) {
        Native.keyframeSequenceSetRepeatMode(this, mode);
    }

    public void setValidRange(int first, int last) {
        Native.keyframeSequenceSetValidRange(this, first, last);
    }
}
