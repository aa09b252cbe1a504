/*
 * Bad glTF input: each case is M3G_IO with a message naming the glTF object
 * (or the part of the file) at fault, nothing returned, nothing leaked (the
 * counting allocator of every M3GTest); external URIs follow the .m3g
 * loader's resolver rules (inside the file's folder, symbolic links
 * contained); and every m3g allocation of an import, failed in turn, gives
 * M3G_NO_MEMORY without a leak.
 */
#include "gltf_test_util.h"

#include <cstdio>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace m3gtest;

namespace {

const char *kPngHuge = /* a PNG declaring 2000 x 2000 RGBA (16 MB) with no pixel data to speak of */
    "iVBORw0KGgoAAAANSUhEUgAAB9AAAAfQCAYAAACaOMR5AAAAC0lEQVR4nGNggAEAAAoAAX+AdF4AAAAASUVORK5CYII=";

/* A valid one-triangle file; `buffer` is the buffer's JSON (uri and byteLength). */
std::string triangle(const std::string &buffer, const std::string &extra = "",
                     const std::string &accessor = R"("componentType":5126,"count":3)",
                     const std::string &view = R"("byteLength":36)") {
    return R"({"asset":{"version":"2.0"},"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
      "buffers":[)" + buffer + R"(],"bufferViews":[{"buffer":0,)" + view + R"(}],
      "accessors":[{"bufferView":0,"type":"VEC3",)" + accessor + R"(,"min":[0,0,0],"max":[1,1,0]}])" + extra + "}";
}

std::vector<uint8_t> triangle_bytes() {
    std::vector<uint8_t> b;
    put_floats(&b, {0, 0, 0, 1, 0, 0, 0, 1, 0});
    return b;
}

std::string embedded() { return R"({"byteLength":36,"uri":")" + data_uri(triangle_bytes()) + R"("})"; }

class GltfErrors : public M3GTest {
protected:
    void expect_io(const std::string &json, const std::string &needle) {
        Import im;
        import_text(json, &im);
        EXPECT_EQ(im.status, M3G_IO) << im.error;
        EXPECT_EQ(im.roots, nullptr);
        EXPECT_EQ(im.count, 0);
        EXPECT_NE(std::string(im.error).find(needle), std::string::npos)
            << "message \"" << im.error << "\" should name " << needle;
    }
};

TEST_F(GltfErrors, TheValidBaseImports) {
    Import im;
    import_text(triangle(embedded()), &im);
    EXPECT_EQ(im.status, M3G_OK) << im.error;
}

TEST_F(GltfErrors, NullArguments) {
    m3g_object **roots;
    int n;
    EXPECT_EQ(m3g_gltf_import(nullptr, 5, nullptr, &roots, &n, nullptr, nullptr, 0), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_gltf_import((const uint8_t *)"{}", 2, nullptr, nullptr, &n, nullptr, nullptr, 0),
              M3G_NULL_POINTER);
    EXPECT_EQ(m3g_gltf_import_file(nullptr, nullptr, &roots, &n, nullptr, nullptr, 0), M3G_NULL_POINTER);
}

TEST_F(GltfErrors, MalformedJson) {
    expect_io(R"({"asset":{"version":"2.0"},"nodes":[{"mesh":0})", "JSON");
    expect_io("", "JSON");
    std::string deep(200, '[');
    expect_io(R"({"asset":{"version":"2.0"},"extras":)" + deep + std::string(200, ']') + "}", "nested deeper");
}

