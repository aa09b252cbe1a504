package javax.microedition.m3g;

/** A scene graph node: transform, alpha, enables, scope, parent, alignment. */
public abstract class Node extends Transformable {

    /** Alignment target: the axis is not aligned. */
    public static final int NONE = 144;
    /** Alignment target: the axis points at the reference node's origin. */
    public static final int ORIGIN = 145;
    /** Alignment target: the reference node's X axis. */
    public static final int X_AXIS = 146;
    /**
     * Alignment target: the reference node's Y axis; in the alignment getters, this node's
     * Y axis.
     */
    public static final int Y_AXIS = 147;
    /**
     * Alignment target: the reference node's Z axis; in the alignment getters, this node's
     * Z axis.
     */
    public static final int Z_AXIS = 148;

    Node(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * Turns this node and its descendants so that their aligned axes point as set by
     * {@link #setAlignment}; a null reference in the alignment stands for {@code reference}.
     * Only orientation changes.
     *
     * @param reference the node taken for a null alignment reference (typically the camera),
     *        or null
     * @throws IllegalArgumentException if {@code reference} is in another scene graph
     * @throws IllegalStateException if an alignment reference is a descendant of the node
     *         aligned, is in another scene graph, or is missing where a null one must be
     *         replaced by {@code reference}
     */
    public final void align(Node reference) {
        Native.nodeAlign(this, reference);
    }

    /**
     * The node an axis of this node is aligned to.
     *
     * @param axis {@link #Z_AXIS} or {@link #Y_AXIS}
     * @return the reference, or null (the node given to {@link #align})
     * @throws IllegalArgumentException if {@code axis} is neither
     */
    public Node getAlignmentReference(int axis) {
        return Native.nodeGetAlignmentReference(this, axis);
    }

    /**
     * What an axis of this node is aligned to.
     *
     * @param axis {@link #Z_AXIS} or {@link #Y_AXIS}
     * @return {@link #NONE}, {@link #ORIGIN}, {@link #X_AXIS}, {@link #Y_AXIS} or {@link #Z_AXIS}
     * @throws IllegalArgumentException if {@code axis} is neither
     */
    public int getAlignmentTarget(int axis) {
        return Native.nodeGetAlignmentTarget(this, axis);
    }

    /**
     * This node's own alpha factor (stored with 16-bit precision).
     *
     * @return the factor in [0, 1]
     */
    public float getAlphaFactor() {
        return Native.nodeGetAlphaFactor(this);
    }

    /**
     * The Group this node is a child of, or, for the skeleton of a SkinnedMesh, that mesh.
     *
     * @return the parent, or null for a root
     */
    public Node getParent() {
        return Native.nodeGetParent(this);
    }

    /**
     * The scope bits, matched against cameras, lights and picking (default: all bits set).
     *
     * @return the scope
     */
    public int getScope() {
        return Native.nodeGetScope(this);
    }

    /**
     * Computes the matrix that maps points from this node's coordinates to those of
     * {@code target}, through their common ancestor.
     *
     * @param target the node whose coordinates the result maps into
     * @param transform receives the matrix when there is one
     * @return true when the two nodes share an ancestor (the matrix is set), false otherwise
     *         ({@code transform} is unchanged)
     * @throws NullPointerException if {@code target} or {@code transform} is null
     * @throws ArithmeticException if a transform that must be inverted on the way is singular
     */
    public boolean getTransformTo(Node target, Transform transform) {
        return Native.nodeGetTransformTo(this, target, Transform.matrixOf(transform));
    }

    /**
     * Whether this node can be picked; a node is pickable only when it and every ancestor up
     * to the picking root have this flag set.
     *
     * @return the picking flag (default true)
     */
    public boolean isPickingEnabled() {
        return Native.nodeIsPickingEnabled(this);
    }

    /**
     * Whether this node is drawn; a node is drawn only when it and every ancestor up to the
     * rendering root have this flag set.
     *
     * @return the rendering flag (default true)
     */
    public boolean isRenderingEnabled() {
        return Native.nodeIsRenderingEnabled(this);
    }

    /**
     * Sets how {@link #align} turns this node: its Z axis towards {@code zTarget} of
     * {@code zRef}, then its Y axis towards {@code yTarget} of {@code yRef}.
     *
     * @param zRef the reference of the Z axis, or null for the node passed to align
     * @param zTarget {@link #NONE}, {@link #ORIGIN}, {@link #X_AXIS}, {@link #Y_AXIS} or
     *        {@link #Z_AXIS}
     * @param yRef the reference of the Y axis, or null for the node passed to align
     * @param yTarget one of the same constants
     * @throws IllegalArgumentException if a target is not one of the constants, a reference
     *         is this node, or both axes name the same reference and target (other than NONE)
     */
    public void setAlignment(Node zRef, int zTarget, Node yRef, int yTarget) {
        Native.nodeSetAlignment(this, zRef, zTarget, yRef, yTarget);
    }

    /**
     * Sets the alpha factor; the effective factor is the product along the path to the root,
     * and multiplies the alpha of what this node draws.
     *
     * @param alphaFactor the factor in [0, 1]
     * @throws IllegalArgumentException if {@code alphaFactor} is outside [0, 1] or NaN
     */
    public void setAlphaFactor(float alphaFactor) {
        Native.nodeSetAlphaFactor(this, alphaFactor);
    }

    /**
     * Enables or disables picking of this node and its descendants.
     *
     * @param enable the picking flag
     */
    public void setPickingEnable(boolean enable) {
        Native.nodeSetPickingEnable(this, enable);
    }

    /**
     * Enables or disables drawing of this node and its descendants.
     *
     * @param enable the rendering flag
     */
    public void setRenderingEnable(boolean enable) {
        Native.nodeSetRenderingEnable(this, enable);
    }

    /**
     * Sets the scope bits: the node is drawn only by a camera, lit only by a light, and picked
     * only by a pick whose scope shares at least one bit with it.
     *
     * @param scope the scope bits (0 excludes the node from all three)
     */
    public void setScope(int scope) {
        Native.nodeSetScope(this, scope);
    }
}
