package javax.microedition.m3g;

/** A scene graph node: transform, alpha, enables, scope, parent, alignment. */
public abstract class Node extends Transformable {

    public static final int NONE = 144;
    public static final int ORIGIN = 145;
    public static final int X_AXIS = 146;
    public static final int Y_AXIS = 147;
    public static final int Z_AXIS = 148;

    Node(long handle, boolean created) {
        super(handle, created);
    }

    public final void align(Node reference) {
        Native.nodeAlign(this, reference);
    }

    public Node getAlignmentReference(int axis) {
        return Native.nodeGetAlignmentReference(this, axis);
    }

    public int getAlignmentTarget(int axis) {
        return Native.nodeGetAlignmentTarget(this, axis);
    }

    public float getAlphaFactor() {
        return Native.nodeGetAlphaFactor(this);
    }

    public Node getParent() {
        return Native.nodeGetParent(this);
    }

    public int getScope() {
        return Native.nodeGetScope(this);
    }

    public boolean getTransformTo(Node target, Transform transform) {
        return Native.nodeGetTransformTo(this, target, Transform.matrixOf(transform));
    }

    public boolean isPickingEnabled() {
        return Native.nodeIsPickingEnabled(this);
    }

    public boolean isRenderingEnabled() {
        return Native.nodeIsRenderingEnabled(this);
    }

    public void setAlignment(Node zRef, int zTarget, Node yRef, int yTarget) {
        Native.nodeSetAlignment(this, zRef, zTarget, yRef, yTarget);
    }

    public void setAlphaFactor(float alphaFactor) {
        Native.nodeSetAlphaFactor(this, alphaFactor);
    }

    public void setPickingEnable(boolean enable) {
        Native.nodeSetPickingEnable(this, enable);
    }

    public void setRenderingEnable(boolean enable) {
        Native.nodeSetRenderingEnable(this, enable);
    }

    public void setScope(int scope) {
        Native.nodeSetScope(this, scope);
    }
}
