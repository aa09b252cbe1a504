package javax.microedition.m3g;

/** The vertex indices of a submesh; TriangleStripArray is the concrete class. */
public abstract class IndexBuffer extends Object3D {

    IndexBuffer(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The number of vertex indices the triangles use (three per triangle, strips expanded).
     *
     * @return the index count
     */
    public abstract int getIndexCount();

    /**
     * Copies out the vertex indices, three per triangle in drawing order.
     *
     * @param indices receives getIndexCount() indices
     * @throws NullPointerException if {@code indices} is null
     * @throws IllegalArgumentException if {@code indices} is shorter than getIndexCount()
     */
    public abstract void getIndices(int[] indices);
}
