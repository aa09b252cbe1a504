package javax.microedition.m3g;

/** A node drawn as a VertexBuffer and submeshes (an IndexBuffer and an Appearance each). */
public class Mesh extends Node {

    public Mesh(VertexBuffer vertices, IndexBuffer submesh, Appearance appearance) {
        super(Native.meshCreate(vertices, new IndexBuffer[] {submesh},
                                new Appearance[] {appearance}), true);
    }

    public Mesh(VertexBuffer vertices, IndexBuffer[] submeshes, Appearance[] appearances) {
        super(Native.meshCreate(vertices, submeshes, appearances), true);
    }

    Mesh(long handle, boolean created) {
        super(handle, created);
    }

    public Appearance getAppearance(int index) {
        return Native.meshGetAppearance(this, index);
    }

    public IndexBuffer getIndexBuffer(int index) {
        return Native.meshGetIndexBuffer(this, index);
    }

    public int getSubmeshCount() {
        return Native.meshGetSubmeshCount(this);
    }

    public VertexBuffer getVertexBuffer() {
        return Native.meshGetVertexBuffer(this);
    }

    public void setAppearance(int index, Appearance appearance) {
        Native.meshSetAppearance(this, index, appearance);
    }
}
