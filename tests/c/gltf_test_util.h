/*
 * gltf_test_util.h - helpers of the glTF importer's tests: the test files,
 * an import that collects the names handed to loader.user_parameters, the
 * three.js reference samples (tests/data/gltf/reference, CSV), and data:
 * URIs for hand-written glTF snippets.
 *
 * Expected values never come from the importer: they are the files' own
 * metadata (read with tinygltf's defaults, which the importer replaces),
 * three.js's samples, or numbers worked by hand in the tests.
 */
#ifndef M3G_GLTF_TEST_UTIL_H
#define M3G_GLTF_TEST_UTIL_H

#include "m3g_test_util.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace m3gtest {

inline std::string gltf_dir() { return std::string(M3G_TEST_DATA_DIR) + "/gltf/"; }

/* Every test file, relative to gltf_dir(). */
inline const std::vector<std::string> &gltf_files() {
    static const std::vector<std::string> files = {
        "khronos/AnimatedTriangle/AnimatedTriangle.gltf",
        "khronos/BoxAnimated/BoxAnimated.gltf",
        "khronos/RiggedSimple/RiggedSimple.gltf",
        "khronos/SimpleSkin/bevy-embedded/SimpleSkin.gltf",
        "khronos/SimpleMorph/glTF/SimpleMorph.gltf",
        "khronos/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf",
        "khronos/MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf",
        "assimp-fixtures/animation_interpolation_step.gltf",
        "assimp-fixtures/animation_interpolation_linear.gltf",
        "assimp-fixtures/animation_interpolation_cubic.gltf",
    };
    return files;
}

/* The result of one import; releases the roots at the end of its scope. */
struct Import {
    m3g_status status = M3G_IO;
    m3g_object **roots = nullptr;
    int count = 0;
    m3g_gltf_summary summary{};
    char error[512] = {0};
    std::map<m3g_object *, std::string> names;

    Import() = default;
    Import(const Import &) = delete;
    Import &operator=(const Import &) = delete;
    ~Import() { m3g_loader_free_roots(roots, count); }
    m3g_object *world() const { return count > 0 ? roots[0] : nullptr; }
    m3g_object *find(int32_t id) const { return world() ? find_object(world(), id) : nullptr; }
};

inline m3g_status collect_names(void *ctx, m3g_object *obj, int count, const uint32_t *ids,
                                const uint8_t *const *data, const uint32_t *lengths) {
    Import *im = static_cast<Import *>(ctx);
    for (int i = 0; i < count; i++)
        if (ids[i] == 0) im->names[obj] = std::string((const char *)data[i], lengths[i]);
    return M3G_OK;
}

inline void import_file(const std::string &path, Import *im, m3g_gltf_options *opts = nullptr) {
    m3g_gltf_options o;
    if (opts)
        o = *opts;
    else
        m3g_gltf_options_init(&o);
    o.loader.user_parameters = collect_names;
    o.loader.user_parameters_ctx = im;
    im->status = m3g_gltf_import_file(path.c_str(), &o, &im->roots, &im->count, &im->summary,
                                      im->error, sizeof im->error);
}

inline void import_text(const std::string &json, Import *im, m3g_gltf_options *opts = nullptr) {
    m3g_gltf_options o;
    if (opts)
        o = *opts;
    else
        m3g_gltf_options_init(&o);
    o.loader.user_parameters = collect_names;
    o.loader.user_parameters_ctx = im;
    im->status = m3g_gltf_import((const uint8_t *)json.data(), json.size(), &o, &im->roots,
                                 &im->count, &im->summary, im->error, sizeof im->error);
}

/* ---- data: URIs ----------------------------------------------------------- */

inline std::string base64(const std::vector<uint8_t> &b) {
    static const char *t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string s;
    size_t i = 0;
    for (; i + 2 < b.size(); i += 3) {
        uint32_t v = (b[i] << 16) | (b[i + 1] << 8) | b[i + 2];
        s += t[v >> 18];
        s += t[(v >> 12) & 63];
        s += t[(v >> 6) & 63];
        s += t[v & 63];
    }
    if (i + 1 == b.size()) {
        uint32_t v = b[i] << 16;
        s += t[v >> 18];
        s += t[(v >> 12) & 63];
        s += "==";
    } else if (i + 2 == b.size()) {
        uint32_t v = (b[i] << 16) | (b[i + 1] << 8);
        s += t[v >> 18];
        s += t[(v >> 12) & 63];
        s += t[(v >> 6) & 63];
        s += '=';
    }
    return s;
}

/* Little-endian bytes of floats / uint16s, appended to a buffer. */
inline void put_floats(std::vector<uint8_t> *b, std::initializer_list<float> v) {
    for (float f : v) {
        uint8_t x[4];
        std::memcpy(x, &f, 4);
        b->insert(b->end(), x, x + 4);
    }
}
inline void put_u16(std::vector<uint8_t> *b, std::initializer_list<int> v) {
    for (int i : v) {
        b->push_back((uint8_t)(i & 0xFF));
        b->push_back((uint8_t)(i >> 8));
    }
}

inline std::string data_uri(const std::vector<uint8_t> &b) {
    return "data:application/octet-stream;base64," + base64(b);
}

/* ---- three.js reference samples ------------------------------------------- */

struct Sample {
    std::string animation;
    int node;
    std::string path;
    double t;
    std::vector<double> v;
};

/* Rows of tests/data/gltf/reference/<name>.csv. */
inline std::vector<Sample> read_samples(const std::string &name) {
    std::ifstream in(gltf_dir() + "reference/" + name + ".csv");
    EXPECT_TRUE(in.good()) << name;
    std::vector<Sample> out;
    std::string line;
    std::getline(in, line); /* header */
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::vector<std::string> f;
        std::string cur;
        bool quoted = false;
        for (char c : line) {
            if (c == '"') quoted = !quoted;
            else if (c == ',' && !quoted) {
                f.push_back(cur);
                cur.clear();
            } else
                cur += c;
        }
        f.push_back(cur);
        Sample s;
        s.animation = f[0];
        s.node = std::stoi(f[1]);
        s.path = f[3];
        s.t = std::stod(f[4]);
        for (size_t k = 5; k < f.size(); k++)
            if (!f[k].empty()) s.v.push_back(std::stod(f[k]));
        out.push_back(s);
    }
    return out;
}

} // namespace m3gtest

#endif
