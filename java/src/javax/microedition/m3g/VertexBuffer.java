package javax.microedition.m3g;

/** The vertex arrays of a mesh in their roles, with scale, bias and a default color. */
public class VertexBuffer extends Object3D {

    public VertexBuffer() {
        super(Native.vertexBufferCreate(), true);
    }

    VertexBuffer(long handle, boolean created) {
        super(handle, created);
    }

    public VertexArray getColors() {
        return Native.vertexBufferGetColors(this);
    }

    public int getDefaultColor() {
        return Native.vertexBufferGetDefaultColor(this);
    }

    public VertexArray getNormals() {
        return Native.vertexBufferGetNormals(this);
    }

    public VertexArray getPositions(float[] scaleBias) {
        return Native.vertexBufferGetPositions(this, scaleBias);
    }

    public VertexArray getTexCoords(int index, float[] scaleBias) {
        return Native.vertexBufferGetTexCoords(this, index, scaleBias);
    }

    public int getVertexCount() {
        return Native.vertexBufferGetVertexCount(this);
    }

    public void setColors(VertexArray colors) {
        Native.vertexBufferSetColors(this, colors);
    }

    public void setDefaultColor(int argb) {
        Native.vertexBufferSetDefaultColor(this, argb);
    }

    public void setNormals(VertexArray normals) {
        Native.vertexBufferSetNormals(this, normals);
    }

    public void setPositions(VertexArray positions, float scale, float[] bias) {
        Native.vertexBufferSetPositions(this, positions, scale, bias);
    }

    public void setTexCoords(int index, VertexArray texCoords, float scale, float[] bias) {
        Native.vertexBufferSetTexCoords(this, index, texCoords, scale, bias);
    }
}
