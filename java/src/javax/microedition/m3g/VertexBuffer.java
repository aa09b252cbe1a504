package javax.microedition.m3g;

/** The vertex arrays of a mesh in their roles, with scale, bias and a default color. */
public class VertexBuffer extends Object3D {

    /** Creates a buffer with no arrays, vertex count 0 and default color 0xFFFFFFFF. */
    public VertexBuffer() {
        super(Native.vertexBufferCreate(), true);
    }

    VertexBuffer(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The per-vertex colors.
     *
     * @return the color array, or null (the default color is used)
     */
    public VertexArray getColors() {
        return Native.vertexBufferGetColors(this);
    }

    /**
     * The color of every vertex when there is no color array.
     *
     * @return the color as 0xAARRGGBB
     */
    public int getDefaultColor() {
        return Native.vertexBufferGetDefaultColor(this);
    }

    /**
     * The per-vertex normals.
     *
     * @return the normal array, or null
     */
    public VertexArray getNormals() {
        return Native.vertexBufferGetNormals(this);
    }

    /**
     * The positions, and optionally their scale and bias.
     *
     * @param scaleBias receives scale, bias x, bias y, bias z when positions are set, or null
     * @return the position array, or null
     * @throws IllegalArgumentException if positions are set and {@code scaleBias} is not null
     *         and shorter than 4
     */
    public VertexArray getPositions(float[] scaleBias) {
        return Native.vertexBufferGetPositions(this, scaleBias);
    }

    /**
     * The texture coordinates of one texture unit, and optionally their scale and bias.
     *
     * @param index the texture unit, in [0, numTextureUnits)
     * @param scaleBias receives the scale then one bias per component when the unit has
     *        coordinates, or null
     * @return the coordinate array, or null
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, numTextureUnits)
     * @throws IllegalArgumentException if {@code scaleBias} is not null and shorter than the
     *         array's component count plus 1
     */
    public VertexArray getTexCoords(int index, float[] scaleBias) {
        return Native.vertexBufferGetTexCoords(this, index, scaleBias);
    }

    /**
     * The vertex count shared by the arrays set.
     *
     * @return the vertex count, 0 when no array is set
     */
    public int getVertexCount() {
        return Native.vertexBufferGetVertexCount(this);
    }

    /**
     * Sets the per-vertex colors, RGB or RGBA bytes (0 to 255, read as unsigned).
     *
     * @param colors an array of 3 or 4 byte components, or null to use the default color
     * @throws IllegalArgumentException if {@code colors} does not have 3 or 4 byte components,
     *         or its vertex count differs from the other arrays'
     */
    public void setColors(VertexArray colors) {
        Native.vertexBufferSetColors(this, colors);
    }

    /**
     * Sets the color used for every vertex when there is no color array.
     *
     * @param argb the color as 0xAARRGGBB
     */
    public void setDefaultColor(int argb) {
        Native.vertexBufferSetDefaultColor(this, argb);
    }

    /**
     * Sets the per-vertex normals (normalized when used, so their scale does not matter).
     *
     * @param normals an array of 3 components, or null for none
     * @throws IllegalArgumentException if {@code normals} does not have 3 components, or its
     *         vertex count differs from the other arrays'
     */
    public void setNormals(VertexArray normals) {
        Native.vertexBufferSetNormals(this, normals);
    }

    /**
     * Sets the positions; each vertex's position is {@code scale * v + bias}.
     *
     * @param positions an array of 3 components, or null for none
     * @param scale the scale applied to every component
     * @param bias the bias x, y, z, or null for (0, 0, 0)
     * @throws IllegalArgumentException if {@code positions} does not have 3 components, its
     *         vertex count differs from the other arrays', or {@code bias} is shorter than 3
     */
    public void setPositions(VertexArray positions, float scale, float[] bias) {
        Native.vertexBufferSetPositions(this, positions, scale, bias);
    }

    /**
     * Sets the texture coordinates of one texture unit; each is {@code scale * v + bias}.
     *
     * @param index the texture unit, in [0, numTextureUnits)
     * @param texCoords an array of 2 or 3 components, or null for none
     * @param scale the scale applied to every component
     * @param bias one bias per component, or null for zeros
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, numTextureUnits)
     * @throws IllegalArgumentException if {@code texCoords} does not have 2 or 3 components,
     *         its vertex count differs from the other arrays', or {@code bias} is too short
     */
    public void setTexCoords(int index, VertexArray texCoords, float scale, float[] bias) {
        Native.vertexBufferSetTexCoords(this, index, texCoords, scale, bias);
    }
}
