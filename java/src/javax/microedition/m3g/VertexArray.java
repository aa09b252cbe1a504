package javax.microedition.m3g;

/**
 * Vertices of 2 to 4 integer components of 8 or 16 bits, given a role
 * (positions, normals, colors, texture coordinates) by a VertexBuffer.
 */
public class VertexArray extends Object3D {

    public VertexArray(int numVertices, int numComponents, int componentSize) {
        super(Native.vertexArrayCreate(numVertices, numComponents, componentSize), true);
    }

    VertexArray(long handle, boolean created) {
        super(handle, created);
    }

    public void get(int firstVertex, int numVertices, byte[] values) {
        Native.vertexArrayGetBytes(this, firstVertex, numVertices, values);
    }

    public void get(int firstVertex, int numVertices, short[] values) {
        Native.vertexArrayGetShorts(this, firstVertex, numVertices, values);
    }

    public int getComponentCount() {
        return Native.vertexArrayGetComponentCount(this);
    }

    public int getComponentType() {
        return Native.vertexArrayGetComponentType(this);
    }

    public int getVertexCount() {
        return Native.vertexArrayGetVertexCount(this);
    }

    public void set(int firstVertex, int numVertices, byte[] values) {
        Native.vertexArraySetBytes(this, firstVertex, numVertices, values);
    }

    public void set(int firstVertex, int numVertices, short[] values) {
        Native.vertexArraySetShorts(this, firstVertex, numVertices, values);
    }
}
