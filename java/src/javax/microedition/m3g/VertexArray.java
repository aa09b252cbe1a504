package javax.microedition.m3g;

/**
 * Vertices of 2 to 4 integer components of 8 or 16 bits, given a role
 * (positions, normals, colors, texture coordinates) by a VertexBuffer.
 */
public class VertexArray extends Object3D {

    /**
     * Creates an array of vertices with all components 0.
     *
     * @param numVertices the vertex count, 1 to 65535
     * @param numComponents components per vertex, 2 to 4
     * @param componentSize bytes per component: 1 (byte) or 2 (short)
     * @throws IllegalArgumentException if a value is out of its range
     */
    public VertexArray(int numVertices, int numComponents, int componentSize) {
        super(Native.vertexArrayCreate(numVertices, numComponents, componentSize), true);
    }

    VertexArray(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * Copies out the components of consecutive vertices of a 1-byte array.
     *
     * @param firstVertex the first vertex read
     * @param numVertices the number of vertices read
     * @param values receives numVertices * getComponentCount() values
     * @throws NullPointerException if {@code values} is null
     * @throws IllegalStateException if the components are not bytes
     * @throws IllegalArgumentException if {@code numVertices} is negative or {@code values} is
     *         too short
     * @throws IndexOutOfBoundsException if the range reaches outside [0, getVertexCount())
     */
    public void get(int firstVertex, int numVertices, byte[] values) {
        Native.vertexArrayGetBytes(this, firstVertex, numVertices, values);
    }

    /**
     * Copies out the components of consecutive vertices of a 2-byte array.
     *
     * @param firstVertex the first vertex read
     * @param numVertices the number of vertices read
     * @param values receives numVertices * getComponentCount() values
     * @throws NullPointerException if {@code values} is null
     * @throws IllegalStateException if the components are not shorts
     * @throws IllegalArgumentException if {@code numVertices} is negative or {@code values} is
     *         too short
     * @throws IndexOutOfBoundsException if the range reaches outside [0, getVertexCount())
     */
    public void get(int firstVertex, int numVertices, short[] values) {
        Native.vertexArrayGetShorts(this, firstVertex, numVertices, values);
    }

    /**
     * The number of components per vertex.
     *
     * @return 2, 3 or 4
     */
    public int getComponentCount() {
        return Native.vertexArrayGetComponentCount(this);
    }

    /**
     * The size of one component.
     *
     * @return 1 (byte) or 2 (short)
     */
    public int getComponentType() {
        return Native.vertexArrayGetComponentType(this);
    }

    /**
     * The number of vertices.
     *
     * @return the vertex count
     */
    public int getVertexCount() {
        return Native.vertexArrayGetVertexCount(this);
    }

    /**
     * Overwrites the components of consecutive vertices of a 1-byte array.
     *
     * @param firstVertex the first vertex written
     * @param numVertices the number of vertices written
     * @param values numVertices * getComponentCount() values, vertex after vertex
     * @throws NullPointerException if {@code values} is null
     * @throws IllegalStateException if the components are not bytes
     * @throws IllegalArgumentException if {@code numVertices} is negative or {@code values} is
     *         too short
     * @throws IndexOutOfBoundsException if the range reaches outside [0, getVertexCount())
     */
    public void set(int firstVertex, int numVertices, byte[] values) {
        Native.vertexArraySetBytes(this, firstVertex, numVertices, values);
    }

    /**
     * Overwrites the components of consecutive vertices of a 2-byte array.
     *
     * @param firstVertex the first vertex written
     * @param numVertices the number of vertices written
     * @param values numVertices * getComponentCount() values, vertex after vertex
     * @throws NullPointerException if {@code values} is null
     * @throws IllegalStateException if the components are not shorts
     * @throws IllegalArgumentException if {@code numVertices} is negative or {@code values} is
     *         too short
     * @throws IndexOutOfBoundsException if the range reaches outside [0, getVertexCount())
     */
    public void set(int firstVertex, int numVertices, short[] values) {
        Native.vertexArraySetShorts(this, firstVertex, numVertices, values);
    }
}
