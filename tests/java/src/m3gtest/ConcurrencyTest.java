package m3gtest;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import javax.microedition.m3g.AnimationController;
import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Node;
import javax.microedition.m3g.Object3D;
import javax.microedition.m3g.Transform;
import javax.microedition.m3g.World;
import org.junit.Test;

/**
 * Several threads animating and mutating shared and private scene graphs at
 * once: nothing may crash or corrupt state (every JNI entry takes one lock).
 */
public class ConcurrencyTest {

    private static final int THREADS = 6;
    private static final long RUN_MS = 3000;

    private static AnimationTrack ramp(AnimationController c) {
        KeyframeSequence ks = new KeyframeSequence(3, 3, KeyframeSequence.SPLINE);
        ks.setKeyframe(0, 0, new float[] {0, 0, 0});
        ks.setKeyframe(1, 50, new float[] {5, 1, 0});
        ks.setKeyframe(2, 100, new float[] {0, 2, 0});
        ks.setDuration(100);
        ks.setRepeatMode(KeyframeSequence.LOOP);
        AnimationTrack t = new AnimationTrack(ks, AnimationTrack.TRANSLATION);
        t.setController(c);
        return t;
    }

    @Test
    public void concurrentAnimationAndMutation() throws Exception {
        final World shared = new World();
        final AnimationController sharedController = new AnimationController();
        final AnimationTrack sharedTrack = ramp(sharedController);
        final List<Throwable> failures = Collections.synchronizedList(new ArrayList<Throwable>());
        final long end = System.currentTimeMillis() + RUN_MS;
        final int[] iterations = new int[THREADS];

        Thread[] threads = new Thread[THREADS];
        for (int n = 0; n < THREADS; n++) {
            final int id = n;
            threads[n] = new Thread(new Runnable() {
                public void run() {
                    try {
                        Group mine = new Group();
                        Group leaf = new Group();
                        mine.addChild(leaf);
                        leaf.addAnimationTrack(ramp(new AnimationController()));
                        leaf.addAnimationTrack(sharedTrack);
                        int i = 0;
                        while (System.currentTimeMillis() < end) {
                            i++;
                            // Private graph: animate and check a value.
                            mine.animate(i);
                            float[] t = new float[3];
                            leaf.getTranslation(t);
                            if (Float.isNaN(t[0]) || Float.isNaN(t[1])) {
                                throw new AssertionError("NaN translation");
                            }
                            // Shared graph: attach, animate, detach.
                            shared.addChild(mine);
                            shared.animate(i * 7);
                            if (mine.getParent() != shared) {
                                throw new AssertionError("parent lost");
                            }
                            int count = shared.getChildCount();
                            if (count > 0) {
                                try {
                                    Node c = shared.getChild(count - 1);
                                    c.getUserID();
                                } catch (IndexOutOfBoundsException raced) {
                                    // another thread removed it in between: fine
                                }
                            }
                            shared.removeChild(mine);
                            sharedController.setWeight((i % 10) / 10f);
                            sharedController.setSpeed(1 + id, i);
                            // Churn of short-lived peers for the reclaimer.
                            Object3D tmp = mine.duplicate();
                            tmp.setUserObject(new int[] {i});
                            new KeyframeSequence(4, 4, KeyframeSequence.SQUAD);
                            if ((i & 1023) == 0) {
                                System.gc();
                            }
                        }
                        iterations[id] = i;
                    } catch (Throwable t) {
                        failures.add(t);
                    }
                }
            }, "m3g-test-" + n);
            threads[n].start();
        }
        for (Thread t : threads) {
            t.join(RUN_MS + 60000);
            assertTrue("thread finished", !t.isAlive());
        }
        if (!failures.isEmpty()) {
            AssertionError e = new AssertionError(failures.size() + " thread(s) failed: "
                                                  + failures.get(0));
            e.initCause(failures.get(0));
            throw e;
        }
        assertEquals("every private group was detached again", 0, shared.getChildCount());
        for (int i = 0; i < THREADS; i++) {
            assertTrue("thread " + i + " made progress", iterations[i] > 10);
        }
        assertEquals("sequence and controller", 2, sharedTrack.getReferences(null));
    }

    /**
     * Transform natives take no lock (a Transform is a plain value): they run
     * while another thread holds the one Native lock. Before, this call
     * waited for the lock and the check below timed out.
     */
    @Test
    public void transformMathRunsWhileTheNativeLockIsHeld() throws Exception {
        final Class<?> nativeClass = Class.forName("javax.microedition.m3g.Native");
        final CountDownLatch held = new CountDownLatch(1);
        final CountDownLatch done = new CountDownLatch(1);
        Thread holder = new Thread(() -> {
            synchronized (nativeClass) {
                held.countDown();
                try {
                    done.await(10, TimeUnit.SECONDS);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        });
        holder.start();
        try {
            assertTrue(held.await(10, TimeUnit.SECONDS));
            final float[] v = {1, 0, 0, 1};
            Thread worker = new Thread(() -> {
                Transform t = new Transform();
                t.postTranslate(2, 3, 4);
                t.postScale(2, 2, 2);
                t.transform(v); // (2 * 1 + 2, 3, 4, 1)
                done.countDown();
            });
            worker.start();
            assertTrue("Transform waited for the Native lock", done.await(5, TimeUnit.SECONDS));
            worker.join();
            assertEquals(4f, v[0], 0f);
            assertEquals(3f, v[1], 0f);
            assertEquals(4f, v[2], 0f);
            assertEquals(1f, v[3], 0f);
        } finally {
            done.countDown();
            holder.join();
        }
    }
}
