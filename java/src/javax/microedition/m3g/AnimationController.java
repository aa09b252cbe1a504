package javax.microedition.m3g;

/** Maps world time to sequence time; has a weight and an active interval. */
public class AnimationController extends Object3D {

    public AnimationController() {
        super(Native.animationControllerCreate(), true);
    }

    AnimationController(long handle, boolean created) {
        super(handle, created);
    }

    public int getActiveIntervalEnd() {
        return Native.animationControllerGetActiveIntervalEnd(this);
    }

    public int getActiveIntervalStart() {
        return Native.animationControllerGetActiveIntervalStart(this);
    }

    public float getPosition(int worldTime) {
        return Native.animationControllerGetPosition(this, worldTime);
    }

    public int getRefWorldTime() {
        return Native.animationControllerGetRefWorldTime(this);
    }

    public float getSpeed() {
        return Native.animationControllerGetSpeed(this);
    }

    public float getWeight() {
        return Native.animationControllerGetWeight(this);
    }

    public void setActiveInterval(int start, int end) {
        Native.animationControllerSetActiveInterval(this, start, end);
    }

    public void setPosition(float sequenceTime, int worldTime) {
        Native.animationControllerSetPosition(this, sequenceTime, worldTime);
    }

    public void setSpeed(float speed, int worldTime) {
        Native.animationControllerSetSpeed(this, speed, worldTime);
    }

    public void setWeight(float weight) {
        Native.animationControllerSetWeight(this, weight);
    }
}
