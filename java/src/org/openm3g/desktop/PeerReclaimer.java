package org.openm3g.desktop;

import java.lang.ref.PhantomReference;
import java.lang.ref.Reference;
import java.lang.ref.ReferenceQueue;

/**
 * Releases native handles once their Java peers have been collected.
 *
 * Each peer gets a PhantomReference carrying its handle; the queue is drained
 * by a daemon thread and, opportunistically, whenever the application creates
 * a new peer (so a busy allocation loop cannot outrun the daemon).
 * Desktop-only: java.lang.ref is not part of CLDC 1.1.
 */
public final class PeerReclaimer {

    private static final ReferenceQueue<Object> QUEUE = new ReferenceQueue<Object>();
    /* Strongly held list of live records; a PhantomReference that is itself
     * unreachable would never be enqueued. Guarded by LOCK. */
    private static final Object LOCK = new Object();
    private static Record head;
    private static int liveCount;
    private static Thread daemon;

    private PeerReclaimer() {
    }

    private static final class Record extends PhantomReference<Object> {
        final long handle;
        final long peerRef;
        final HandleReleaser releaser;
        Record prev, next;

        Record(Object peer, long handle, long peerRef, HandleReleaser releaser) {
            super(peer, QUEUE);
            this.handle = handle;
            this.peerRef = peerRef;
            this.releaser = releaser;
        }
    }

    /** Arranges for {@code releaser.release(handle, peerRef)} after {@code peer} is collected. */
    public static void track(Object peer, long handle, long peerRef, HandleReleaser releaser) {
        if (peer == null || releaser == null) {
            throw new NullPointerException();
        }
        Record r = new Record(peer, handle, peerRef, releaser);
        synchronized (LOCK) {
            r.next = head;
            if (head != null) {
                head.prev = r;
            }
            head = r;
            liveCount++;
            if (daemon == null) {
                startDaemon();
            }
        }
    }

    /** Releases every peer already known to be collected; never blocks on the GC. */
    public static void drain() {
        Reference<?> r;
        while ((r = QUEUE.poll()) != null) {
            release((Record) r);
        }
    }

    /** Number of tracked peers not yet released (for tests and diagnostics). */
    public static int liveCount() {
        synchronized (LOCK) {
            return liveCount;
        }
    }

    private static void release(Record r) {
        synchronized (LOCK) {
            if (r.prev == null && r.next == null && head != r) {
                return; // already released by the other drainer
            }
            if (r.prev != null) {
                r.prev.next = r.next;
            } else {
                head = r.next;
            }
            if (r.next != null) {
                r.next.prev = r.prev;
            }
            r.prev = r.next = null;
            liveCount--;
        }
        // Outside LOCK: release() takes the native-call lock, and a native
        // call holding that lock may be creating a peer (which takes LOCK).
        r.releaser.release(r.handle, r.peerRef);
    }

    private static void startDaemon() {
        Thread t = new Thread(new Runnable() {
            public void run() {
                for (;;) {
                    try {
                        release((Record) QUEUE.remove());
                    } catch (InterruptedException e) {
                        // keep reclaiming; the thread is a daemon and dies with the VM
                    } catch (Throwable e) {
                        // a failed release must not stop reclamation of the others
                    }
                }
            }
        }, "m3g-peer-reclaimer");
        t.setDaemon(true);
        t.start();
        daemon = t;
    }
}
