package javax.microedition.m3g;

/** A Mesh whose base vertex buffer is blended with weighted morph targets. */
public class MorphingMesh extends Mesh {

    public MorphingMesh(VertexBuffer base, VertexBuffer[] targets, IndexBuffer submesh,
                        Appearance appearance) {
        super(Native.morphingMeshCreate(base, targets, new IndexBuffer[] {submesh},
                                        new Appearance[] {appearance}), true);
    }

    public MorphingMesh(VertexBuffer base, VertexBuffer[] targets, IndexBuffer[] submeshes,
                        Appearance[] appearances) {
        super(Native.morphingMeshCreate(base, targets, submeshes, appearances), true);
    }

    MorphingMesh(long handle, boolean created) {
        super(handle, created);
    }

    public VertexBuffer getMorphTarget(int index) {
        return Native.morphingMeshGetMorphTarget(this, index);
    }

    public int getMorphTargetCount() {
        return Native.morphingMeshGetMorphTargetCount(this);
    }

    public void getWeights(float[] weights) {
        Native.morphingMeshGetWeights(this, weights);
    }

    public void setWeights(float[] weights) {
        Native.morphingMeshSetWeights(this, weights);
    }
}
