package javax.microedition.m3g;

/**
 * The one hook between the public package and its host platform: native
 * library loading and reclamation of collected peers. On a desktop JVM both
 * come from org.openm3g.desktop; a CLDC port replaces only this file.
 */
final class Platform {

    private Platform() {
    }

    private static final org.openm3g.desktop.HandleReleaser RELEASER =
        new org.openm3g.desktop.HandleReleaser() {
            public void release(long handle, long peerRef) {
                Native.releasePeer(handle, peerRef);
            }
        };

    static void loadLibrary() {
        org.openm3g.desktop.NativeLoader.load();
    }

    /** Arranges for the peer's native reference to be released once it is collected. */
    static void track(Object3D peer, long handle, long peerRef) {
        org.openm3g.desktop.PeerReclaimer.track(peer, handle, peerRef, RELEASER);
    }

    /** Releases the peers already collected (called when the application creates one). */
    static void reclaim() {
        org.openm3g.desktop.PeerReclaimer.drain();
    }
}
