package m3gtest;

import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;

import javax.microedition.m3g.AnimationController;
import org.junit.Test;

/** semantics.md section 3. */
public class AnimationControllerTest {

    @Test
    public void defaults() {
        AnimationController c = new AnimationController();
        assertEquals(0, c.getActiveIntervalStart());
        assertEquals(0, c.getActiveIntervalEnd());
        near("weight", 1, c.getWeight());
        near("speed", 1, c.getSpeed());
        assertEquals(0, c.getRefWorldTime());
        // t_seq(w) = 0 + 1 * (w - 0)
        near("position(0)", 0, c.getPosition(0));
        near("position(250)", 250, c.getPosition(250));
        near("position(-40)", -40, c.getPosition(-40));
    }

    @Test
    public void activeInterval() {
        final AnimationController c = new AnimationController();
        c.setActiveInterval(100, 200);
        assertEquals(100, c.getActiveIntervalStart());
        assertEquals(200, c.getActiveIntervalEnd());
        c.setActiveInterval(5, 5);
        assertEquals(5, c.getActiveIntervalStart());
        assertEquals(5, c.getActiveIntervalEnd());
        expect(IllegalArgumentException.class, () -> c.setActiveInterval(10, 5));
        assertEquals("unchanged after the refusal", 5, c.getActiveIntervalStart());
    }

    @Test
    public void weight() {
        final AnimationController c = new AnimationController();
        c.setWeight(0.25f);
        near("weight", 0.25, c.getWeight());
        c.setWeight(0);
        near("zero weight", 0, c.getWeight());
        expect(IllegalArgumentException.class, () -> c.setWeight(-0.001f));
        expect(IllegalArgumentException.class, () -> c.setWeight(-5));
        near("unchanged", 0, c.getWeight());
    }

    @Test
    public void setPosition() {
        AnimationController c = new AnimationController();
        c.setPosition(3.5f, 100);
        assertEquals(100, c.getRefWorldTime());
        near("position(100)", 3.5, c.getPosition(100));
        near("position(110)", 13.5, c.getPosition(110));
        near("speed unchanged", 1, c.getSpeed());
    }

    @Test
    public void setSpeedKeepsTheMappingContinuous() {
        // Section 3's example: s_ref = 0, w_ref = 1000, speed 2 -> t(1500) = 1000;
        // after setSpeed(0.5, 1500): t(1700) = 1100.
        AnimationController c = new AnimationController();
        c.setPosition(0, 1000);
        c.setSpeed(2, 1000);
        near("speed", 2, c.getSpeed());
        near("t(1500)", 1000, c.getPosition(1500));
        c.setSpeed(0.5f, 1500);
        assertEquals(1500, c.getRefWorldTime());
        near("t(1500) after", 1000, c.getPosition(1500));
        near("t(1700)", 1100, c.getPosition(1700));
    }

    @Test
    public void zeroAndNegativeSpeeds() {
        AnimationController c = new AnimationController();
        c.setSpeed(0, 10); // s_ref = t(10) = 10 with the old speed 1
        near("paused", 10, c.getPosition(500));
        c.setSpeed(-1, 20); // s_ref = 10
        near("backwards", 0, c.getPosition(30));
        near("speed", -1, c.getSpeed());
    }
}
