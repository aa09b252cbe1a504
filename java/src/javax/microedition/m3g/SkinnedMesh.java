package javax.microedition.m3g;

/** A Mesh whose vertices follow the bones of a skeleton Group, its only child. */
public class SkinnedMesh extends Mesh {

    /**
     * Creates a skinned mesh of one submesh; the skeleton becomes the mesh's only child.
     *
     * @param vertices the vertices in their rest pose
     * @param submesh the triangles
     * @param appearance the appearance, or null
     * @param skeleton the group of bones the vertices follow
     * @throws NullPointerException if {@code vertices}, {@code submesh} or {@code skeleton} is
     *         null
     * @throws IllegalArgumentException if {@code skeleton} already has a parent or is a World
     */
    public SkinnedMesh(VertexBuffer vertices, IndexBuffer submesh, Appearance appearance,
                       Group skeleton) {
        super(Native.skinnedMeshCreate(vertices, new IndexBuffer[] {submesh},
                                       new Appearance[] {appearance}, skeleton), true);
    }

    /**
     * Creates a skinned mesh of several submeshes; the skeleton becomes the mesh's only child.
     *
     * @param vertices the vertices in their rest pose
     * @param submeshes the triangles of each submesh, at least one
     * @param appearances the appearance of each submesh, or null for none
     * @param skeleton the group of bones (nodes) the vertices follow
     * @throws NullPointerException if {@code vertices}, {@code submeshes}, an element of it or
     *         {@code skeleton} is null
     * @throws IllegalArgumentException if {@code skeleton} already has a parent or is a World,
     *         {@code submeshes} is empty, or {@code appearances} is shorter than it
     */
    public SkinnedMesh(VertexBuffer vertices, IndexBuffer[] submeshes, Appearance[] appearances,
                       Group skeleton) {
        super(Native.skinnedMeshCreate(vertices, submeshes, appearances, skeleton), true);
    }

    SkinnedMesh(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * Makes a range of vertices follow a bone. The bone's rest pose is taken the first time it
     * is added; a vertex's position is the blend of its bones' transforms by their weights
     * divided by the weights' sum, and adding a bone again adds to its weight.
     *
     * @param bone a node in the skeleton
     * @param weight the bone's weight for these vertices, above 0
     * @param firstVertex the first vertex of the range
     * @param numVertices the number of vertices, above 0
     * @throws NullPointerException if {@code bone} is null
     * @throws IllegalArgumentException if {@code bone} is not in this mesh's skeleton, or
     *         {@code weight} or {@code numVertices} is not above 0
     * @throws IndexOutOfBoundsException if {@code firstVertex} is negative or the range ends
     *         past vertex 65535
     */
    public void addTransform(Node bone, int weight, int firstVertex, int numVertices) {
        Native.skinnedMeshAddTransform(this, bone, weight, firstVertex, numVertices);
    }

    /**
     * Reads a bone's rest pose: the transform from this mesh's coordinates to the bone's,
     * taken when the bone was first added (unchanged when it never was).
     *
     * @param bone a node in the skeleton
     * @param transform receives the rest transform
     * @throws NullPointerException if {@code bone} or {@code transform} is null
     * @throws IllegalArgumentException if {@code bone} is not in this mesh's skeleton
     */
    public void getBoneTransform(Node bone, Transform transform) {
        Native.skinnedMeshGetBoneTransform(this, bone, Transform.matrixOf(transform));
    }

    /**
     * Lists the vertices a bone moves, with its normalized weight on each.
     *
     * @param bone a node in the skeleton
     * @param indices receives the vertex indices, or null to count only
     * @param weights receives the weights (in [0, 1]), or null to count only
     * @return the number of vertices the bone moves
     * @throws NullPointerException if {@code bone} is null
     * @throws IllegalArgumentException if {@code bone} is not in this mesh's skeleton, or both
     *         arrays are given and one is shorter than the count
     */
    public int getBoneVertices(Node bone, int[] indices, float[] weights) {
        return Native.skinnedMeshGetBoneVertices(this, bone, indices, weights);
    }

    /**
     * The skeleton group, whose parent is this mesh.
     *
     * @return the skeleton
     */
    public Group getSkeleton() {
        return Native.skinnedMeshGetSkeleton(this);
    }
}
