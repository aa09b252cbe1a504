package javax.microedition.m3g;

/** A Mesh whose vertices follow the bones of a skeleton Group, its only child. */
public class SkinnedMesh extends Mesh {

    public SkinnedMesh(VertexBuffer vertices, IndexBuffer submesh, Appearance appearance,
                       Group skeleton) {
        super(Native.skinnedMeshCreate(vertices, new IndexBuffer[] {submesh},
                                       new Appearance[] {appearance}, skeleton), true);
    }

    public SkinnedMesh(VertexBuffer vertices, IndexBuffer[] submeshes, Appearance[] appearances,
                       Group skeleton) {
        super(Native.skinnedMeshCreate(vertices, submeshes, appearances, skeleton), true);
    }

    SkinnedMesh(long handle, boolean created) {
        super(handle, created);
    }

    public void addTransform(Node bone, int weight, int firstVertex, int numVertices) {
        Native.skinnedMeshAddTransform(this, bone, weight, firstVertex, numVertices);
    }

    public void getBoneTransform(Node bone, Transform transform) {
        Native.skinnedMeshGetBoneTransform(this, bone, Transform.matrixOf(transform));
    }

    public int getBoneVertices(Node bone, int[] indices, float[] weights) {
        return Native.skinnedMeshGetBoneVertices(this, bone, indices, weights);
    }

    public Group getSkeleton() {
        return Native.skinnedMeshGetSkeleton(this);
    }
}
