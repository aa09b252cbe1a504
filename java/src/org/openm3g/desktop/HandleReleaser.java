package org.openm3g.desktop;

/**
 * Releases the native reference that a collected Java peer held. Implemented
 * inside javax.microedition.m3g (the only code allowed to touch handles).
 */
public interface HandleReleaser {
    /**
     * @param handle native object the peer referenced
     * @param peerRef the peer's weak-reference token (0 when none)
     */
    void release(long handle, long peerRef);
}
