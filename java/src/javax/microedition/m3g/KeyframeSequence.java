package javax.microedition.m3g;

/** Keyframes (time, value vector) with an interpolation and a repeat mode. */
public class KeyframeSequence extends Object3D {

    /**
     * Repeat mode: before the first valid keyframe the sequence holds that keyframe's value,
     * after the last one the last value.
     */
    public static final int CONSTANT = 192;
    /** Interpolation: straight-line blend of the two surrounding keyframes, per component. */
    public static final int LINEAR = 176;
    /**
     * Repeat mode: sequence time wraps modulo the duration, and the last keyframe blends
     * into the first.
     */
    public static final int LOOP = 193;
    /** Interpolation: spherical linear blend of unit quaternions (4 components only). */
    public static final int SLERP = 177;
    /**
     * Interpolation: Catmull-Rom style cubic curve through the keyframes, with tangents
     * scaled for uneven keyframe spacing.
     */
    public static final int SPLINE = 178;
    /** Interpolation: smooth spherical cubic blend of unit quaternions (4 components only). */
    public static final int SQUAD = 179;
    /** Interpolation: the value of the last keyframe at or before the time, with no blending. */
    public static final int STEP = 180;

    /**
     * Creates a sequence of keyframes, all at time 0 with all values 0, duration 0 (not set),
     * repeat mode {@link #CONSTANT} and every keyframe in the valid range.
     *
     * @param numKeyframes the number of keyframes, 1 or more
     * @param numComponents the number of values per keyframe, 1 or more
     * @param interpolation {@link #STEP}, {@link #LINEAR}, {@link #SPLINE}, {@link #SLERP}
     *        or {@link #SQUAD}
     * @throws IllegalArgumentException if a count is below 1, the interpolation is unknown,
     *         or it is SLERP or SQUAD with a component count other than 4
     */
    public KeyframeSequence(int numKeyframes, int numComponents, int interpolation) {
        super(Native.keyframeSequenceCreate(numKeyframes, numComponents, interpolation), true);
    }

    KeyframeSequence(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The number of values in each keyframe.
     *
     * @return the component count
     */
    public int getComponentCount() {
        return Native.keyframeSequenceGetComponentCount(this);
    }

    /**
     * The length of one pass of the sequence, in sequence time.
     *
     * @return the duration; 0 when it has not been set
     */
    public int getDuration() {
        return Native.keyframeSequenceGetDuration(this);
    }

    /**
     * The interpolation given at construction.
     *
     * @return one of the interpolation constants of this class
     */
    public int getInterpolationType() {
        return Native.keyframeSequenceGetInterpolationType(this);
    }

    /**
     * Reads one keyframe: its time, and its values when an array is given (for SLERP and
     * SQUAD the values as stored, that is normalized).
     *
     * @param index the keyframe's index
     * @param value receives the values, or null to read the time only
     * @return the keyframe's time
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, getKeyframeCount())
     * @throws IllegalArgumentException if {@code value} is shorter than the component count
     */
    public int getKeyframe(int index, float[] value) {
        return Native.keyframeSequenceGetKeyframe(this, index, value);
    }

    /**
     * The number of keyframes given at construction.
     *
     * @return the keyframe count
     */
    public int getKeyframeCount() {
        return Native.keyframeSequenceGetKeyframeCount(this);
    }

    /**
     * How times outside [first valid time, last valid time] are treated.
     *
     * @return {@link #CONSTANT} or {@link #LOOP}
     */
    public int getRepeatMode() {
        return Native.keyframeSequenceGetRepeatMode(this);
    }

    /**
     * The index of the first keyframe of the valid range.
     *
     * @return the first valid index
     */
    public int getValidRangeFirst() {
        return Native.keyframeSequenceGetValidRangeFirst(this);
    }

    /**
     * The index of the last keyframe of the valid range.
     *
     * @return the last valid index
     */
    public int getValidRangeLast() {
        return Native.keyframeSequenceGetValidRangeLast(this);
    }

    /**
     * Sets the duration; the valid keyframes' times must lie within [0, duration] when the
     * sequence is used.
     *
     * @param duration the duration, 1 or more
     * @throws IllegalArgumentException if {@code duration <= 0}
     */
    public void setDuration(int duration) {
        Native.keyframeSequenceSetDuration(this, duration);
    }

    /**
     * Sets the time and values of one keyframe. Values beyond the component count are
     * ignored; for SLERP and SQUAD the quaternion is stored normalized (a zero one becomes
     * the identity). The times of the valid keyframes must not decrease in range order when
     * the sequence is used; {@link Object3D#animate} throws IllegalStateException otherwise.
     *
     * @param index the keyframe's index
     * @param time the keyframe's time, 0 or more
     * @param value the values, at least the component count of them
     * @throws NullPointerException if {@code value} is null
     * @throws IllegalArgumentException if {@code value} is too short or {@code time < 0}
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, getKeyframeCount())
     */
    public void setKeyframe(int index, int time, float[] value) {
        Native.keyframeSequenceSetKeyframe(this, index, time, value);
    }

    /**
     * Sets how times outside the valid keyframes' span are treated.
     *
     * @param mode {@link #CONSTANT} or {@link #LOOP}
     * @throws IllegalArgumentException if {@code mode} is neither
     */
    public void setRepeatMode(int mode) {
        Native.keyframeSequenceSetRepeatMode(this, mode);
    }

    /**
     * Selects the keyframes that take part: {@code first..last}, or, when {@code first >
     * last}, {@code first..N-1} followed by {@code 0..last} (wrapping around).
     *
     * @param first the index of the first valid keyframe
     * @param last the index of the last valid keyframe
     * @throws IndexOutOfBoundsException if either index is outside [0, getKeyframeCount())
     */
    public void setValidRange(int first, int last) {
        Native.keyframeSequenceSetValidRange(this, first, last);
    }
}
