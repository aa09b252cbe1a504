package javax.microedition.m3g;

/** A node drawn as a VertexBuffer and submeshes (an IndexBuffer and an Appearance each). */
public class Mesh extends Node {

    /**
     * Creates a mesh of one submesh.
     *
     * @param vertices the vertices
     * @param submesh the triangles
     * @param appearance the appearance, or null (the mesh is not drawn until one is set)
     * @throws NullPointerException if {@code vertices} or {@code submesh} is null
     */
    public Mesh(VertexBuffer vertices, IndexBuffer submesh, Appearance appearance) {
        super(Native.meshCreate(vertices, new IndexBuffer[] {submesh},
                                new Appearance[] {appearance}), true);
    }

    /**
     * Creates a mesh of several submeshes sharing one vertex buffer.
     *
     * @param vertices the vertices
     * @param submeshes the triangles of each submesh, at least one
     * @param appearances the appearance of each submesh (an element may be null: that
     *        submesh is not drawn), or null for none at all
     * @throws NullPointerException if {@code vertices}, {@code submeshes} or an element of it
     *         is null
     * @throws IllegalArgumentException if {@code submeshes} is empty or {@code appearances} is
     *         shorter than it
     */
    public Mesh(VertexBuffer vertices, IndexBuffer[] submeshes, Appearance[] appearances) {
        super(Native.meshCreate(vertices, submeshes, appearances), true);
    }

    Mesh(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The appearance of one submesh.
     *
     * @param index the submesh's index
     * @return the appearance, or null
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, getSubmeshCount())
     */
    public Appearance getAppearance(int index) {
        return Native.meshGetAppearance(this, index);
    }

    /**
     * The triangles of one submesh.
     *
     * @param index the submesh's index
     * @return the index buffer
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, getSubmeshCount())
     */
    public IndexBuffer getIndexBuffer(int index) {
        return Native.meshGetIndexBuffer(this, index);
    }

    /**
     * The number of submeshes.
     *
     * @return the submesh count, 1 or more
     */
    public int getSubmeshCount() {
        return Native.meshGetSubmeshCount(this);
    }

    /**
     * The vertices all submeshes use.
     *
     * @return the vertex buffer
     */
    public VertexBuffer getVertexBuffer() {
        return Native.meshGetVertexBuffer(this);
    }

    /**
     * Replaces the appearance of one submesh.
     *
     * @param index the submesh's index
     * @param appearance the appearance, or null to stop drawing that submesh
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, getSubmeshCount())
     */
    public void setAppearance(int index, Appearance appearance) {
        Native.meshSetAppearance(this, index, appearance);
    }
}