std::vector<uint8_t> glb() {
    std::string json = triangle(R"({"byteLength":36})");
    while (json.size() % 4) json += ' ';
    std::vector<uint8_t> bin = triangle_bytes();
    std::vector<uint8_t> out;
    auto u32 = [&](uint32_t v) {
        for (int k = 0; k < 4; k++) out.push_back((uint8_t)(v >> (8 * k)));
    };
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    u32(2);
    u32((uint32_t)(12 + 8 + json.size() + 8 + bin.size()));
    u32((uint32_t)json.size());
    u32(0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    u32((uint32_t)bin.size());
    u32(0x004E4942);
    out.insert(out.end(), bin.begin(), bin.end());
    return out;
}

TEST_F(GltfErrors, GlbImportsAndATruncatedOneFails) {
    std::vector<uint8_t> b = glb();
    {
        Import im;
        im.status = m3g_gltf_import(b.data(), b.size(), nullptr, &im.roots, &im.count, &im.summary,
                                    im.error, sizeof im.error);
        ASSERT_EQ(im.status, M3G_OK) << im.error;
        EXPECT_EQ(im.summary.vertices, 3);
    }
    for (size_t cut : {b.size() - 1, b.size() - 20, (size_t)30, (size_t)19, (size_t)8}) {
        Import im;
        im.status = m3g_gltf_import(b.data(), cut, nullptr, &im.roots, &im.count, nullptr, im.error,
                                    sizeof im.error);
        EXPECT_EQ(im.status, M3G_IO) << "cut at " << cut;
        EXPECT_NE(std::string(im.error).find("GLB"), std::string::npos) << im.error;
    }
}

TEST_F(GltfErrors, AccessorsOutOfRangeOrOfTheWrongType) {
    /* 4 elements of 12 bytes do not fit the 36-byte view */
    expect_io(triangle(embedded(), "", R"("componentType":5126,"count":4)"), "accessors[0]: 4 elements");
    /* POSITION as UNSIGNED_INT */
    expect_io(triangle(embedded(), "", R"("componentType":5125,"count":3)"), "accessors[0]: componentType 5125");
    /* a byteOffset past the view */
    expect_io(triangle(embedded(), "", R"("componentType":5126,"count":3,"byteOffset":40)"), "accessors[0]");
    /* no such accessor for indices */
    expect_io(R"({"asset":{"version":"2.0"},"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":5}}]}]})",
              "accessor 5 does not exist");
}

TEST_F(GltfErrors, IndexPastTheVertices) {
    std::vector<uint8_t> b = triangle_bytes();
    put_u16(&b, {0, 1, 7});
    std::string json = R"({"asset":{"version":"2.0"},"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
      "buffers":[{"byteLength":42,"uri":")" + data_uri(b) + R"("}],
      "bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                   {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
    expect_io(json, "accessors[1]: index 7");
}

TEST_F(GltfErrors, BufferViewOverlappingItsBuffersEnd) {
    expect_io(triangle(embedded(), "", R"("componentType":5126,"count":3)", R"("byteOffset":8,"byteLength":36)"),
              "bufferViews[0]");
}

TEST_F(GltfErrors, CyclesAndSharedNodes) {
    expect_io(R"({"asset":{"version":"2.0"},"nodes":[{"children":[1]},{"children":[0]}]})", "cycle");
    expect_io(R"({"asset":{"version":"2.0"},"nodes":[{"children":[2]},{"children":[2]},{}]})",
              "nodes[2]: has two parents");
    expect_io(R"({"asset":{"version":"2.0"},"nodes":[{"children":[0]}]})", "nodes[0]");
}

TEST_F(GltfErrors, AJointOfTwoSkins) {
    expect_io(R"({"asset":{"version":"2.0"},"nodes":[{"children":[1]},{},{}],
      "skins":[{"joints":[0,1]},{"joints":[2,1]}]})",
              "nodes[1]: a joint of skins[0] and skins[1]");
}

TEST_F(GltfErrors, UnsupportedRequiredExtension) {
    expect_io(triangle(embedded(), R"(,"extensionsUsed":["KHR_draco_mesh_compression"],"extensionsRequired":["KHR_draco_mesh_compression"])"),
              "extensionsRequired[0]: KHR_draco_mesh_compression is not supported");
}

