package m3gtest;

import static org.junit.Assert.assertEquals;

import java.lang.reflect.Constructor;
import java.lang.reflect.Field;
import java.lang.reflect.Member;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.TreeSet;
import org.junit.Test;

/**
 * The public and protected surface of the nine classes is exactly that of
 * /shared/spec/api.txt (copied below), less the members that need classes or
 * C calls that do not exist yet (NOT_YET).
 */
public class ApiSurfaceTest {

    /** The nine classes' entries of api.txt, verbatim. */
    private static final String[] API = {
        "public class AnimationController extends Object3D",
        "  public AnimationController()",
        "  public int getActiveIntervalEnd()",
        "  public int getActiveIntervalStart()",
        "  public float getPosition(int)",
        "  public int getRefWorldTime()",
        "  public float getSpeed()",
        "  public float getWeight()",
        "  public void setActiveInterval(int, int)",
        "  public void setPosition(float, int)",
        "  public void setSpeed(float, int)",
        "  public void setWeight(float)",
        "public class AnimationTrack extends Object3D",
        "  public static final int ALPHA = 256",
        "  public static final int AMBIENT_COLOR = 257",
        "  public AnimationTrack(KeyframeSequence, int)",
        "  public static final int COLOR = 258",
        "  public static final int CROP = 259",
        "  public static final int DENSITY = 260",
        "  public static final int DIFFUSE_COLOR = 261",
        "  public static final int EMISSIVE_COLOR = 262",
        "  public static final int FAR_DISTANCE = 263",
        "  public static final int FIELD_OF_VIEW = 264",
        "  public static final int INTENSITY = 265",
        "  public static final int MORPH_WEIGHTS = 266",
        "  public static final int NEAR_DISTANCE = 267",
        "  public static final int ORIENTATION = 268",
        "  public static final int PICKABILITY = 269",
        "  public static final int SCALE = 270",
        "  public static final int SHININESS = 271",
        "  public static final int SPECULAR_COLOR = 272",
        "  public static final int SPOT_ANGLE = 273",
        "  public static final int SPOT_EXPONENT = 274",
        "  public static final int TRANSLATION = 275",
        "  public static final int VISIBILITY = 276",
        "  public AnimationController getController()",
        "  public KeyframeSequence getKeyframeSequence()",
        "  public int getTargetProperty()",
        "  public void setController(AnimationController)",
        "public class Group extends Node",
        "  public Group()",
        "  public void addChild(Node)",
        "  public Node getChild(int)",
        "  public int getChildCount()",
        "  public boolean pick(int, float, float, Camera, RayIntersection)",
        "  public boolean pick(int, float, float, float, float, float, float, RayIntersection)",
        "  public void removeChild(Node)",
        "public class KeyframeSequence extends Object3D",
        "  public static final int CONSTANT = 192",
        "  public KeyframeSequence(int, int, int)",
        "  public static final int LINEAR = 176",
        "  public static final int LOOP = 193",
        "  public static final int SLERP = 177",
        "  public static final int SPLINE = 178",
        "  public static final int SQUAD = 179",
        "  public static final int STEP = 180",
        "  public int getComponentCount()",
        "  public int getDuration()",
        "  public int getInterpolationType()",
        "  public int getKeyframe(int, float[])",
        "  public int getKeyframeCount()",
        "  public int getRepeatMode()",
        "  public int getValidRangeFirst()",
        "  public int getValidRangeLast()",
        "  public void setDuration(int)",
        "  public void setKeyframe(int, int, float[])",
        "  public void setRepeatMode(int)",
        "  public void setValidRange(int, int)",
        "public abstract class Node extends Transformable",
        "  public static final int NONE = 144",
        "  public static final int ORIGIN = 145",
        "  public static final int X_AXIS = 146",
        "  public static final int Y_AXIS = 147",
        "  public static final int Z_AXIS = 148",
        "  public final void align(Node)",
        "  public Node getAlignmentReference(int)",
        "  public int getAlignmentTarget(int)",
        "  public float getAlphaFactor()",
        "  public Node getParent()",
        "  public int getScope()",
        "  public boolean getTransformTo(Node, Transform)",
        "  public boolean isPickingEnabled()",
        "  public boolean isRenderingEnabled()",
        "  public void setAlignment(Node, int, Node, int)",
        "  public void setAlphaFactor(float)",
        "  public void setPickingEnable(boolean)",
        "  public void setRenderingEnable(boolean)",
        "  public void setScope(int)",
        "public abstract class Object3D",
        "  public void addAnimationTrack(AnimationTrack)",
        "  public final int animate(int)",
        "  public final Object3D duplicate()",
        "  public Object3D find(int)",
        "  public AnimationTrack getAnimationTrack(int)",
        "  public int getAnimationTrackCount()",
        "  public int getReferences(Object3D[])",
        "  public int getUserID()",
        "  public Object getUserObject()",
        "  public void removeAnimationTrack(AnimationTrack)",
        "  public void setUserID(int)",
        "  public void setUserObject(Object)",
        "public class Transform",
        "  public Transform()",
        "  public Transform(Transform)",
        "  public void get(float[])",
        "  public void invert()",
        "  public void postMultiply(Transform)",
        "  public void postRotate(float, float, float, float)",
        "  public void postRotateQuat(float, float, float, float)",
        "  public void postScale(float, float, float)",
        "  public void postTranslate(float, float, float)",
        "  public void set(Transform)",
        "  public void set(float[])",
        "  public void setIdentity()",
        "  public void transform(VertexArray, float[], boolean)",
        "  public void transform(float[])",
        "  public void transpose()",
        "public abstract class Transformable extends Object3D",
        "  public void getCompositeTransform(Transform)",
        "  public void getOrientation(float[])",
        "  public void getScale(float[])",
        "  public void getTransform(Transform)",
        "  public void getTranslation(float[])",
        "  public void postRotate(float, float, float, float)",
        "  public void preRotate(float, float, float, float)",
        "  public void scale(float, float, float)",
        "  public void setOrientation(float, float, float, float)",
        "  public void setScale(float, float, float)",
        "  public void setTransform(Transform)",
        "  public void setTranslation(float, float, float)",
        "  public void translate(float, float, float)",
        "public class World extends Group",
        "  public World()",
        "  public Camera getActiveCamera()",
        "  public Background getBackground()",
        "  public void setActiveCamera(Camera)",
        "  public void setBackground(Background)"
    };

