package javax.microedition.m3g;

import java.lang.ref.WeakReference;

/**
 * Releases the native reference of each peer once the peer has been collected.
 *
 * CLDC 1.1 has WeakReference but no ReferenceQueue (nor daemon threads), so
 * tracked peers are scanned for cleared references when the application
 * creates peers: once the number tracked has grown by half since the last
 * scan, so the cost per peer stays constant and at most about a third of the
 * tracked peers are dead ones waiting.
 *
 * Lock order: a native call (holding the Native lock) may create a peer, which
 * takes LOCK; so LOCK is never held while calling into Native.
 */
final class Reclaimer {

    private static final Object LOCK = new Object();
    private static WeakReference[] peers = new WeakReference[64];
    private static long[] handles = new long[64];
    private static long[] peerRefs = new long[64];
    private static int count;
    private static int countAtLastScan;

    private Reclaimer() {
    }

    /** Arranges for the peer's native reference to be released once it is collected. */
    static void track(Object3D peer, long handle, long peerRef) {
        synchronized (LOCK) {
            if (count == peers.length) {
                int n = count * 2;
                WeakReference[] p = new WeakReference[n];
                long[] h = new long[n];
                long[] r = new long[n];
                System.arraycopy(peers, 0, p, 0, count);
                System.arraycopy(handles, 0, h, 0, count);
                System.arraycopy(peerRefs, 0, r, 0, count);
                peers = p;
                handles = h;
                peerRefs = r;
            }
            peers[count] = new WeakReference(peer);
            handles[count] = handle;
            peerRefs[count] = peerRef;
            count++;
        }
    }

    /** Releases the peers already collected, when enough have been created since the last scan. */
    static void reclaim() {
        boolean due;
        synchronized (LOCK) {
            due = count >= 64 && count >= countAtLastScan + countAtLastScan / 2;
        }
        if (due) {
            scan();
        }
    }

    /** Releases every peer already collected. */
    static void scan() {
        long[] h;
        long[] r;
        int released = 0;
        synchronized (LOCK) {
            h = new long[count];
            r = new long[count];
            int kept = 0;
            for (int i = 0; i < count; i++) {
                if (peers[i].get() == null) {
                    h[released] = handles[i];
                    r[released] = peerRefs[i];
                    released++;
                } else {
                    peers[kept] = peers[i];
                    handles[kept] = handles[i];
                    peerRefs[kept] = peerRefs[i];
                    kept++;
                }
            }
            for (int i = kept; i < count; i++) {
                peers[i] = null;
            }
            count = kept;
            countAtLastScan = kept;
        }
        for (int i = 0; i < released; i++) {
            Native.releasePeer(h[i], r[i]);
        }
    }

    /** Number of tracked peers not yet released (for tests and diagnostics). */
    static int liveCount() {
        synchronized (LOCK) {
            return count;
        }
    }
}
