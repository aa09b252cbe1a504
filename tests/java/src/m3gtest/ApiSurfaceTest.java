package m3gtest;

import static org.junit.Assert.assertEquals;
import static org.junit.Assert.assertNotNull;

import java.io.BufferedReader;
import java.io.FileInputStream;
import java.io.IOException;
import java.io.InputStreamReader;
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
 * The public and protected surface of every class of the spec that the jar
 * carries is exactly that of api.txt (a copy of /shared/spec/api.txt in
 * tests/java/resources, passed as -Dm3g.api), less the members that wait for
 * classes of later issues (NOT_YET). Classes not carried yet must be listed in
 * NOT_YET_CLASSES, so a class can only appear complete.
 */
public class ApiSurfaceTest {

    /** Classes of later issues (none now: Graphics3D came with the renderer). */
    private static final List<String> NOT_YET_CLASSES = Arrays.<String>asList();

    /** api.txt's declarations, up to its "# disputed" part. */
    private static List<String> apiLines() throws IOException {
        String path = System.getProperty("m3g.api");
        assertNotNull("-Dm3g.api=<path of api.txt> is set", path);
        List<String> out = new ArrayList<String>();
        BufferedReader r = new BufferedReader(new InputStreamReader(new FileInputStream(path), "UTF-8"));
        try {
            for (String line; (line = r.readLine()) != null;) {
                if (line.startsWith("# disputed")) {
                    break;
                }
                if (!line.trim().isEmpty() && !line.startsWith("#")) {
                    out.add(line);
                }
            }
        } finally {
            r.close();
        }
        return out;
    }

    /** Members of carried classes that wait for a later issue (none now). */
    private static final List<String> NOT_YET = Arrays.<String>asList();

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

    /** " throws A, B" as api.txt writes it, or "". */
    private static String throwsClause(Class<?>[] exceptions) {
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < exceptions.length; i++) {
            b.append(i == 0 ? " throws " : ", ").append(type(exceptions[i]));
        }
        return b.toString();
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
                        + m.getName() + params(m.getParameterTypes())
                        + throwsClause(m.getExceptionTypes()));
            }
        }
        return out;
    }

    @Test
    public void surfaceMatchesTheSpec() throws Exception {
        TreeSet<String> expected = new TreeSet<String>();
        TreeSet<String> actual = new TreeSet<String>();
        TreeSet<String> absent = new TreeSet<String>();
        String owner = null;
        boolean carried = false;
        int classes = 0;
        for (String line : apiLines()) {
            if (!line.startsWith(" ")) {
                owner = line.replaceAll(".*class (\\w+).*", "$1");
                classes++;
                Class<?> c;
                try {
                    c = Class.forName("javax.microedition.m3g." + owner);
                } catch (ClassNotFoundException e) {
                    c = null;
                }
                carried = c != null;
                if (!carried && !NOT_YET_CLASSES.contains(owner)) {
                    absent.add(owner);
                }
                if (carried) {
                    actual.addAll(prefix(owner, describe(c)));
                }
            }
            if (carried && !NOT_YET.contains(line)) {
                expected.add(owner + ":" + line);
            }
        }
        assertEquals("classes in api.txt", 30, classes);
        assertEquals("classes of the spec missing from the jar", new TreeSet<String>(), absent);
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
