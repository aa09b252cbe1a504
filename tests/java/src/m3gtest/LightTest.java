package m3gtest;

import static m3gtest.CameraTest.animateTo;
import static m3gtest.Check.expect;
import static m3gtest.Check.near;
import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertSame;

import javax.microedition.m3g.AnimationTrack;
import javax.microedition.m3g.Group;
import javax.microedition.m3g.KeyframeSequence;
import javax.microedition.m3g.Light;
import org.junit.Test;

/** Light (include/m3g/light.h; semantics.md 2.2). */
public class LightTest {

    @Test
    public void constantsAndDefaults() {
        assertEquals(128, Light.AMBIENT);
        assertEquals(129, Light.DIRECTIONAL);
        assertEquals(130, Light.OMNI);
        assertEquals(131, Light.SPOT);
        Light l = new Light();
        assertEquals(Light.DIRECTIONAL, l.getMode());
        assertEquals(0x00FFFFFF, l.getColor());
        near("intensity", 1, l.getIntensity());
        near("constant", 1, l.getConstantAttenuation());
        near("linear", 0, l.getLinearAttenuation());
        near("quadratic", 0, l.getQuadraticAttenuation());
        near("spot angle", 45, l.getSpotAngle());
        near("spot exponent", 0, l.getSpotExponent());
    }

    @Test
    public void settersAndExceptions() {
        final Light l = new Light();
        l.setMode(Light.SPOT);
        assertEquals(Light.SPOT, l.getMode());
        expect(IllegalArgumentException.class, () -> l.setMode(127));
        expect(IllegalArgumentException.class, () -> l.setMode(132));
        assertEquals(Light.SPOT, l.getMode());
        l.setColor(0xFF123456);
        assertEquals(0x00123456, l.getColor());
        l.setIntensity(-2.5f);
        near("intensity", -2.5, l.getIntensity());
        l.setAttenuation(0.5f, 0.25f, 2);
        near("constant", 0.5, l.getConstantAttenuation());
        near("linear", 0.25, l.getLinearAttenuation());
        near("quadratic", 2, l.getQuadraticAttenuation());
        expect(IllegalArgumentException.class, () -> l.setAttenuation(0, 0, 0));
        expect(IllegalArgumentException.class, () -> l.setAttenuation(-1, 1, 1));
        expect(IllegalArgumentException.class, () -> l.setAttenuation(1, -1, 1));
        expect(IllegalArgumentException.class, () -> l.setAttenuation(1, 1, -1));
        near("unchanged", 0.5, l.getConstantAttenuation());
        l.setSpotAngle(90);
        near("angle", 90, l.getSpotAngle());
        expect(IllegalArgumentException.class, () -> l.setSpotAngle(-0.5f));
        expect(IllegalArgumentException.class, () -> l.setSpotAngle(90.5f));
        l.setSpotExponent(128);
        near("exponent", 128, l.getSpotExponent());
        expect(IllegalArgumentException.class, () -> l.setSpotExponent(-1));
        expect(IllegalArgumentException.class, () -> l.setSpotExponent(129));
        near("exponent unchanged", 128, l.getSpotExponent());
    }

    @Test
    public void animatedValues() {
        Light l = new Light();
        // 0.5 * 255 = 127.5 -> 128; -1 -> 0; 2 -> 255
        assertEquals(Integer.MAX_VALUE, animateTo(l, AnimationTrack.COLOR, 0.5f, -1, 2));
        assertEquals(0x008000FF, l.getColor());
        animateTo(l, AnimationTrack.INTENSITY, -3.5f); // not clamped
        near("intensity", -3.5, l.getIntensity());
        animateTo(l, AnimationTrack.SPOT_ANGLE, 120);
        near("angle clamped", 90, l.getSpotAngle());
        animateTo(l, AnimationTrack.SPOT_ANGLE, -10);
        near("angle clamped", 0, l.getSpotAngle());
        animateTo(l, AnimationTrack.SPOT_EXPONENT, 300);
        near("exponent clamped", 128, l.getSpotExponent());
        animateTo(l, AnimationTrack.SPOT_EXPONENT, -1);
        near("exponent clamped", 0, l.getSpotExponent());
    }

    @Test
    public void animatedThroughAGroup() {
        Group g = new Group();
        Light l = new Light();
        g.addChild(l);
        KeyframeSequence s = new KeyframeSequence(1, 1, KeyframeSequence.STEP);
        s.setKeyframe(0, 0, new float[] {60});
        AnimationTrack t = new AnimationTrack(s, AnimationTrack.SPOT_ANGLE);
        t.setController(new javax.microedition.m3g.AnimationController());
        l.addAnimationTrack(t);
        g.animate(0);
        near("angle", 60, l.getSpotAngle());
    }

    @Test
    public void incompatibleProperty() {
        final Light l = new Light();
        final KeyframeSequence one = new KeyframeSequence(1, 1, KeyframeSequence.STEP);
        expect(IllegalArgumentException.class,
               () -> l.addAnimationTrack(new AnimationTrack(one, AnimationTrack.FIELD_OF_VIEW)));
    }

    @Test
    public void duplicateAndIdentity() {
        Light l = new Light();
        l.setMode(Light.OMNI);
        l.setColor(0x102030);
        l.setAttenuation(1, 2, 3);
        Light d = (Light) l.duplicate();
        assertEquals(Light.OMNI, d.getMode());
        assertEquals(0x102030, d.getColor());
        near("quadratic", 3, d.getQuadraticAttenuation());
        Group g = new Group();
        g.addChild(l);
        assertSame(l, g.getChild(0));
        l.setUserID(5);
        assertSame(l, g.find(5));
    }
}
