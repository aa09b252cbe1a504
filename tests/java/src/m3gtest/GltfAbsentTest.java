package m3gtest;

import static org.junit.Assert.assertTrue;
import static org.junit.Assert.fail;

import java.io.IOException;
import javax.microedition.m3g.Loader;
import org.junit.Test;

/**
 * A library built without the glTF importer (-DM3G_WITH_GLTF=OFF; registered only in
 * such a build): a glTF name or GLB bytes is an IOException that names the missing
 * feature (include/m3g/gltf.h), not an attempt to read the data as .m3g.
 */
public class GltfAbsentTest {

    static void expectMissingFeature(GltfData.Body<?> load) throws Exception {
        try {
            load.run();
            fail("a glTF asset loaded without the importer");
        } catch (IOException e) {
            assertTrue(e.getMessage(), e.getMessage().contains("glTF import is not built"));
        }
    }

    @Test
    public void glbBytesNameTheMissingImporter() throws Exception {
        final byte[] glb = GltfData.animatedMorphCubeGlb();
        expectMissingFeature(new GltfData.Body<Object>() {
            public Object run() throws Exception {
                return Loader.load(glb, 0);
            }
        });
    }

    @Test
    public void aGltfNameNamesTheMissingImporter() throws Exception {
        expectMissingFeature(new GltfData.Body<Object>() {
            public Object run() throws Exception {
                return GltfData.load(GltfImportTest.TRIANGLE);
            }
        });
    }
}
