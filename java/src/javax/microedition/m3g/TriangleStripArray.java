package javax.microedition.m3g;

/** Triangle strips with implicit (consecutive) or explicit indices. */
public class TriangleStripArray extends IndexBuffer {

    /**
     * Creates strips of consecutive vertex indices starting at {@code firstIndex}.
     *
     * @param firstIndex the first vertex index
     * @param stripLengths the number of indices in each strip, each 3 or more
     * @throws NullPointerException if {@code stripLengths} is null
     * @throws IllegalArgumentException if {@code stripLengths} is empty or a length is below 3
     * @throws IndexOutOfBoundsException if {@code firstIndex} is negative or the last index is
     *         above 65535
     */
    public TriangleStripArray(int firstIndex, int[] stripLengths) {
        super(Native.triangleStripArrayCreateImplicit(firstIndex, stripLengths), true);
    }

    /**
     * Creates strips from an explicit list of vertex indices, taken in order: the first
     * {@code stripLengths[0]} make the first strip, and so on.
     *
     * @param indices the vertex indices, at least the sum of the strip lengths of them
     * @param stripLengths the number of indices in each strip, each 3 or more
     * @throws NullPointerException if an array is null
     * @throws IllegalArgumentException if {@code stripLengths} is empty, a length is below 3,
     *         or {@code indices} is too short
     * @throws IndexOutOfBoundsException if a used index is negative or above 65535
     */
    public TriangleStripArray(int[] indices, int[] stripLengths) {
        super(Native.triangleStripArrayCreateExplicit(indices, stripLengths), true);
    }

    TriangleStripArray(long handle, boolean created) {
        super(handle, created);
    }

    public int getIndexCount() {
        return Native.indexBufferGetIndexCount(this);
    }

    public void getIndices(int[] indices) {
        Native.indexBufferGetIndices(this, indices);
    }
}