TEST_F(GltfErrors, ImageLargerThanTheAllocationLimitIsNotDecoded) {
    std::string json = triangle(embedded(), std::string(R"(,"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],
      "textures":[{"source":0}],"images":[{"uri":"data:image/png;base64,)") + kPngHuge + R"("}])");
    const std::string attrs = R"("attributes":{"POSITION":0})";
    json.replace(json.find(attrs), attrs.size(), attrs + R"(,"material":0)");
    Import im;
    m3g_gltf_options o;
    m3g_gltf_options_init(&o);
    o.loader.allocation_limit = 1 << 20;
    import_text(json, &im, &o);
    EXPECT_EQ(im.status, M3G_IO);
    EXPECT_NE(std::string(im.error).find("images[0]"), std::string::npos) << im.error;
    EXPECT_NE(std::string(im.error).find("allocation limit"), std::string::npos) << im.error;
}

TEST_F(GltfErrors, FailingUserParameterCallback) {
    std::string json = triangle(embedded());
    const std::string nodes = R"("nodes":[{"mesh":0}])";
    json.replace(json.find(nodes), nodes.size(), R"("nodes":[{"mesh":0,"name":"n"}])");
    for (m3g_status st : {M3G_NO_MEMORY, M3G_INVALID_VALUE}) {
        m3g_gltf_options o;
        m3g_gltf_options_init(&o);
        static m3g_status answer;
        answer = st;
        o.loader.user_parameters = [](void *, m3g_object *, int, const uint32_t *, const uint8_t *const *,
                                      const uint32_t *) { return answer; };
        m3g_object **roots = nullptr;
        int n = 0;
        char err[256];
        EXPECT_EQ(m3g_gltf_import((const uint8_t *)json.data(), json.size(), &o, &roots, &n, nullptr, err,
                                  sizeof err),
                  st == M3G_NO_MEMORY ? M3G_NO_MEMORY : M3G_IO);
        EXPECT_EQ(roots, nullptr);
    }
}

/* ---- external files: the loader's resolver rules ------------------------- */

class GltfFiles : public M3GTest {
protected:
    std::string dir, outside;
    void SetUp() override {
        M3GTest::SetUp();
        char tmpl[] = "/tmp/m3g_gltf_XXXXXX";
        ASSERT_NE(mkdtemp(tmpl), nullptr);
        dir = tmpl;
        char tmpl2[] = "/tmp/m3g_gltf_out_XXXXXX";
        ASSERT_NE(mkdtemp(tmpl2), nullptr);
        outside = tmpl2;
        write(outside + "/secret.bin", triangle_bytes());
        write(dir + "/tri.bin", triangle_bytes());
        mkdir((dir + "/sub").c_str(), 0700);
        write(dir + "/sub/tri.bin", triangle_bytes());
    }
    void TearDown() override {
        std::string cmd = "rm -rf '" + dir + "' '" + outside + "'";
        EXPECT_EQ(std::system(cmd.c_str()), 0);
        M3GTest::TearDown();
    }
    static void write(const std::string &path, const std::vector<uint8_t> &b) {
        std::ofstream o(path, std::ios::binary);
        o.write((const char *)b.data(), (std::streamsize)b.size());
    }
    void import_with_uri(const std::string &uri, Import *im) {
        std::string json = triangle(R"({"byteLength":36,"uri":")" + uri + R"("})");
        write(dir + "/a.gltf", std::vector<uint8_t>(json.begin(), json.end()));
        import_file(dir + "/a.gltf", im);
    }
    void expect_refused(const std::string &uri, const std::string &needle) {
        Import im;
        import_with_uri(uri, &im);
        EXPECT_EQ(im.status, M3G_IO) << uri;
        EXPECT_EQ(im.roots, nullptr);
        EXPECT_NE(std::string(im.error).find(needle), std::string::npos) << uri << ": " << im.error;
    }
};

TEST_F(GltfFiles, RelativeUrisInsideTheFolderWork) {
    for (const char *uri : {"tri.bin", "./tri.bin", "sub/tri.bin", "sub/../tri.bin", "sub%2Ftri.bin"}) {
        Import im;
        import_with_uri(uri, &im);
        EXPECT_EQ(im.status, M3G_OK) << uri << ": " << im.error;
    }
}

