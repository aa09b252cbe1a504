package javax.microedition.m3g;

/** The vertex indices of a submesh; TriangleStripArray is the concrete class. */
public abstract class IndexBuffer extends Object3D {

    IndexBuffer(long handle, boolean created) {
        super(handle, created);
    }

    public abstract int getIndexCount();

    public abstract void getIndices(int[] indices);
}
