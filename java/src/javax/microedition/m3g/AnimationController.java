package javax.microedition.m3g;

/** Maps world time to sequence time; has a weight and an active interval. */
public class AnimationController extends Object3D {

    /**
     * Creates a controller that is always active (interval [0, 0)), with weight 1, speed 1 and
     * the reference point (sequence time 0 at world time 0).
     */
    public AnimationController() {
        super(Native.animationControllerCreate(), true);
    }

    AnimationController(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The world time at which the controller stops being active (exclusive).
     *
     * @return the end of the active interval
     */
    public int getActiveIntervalEnd() {
        return Native.animationControllerGetActiveIntervalEnd(this);
    }

    /**
     * The world time from which the controller is active (inclusive).
     *
     * @return the start of the active interval
     */
    public int getActiveIntervalStart() {
        return Native.animationControllerGetActiveIntervalStart(this);
    }

    /**
     * The sequence time this controller maps a world time to:
     * {@code refSequenceTime + speed * (worldTime - refWorldTime)}.
     *
     * @param worldTime the world time to map
     * @return the sequence time, unrounded
     */
    public float getPosition(int worldTime) {
        return Native.animationControllerGetPosition(this, worldTime);
    }

    /**
     * The world time of the reference point set by {@link #setPosition} or {@link #setSpeed}.
     *
     * @return the reference world time
     */
    public int getRefWorldTime() {
        return Native.animationControllerGetRefWorldTime(this);
    }

    /**
     * The rate at which sequence time advances per unit of world time.
     *
     * @return the speed; 0 pauses, a negative speed plays backwards
     */
    public float getSpeed() {
        return Native.animationControllerGetSpeed(this);
    }

    /**
     * The blending weight of the tracks this controller drives.
     *
     * @return the weight, 0 or more
     */
    public float getWeight() {
        return Native.animationControllerGetWeight(this);
    }

    /**
     * Sets the world-time interval [start, end) in which the controller affects its tracks;
     * outside it the targets keep their values. When start equals end the controller is
     * always active.
     *
     * @param start the first active world time
     * @param end the first world time after the interval
     * @throws IllegalArgumentException if {@code start > end}
     */
    public void setActiveInterval(int start, int end) {
        Native.animationControllerSetActiveInterval(this, start, end);
    }

    /**
     * Makes the given world time map to the given sequence time; the speed is unchanged.
     *
     * @param sequenceTime the sequence time at {@code worldTime}
     * @param worldTime the new reference world time
     */
    public void setPosition(float sequenceTime, int worldTime) {
        Native.animationControllerSetPosition(this, sequenceTime, worldTime);
    }

    /**
     * Changes the speed without a jump: the sequence time at {@code worldTime} (computed with
     * the old speed) becomes the new reference point, then the new speed applies from there.
     *
     * @param speed the new speed; any value, 0 pauses
     * @param worldTime the world time at which the mapping stays continuous
     */
    public void setSpeed(float speed, int worldTime) {
        Native.animationControllerSetSpeed(this, speed, worldTime);
    }

    /**
     * Sets the weight by which the samples of this controller's tracks are multiplied when
     * several tracks animate one property (the weighted values are summed, not averaged).
     * A weight of 0 makes the tracks contribute nothing.
     *
     * @param weight the weight, 0 or more
     * @throws IllegalArgumentException if {@code weight < 0}
     */
    public void setWeight(float weight) {
        Native.animationControllerSetWeight(this, weight);
    }
}