TEST_F(GltfFiles, MissingAbsoluteSchemesAndEscapesAreRefused) {
    expect_refused("missing.bin", "no such file");
    expect_refused("/etc/passwd", "not a relative path");
    expect_refused(outside + "/secret.bin", "not a relative path");
    expect_refused("file:///etc/passwd", "not a relative path");
    expect_refused("http://example.com/a.bin", "not a relative path");
    expect_refused("../" + outside.substr(5) + "/secret.bin", "climbs above");
    expect_refused("sub/../../x.bin", "climbs above");
    expect_refused("%2E%2E/x.bin", "climbs above");
}

TEST_F(GltfFiles, SymbolicLinksOutOfTheFolderAreRefused) {
    ASSERT_EQ(symlink((outside + "/secret.bin").c_str(), (dir + "/link.bin").c_str()), 0);
    expect_refused("link.bin", "symbolic link leads out");
    ASSERT_EQ(symlink("tri.bin", (dir + "/inner.bin").c_str()), 0);
    Import im;
    import_with_uri("inner.bin", &im);
    EXPECT_EQ(im.status, M3G_OK) << im.error;
}

TEST_F(GltfFiles, MissingImage) {
    std::string json = triangle(R"({"byteLength":36,"uri":"tri.bin"})",
                                R"(,"images":[{"uri":"nope.png"}],"textures":[{"source":0}])");
    write(dir + "/b.gltf", std::vector<uint8_t>(json.begin(), json.end()));
    Import im;
    import_file(dir + "/b.gltf", &im);
    EXPECT_EQ(im.status, M3G_IO);
    EXPECT_NE(std::string(im.error).find("images[0]: uri \"nope.png\""), std::string::npos) << im.error;
}

TEST_F(GltfFiles, MemoryImportWithoutResolverRefusesExternalFiles) {
    std::string json = triangle(R"({"byteLength":36,"uri":"tri.bin"})");
    Import im;
    import_text(json, &im);
    EXPECT_EQ(im.status, M3G_IO);
    EXPECT_NE(std::string(im.error).find("no resolver"), std::string::npos) << im.error;
}

/* ---- out of memory ---------------------------------------------------------- */

class GltfOutOfMemory : public M3GTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(GltfOutOfMemory, EveryAllocationFailedInTurn) {
    std::string path = gltf_dir() + GetParam();
    long n = 0;
    for (;; n++) {
        long before = alloc_stats().live_blocks;
        long failed = failed_allocations();
        m3g_object **roots = nullptr;
        int count = 0;
        char err[256] = {0};
        fail_allocation_after(n);
        m3g_status st = m3g_gltf_import_file(path.c_str(), nullptr, &roots, &count, nullptr, err, sizeof err);
        stop_failing_allocations();
        bool hit = failed_allocations() > failed;
        if (st == M3G_OK) {
            m3g_loader_free_roots(roots, count);
            EXPECT_EQ(alloc_stats().live_blocks, before) << "allocation " << n;
            if (!hit) break; /* every allocation has been failed once */
            continue;        /* a failure the import survives (e.g. the framing bounds) */
        }
        EXPECT_EQ(st, M3G_NO_MEMORY) << "allocation " << n << ": " << err;
        EXPECT_EQ(roots, nullptr);
        EXPECT_NE(std::string(err).find("out of memory"), std::string::npos) << err;
        EXPECT_EQ(alloc_stats().live_blocks, before) << "leak after failing allocation " << n;
        if (HasFailure()) break;
    }
    EXPECT_GT(n, 10);
}

INSTANTIATE_TEST_SUITE_P(Files, GltfOutOfMemory,
                         ::testing::Values("khronos/AnimatedTriangle/AnimatedTriangle.gltf",
                                           "khronos/SimpleSkin/bevy-embedded/SimpleSkin.gltf",
                                           "khronos/SimpleMorph/glTF/SimpleMorph.gltf",
                                           "khronos/MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf",
                                           "assimp-fixtures/animation_interpolation_cubic.gltf"),
                         [](const ::testing::TestParamInfo<std::string> &i) {
                             std::string s = i.param.substr(i.param.rfind('/') + 1);
                             return s.substr(0, s.find('.'));
                         });

} // namespace
