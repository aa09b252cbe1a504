package m3gtest;

import static org.junit.Assert.assertNotNull;

import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.FileInputStream;
import java.io.IOException;
import java.io.InputStream;

/** The project's test data (tests/data) and reading files whole, for every test class. */
final class TestFiles {

    private TestFiles() {
    }

    /** tests/data, found from the m3g.api property (tests/java/resources/api.txt). */
    static File dataRoot() {
        String api = System.getProperty("m3g.api");
        assertNotNull("m3g.api property", api);
        return new File(new File(api).getAbsoluteFile().getParentFile().getParentFile()
                            .getParentFile(), "data");
    }

    static byte[] read(File f) throws IOException {
        return readAll(new FileInputStream(f));
    }

    /** Everything in `in`, which is closed. */
    static byte[] readAll(InputStream in) throws IOException {
        try {
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            byte[] buf = new byte[8192];
            int n;
            while ((n = in.read(buf)) > 0) {
                out.write(buf, 0, n);
            }
            return out.toByteArray();
        } finally {
            in.close();
        }
    }
}
