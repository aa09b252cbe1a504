package javax.microedition.m3g;

/** A Mesh whose base vertex buffer is blended with weighted morph targets. */
public class MorphingMesh extends Mesh {

    /**
     * Creates a morphing mesh of one submesh; all weights start at 0.
     *
     * @param base the base vertices
     * @param targets the morph targets, at least one
     * @param submesh the triangles
     * @param appearance the appearance, or null
     * @throws NullPointerException if {@code base}, {@code targets}, an element of it or
     *         {@code submesh} is null
     * @throws IllegalArgumentException if {@code targets} is empty
     */
    public MorphingMesh(VertexBuffer base, VertexBuffer[] targets, IndexBuffer submesh,
                        Appearance appearance) {
        super(Native.morphingMeshCreate(base, targets, new IndexBuffer[] {submesh},
                                        new Appearance[] {appearance}), true);
    }

    /**
     * Creates a morphing mesh of several submeshes; all weights start at 0.
     *
     * @param base the base vertices (also supplying every array the targets lack, and all
     *        scales and biases)
     * @param targets the morph targets, at least one; each has the same kinds of arrays
     *        with the same sizes
     * @param submeshes the triangles of each submesh, at least one
     * @param appearances the appearance of each submesh, or null for none
     * @throws NullPointerException if {@code base}, {@code targets}, {@code submeshes} or an
     *         element of the two arrays is null
     * @throws IllegalArgumentException if {@code targets} or {@code submeshes} is empty, or
     *         {@code appearances} is shorter than {@code submeshes}
     */
    public MorphingMesh(VertexBuffer base, VertexBuffer[] targets, IndexBuffer[] submeshes,
                        Appearance[] appearances) {
        super(Native.morphingMeshCreate(base, targets, submeshes, appearances), true);
    }

    MorphingMesh(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * One of the morph targets.
     *
     * @param index the target's index
     * @return the target's vertex buffer
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, getMorphTargetCount())
     */
    public VertexBuffer getMorphTarget(int index) {
        return Native.morphingMeshGetMorphTarget(this, index);
    }

    /**
     * The number of morph targets.
     *
     * @return the target count
     */
    public int getMorphTargetCount() {
        return Native.morphingMeshGetMorphTargetCount(this);
    }

    /**
     * Copies out the weight of each morph target.
     *
     * @param weights receives getMorphTargetCount() weights
     * @throws NullPointerException if {@code weights} is null
     * @throws IllegalArgumentException if {@code weights} is shorter than the target count
     */
    public void getWeights(float[] weights) {
        Native.morphingMeshGetWeights(this, weights);
    }

    /**
     * Sets the target weights: each vertex becomes {@code base + sum of w[i] * (target[i] -
     * base)}; weights may be any values and need not sum to 1.
     *
     * @param weights one weight per morph target (extra ones are ignored)
     * @throws NullPointerException if {@code weights} is null
     * @throws IllegalArgumentException if {@code weights} is shorter than the target count
     */
    public void setWeights(float[] weights) {
        Native.morphingMeshSetWeights(this, weights);
    }
}
