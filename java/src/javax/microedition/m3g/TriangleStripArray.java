package javax.microedition.m3g;

/** Triangle strips with implicit (consecutive) or explicit indices. */
public class TriangleStripArray extends IndexBuffer {

    public TriangleStripArray(int firstIndex, int[] stripLengths) {
        super(Native.triangleStripArrayCreateImplicit(firstIndex, stripLengths), true);
    }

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