    /** Members that wait for other classes (Camera, Background, RayIntersection,
     * VertexArray) or for a C alignment API. */
    private static final List<String> NOT_YET = Arrays.asList(
        "  public boolean pick(int, float, float, Camera, RayIntersection)",
        "  public boolean pick(int, float, float, float, float, float, float, RayIntersection)",
        "  public final void align(Node)",
        "  public Node getAlignmentReference(int)",
        "  public int getAlignmentTarget(int)",
        "  public void setAlignment(Node, int, Node, int)",
        "  public void transform(VertexArray, float[], boolean)",
        "  public Camera getActiveCamera()",
        "  public Background getBackground()",
        "  public void setActiveCamera(Camera)",
        "  public void setBackground(Background)");

    private static String type(Class<?> c) {
        return c.isArray() ? type(c.getComponentType()) + "[]" : c.getSimpleName();
    }

    private static String params(Class<?>[] ps) {
        StringBuilder b = new StringBuilder("(");
        for (int i = 0; i < ps.length; i++) {
            b.append(i == 0 ? "" : ", ").append(type(ps[i]));
        }
        return b.append(')').toString();
    }

    private static boolean visible(Member m) {
        return (m.getModifiers() & (Modifier.PUBLIC | Modifier.PROTECTED)) != 0
               && !m.isSynthetic();
    }

    private static String mods(int m) {
        StringBuilder b = new StringBuilder(Modifier.isPublic(m) ? "public" : "protected");
        if (Modifier.isAbstract(m)) {
            b.append(" abstract");
        }
        if (Modifier.isStatic(m)) {
            b.append(" static");
        }
        if (Modifier.isFinal(m)) {
            b.append(" final");
        }
        return b.toString();
    }

    private static List<String> describe(Class<?> c) throws IllegalAccessException {
        List<String> out = new ArrayList<String>();
        int cm = c.getModifiers();
        String decl = (Modifier.isPublic(cm) ? "public " : "")
                      + (Modifier.isAbstract(cm) ? "abstract " : "")
                      + (Modifier.isFinal(cm) ? "final " : "") + "class " + c.getSimpleName();
        if (c.getSuperclass() != Object.class) {
            decl += " extends " + c.getSuperclass().getSimpleName();
        }
        out.add(decl);
        for (Field f : c.getDeclaredFields()) {
            if (visible(f)) {
                String s = "  " + mods(f.getModifiers()) + " " + type(f.getType()) + " "
                           + f.getName();
                if (Modifier.isStatic(f.getModifiers()) && f.getType() == int.class) {
                    s += " = " + f.getInt(null);
                }
                out.add(s);
            }
        }
        for (Constructor<?> k : c.getDeclaredConstructors()) {
            if (visible(k)) {
                out.add("  " + mods(k.getModifiers()) + " " + c.getSimpleName()
                        + params(k.getParameterTypes()));
            }
        }
        for (Method m : c.getDeclaredMethods()) {
            if (visible(m) && !m.isBridge()) {
                out.add("  " + mods(m.getModifiers()) + " " + type(m.getReturnType()) + " "
                        + m.getName() + params(m.getParameterTypes()));
            }
        }
        return out;
    }

    @Test
    public void surfaceMatchesTheSpec() throws Exception {
        TreeSet<String> expected = new TreeSet<String>();
        TreeSet<String> actual = new TreeSet<String>();
        String owner = null;
        for (String line : API) {
            if (!line.startsWith(" ")) {
                owner = line.replaceAll(".*class (\\w+).*", "$1");
                actual.addAll(prefix(owner, describe(
                    Class.forName("javax.microedition.m3g." + owner))));
            }
            if (!NOT_YET.contains(line)) {
                expected.add(owner + ":" + line);
            }
        }
        TreeSet<String> missing = new TreeSet<String>(expected);
        missing.removeAll(actual);
        TreeSet<String> extra = new TreeSet<String>(actual);
        extra.removeAll(expected);
        assertEquals("missing from the jar", new TreeSet<String>(), missing);
        assertEquals("not in the spec", new TreeSet<String>(), extra);
    }

    private static List<String> prefix(String owner, List<String> lines) {
        List<String> out = new ArrayList<String>();
        for (String l : lines) {
            out.add(owner + ":" + l);
        }
        return out;
    }

    @Test
    public void noOtherPublicClassesInThePackage() throws Exception {
        // Native and Platform are package-private helpers, invisible to applications.
        for (String name : new String[] {"Native", "Platform"}) {
            Class<?> c = Class.forName("javax.microedition.m3g." + name);
            assertEquals(name + " is package-private", 0, c.getModifiers() & Modifier.PUBLIC);
        }
    }
}
