/*
 * test_loader.cpp - the .m3g loader (semantics section 8): the real files of
 * tests/data/m3g (expected object counts read from the files' structure with
 * an independent parser, cross-checked with testdata/README.md), external
 * references, truncation and corruption sweeps, and hand-made files for each
 * check. Every case runs under the counting allocator (no block may leak,
 * also after a failure).
 */
#include "m3g_test_util.h"

extern "C" {
#include <m3g/loader.h>
#include <zlib.h>
}

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <fstream>
#include <functional>
#include <algorithm>
#include <map>
#include <set>
#include <string>

using namespace m3gtest;

namespace {



struct Loaded {
    m3g_object **roots = nullptr;
    int count = 0;
    m3g_status st = M3G_OK;
    char err[512] = {0};
    ~Loaded() { m3g_loader_free_roots(roots, count); }
};

/* Every object reachable from the roots, once. */
void collect(m3g_object *o, std::set<m3g_object *> &seen) {
    if (!o || !seen.insert(o).second) return;
    int n = 0;
    ASSERT_EQ(m3g_object_get_references(o, nullptr, 0, &n), M3G_OK);
    std::vector<m3g_object *> refs(n ? n : 1);
    ASSERT_EQ(m3g_object_get_references(o, refs.data(), n, &n), M3G_OK);
    for (int i = 0; i < n; i++) collect(refs[i], seen);
}

std::map<int, int> class_counts(const Loaded &l) {
    std::set<m3g_object *> seen;
    for (int i = 0; i < l.count; i++) collect(l.roots[i], seen);
    std::map<int, int> c;
    for (m3g_object *o : seen) c[m3g_object_get_class(o)]++;
    return c;
}

/* Resolver over tests/data/m3g, counting requests; `missing` names fail. */
struct DirResolver {
    std::map<std::string, int> asked;
    std::set<std::string> missing;
    static void release(void *, const uint8_t *data, size_t) { delete[] data; }
    static m3g_status resolve(void *ctx, const char *uri, m3g_loader_blob *out) {
        DirResolver *r = static_cast<DirResolver *>(ctx);
        r->asked[uri]++;
        if (r->missing.count(uri)) return M3G_IO;
        std::ifstream in(data_dir() + uri, std::ios::binary);
        if (!in.good()) return M3G_IO;
        std::vector<uint8_t> v((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
        uint8_t *copy = new uint8_t[v.size() ? v.size() : 1];
        if (!v.empty()) memcpy(copy, v.data(), v.size());
        out->data = copy;
        out->size = v.size();
        out->release = release;
        out->release_ctx = nullptr;
        return M3G_OK;
    }
};

void load(Loaded &l, const std::vector<uint8_t> &d, const m3g_loader_options *o = nullptr) {
    l.st = m3g_loader_load(d.data(), d.size(), o, &l.roots, &l.count, l.err, sizeof l.err);
}

/* ---- a small writer for hand-made files ----------------------------------- */

struct Bytes {
    std::vector<uint8_t> v;
    Bytes &u8(unsigned x) { v.push_back((uint8_t)x); return *this; }
    Bytes &u16(unsigned x) { u8(x & 0xFF); return u8((x >> 8) & 0xFF); }
    Bytes &u32(uint32_t x) { u16(x & 0xFFFF); return u16(x >> 16); }
    Bytes &f32(float f) { uint32_t u; memcpy(&u, &f, 4); return u32(u); }
    Bytes &raw(const std::vector<uint8_t> &b) { v.insert(v.end(), b.begin(), b.end()); return *this; }
    Bytes &str(const char *s) { while (*s) u8((uint8_t)*s++); return u8(0); }
};

std::vector<uint8_t> object(int type, const Bytes &data) {
    Bytes b;
    b.u8(type).u32((uint32_t)data.v.size()).raw(data.v);
    return b.v;
}

/* A section of `scheme` holding `stored` as its object bytes and declaring
 * `ulen`, with a correct TotalSectionLength and Adler-32. */
std::vector<uint8_t> raw_section(int scheme, const std::vector<uint8_t> &stored, uint32_t ulen) {
    Bytes b;
    b.u8(scheme).u32((uint32_t)stored.size() + 13).u32(ulen).raw(stored);
    uint32_t a = adler32(adler32(0, Z_NULL, 0), b.v.data(), (uInt)b.v.size());
    b.u32(a);
    return b.v;
}

/* zlib's own compress() of `data` (an RFC 1950 stream). */
std::vector<uint8_t> zlib_stream(const std::vector<uint8_t> &data) {
    uLongf n = compressBound(data.size());
    std::vector<uint8_t> z(n);
    EXPECT_EQ(compress2(z.data(), &n, data.data(), data.size(), 9), Z_OK);
    z.resize(n);
    return z;
}

std::vector<uint8_t> section(const std::vector<uint8_t> &objs, bool compress = false) {
    if (compress) return raw_section(1, zlib_stream(objs), (uint32_t)objs.size());
    return raw_section(0, objs, (uint32_t)objs.size());
}

const uint8_t kIdent[12] = {0xAB, 0x4A, 0x53, 0x52, 0x31, 0x38, 0x34, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};

Bytes header_data(uint32_t total, int major = 1, int minor = 0) {
    Bytes h;
    h.u8(major).u8(minor).u8(0).u32(total).u32(0).str("test");
    return h;
}

/* A file: identifier, header section, then `sections` as they are. The
 * header's TotalFileSize is fixed up. */
std::vector<uint8_t> make_file_of_sections(const std::vector<std::vector<uint8_t>> &sections,
                                           int major = 1, int minor = 0) {
    uint32_t total = 12 + (uint32_t)section(object(0, header_data(0, major, minor))).size();
    for (auto &s : sections) total += (uint32_t)s.size();
    std::vector<uint8_t> f(kIdent, kIdent + 12);
    std::vector<uint8_t> h = section(object(0, header_data(total, major, minor)));
    f.insert(f.end(), h.begin(), h.end());
    for (auto &s : sections) f.insert(f.end(), s.begin(), s.end());
    return f;
}

/* A file: identifier, header section, and one section with `objs`. */
std::vector<uint8_t> make_file(const std::vector<uint8_t> &objs, bool compress = false,
                               int major = 1, int minor = 0) {
    return make_file_of_sections({section(objs, compress)}, major, minor);
}

/* Object3D data with no tracks and no parameters. */
Bytes obj3d(uint32_t user_id = 0) {
    Bytes b;
    b.u32(user_id).u32(0).u32(0);
    return b;
}

Bytes node_fields(Bytes b) {
    b.u8(0).u8(0);                 /* no component / general transform */
    b.u8(1).u8(1).u8(255).u32(0xFFFFFFFFu).u8(0); /* rendering, picking, alpha, scope, align */
    return b;
}

std::vector<uint8_t> group_obj(uint32_t user_id, std::vector<uint32_t> children = {}) {
    Bytes b = node_fields(obj3d(user_id));
    b.u32((uint32_t)children.size());
    for (uint32_t c : children) b.u32(c);
    return object(9, b);
}

std::vector<uint8_t> cat(std::initializer_list<std::vector<uint8_t>> parts) {
    std::vector<uint8_t> r;
    for (auto &p : parts) r.insert(r.end(), p.begin(), p.end());
    return r;
}

class Loader : public M3GTest {};

/* ---- real files -------------------------------------------------------- */

struct RealFile {
    const char *name;
    std::map<int, int> counts; /* class id -> objects (header excluded) */
};

/* Counts from the files' object tables (an independent Python reader over the
 * sections); they agree with testdata/README.md (40 Groups and 23
 * KeyframeSequences in test.m3g, 32 Groups in boy.m3g, 15 in robot.m3g, 9
 * textures in memory.m3g). An ExternalReference to a PNG counts as Image2D. */
const RealFile kFiles[] = {
    {"cube.m3g", {{3, 1}, {4, 1}, {5, 1}, {8, 1}, {11, 1}, {12, 1}, {13, 1}, {14, 1}, {20, 2}, {21, 1}, {22, 1}}},
    {"simple.m3g", {{3, 1}, {4, 1}, {5, 1}, {8, 1}, {11, 1}, {12, 1}, {13, 1}, {14, 1}, {20, 2}, {21, 1}, {22, 1}}},
    {"helloworld.m3g", {{3, 1}, {4, 1}, {5, 1}, {8, 1}, {11, 1}, {12, 1}, {13, 1}, {14, 1}, {20, 2}, {21, 1}, {22, 1}}},
    {"monkey_step1.m3g", {{3, 1}, {4, 1}, {5, 1}, {8, 1}, {11, 1}, {12, 1}, {13, 1}, {14, 1}, {20, 2}, {21, 1}, {22, 1}}},
    {"viewer_teapot.m3g", {{3, 1}, {4, 1}, {5, 1}, {8, 1}, {10, 1}, {11, 1}, {12, 2}, {13, 1}, {14, 1}, {17, 1}, {20, 3}, {21, 1}, {22, 1}}},
    {"scene.m3g", {{3, 4}, {4, 1}, {5, 1}, {8, 4}, {9, 1}, {10, 1}, {11, 4}, {12, 2}, {13, 4}, {14, 4}, {17, 1}, {20, 9}, {21, 4}, {22, 1}}},
    {"kitune-miko.m3g", {{3, 14}, {4, 1}, {5, 1}, {10, 1}, {11, 14}, {12, 2}, {13, 3}, {14, 1}, {17, 1}, {20, 3}, {21, 1}, {22, 1}}},
    {"test.m3g", {{1, 23}, {2, 23}, {3, 3}, {5, 1}, {8, 1}, {9, 40}, {10, 2}, {11, 3}, {12, 1}, {13, 3}, {14, 2}, {16, 1}, {17, 2}, {19, 23}, {20, 9}, {21, 3}, {22, 1}}},
    {"m3x_teapot.m3g", {{3, 1}, {5, 1}, {8, 1}, {11, 1}, {14, 1}, {20, 2}, {21, 1}, {22, 1}}},
    {"m3x_quad.m3g", {{20, 1}}},
    {"robot.m3g", {{1, 1}, {2, 14}, {3, 1}, {4, 1}, {5, 1}, {8, 1}, {9, 15}, {10, 1}, {11, 1}, {12, 1}, {13, 1}, {16, 1}, {17, 1}, {19, 14}, {20, 3}, {21, 1}, {22, 1}}},
    {"memory.m3g", {{3, 9}, {4, 1}, {5, 1}, {8, 9}, {10, 1}, {11, 9}, {14, 9}, {17, 9}, {20, 18}, {21, 9}, {22, 1}}},
    {"monkey_step3.m3g", {{3, 1}, {4, 1}, {5, 1}, {8, 1}, {10, 1}, {11, 1}, {12, 1}, {13, 1}, {14, 1}, {17, 1}, {20, 3}, {21, 1}, {22, 1}}},
};

TEST_F(Loader, RealFilesLoadWithTheirObjectCounts) {
    for (const RealFile &f : kFiles) {
        SCOPED_TRACE(f.name);
        DirResolver res;
        m3g_loader_options o;
        m3g_loader_options_init(&o);
        o.resolve = DirResolver::resolve;
        o.resolve_ctx = &res;
        Loaded l;
        load(l, read_bytes(f.name), &o);
        ASSERT_EQ(l.st, M3G_OK) << l.err;
        EXPECT_GE(l.count, 1);
        EXPECT_EQ(class_counts(l), f.counts);
        for (auto &a : res.asked) EXPECT_EQ(a.second, 1) << a.first;
        /* every object animates */
        for (int i = 0; i < l.count; i++) {
            int32_t validity = 0;
            EXPECT_EQ(m3g_object_animate(l.roots[i], 0, &validity), M3G_OK);
            EXPECT_EQ(m3g_object_animate(l.roots[i], 1000, &validity), M3G_OK);
        }
    }
}

TEST_F(Loader, WorldIsTheOnlyRootOfASceneFile) {
    Loaded l;
    load(l, read_bytes("simple.m3g"));
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    ASSERT_EQ(l.count, 1);
    EXPECT_EQ(m3g_object_get_class(l.roots[0]), M3G_CLASS_WORLD);
    m3g_world *w = m3g_as_world(l.roots[0]);
    EXPECT_NE(m3g_world_get_active_camera(w), nullptr);
    EXPECT_NE(m3g_world_get_background(w), nullptr);
}

TEST_F(Loader, AnimatedFileMovesItsBones) {
    Loaded l;
    load(l, read_bytes("test.m3g"));
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    std::set<m3g_object *> seen;
    for (int i = 0; i < l.count; i++) collect(l.roots[i], seen);
    /* some node with tracks changes its transform between two times */
    bool moved = false;
    for (m3g_object *o : seen) {
        if (!m3g_as_node(o) || m3g_object_get_animation_track_count(o) == 0) continue;
        int32_t v;
        float a[4], b[4];
        for (int i = 0; i < l.count; i++) ASSERT_EQ(m3g_object_animate(l.roots[i], 0, &v), M3G_OK);
        m3g_transformable_get_orientation(m3g_as_transformable(o), a, 4);
        for (int i = 0; i < l.count; i++) ASSERT_EQ(m3g_object_animate(l.roots[i], 1500, &v), M3G_OK);
        m3g_transformable_get_orientation(m3g_as_transformable(o), b, 4);
        if (memcmp(a, b, sizeof a) != 0) moved = true;
    }
    EXPECT_TRUE(moved);
}

TEST_F(Loader, BoyFailsOnItsMissingPngAndLoadsWithOne) {
    {
        Loaded l;
        load(l, read_bytes("boy.m3g")); /* no resolver */
        EXPECT_EQ(l.st, M3G_IO);
        EXPECT_NE(std::string(l.err).find("boy_128X128.png"), std::string::npos) << l.err;
        EXPECT_EQ(l.roots, nullptr);
    }
    {
        DirResolver res; /* the file is not there */
        m3g_loader_options o;
        m3g_loader_options_init(&o);
        o.resolve = DirResolver::resolve;
        o.resolve_ctx = &res;
        Loaded l;
        load(l, read_bytes("boy.m3g"), &o);
        EXPECT_EQ(l.st, M3G_IO);
        EXPECT_NE(std::string(l.err).find("boy_128X128.png"), std::string::npos) << l.err;
    }
    {
        /* a resolver that supplies a PNG for it */
        struct Sub {
            static m3g_status resolve(void *, const char *uri, m3g_loader_blob *out) {
                if (std::string(uri) != "boy_128X128.png") return M3G_IO;
                static std::vector<uint8_t> png = read_bytes("monkey_texture.png");
                out->data = png.data();
                out->size = png.size();
                return M3G_OK;
            }
        };
        m3g_loader_options o;
        m3g_loader_options_init(&o);
        o.resolve = Sub::resolve;
        Loaded l;
        load(l, read_bytes("boy.m3g"), &o);
        ASSERT_EQ(l.st, M3G_OK) << l.err;
        std::map<int, int> want = {{1, 1}, {2, 30}, {3, 2}, {4, 1}, {6, 2}, {8, 2}, {9, 32}, {10, 1}, {11, 1},
                                   {12, 2}, {13, 2}, {16, 1}, {17, 1}, {19, 30}, {20, 3}, {21, 1}, {22, 1}};
        EXPECT_EQ(class_counts(l), want);
        for (int i = 0; i < l.count; i++) {
            int32_t v;
            EXPECT_EQ(m3g_object_animate(l.roots[i], 500, &v), M3G_OK);
        }
    }
}

TEST_F(Loader, LoadFileResolvesBesideTheFile) {
    Loaded l;
    l.st = m3g_loader_load_file((data_dir() + "robot.m3g").c_str(), nullptr, &l.roots, &l.count,
                                l.err, sizeof l.err);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    EXPECT_EQ(class_counts(l)[M3G_CLASS_IMAGE2D], 1);
    Loaded missing;
    missing.st = m3g_loader_load_file((data_dir() + "boy.m3g").c_str(), nullptr, &missing.roots,
                                      &missing.count, missing.err, sizeof missing.err);
    EXPECT_EQ(missing.st, M3G_IO);
    Loaded none;
    none.st = m3g_loader_load_file((data_dir() + "no-such-file.m3g").c_str(), nullptr,
                                   &none.roots, &none.count, none.err, sizeof none.err);
    EXPECT_EQ(none.st, M3G_IO);
}

TEST_F(Loader, PngLoadsAsOneImmutableImage) {
    Loaded l;
    load(l, read_bytes("robot_texture.png"));
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    ASSERT_EQ(l.count, 1);
    m3g_image2d *img = m3g_as_image2d(l.roots[0]);
    ASSERT_NE(img, nullptr);
    EXPECT_FALSE(m3g_image2d_is_mutable(img));
    EXPECT_GT(m3g_image2d_get_width(img), 0);
}

/* ---- sweeps -------------------------------------------------------------- */

TEST_F(Loader, TruncationAtEveryOffsetFailsCleanly) {
    for (const char *name : {"simple.m3g", "m3x_quad.m3g", "m3x_teapot.m3g", "test.m3g"}) {
        std::vector<uint8_t> d = read_bytes(name);
        size_t stride = d.size() > 20000 ? 97 : 1;
        for (size_t n = 0; n < d.size(); n += stride) {
            std::vector<uint8_t> t(d.begin(), d.begin() + n);
            Loaded l;
            load(l, t);
            ASSERT_EQ(l.st, M3G_IO) << name << " cut at " << n;
            ASSERT_EQ(l.roots, nullptr);
            ASSERT_NE(l.err[0], 0);
        }
    }
}

TEST_F(Loader, SingleByteCorruptionFailsCleanly) {
    for (const char *name : {"simple.m3g", "m3x_teapot.m3g", "kitune-miko.m3g"}) {
        std::vector<uint8_t> d = read_bytes(name);
        size_t stride = d.size() > 20000 ? 211 : 1;
        for (size_t i = 0; i < d.size(); i += stride) {
            std::vector<uint8_t> c = d;
            c[i] ^= 0x5A;
            Loaded l;
            load(l, c);
            /* the checksum catches every change of section bytes; the
             * identifier check the rest */
            ASSERT_EQ(l.st, M3G_IO) << name << " byte " << i;
        }
    }
}

TEST_F(Loader, CorruptionBehindAValidChecksumFailsOrLoadsWithoutLeaking) {
    /* flip object bytes and recompute the section checksum: every check of
     * the object readers gets exercised; must not crash or leak */
    std::vector<uint8_t> d = read_bytes("simple.m3g");
    for (size_t i = 12; i < d.size(); i++) {
        for (uint8_t x : {0x01, 0x80, 0xFF}) {
            std::vector<uint8_t> c = d;
            c[i] ^= x;
            /* recompute every section's Adler-32 */
            size_t pos = 12;
            while (pos + 13 <= c.size()) {
                uint32_t total = c[pos + 1] | c[pos + 2] << 8 | c[pos + 3] << 16 | (uint32_t)c[pos + 4] << 24;
                if (total < 13 || total > c.size() - pos) break;
                uint32_t a = adler32(adler32(0, Z_NULL, 0), &c[pos], total - 4);
                for (int k = 0; k < 4; k++) c[pos + total - 4 + k] = (uint8_t)(a >> (8 * k));
                pos += total;
            }
            Loaded l;
            load(l, c);
            if (l.st != M3G_OK) {
                ASSERT_EQ(l.st, M3G_IO) << i;
            }
        }
    }
}

/* ---- hand-made files, one per check -------------------------------------- */

TEST_F(Loader, MinimalHandMadeFileLoads) {
    Loaded l;
    load(l, make_file(group_obj(42)));
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    ASSERT_EQ(l.count, 1);
    EXPECT_EQ(m3g_object_get_user_id(l.roots[0]), 42);
    Loaded z;
    load(z, make_file(group_obj(7), true));
    ASSERT_EQ(z.st, M3G_OK) << z.err;
    EXPECT_EQ(m3g_object_get_user_id(z.roots[0]), 7);
}

TEST_F(Loader, RootsAreTheUnreferencedObjects) {
    /* 2: child group, 3: parent group (child 2), 4: lone group */
    Loaded l;
    load(l, make_file(cat({group_obj(1), group_obj(2, {2}), group_obj(3)})));
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    ASSERT_EQ(l.count, 2);
    EXPECT_EQ(m3g_object_get_user_id(l.roots[0]), 2);
    EXPECT_EQ(m3g_object_get_user_id(l.roots[1]), 3);
}

TEST_F(Loader, BadIdentifier) {
    std::vector<uint8_t> f = make_file(group_obj(1));
    f[1] = 'X';
    Loaded l;
    load(l, f);
    EXPECT_EQ(l.st, M3G_IO);
    EXPECT_NE(std::string(l.err).find("identifier"), std::string::npos) << l.err;
    Loaded e;
    load(e, {});
    EXPECT_EQ(e.st, M3G_IO);
}

TEST_F(Loader, BadChecksum) {
    std::vector<uint8_t> f = make_file(group_obj(1));
    f.back() ^= 1;
    Loaded l;
    load(l, f);
    EXPECT_EQ(l.st, M3G_IO);
    EXPECT_NE(std::string(l.err).find("Checksum"), std::string::npos) << l.err;
    EXPECT_NE(std::string(l.err).find("section 1"), std::string::npos) << l.err;
}

TEST_F(Loader, Version20IsRefused) {
    Loaded l;
    load(l, make_file(group_obj(1), false, 2, 0));
    EXPECT_EQ(l.st, M3G_IO);
    EXPECT_NE(std::string(l.err).find("version 2.0"), std::string::npos) << l.err;
}

TEST_F(Loader, WrongTotalFileSize) {
    std::vector<uint8_t> f = make_file(group_obj(1));
    f.push_back(0); /* trailing byte: not a section, size mismatch */
    Loaded l;
    load(l, f);
    EXPECT_EQ(l.st, M3G_IO);
}

TEST_F(Loader, ForwardObjectIndex) {
    /* object 2 names object 3 as child */
    Loaded l;
    load(l, make_file(cat({group_obj(1, {3}), group_obj(2)})));
    EXPECT_EQ(l.st, M3G_IO);
    EXPECT_NE(std::string(l.err).find("object 2 (Group), field children"), std::string::npos) << l.err;
    Loaded self;
    load(self, make_file(group_obj(1, {2})));
    EXPECT_EQ(self.st, M3G_IO);
}

TEST_F(Loader, WrongClassIndex) {
    /* a Material (index 2), then a Group naming it as a child */
    Bytes m = obj3d();
    m.u8(0).u8(0).u8(0).u8(0).u8(0).u8(0).u8(255).u8(0).u8(0).u8(0).u8(0).u8(0).u8(0).f32(0).u8(0);
    Loaded l;
    load(l, make_file(cat({object(13, m), group_obj(1, {2})})));
    EXPECT_EQ(l.st, M3G_IO);
    EXPECT_NE(std::string(l.err).find("is a Material, not a Node"), std::string::npos) << l.err;
    Loaded h;
    load(h, make_file(group_obj(1, {1}))); /* the header */
    EXPECT_EQ(h.st, M3G_IO);
}

TEST_F(Loader, NanAndOtherBadFloats) {
    for (uint32_t bits : {0x7FC00000u, 0x7F800000u, 0xFF800000u, 0x80000000u, 0x00000001u}) {
        Bytes b = obj3d();
        b.u8(1); /* hasComponentTransform */
        float fb;
        memcpy(&fb, &bits, 4);
        b.f32(0).f32(0).f32(0).f32(1).f32(1).f32(1).f32(fb).f32(0).f32(0).f32(1);
        b.u8(0).u8(1).u8(1).u8(255).u32(0).u8(0).u32(0);
        Loaded l;
        load(l, make_file(object(9, b)));
        EXPECT_EQ(l.st, M3G_IO) << std::hex << bits;
        EXPECT_NE(std::string(l.err).find("orientationAngle"), std::string::npos) << l.err;
    }
}

TEST_F(Loader, BooleanTwo) {
    Bytes b = obj3d();
    b.u8(2);
    Loaded l;
    load(l, make_file(object(9, b)));
    EXPECT_EQ(l.st, M3G_IO);
    EXPECT_NE(std::string(l.err).find("hasComponentTransform"), std::string::npos) << l.err;
}

TEST_F(Loader, HugeDeclaredCountIsRefusedBeforeAllocating) {
    Bytes b = node_fields(obj3d());
    b.u32(0x40000000u); /* childCount */
    long before = alloc_stats().total_allocs;
    Loaded l;
    load(l, make_file(object(9, b)));
    EXPECT_EQ(l.st, M3G_IO);
    EXPECT_NE(std::string(l.err).find("childCount"), std::string::npos) << l.err;
    EXPECT_LT(alloc_stats().total_allocs - before, 20);
    /* user parameters and animation tracks too */
    Bytes p;
    p.u32(0).u32(0xFFFFFFF0u);
    Loaded l2;
    load(l2, make_file(object(9, p)));
    EXPECT_EQ(l2.st, M3G_IO);
    Bytes q;
    q.u32(0).u32(0).u32(1).u32(5).u32(0xFFFFFF00u);
    Loaded l3;
    load(l3, make_file(object(9, q)));
    EXPECT_EQ(l3.st, M3G_IO);
}

TEST_F(Loader, CompressedSectionLengthMustMatch) {
    std::vector<uint8_t> objs = group_obj(1);
    std::vector<uint8_t> f = make_file(objs, true);
    /* declare one byte more than inflates, fix the checksum */
    size_t pos = 12 + section(object(0, header_data(0))).size();
    f[pos + 5]++;
    uint32_t total = f[pos + 1] | f[pos + 2] << 8 | f[pos + 3] << 16 | (uint32_t)f[pos + 4] << 24;
    uint32_t a = adler32(adler32(0, Z_NULL, 0), &f[pos], total - 4);
    for (int k = 0; k < 4; k++) f[pos + total - 4 + k] = (uint8_t)(a >> (8 * k));
    Loaded l;
    load(l, f);
    EXPECT_EQ(l.st, M3G_IO);
    EXPECT_NE(std::string(l.err).find("UncompressedLength"), std::string::npos) << l.err;
    /* and a small allocation limit refuses it */
    m3g_loader_options o;
    m3g_loader_options_init(&o);
    o.allocation_limit = 4;
    Loaded s;
    load(s, make_file(objs, true), &o);
    EXPECT_EQ(s.st, M3G_IO);
    EXPECT_NE(std::string(s.err).find("allocation limit"), std::string::npos) << s.err;
}

TEST_F(Loader, EmptySectionsHoldNoObjects) {
    /* Group 2 in a raw section, an empty zlib section (UncompressedLength 0,
     * a stream of nothing), an empty raw section, then group 3 (child 2) in
     * a zlib section: the file loads and holds the two groups. */
    std::vector<uint8_t> empty_stream = zlib_stream({});
    std::vector<uint8_t> f =
        make_file_of_sections({section(group_obj(20)), raw_section(1, empty_stream, 0),
                               raw_section(0, {}, 0), section(group_obj(30, {2}), true)});
    Loaded l;
    load(l, f);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    ASSERT_EQ(l.count, 1);
    EXPECT_EQ(m3g_object_get_user_id(l.roots[0]), 30);
    m3g_node *child = nullptr;
    ASSERT_EQ(m3g_group_get_child(m3g_as_group(l.roots[0]), 0, &child), M3G_OK);
    EXPECT_EQ(m3g_object_get_user_id(M3G_OBJECT(child)), 20);
    /* a file whose only object section is an empty zlib one has no roots */
    Loaded only;
    load(only, make_file_of_sections({raw_section(1, empty_stream, 0)}));
    ASSERT_EQ(only.st, M3G_OK) << only.err;
    EXPECT_EQ(only.count, 0);

    /* still wrong: a stream that inflates to more or less than declared, or
     * is not one whole zlib stream */
    std::vector<uint8_t> group_stream = zlib_stream(group_obj(1));
    struct Bad {
        const char *what;
        std::vector<uint8_t> sec;
        const char *msg;
    } bad[] = {
        {"0 declared, data inside", raw_section(1, zlib_stream(group_obj(1)), 0),
         "more than the declared 0 bytes"},
        {"5 declared, nothing inside", raw_section(1, empty_stream, 5),
         "decompressed to 0 bytes, 5 declared"},
        {"no zlib stream at all", raw_section(1, {}, 0), "corrupt or truncated"},
        {"stream cut before its Adler-32",
         raw_section(1, std::vector<uint8_t>(empty_stream.begin(), empty_stream.end() - 2), 0),
         "corrupt or truncated"},
        {"a group's stream cut before its Adler-32, its full length declared",
         raw_section(1, std::vector<uint8_t>(group_stream.begin(), group_stream.end() - 4),
                     (uint32_t)group_obj(1).size()),
         "corrupt or truncated"},
        {"bytes after the stream", raw_section(1, cat({empty_stream, {0}}), 0),
         "after the end of the zlib stream"},
        {"raw section declaring 1 byte of none", raw_section(0, {}, 1), "1 declared, 0 stored"},
    };
    for (const Bad &b : bad) {
        SCOPED_TRACE(b.what);
        Loaded e;
        load(e, make_file_of_sections({section(group_obj(20)), b.sec}));
        EXPECT_EQ(e.st, M3G_IO);
        EXPECT_NE(std::string(e.err).find(b.msg), std::string::npos) << e.err;
        EXPECT_EQ(e.roots, nullptr);
    }
}

TEST_F(Loader, ObjectLengthMustBeConsumedExactly) {
    std::vector<uint8_t> g = group_obj(1);
    g[1]++;           /* length one more */
    g.push_back(0);   /* and a byte to cover it */
    Loaded l;
    load(l, make_file(g));
    EXPECT_EQ(l.st, M3G_IO);
    EXPECT_NE(std::string(l.err).find("Length"), std::string::npos) << l.err;
}

TEST_F(Loader, UnknownObjectTypeAndHeaderRules) {
    Loaded l;
    load(l, make_file(object(23, Bytes())));
    EXPECT_EQ(l.st, M3G_IO);
    EXPECT_NE(std::string(l.err).find("unknown object type 23"), std::string::npos) << l.err;
    Loaded h;
    load(h, make_file(object(0, header_data(0))));
    EXPECT_EQ(h.st, M3G_IO);
}

TEST_F(Loader, UserParameters) {
    struct Seen {
        int calls = 0;
        std::map<uint32_t, std::string> params;
        static m3g_status cb(void *ctx, m3g_object *, int count, const uint32_t *ids,
                             const uint8_t *const *data, const uint32_t *lengths) {
            Seen *s = static_cast<Seen *>(ctx);
            s->calls++;
            for (int i = 0; i < count; i++)
                s->params[ids[i]] = std::string((const char *)data[i], lengths[i]);
            return M3G_OK;
        }
    };
    Bytes b;
    b.u32(5).u32(0).u32(2).u32(10).u32(3).u8('a').u8('b').u8('c').u32(11).u32(0);
    Bytes g = node_fields(b);
    g.u32(0);
    Seen seen;
    m3g_loader_options o;
    m3g_loader_options_init(&o);
    o.user_parameters = Seen::cb;
    o.user_parameters_ctx = &seen;
    Loaded l;
    load(l, make_file(object(9, g)), &o);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    EXPECT_EQ(seen.calls, 1);
    EXPECT_EQ(seen.params[10], "abc");
    EXPECT_EQ(seen.params[11], "");

    Bytes d;
    d.u32(5).u32(0).u32(2).u32(10).u32(0).u32(10).u32(0);
    Bytes gd = node_fields(d);
    gd.u32(0);
    Loaded dup;
    load(dup, make_file(object(9, gd)), &o);
    EXPECT_EQ(dup.st, M3G_IO);
    EXPECT_NE(std::string(dup.err).find("duplicate user parameter id 10"), std::string::npos) << dup.err;
}

TEST_F(Loader, ExternalReferencesLoopsAndCache) {
    /* a.m3g references b.m3g twice; b references a: a loop */
    struct Mem {
        std::map<std::string, std::vector<uint8_t>> files;
        std::map<std::string, int> asked;
        static m3g_status resolve(void *ctx, const char *uri, m3g_loader_blob *out) {
            Mem *m = static_cast<Mem *>(ctx);
            m->asked[uri]++;
            auto it = m->files.find(uri);
            if (it == m->files.end()) return M3G_IO;
            out->data = it->second.data();
            out->size = it->second.size();
            return M3G_OK;
        }
    };
    Bytes ref_b;
    ref_b.str("b.m3g");
    Mem mem;
    mem.files["b.m3g"] = make_file(group_obj(77));
    m3g_loader_options o;
    m3g_loader_options_init(&o);
    o.resolve = Mem::resolve;
    o.resolve_ctx = &mem;
    /* 2, 3: references to b; 4: group with children 2 and 3 would be the same node twice,
     * so use them as alignment-free separate uses: group 4 child 2 */
    Loaded l;
    load(l, make_file(cat({object(255, ref_b), object(255, ref_b), group_obj(1, {2})})), &o);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    EXPECT_EQ(mem.asked["b.m3g"], 1);
    ASSERT_EQ(l.count, 1); /* index 3 is the same object as index 2, now referenced */
    m3g_node *child = nullptr;
    ASSERT_EQ(m3g_group_get_child(m3g_as_group(l.roots[0]), 0, &child), M3G_OK);
    EXPECT_EQ(m3g_object_get_user_id(M3G_OBJECT(child)), 77);

    Bytes ref_a;
    ref_a.str("a.m3g");
    mem.files["a.m3g"] = make_file(cat({object(255, ref_b)}));
    mem.files["b.m3g"] = make_file(cat({object(255, ref_a)}));
    Loaded loop;
    load(loop, mem.files["a.m3g"], &o);
    EXPECT_EQ(loop.st, M3G_IO);
    EXPECT_NE(std::string(loop.err).find("reference loop"), std::string::npos) << loop.err;

    Loaded noresolver;
    load(noresolver, make_file(object(255, ref_b)));
    EXPECT_EQ(noresolver.st, M3G_IO);
}

TEST_F(Loader, FileResolverRefusesEscapes) {
    char dir[] = "/tmp/m3g_loader_testXXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    std::string d = dir;
    auto write = [&](const std::string &name, const std::vector<uint8_t> &bytes) {
        FILE *f = fopen((d + "/" + name).c_str(), "wb");
        ASSERT_NE(f, nullptr);
        fwrite(bytes.data(), 1, bytes.size(), f);
        fclose(f);
    };
    write("inner.m3g", make_file(group_obj(5)));
    for (const char *uri : {"inner.m3g", "a/../inner.m3g", "./inner.m3g", "/etc/passwd",
                            "../inner.m3g", "file:inner.m3g", "C:inner.m3g", "a\\inner.m3g",
                            "a//inner.m3g", "", "loop.m3g", "outer.m3g", "./outer.m3g"}) {
        Bytes r;
        r.str(uri);
        write("outer.m3g", make_file(object(255, r)));
        Bytes self;
        self.str("loop.m3g");
        write("loop.m3g", make_file(object(255, self)));
        Loaded l;
        l.st = m3g_loader_load_file((d + "/outer.m3g").c_str(), nullptr, &l.roots, &l.count, l.err,
                                    sizeof l.err);
        std::string u = uri;
        if (u == "inner.m3g" || u == "a/../inner.m3g" || u == "./inner.m3g") {
            ASSERT_EQ(l.st, M3G_OK) << uri << ": " << l.err;
            EXPECT_EQ(m3g_object_get_user_id(l.roots[0]), 5);
        } else {
            EXPECT_EQ(l.st, M3G_IO) << uri;
            if (u == "outer.m3g" || u == "./outer.m3g") { /* back to the top file itself */
                EXPECT_NE(std::string(l.err).find("reference loop"), std::string::npos) << l.err;
            }
        }
    }
    for (const char *n : {"inner.m3g", "outer.m3g", "loop.m3g"}) remove((d + "/" + n).c_str());
    rmdir(dir);
}

/* ---- external references relative to the referencing file ---------------- */

/* A temporary folder tree, removed (files, then folders) at the end. */
struct TempTree {
    std::string root;
    std::vector<std::string> files, dirs, fifos;
    TempTree() {
        char d[] = "/tmp/m3g_loader_treeXXXXXX";
        EXPECT_NE(mkdtemp(d), nullptr);
        root = d;
    }
    void mkdir(const std::string &rel) {
        EXPECT_EQ(::mkdir((root + "/" + rel).c_str(), 0700), 0) << rel;
        dirs.insert(dirs.begin(), rel);
    }
    void write(const std::string &rel, const std::vector<uint8_t> &bytes) {
        FILE *f = fopen((root + "/" + rel).c_str(), "wb");
        ASSERT_NE(f, nullptr) << rel;
        fwrite(bytes.data(), 1, bytes.size(), f);
        fclose(f);
        files.push_back(rel);
    }
    void symlink(const std::string &rel, const std::string &target) {
        EXPECT_EQ(::symlink(target.c_str(), (root + "/" + rel).c_str()), 0) << rel;
        files.push_back(rel);
    }
    void fifo(const std::string &rel) {
        EXPECT_EQ(::mkfifo((root + "/" + rel).c_str(), 0600), 0) << rel;
        files.push_back(rel);
        fifos.push_back(root + "/" + rel);
    }
    /* Loads in a thread: a load that does not come back within 10 s (it
     * blocks on a FIFO, a regression) fails the test, and the FIFOs are
     * opened for writing (an open that waits for a writer then returns). */
    void load(Loaded &l, const std::string &rel, const m3g_loader_options *o = nullptr) {
        std::atomic<bool> done(false);
        std::string path = root + "/" + rel;
        std::thread th([&] {
            l.st = m3g_loader_load_file(path.c_str(), o, &l.roots, &l.count, l.err, sizeof l.err);
            done = true;
        });
        auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (!done && std::chrono::steady_clock::now() < until)
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        if (!done) {
            ADD_FAILURE() << rel << ": the load blocked";
            for (int i = 0; i < 500 && !done; i++) {
                for (auto &f : fifos) {
                    int fd = ::open(f.c_str(), O_WRONLY | O_NONBLOCK);
                    if (fd >= 0) ::close(fd);
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
            if (!done) { /* blocked on something else (a tty): do not hang the suite */
                fprintf(stderr, "%s: the load still blocks, giving up\n", rel.c_str());
                std::_Exit(1);
            }
        }
        th.join();
    }
    ~TempTree() {
        for (auto &f : files) remove((root + "/" + f).c_str());
        for (auto &d : dirs) rmdir((root + "/" + d).c_str());
        rmdir(root.c_str());
    }
};

std::vector<uint8_t> ext_obj(const char *uri) {
    Bytes b;
    b.str(uri);
    return object(255, b);
}

/* Texture2D of image index `image` (identity, modulate, repeat, nearest). */
std::vector<uint8_t> texture_obj(uint32_t image, uint32_t user_id = 0) {
    Bytes b = obj3d(user_id);
    b.u8(0).u8(0).u32(image).u8(0).u8(0).u8(0).u8(M3G_FUNC_MODULATE);
    b.u8(M3G_WRAP_REPEAT).u8(M3G_WRAP_REPEAT).u8(M3G_FILTER_BASE_LEVEL).u8(M3G_FILTER_NEAREST);
    return object(17, b);
}

m3g_image2d *texture_image(m3g_object *o) {
    EXPECT_EQ(m3g_object_get_class(o), M3G_CLASS_TEXTURE2D);
    return m3g_texture2d_get_image(m3g_as_texture2d(o));
}

/* In-memory resolver that counts what it is asked for. */
struct CountingResolver {
    std::map<std::string, std::vector<uint8_t>> files;
    std::map<std::string, int> asked;
    static m3g_status resolve(void *ctx, const char *uri, m3g_loader_blob *out) {
        CountingResolver *m = static_cast<CountingResolver *>(ctx);
        m->asked[uri]++;
        auto it = m->files.find(uri);
        if (it == m->files.end()) return M3G_IO;
        out->data = it->second.data();
        out->size = it->second.size();
        return M3G_OK;
    }
    m3g_loader_options opts() {
        m3g_loader_options o;
        m3g_loader_options_init(&o);
        o.resolve = resolve;
        o.resolve_ctx = this;
        return o;
    }
};

TEST_F(Loader, NestedFileResolvesBesideItself) {
    TempTree t;
    t.mkdir("sub");
    /* sub/a.m3g: a texture of "b.png", which sits in sub/ only */
    t.write("sub/b.png", read_bytes("monkey_texture.png"));
    t.write("sub/a.m3g", make_file(cat({ext_obj("b.png"), texture_obj(2, 7)})));
    t.write("top.m3g", make_file(cat({ext_obj("sub/a.m3g")})));
    Loaded l;
    t.load(l, "top.m3g");
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    ASSERT_EQ(l.count, 1);
    EXPECT_EQ(m3g_object_get_user_id(l.roots[0]), 7);
    EXPECT_NE(texture_image(l.roots[0]), nullptr);

    /* the same through a custom resolver: it is asked for "sub/b.png" */
    CountingResolver mem;
    mem.files["sub/a.m3g"] = make_file(cat({ext_obj("b.png"), texture_obj(2, 7)}));
    mem.files["sub/b.png"] = read_bytes("monkey_texture.png");
    m3g_loader_options o = mem.opts();
    Loaded m;
    load(m, make_file(cat({ext_obj("sub/a.m3g")})), &o);
    ASSERT_EQ(m.st, M3G_OK) << m.err;
    EXPECT_EQ(mem.asked, (std::map<std::string, int>{{"sub/a.m3g", 1}, {"sub/b.png", 1}}));
}

TEST_F(Loader, SpellingsOfOneUriShareOneLoad) {
    /* "x.png", "./x.png", "sub/../x.png" and, from sub/a.m3g, "../x.png" and
     * "./../x.png": one request, one Image2D */
    CountingResolver mem;
    mem.files["x.png"] = read_bytes("monkey_texture.png");
    mem.files["sub/a.m3g"] = make_file(cat({ext_obj("../x.png"), ext_obj("./.././x.png"),
                                            texture_obj(2, 20), texture_obj(3, 21)}));
    /* 2..4 the spellings, 5 sub/a.m3g (its first root: texture 20), 6..8 textures */
    std::vector<uint8_t> top =
        make_file(cat({ext_obj("x.png"), ext_obj("./x.png"), ext_obj("sub/../x.png"),
                       ext_obj("sub/a.m3g"), texture_obj(2, 10), texture_obj(3, 11),
                       texture_obj(4, 12)}));
    m3g_loader_options o = mem.opts();
    Loaded l;
    load(l, top, &o);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    EXPECT_EQ(mem.asked, (std::map<std::string, int>{{"x.png", 1}, {"sub/a.m3g", 1}}));
    ASSERT_EQ(l.count, 4); /* texture 20 (from sub/a.m3g) and the three textures */
    m3g_image2d *img = texture_image(l.roots[0]);
    ASSERT_NE(img, nullptr);
    for (int i = 0; i < l.count; i++) EXPECT_EQ(texture_image(l.roots[i]), img) << i;

    /* the file resolver reads x.png once too (same tree on disk) */
    TempTree t;
    t.mkdir("sub");
    t.write("x.png", mem.files["x.png"]);
    t.write("sub/a.m3g", mem.files["sub/a.m3g"]);
    t.write("top.m3g", top);
    Loaded d;
    t.load(d, "top.m3g");
    ASSERT_EQ(d.st, M3G_OK) << d.err;
    ASSERT_EQ(d.count, 4);
    for (int i = 0; i < d.count; i++)
        EXPECT_EQ(texture_image(d.roots[i]), texture_image(d.roots[0])) << i;
}

TEST_F(Loader, DotDotMayNotLeaveTheTopFolder) {
    TempTree t;
    t.mkdir("sub");
    t.mkdir("sub/deep");
    t.write("x.png", read_bytes("monkey_texture.png"));
    struct Case {
        const char *file, *uri;
        bool ok;
    } cases[] = {
        {"sub/a.m3g", "../x.png", true},        /* sub/.. is the top folder */
        {"sub/a.m3g", "deep/../../x.png", true},
        {"sub/deep/a.m3g", "../../x.png", true},
        {"top.m3g", "sub/../x.png", true},
        {"sub/a.m3g", "../../x.png", false},    /* above the top folder */
        {"sub/deep/a.m3g", "../../../x.png", false},
        {"top.m3g", "../x.png", false},
        {"top.m3g", "sub/../../x.png", false},
        {"sub/a.m3g", "..", false},             /* folders, not files */
        {"sub/a.m3g", ".", false},
        {"sub/a.m3g", "/x.png", false},
        {"sub/a.m3g", "http://h/x.png", false},
        {"sub/a.m3g", "deep\\..\\x.png", false},
        {"sub/a.m3g", "deep//x.png", false},
    };
    for (const Case &c : cases) {
        SCOPED_TRACE(std::string(c.file) + " -> " + c.uri);
        t.write(c.file, make_file(cat({ext_obj(c.uri)})));
        std::string f = c.file;
        if (f != "top.m3g") t.write("top.m3g", make_file(cat({ext_obj(c.file)})));
        Loaded l;
        t.load(l, "top.m3g");
        if (c.ok) {
            ASSERT_EQ(l.st, M3G_OK) << l.err;
            ASSERT_EQ(l.count, 1);
            EXPECT_EQ(m3g_object_get_class(l.roots[0]), M3G_CLASS_IMAGE2D);
        } else {
            EXPECT_EQ(l.st, M3G_IO);
            EXPECT_NE(std::string(l.err).find(std::string("\"") + c.uri + "\""), std::string::npos)
                << l.err;
        }
    }
    /* the same refusal for a custom resolver, which is never asked */
    CountingResolver mem;
    mem.files["sub/a.m3g"] = make_file(cat({ext_obj("../../x.png")}));
    mem.files["x.png"] = read_bytes("monkey_texture.png");
    m3g_loader_options o = mem.opts();
    Loaded m;
    load(m, make_file(cat({ext_obj("sub/a.m3g")})), &o);
    EXPECT_EQ(m.st, M3G_IO);
    EXPECT_NE(std::string(m.err).find("climbs above the top file's folder"), std::string::npos)
        << m.err;
    EXPECT_EQ(mem.asked, (std::map<std::string, int>{{"sub/a.m3g", 1}}));
}

TEST_F(Loader, LoopsThroughNormalisedNamesAreRefused) {
    /* a.m3g -> sub/b.m3g -> ../a.m3g (= a.m3g) -> sub/b.m3g: a loop */
    CountingResolver mem;
    mem.files["a.m3g"] = make_file(cat({ext_obj("sub/b.m3g")}));
    mem.files["sub/b.m3g"] = make_file(cat({ext_obj("../a.m3g")}));
    m3g_loader_options o = mem.opts();
    Loaded l;
    load(l, mem.files["a.m3g"], &o);
    EXPECT_EQ(l.st, M3G_IO);
    EXPECT_NE(std::string(l.err).find("reference loop"), std::string::npos) << l.err;
    /* a file that references itself by another spelling */
    mem.files["sub/c.m3g"] = make_file(cat({ext_obj("../sub/./c.m3g")}));
    Loaded self;
    load(self, make_file(cat({ext_obj("sub/c.m3g")})), &o);
    EXPECT_EQ(self.st, M3G_IO);
    EXPECT_NE(std::string(self.err).find("reference loop through \"sub/c.m3g\""),
              std::string::npos)
        << self.err;
    /* from disk, the loop back to the top file is seen at once */
    TempTree t;
    t.mkdir("sub");
    t.write("a.m3g", mem.files["a.m3g"]);
    t.write("sub/b.m3g", mem.files["sub/b.m3g"]);
    Loaded d;
    t.load(d, "a.m3g");
    EXPECT_EQ(d.st, M3G_IO);
    EXPECT_NE(std::string(d.err).find("reference loop through \"a.m3g\""), std::string::npos)
        << d.err;
}

/* ---- what the file resolver opens ----------------------------------------- */

bool has(const Loaded &l, const std::string &what) {
    return std::string(l.err).find(what) != std::string::npos;
}

TEST_F(Loader, OnlyRegularFilesAreRead) {
    TempTree t;
    t.mkdir("sub");
    t.fifo("pipe.m3g");
    t.fifo("pipe.png");
    t.write("tex.png", read_bytes("monkey_texture.png"));
    /* the top file a FIFO: refused at once, not waited on */
    Loaded top;
    t.load(top, "pipe.m3g");
    EXPECT_EQ(top.st, M3G_IO);
    EXPECT_TRUE(has(top, "pipe.m3g\": not a regular file: a named pipe (FIFO)")) << top.err;
    EXPECT_EQ(top.roots, nullptr);
    /* references to a FIFO, as a .m3g file and as a PNG image */
    t.write("a.m3g", make_file(cat({ext_obj("pipe.m3g")})));
    t.write("b.m3g", make_file(cat({ext_obj("pipe.png"), texture_obj(2)})));
    for (const char *f : {"a.m3g", "b.m3g"}) {
        SCOPED_TRACE(f);
        Loaded l;
        t.load(l, f);
        EXPECT_EQ(l.st, M3G_IO);
        EXPECT_TRUE(has(l, "could not be resolved (not a regular file: a named pipe (FIFO))"))
            << l.err;
    }
    /* a folder, as the top file and as a reference */
    Loaded dir;
    t.load(dir, "sub");
    EXPECT_EQ(dir.st, M3G_IO);
    EXPECT_TRUE(has(dir, "not a regular file: a folder")) << dir.err;
    t.write("c.m3g", make_file(cat({ext_obj("sub")})));
    Loaded cref;
    t.load(cref, "c.m3g");
    EXPECT_EQ(cref.st, M3G_IO);
    EXPECT_TRUE(has(cref, "\"sub\" could not be resolved (not a regular file: a folder)"))
        << cref.err;
    /* a device as the top file */
    Loaded dev;
    dev.st = m3g_loader_load_file("/dev/null", nullptr, &dev.roots, &dev.count, dev.err,
                                  sizeof dev.err);
    EXPECT_EQ(dev.st, M3G_IO);
    EXPECT_TRUE(has(dev, "not a regular file: a character device")) << dev.err;
    /* a missing one says so */
    t.write("d.m3g", make_file(cat({ext_obj("gone.png"), texture_obj(2)})));
    Loaded gone;
    t.load(gone, "d.m3g");
    EXPECT_EQ(gone.st, M3G_IO);
    EXPECT_TRUE(has(gone, "\"gone.png\" could not be resolved (no such file)")) << gone.err;
    Loaded nofile;
    t.load(nofile, "nothing.m3g");
    EXPECT_EQ(nofile.st, M3G_IO);
    EXPECT_TRUE(has(nofile, "nothing.m3g\": no such file")) << nofile.err;
    /* and a regular file beside the FIFOs still loads */
    t.write("e.m3g", make_file(cat({ext_obj("tex.png"), texture_obj(2, 9)})));
    Loaded ok;
    t.load(ok, "e.m3g");
    ASSERT_EQ(ok.st, M3G_OK) << ok.err;
    ASSERT_EQ(ok.count, 1);
    EXPECT_NE(texture_image(ok.roots[0]), nullptr);
}

TEST_F(Loader, SymbolicLinksMayNotLeaveTheTopFolder) {
    /* root/top is the top file's folder; root/outside is not */
    TempTree t;
    t.mkdir("top");
    t.mkdir("top/sub");
    t.mkdir("outside");
    t.write("outside/secret.m3g", make_file(group_obj(666)));
    t.write("outside/secret.png", read_bytes("monkey_texture.png"));
    t.write("top/inner.m3g", make_file(group_obj(5)));
    t.write("top/sub/deep.m3g", make_file(group_obj(6)));
    t.write("top/tex.png", read_bytes("monkey_texture.png"));
    t.symlink("top/link.m3g", "../outside/secret.m3g");
    t.symlink("top/linkdir", "../outside");
    t.symlink("top/img.png", "../outside/secret.png");
    t.symlink("top/sub/out.m3g", "../../outside/secret.m3g");
    t.symlink("top/etc.m3g", "/etc/passwd");
    t.symlink("top/etcdir", "/etc");
    t.symlink("top/self", "/proc/self");
    t.symlink("top/environ.m3g", "/proc/self/environ");
    t.symlink("top/stdin.m3g", "/dev/stdin");
    t.symlink("top/tty.m3g", "/dev/tty");
    t.symlink("top/abs_out.m3g", t.root + "/outside/secret.m3g");
    /* links that stay inside the folder are followed */
    t.symlink("top/alias.m3g", "inner.m3g");
    t.symlink("top/abs_in.m3g", t.root + "/top/inner.m3g");
    t.symlink("top/round.m3g", "../top/inner.m3g"); /* out and back in */
    t.symlink("top/subl", "sub");
    t.symlink("top/sub/up.m3g", "../inner.m3g");
    t.symlink("top/tex_alias.png", "tex.png");
    /* and broken ones are refused */
    t.symlink("top/dangling.m3g", "nothing.m3g");
    t.symlink("top/loop.m3g", "loop.m3g");
    t.symlink("top/here", ".");
    struct Case {
        const char *uri;
        int user_id;     /* of the loaded group; 0: refused */
        const char *why; /* in the message when refused; NULL: target may be missing */
        bool image = false;
    } cases[] = {
        {"link.m3g", 0, "a symbolic link leads out of the top file's folder"},
        {"linkdir/secret.m3g", 0, "a symbolic link leads out of the top file's folder"},
        {"img.png", 0, "a symbolic link leads out of the top file's folder", true},
        {"sub/out.m3g", 0, "a symbolic link leads out of the top file's folder"},
        {"abs_out.m3g", 0, "a symbolic link leads out of the top file's folder"},
        {"etc.m3g", 0, access("/etc/passwd", F_OK) == 0 ? "leads out" : nullptr},
        {"etcdir/passwd", 0, access("/etc/passwd", F_OK) == 0 ? "leads out" : nullptr},
        {"self/environ", 0, access("/proc/self/environ", F_OK) == 0 ? "leads out" : nullptr},
        {"environ.m3g", 0, access("/proc/self/environ", F_OK) == 0 ? "leads out" : nullptr},
        {"stdin.m3g", 0, nullptr},
        {"tty.m3g", 0, nullptr},
        {"dangling.m3g", 0, "(no such file)"},
        {"loop.m3g", 0, "loop of links"},
        {"here", 0, "not a regular file: a folder"},
        {"alias.m3g", 5, nullptr},
        {"abs_in.m3g", 5, nullptr},
        {"round.m3g", 5, nullptr},
        {"subl/deep.m3g", 6, nullptr},
        {"sub/up.m3g", 5, nullptr},
        {"tex_alias.png", 1, nullptr, true},
    };
    for (const Case &c : cases) {
        SCOPED_TRACE(c.uri);
        if (c.image)
            t.write("top/top.m3g", make_file(cat({ext_obj(c.uri), texture_obj(2, 9)})));
        else
            t.write("top/top.m3g", make_file(cat({ext_obj(c.uri)})));
        Loaded l;
        t.load(l, "top/top.m3g");
        if (c.user_id) {
            ASSERT_EQ(l.st, M3G_OK) << l.err;
            ASSERT_EQ(l.count, 1);
            if (c.image)
                EXPECT_NE(texture_image(l.roots[0]), nullptr);
            else
                EXPECT_EQ(m3g_object_get_user_id(l.roots[0]), c.user_id);
        } else {
            EXPECT_EQ(l.st, M3G_IO);
            EXPECT_EQ(l.roots, nullptr);
            EXPECT_TRUE(has(l, std::string("\"") + c.uri + "\" could not be resolved")) << l.err;
            if (c.why) {
                EXPECT_TRUE(has(l, c.why)) << l.err;
            }
        }
    }
    /* the top file may be anywhere, through a link too; its folder as given
     * is the top folder (here outside/, where the references are missing) */
    t.write("top/top.m3g", make_file(cat({ext_obj("inner.m3g")})));
    t.symlink("toplink", "top");
    Loaded via_dir;
    t.load(via_dir, "toplink/top.m3g");
    ASSERT_EQ(via_dir.st, M3G_OK) << via_dir.err;
    EXPECT_EQ(m3g_object_get_user_id(via_dir.roots[0]), 5);
    t.symlink("outside/top_alias.m3g", "../top/top.m3g");
    Loaded via_file;
    t.load(via_file, "outside/top_alias.m3g");
    EXPECT_EQ(via_file.st, M3G_IO);
    EXPECT_TRUE(has(via_file, "\"inner.m3g\" could not be resolved (no such file)"))
        << via_file.err;
}

TEST_F(Loader, NullArguments) {
    m3g_object **roots;
    int n;
    EXPECT_EQ(m3g_loader_load(nullptr, 5, nullptr, &roots, &n, nullptr, 0), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_loader_load(kIdent, 12, nullptr, nullptr, &n, nullptr, 0), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_loader_load(nullptr, 0, nullptr, &roots, &n, nullptr, 0), M3G_IO);
    EXPECT_EQ(m3g_loader_load_file(nullptr, nullptr, &roots, &n, nullptr, 0), M3G_NULL_POINTER);
    m3g_loader_free_roots(nullptr, 0);
}

/* ---- the choices of semantics 8.5, pinned with hand-made files ------------ */

std::vector<uint8_t> vertex_array_obj(int size, int comps, int enc, int count,
                                      const std::vector<int> &vals) {
    Bytes b = obj3d();
    b.u8(size).u8(comps).u8(enc).u16(count);
    for (int v : vals) size == 1 ? b.u8(v & 0xFF) : b.u16(v & 0xFFFF);
    return object(20, b);
}

TEST_F(Loader, VertexArrayDeltaIsPerComponent) {
    /* 3 vertices, 2 components: (1,10) (+1,+10) (+1,-30) -> (1,10) (2,20) (3,-10) */
    Loaded l;
    load(l, make_file(vertex_array_obj(2, 2, 1, 3, {1, 10, 1, 10, 1, -30})));
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    int16_t v[6];
    ASSERT_EQ(m3g_vertex_array_get_shorts(m3g_as_vertex_array(l.roots[0]), 0, 3, v, 6), M3G_OK);
    EXPECT_EQ(std::vector<int>(v, v + 6), (std::vector<int>{1, 10, 2, 20, 3, -10}));
    /* bytes wrap around: 127 + 2 -> -127 */
    Loaded b;
    load(b, make_file(vertex_array_obj(1, 2, 1, 2, {127, 0, 2, 0xFF})));
    ASSERT_EQ(b.st, M3G_OK) << b.err;
    int8_t w[4];
    ASSERT_EQ(m3g_vertex_array_get_bytes(m3g_as_vertex_array(b.roots[0]), 0, 2, w, 4), M3G_OK);
    EXPECT_EQ(std::vector<int>(w, w + 4), (std::vector<int>{127, 0, -127, -1}));
    /* component size 3 is an error */
    Loaded bad;
    load(bad, make_file(vertex_array_obj(3, 2, 0, 1, {0, 0, 0, 0, 0, 0})));
    EXPECT_EQ(bad.st, M3G_IO);
    EXPECT_NE(std::string(bad.err).find("componentSize"), std::string::npos) << bad.err;
}

TEST_F(Loader, BackgroundClearFlagsInSpecOrder) {
    Bytes b = obj3d();
    b.u8(1).u8(2).u8(3).u8(4); /* RGBA */
    b.u32(0).u8(32).u8(32).u32(0).u32(0).u32(0).u32(0);
    b.u8(1).u8(0); /* depthClearEnabled = true, colorClearEnabled = false */
    Loaded l;
    load(l, make_file(object(4, b)));
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    m3g_background *bg = m3g_as_background(l.roots[0]);
    EXPECT_TRUE(m3g_background_is_depth_clear_enabled(bg));
    EXPECT_FALSE(m3g_background_is_color_clear_enabled(bg));
    EXPECT_EQ(m3g_background_get_color(bg), 0x04010203u);
}

TEST_F(Loader, AppearanceLayerIsSigned) {
    Bytes b = obj3d();
    b.u8(0xFE).u32(0).u32(0).u32(0).u32(0).u32(0); /* layer -2 */
    Loaded l;
    load(l, make_file(object(3, b)));
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    EXPECT_EQ(m3g_appearance_get_layer(m3g_as_appearance(l.roots[0])), -2);
}

TEST_F(Loader, MorphingMeshInitialWeightsAreApplied) {
    /* 2: positions, 3: base VB, 4: target VB, 5: strip, 6: morphing mesh */
    auto vb = [](uint32_t positions) {
        Bytes b = obj3d();
        b.u8(255).u8(255).u8(255).u8(255).u32(positions).f32(0).f32(0).f32(0).f32(1);
        b.u32(0).u32(0).u32(0);
        return object(21, b);
    };
    Bytes tsa = obj3d();
    tsa.u8(0).u32(0).u32(1).u32(3);
    Bytes mm = node_fields(obj3d(9));
    mm.u32(3).u32(1).u32(5).u32(0); /* vertexBuffer, 1 submesh (strip 5, no appearance) */
    mm.u32(1).u32(4).f32(0.25f);    /* one target, weight 0.25 */
    Loaded l;
    load(l, make_file(cat({vertex_array_obj(2, 3, 0, 3, {0, 0, 0, 1, 0, 0, 0, 1, 0}), vb(2), vb(2),
                           object(11, tsa), object(15, mm)})));
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    ASSERT_EQ(l.count, 1);
    m3g_morphing_mesh *m = m3g_as_morphing_mesh(l.roots[0]);
    ASSERT_NE(m, nullptr);
    float w = 0;
    ASSERT_EQ(m3g_morphing_mesh_get_weights(m, &w, 1), M3G_OK);
    EXPECT_FLOAT_EQ(w, 0.25f);
    EXPECT_EQ(m3g_object_get_user_id(l.roots[0]), 9);
}

TEST_F(Loader, KeyframeEncodingsAndAnimationReferences) {
    /* 2: sequence (encoding 1: bias 10, scale 255 -> value = 10 + q), 3: controller,
     * 4: track (TRANSLATION), 5: group animated by it */
    Bytes ks = obj3d();
    ks.u8(176).u8(192).u8(1).u32(100).u32(0).u32(1).u32(3).u32(2);
    ks.f32(10).f32(10).f32(10).f32(255).f32(255).f32(255);
    ks.u32(0).u8(0).u8(1).u8(2).u32(100).u8(100).u8(101).u8(102);
    Bytes ac = obj3d();
    ac.f32(2).f32(1).u32(0).u32(0).f32(0).u32(0); /* speed 2, weight 1, always active */
    Bytes tr = obj3d();
    tr.u32(2).u32(3).u32(275);
    Bytes g;
    g.u32(0).u32(1).u32(4).u32(0); /* one animation track: 4 */
    g = node_fields(g);
    g.u32(0);
    Loaded l;
    load(l, make_file(cat({object(19, ks), object(1, ac), object(2, tr), object(9, g)})));
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    ASSERT_EQ(l.count, 1);
    m3g_object *grp = l.roots[0];
    int32_t v;
    ASSERT_EQ(m3g_object_animate(grp, 25, &v), M3G_OK); /* sequence time 50: halfway */
    float t[3];
    ASSERT_EQ(m3g_transformable_get_translation(m3g_as_transformable(grp), t, 3), M3G_OK);
    EXPECT_NEAR(t[0], 60, 1e-3);
    EXPECT_NEAR(t[1], 61, 1e-3);
    EXPECT_NEAR(t[2], 62, 1e-3);
    /* an unknown keyframe encoding */
    Bytes bad = obj3d();
    bad.u8(176).u8(192).u8(3).u32(100).u32(0).u32(0).u32(1).u32(1);
    Loaded b;
    load(b, make_file(object(19, bad)));
    EXPECT_EQ(b.st, M3G_IO);
    EXPECT_NE(std::string(b.err).find("encoding"), std::string::npos) << b.err;
}

/* The file with every section stored uncompressed (same objects), so that
 * corruption reaches the object readers behind a valid checksum. */
std::vector<uint8_t> uncompressed_copy(const std::vector<uint8_t> &d) {
    std::vector<std::vector<uint8_t>> sections;
    size_t pos = 12;
    while (pos + 13 <= d.size()) {
        uint32_t total = d[pos + 1] | d[pos + 2] << 8 | d[pos + 3] << 16 | (uint32_t)d[pos + 4] << 24;
        uint32_t ulen = d[pos + 5] | d[pos + 6] << 8 | d[pos + 7] << 16 | (uint32_t)d[pos + 8] << 24;
        std::vector<uint8_t> objs(ulen);
        if (d[pos] == 1) {
            uLongf n = ulen;
            EXPECT_EQ(uncompress(objs.data(), &n, &d[pos + 9], total - 13), Z_OK);
        } else {
            memcpy(objs.data(), &d[pos + 9], ulen);
        }
        sections.push_back(objs);
        pos += total;
    }
    size_t total = 12;
    for (auto &s : sections) total += s.size() + 13;
    /* header: TotalFileSize at object offset 5 + 3 */
    std::vector<uint8_t> &h = sections[0];
    for (int k = 0; k < 4; k++) h[5 + 3 + k] = (uint8_t)(total >> (8 * k));
    std::vector<uint8_t> out(kIdent, kIdent + 12);
    for (auto &s : sections) {
        std::vector<uint8_t> sec = section(s);
        out.insert(out.end(), sec.begin(), sec.end());
    }
    return out;
}

void fix_checksums(std::vector<uint8_t> &c) {
    size_t pos = 12;
    while (pos + 13 <= c.size()) {
        uint32_t total = c[pos + 1] | c[pos + 2] << 8 | c[pos + 3] << 16 | (uint32_t)c[pos + 4] << 24;
        if (total < 13 || total > c.size() - pos) break;
        uint32_t a = adler32(adler32(0, Z_NULL, 0), &c[pos], total - 4);
        for (int k = 0; k < 4; k++) c[pos + total - 4 + k] = (uint8_t)(a >> (8 * k));
        pos += total;
    }
}

TEST_F(Loader, CorruptedObjectsOfRealFilesFailCleanly) {
    DirResolver res;
    m3g_loader_options o;
    m3g_loader_options_init(&o);
    o.resolve = DirResolver::resolve;
    o.resolve_ctx = &res;
    for (const char *name : {"test.m3g", "robot.m3g", "kitune-miko.m3g", "scene.m3g"}) {
        std::vector<uint8_t> d = uncompressed_copy(read_bytes(name));
        {
            Loaded l;
            load(l, d, &o);
            ASSERT_EQ(l.st, M3G_OK) << name << ": " << l.err;
        }
        uint32_t seed = 12345;
        size_t stride = d.size() / 300 + 1;
        for (size_t i = 12; i < d.size(); i += stride) {
            std::vector<uint8_t> c = d;
            seed = seed * 1103515245u + 12345u;
            c[i] ^= (uint8_t)(1u << ((seed >> 16) & 7));
            if ((seed >> 20) & 1) c[i] = 0xFF;
            fix_checksums(c);
            Loaded l;
            load(l, c, &o);
            if (l.st != M3G_OK) {
                ASSERT_EQ(l.st, M3G_IO) << name << " byte " << i;
                ASSERT_EQ(l.roots, nullptr);
            }
        }
    }
}

TEST_F(Loader, UserIdsOfRealFiles) {
    /* the only non-zero user IDs in these files (read from their object data) */
    {
        Loaded l;
        load(l, read_bytes("test.m3g"));
        ASSERT_EQ(l.st, M3G_OK) << l.err;
        ASSERT_EQ(l.count, 1);
        m3g_object *t = find_object(l.roots[0], 269364576);
        ASSERT_NE(t, nullptr);
        EXPECT_EQ(m3g_object_get_class(t), M3G_CLASS_ANIMATION_TRACK);
    }
    {
        DirResolver res;
        m3g_loader_options o;
        m3g_loader_options_init(&o);
        o.resolve = DirResolver::resolve;
        o.resolve_ctx = &res;
        Loaded l;
        load(l, read_bytes("robot.m3g"), &o);
        ASSERT_EQ(l.st, M3G_OK) << l.err;
        m3g_object *sm = find_object(l.roots[0], 1);
        ASSERT_NE(sm, nullptr);
        EXPECT_EQ(m3g_object_get_class(sm), M3G_CLASS_SKINNED_MESH);
        EXPECT_EQ(m3g_object_get_user_id(l.roots[0]), 0);
    }
}

TEST_F(Loader, SkinnedMeshPastTheBoneCapIsIO) {
    /* 65536 distinct bones: the core refuses the last one with M3G_NO_MEMORY,
     * but nothing failed to allocate, so the file is refused (M3G_IO). Takes
     * a few seconds: the core looks bones up linearly. Indices: 2 positions,
     * 3 vertex buffer, 4 strips, 5.. bones, then the skeleton and the mesh. */
    const uint32_t bones = 65536;
    const uint32_t first_bone = 5, skeleton = first_bone + bones;
    std::vector<std::vector<uint8_t>> parts;
    parts.push_back(vertex_array_obj(2, 3, 0, 1, {0, 0, 0}));
    Bytes vb = obj3d();
    vb.u8(255).u8(255).u8(255).u8(255).u32(2).f32(0).f32(0).f32(0).f32(1).u32(0).u32(0).u32(0);
    parts.push_back(object(21, vb));
    Bytes tsa = obj3d();
    tsa.u8(0).u32(0).u32(1).u32(3);
    parts.push_back(object(11, tsa));
    std::vector<uint32_t> children;
    for (uint32_t b = 0; b < bones; b++) {
        parts.push_back(group_obj(0));
        children.push_back(first_bone + b);
    }
    parts.push_back(group_obj(0, children));
    Bytes sm = node_fields(obj3d());
    sm.u32(3).u32(1).u32(4).u32(0).u32(skeleton).u32(bones);
    for (uint32_t b = 0; b < bones; b++) sm.u32(first_bone + b).u32(0).u32(1).u32(1);
    parts.push_back(object(16, sm));
    std::vector<uint8_t> objs;
    for (auto &p : parts) objs.insert(objs.end(), p.begin(), p.end());
    const long failed_before = failed_allocations();
    Loaded l;
    load(l, make_file(objs));
    EXPECT_EQ(l.st, M3G_IO) << l.err;
    EXPECT_NE(std::string(l.err).find("65535 distinct bones"), std::string::npos) << l.err;
    EXPECT_EQ(failed_allocations(), failed_before);
}

/* ---- out of memory --------------------------------------------------------- */

/* Fails the first, second, ... allocation of run(l) (one failure per run)
 * until a run gets through without a failed allocation, which must load.
 * A run whose allocation failed and that then fails must fail with
 * M3G_NO_MEMORY (never M3G_IO: the file is fine) and an "out of memory while"
 * message, return no roots, and leave no block behind (a run that absorbs the
 * failure, as libpng does for an ancillary chunk, may load). */
template <class Run>
void sweep_out_of_memory(const char *what, Run run, long min_allocations = 10) {
    const long baseline = alloc_stats().live_blocks;
    long failed_runs = 0;
    for (long n = 0; n < 100000; n++) {
        const long failed_before = failed_allocations();
        bool hit;
        {
            Loaded l;
            fail_allocation_after(n);
            run(l);
            stop_failing_allocations();
            hit = failed_allocations() > failed_before;
            if (!hit) {
                ASSERT_EQ(l.st, M3G_OK) << what << ": " << l.err;
                EXPECT_GE(n, min_allocations) << what << ": the sweep went through few allocations";
                EXPECT_GT(failed_runs, 0) << what;
            } else if (l.st != M3G_OK) {
                failed_runs++;
                ASSERT_EQ(l.st, M3G_NO_MEMORY)
                    << what << ", allocation " << n << " failed: " << l.err;
                ASSERT_NE(std::string(l.err).find("out of memory while"), std::string::npos)
                    << what << ", allocation " << n << ": " << l.err;
                ASSERT_EQ(l.roots, nullptr) << what << ", allocation " << n;
                ASSERT_EQ(l.count, 0) << what << ", allocation " << n;
            }
        }
        ASSERT_EQ(alloc_stats().live_blocks, baseline) << what << ", allocation " << n << " leaked";
        if (!hit) return;
    }
    FAIL() << what << ": the sweep did not end";
}

/* In-memory resolver (allocates nothing through the m3g allocator). */
struct MemResolver {
    std::map<std::string, std::vector<uint8_t>> files;
    static m3g_status resolve(void *ctx, const char *uri, m3g_loader_blob *out) {
        MemResolver *m = static_cast<MemResolver *>(ctx);
        auto it = m->files.find(uri);
        if (it == m->files.end()) return M3G_IO;
        out->data = it->second.data();
        out->size = it->second.size();
        return M3G_OK;
    }
};

/* A user-parameter callback that keeps what it saw (no m3g allocations). */
struct ParamCount {
    int calls = 0;
    static m3g_status cb(void *ctx, m3g_object *, int, const uint32_t *, const uint8_t *const *,
                         const uint32_t *) {
        static_cast<ParamCount *>(ctx)->calls++;
        return M3G_OK;
    }
};

/* A compressed file with many kinds of objects: user parameters, explicit
 * strip indices, a morphing mesh, a keyframe sequence with a controller and
 * a track, two references to one external file, and a PNG reference.
 * Indices: 2 positions, 3 and 4 vertex buffers, 5 strips, 6 morphing mesh,
 * 7 sequence, 8 controller, 9 track, 10 and 11 b.m3g, 12 tex.png, 13 group. */
std::vector<uint8_t> kitchen_sink_file() {
    auto vb = [](uint32_t positions) {
        Bytes b = obj3d();
        b.u8(255).u8(255).u8(255).u8(255).u32(positions).f32(0).f32(0).f32(0).f32(1);
        b.u32(0).u32(0).u32(0);
        return object(21, b);
    };
    Bytes params; /* user ID 5, no tracks, two parameters */
    params.u32(5).u32(0).u32(2).u32(10).u32(3).u8('a').u8('b').u8('c').u32(11).u32(0);
    Bytes tsa = params;
    tsa.u8(129).u32(3).u8(0).u8(1).u8(2).u32(1).u32(3); /* explicit 8-bit indices */
    Bytes mm = node_fields(obj3d(9));
    mm.u32(3).u32(1).u32(5).u32(0); /* vertexBuffer 3, strip 5, no appearance */
    mm.u32(1).u32(4).f32(0.25f);    /* one target (4), weight 0.25 */
    Bytes ks = obj3d();
    ks.u8(176).u8(192).u8(1).u32(100).u32(0).u32(1).u32(3).u32(2);
    ks.f32(10).f32(10).f32(10).f32(255).f32(255).f32(255);
    ks.u32(0).u8(0).u8(1).u8(2).u32(100).u8(100).u8(101).u8(102);
    Bytes ac = obj3d();
    ac.f32(2).f32(1).u32(0).u32(0).f32(0).u32(0);
    Bytes tr = obj3d();
    tr.u32(7).u32(8).u32(275); /* sequence 7, controller 8, TRANSLATION */
    Bytes ref_b, ref_png;
    ref_b.str("b.m3g");
    ref_png.str("tex.png");
    Bytes g; /* group 13: user ID 1, track 9, one parameter, children 6 (mesh), 10 (b.m3g) */
    g.u32(1).u32(1).u32(9).u32(1).u32(20).u32(2).u8('x').u8('y');
    g = node_fields(g);
    g.u32(2).u32(6).u32(10);
    return make_file(cat({vertex_array_obj(2, 3, 0, 3, {0, 0, 0, 1, 0, 0, 0, 1, 0}), vb(2),
                          vb(2), object(11, tsa), object(15, mm), object(19, ks), object(1, ac),
                          object(2, tr), object(255, ref_b), object(255, ref_b),
                          object(255, ref_png), object(9, g)}),
                     true);
}

TEST_F(Loader, KitchenSinkFileLoads) {
    MemResolver mem;
    mem.files["b.m3g"] = make_file(cat({group_obj(77)}), true);
    mem.files["tex.png"] = read_bytes("monkey_texture.png");
    ParamCount pc;
    m3g_loader_options o;
    m3g_loader_options_init(&o);
    o.resolve = MemResolver::resolve;
    o.resolve_ctx = &mem;
    o.user_parameters = ParamCount::cb;
    o.user_parameters_ctx = &pc;
    Loaded l;
    load(l, kitchen_sink_file(), &o);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    EXPECT_EQ(pc.calls, 2);
    /* roots: the group (13) and the PNG image (12) nobody references; 11 is
     * the same object as 10, a child of 13 */
    EXPECT_EQ(l.count, 2);
}

TEST_F(Loader, OutOfMemoryAtEveryAllocationIsNoMemory) {
    for (const char *name : {"simple.m3g", "m3x_teapot.m3g" /* zlib */, "test.m3g",
                             "kitune-miko.m3g", "robot_texture.png"}) {
        std::vector<uint8_t> d = read_bytes(name);
        sweep_out_of_memory(name, [&](Loaded &l) { load(l, d); });
    }
}

TEST_F(Loader, OutOfMemoryInNestedFilesParametersAndZlibIsNoMemory) {
    MemResolver mem;
    mem.files["b.m3g"] = make_file(cat({group_obj(77)}), true);
    mem.files["tex.png"] = read_bytes("monkey_texture.png");
    ParamCount pc;
    m3g_loader_options o;
    m3g_loader_options_init(&o);
    o.resolve = MemResolver::resolve;
    o.resolve_ctx = &mem;
    o.user_parameters = ParamCount::cb;
    o.user_parameters_ctx = &pc;
    std::vector<uint8_t> d = kitchen_sink_file();
    sweep_out_of_memory("kitchen sink", [&](Loaded &l) { load(l, d, &o); });
}

TEST_F(Loader, OutOfMemoryInLoadFileIsNoMemory) {
    /* the file resolver: robot.m3g references robot_texture.png beside it */
    std::string path = data_dir() + "robot.m3g";
    sweep_out_of_memory("robot.m3g from disk", [&](Loaded &l) {
        l.st = m3g_loader_load_file(path.c_str(), nullptr, &l.roots, &l.count, l.err, sizeof l.err);
    });
}

TEST_F(Loader, CallbacksOutOfMemoryIsNoMemory) {
    Bytes ref;
    ref.str("x.m3g");
    struct Oom {
        static m3g_status resolve(void *, const char *, m3g_loader_blob *) { return M3G_NO_MEMORY; }
        static m3g_status params(void *, m3g_object *, int, const uint32_t *,
                                 const uint8_t *const *, const uint32_t *) {
            return M3G_NO_MEMORY;
        }
    };
    m3g_loader_options o;
    m3g_loader_options_init(&o);
    o.resolve = Oom::resolve;
    Loaded r;
    load(r, make_file(object(255, ref)), &o);
    EXPECT_EQ(r.st, M3G_NO_MEMORY);
    EXPECT_NE(std::string(r.err).find("out of memory while resolving"), std::string::npos) << r.err;
    EXPECT_EQ(r.roots, nullptr);

    Bytes b;
    b.u32(5).u32(0).u32(1).u32(10).u32(1).u8('a');
    Bytes g = node_fields(b);
    g.u32(0);
    m3g_loader_options_init(&o);
    o.user_parameters = Oom::params;
    Loaded p;
    load(p, make_file(object(9, g)), &o);
    EXPECT_EQ(p.st, M3G_NO_MEMORY);
    EXPECT_NE(std::string(p.err).find("out of memory while"), std::string::npos) << p.err;
    EXPECT_EQ(p.roots, nullptr);
}

TEST_F(Loader, AllocationLimitRefusalIsIONotNoMemory) {
    /* a file that asks for more than allocation_limit is refused (M3G_IO),
     * not an allocator failure: nothing failed to allocate */
    const long failed_before = failed_allocations();
    m3g_loader_options o;
    m3g_loader_options_init(&o);
    o.allocation_limit = 64 * 1024;
    auto expect_refused = [](const Loaded &l, const char *what) {
        EXPECT_EQ(l.st, M3G_IO) << what << ": " << l.err;
        EXPECT_NE(std::string(l.err).find("allocation limit"), std::string::npos)
            << what << ": " << l.err;
        EXPECT_EQ(std::string(l.err).find("out of memory"), std::string::npos)
            << what << ": " << l.err;
        EXPECT_EQ(l.roots, nullptr) << what;
    };
    {
        /* a mutable 512x512 RGBA Image2D: 1 MiB of pixels */
        Bytes img = obj3d();
        img.u8(M3G_RGBA).u8(1).u32(512).u32(512);
        Loaded l;
        load(l, make_file(object(10, img)), &o);
        expect_refused(l, "Image2D");
    }
    {
        /* a compressed section that inflates past the limit */
        std::vector<uint8_t> objs;
        while (objs.size() <= o.allocation_limit) {
            std::vector<uint8_t> g = group_obj(1);
            objs.insert(objs.end(), g.begin(), g.end());
        }
        Loaded l;
        load(l, make_file(objs, true), &o);
        expect_refused(l, "compressed section");
    }
    {
        /* a PNG that decodes past the limit, directly and referenced */
        std::vector<uint8_t> png = read_bytes("robot_texture.png");
        m3g_loader_options small = o;
        small.allocation_limit = 1024;
        Loaded l;
        load(l, png, &small);
        expect_refused(l, "PNG");
        MemResolver mem;
        mem.files["tex.png"] = png;
        small.resolve = MemResolver::resolve;
        small.resolve_ctx = &mem;
        Bytes ref;
        ref.str("tex.png");
        Loaded r;
        load(r, make_file(object(255, ref)), &small);
        expect_refused(r, "referenced PNG");
    }
    {
        /* a file on disk larger than the limit */
        m3g_loader_options small = o;
        small.allocation_limit = 1024;
        Loaded l;
        l.st = m3g_loader_load_file((data_dir() + "robot.m3g").c_str(), &small, &l.roots,
                                    &l.count, l.err, sizeof l.err);
        expect_refused(l, "load_file");
    }
    EXPECT_EQ(failed_allocations(), failed_before);
}


/* ---- zlib sections inflated while parsed (issue 14) ------------------------------ */

/* The loader's own memory at its peak (the peak of the counting allocator
 * during the load less what the loaded objects still hold after it). */
size_t loader_extra_bytes(const std::vector<uint8_t> &d, Loaded &l) {
    alloc_stats().peak_bytes = alloc_stats().live_bytes;
    size_t before = alloc_stats().live_bytes;
    load(l, d);
    size_t peak = alloc_stats().peak_bytes - before, kept = alloc_stats().live_bytes - before;
    return peak - kept;
}

TEST_F(Loader, ZlibFilesAreParsedWithUnderTwiceTheFileSizeOfWorkingMemory) {
    /* The whole inflated section was held while the objects were built:
     * kitune-miko.m3g (235 KiB, a 768 KiB image inside) needed 3.9x its size
     * beyond the objects, test.m3g 2.1x. Now only the current object (a
     * large image not even that) and zlib's state are (about 40 KiB, so a
     * file of a few KiB, m3x_teapot.m3g, is over 2x). */
    for (const char *name : {"kitune-miko.m3g", "test.m3g"}) {
        std::vector<uint8_t> d = read_bytes(name);
        Loaded l;
        size_t extra = loader_extra_bytes(d, l);
        ASSERT_EQ(l.st, M3G_OK) << name << ": " << l.err;
        EXPECT_LE(extra, 2 * d.size()) << name;
    }
}

/* An immutable Image2D object (types 10) of w x h `format` with the given
 * pixels, or palette + indices. */
std::vector<uint8_t> image_obj(int format, uint32_t w, uint32_t h,
                               const std::vector<uint8_t> &palette,
                               const std::vector<uint8_t> &pixels, Bytes o3d = obj3d()) {
    Bytes b = o3d;
    b.u8(format).u8(0).u32(w).u32(h).u32((uint32_t)palette.size()).raw(palette);
    b.u32((uint32_t)pixels.size()).raw(pixels);
    return object(10, b);
}

std::vector<uint8_t> pattern(size_t n, unsigned mul) {
    std::vector<uint8_t> v(n);
    for (size_t i = 0; i < n; i++) v[i] = (uint8_t)(i * mul + i / 251);
    return v;
}

TEST_F(Loader, LargeImagesInZlibSectionsLoadTheirPixels) {
    /* 128 x 128 RGB is 48 KiB of pixels, more than the loader inflates at a
     * time: they go straight into the image. A palette image, and one whose
     * user parameter alone is that large, are read whole instead. */
    std::vector<uint8_t> rgb = pattern(128 * 128 * 3, 7);
    std::vector<uint8_t> palette = pattern(256 * 4, 13), indices = pattern(256 * 256, 5);
    Bytes big_param;
    std::vector<uint8_t> param = pattern(40000, 3);
    big_param.u32(0).u32(0).u32(1).u32(7).u32((uint32_t)param.size()).raw(param);
    struct Case {
        const char *what;
        std::vector<uint8_t> obj;
        int format, w, h;
        std::vector<uint8_t> want;
    } cases[] = {
        {"RGB", image_obj(M3G_RGB, 128, 128, {}, rgb), M3G_RGB, 128, 128, rgb},
        {"RGBA", image_obj(M3G_RGBA, 128, 96, {}, pattern(128 * 96 * 4, 11)), M3G_RGBA, 128, 96,
         pattern(128 * 96 * 4, 11)},
        {"palette", image_obj(M3G_RGBA, 256, 256, palette, indices), M3G_RGBA, 256, 256, {}},
        {"large user parameter", image_obj(M3G_RGB, 128, 128, {}, rgb, big_param), M3G_RGB, 128,
         128, rgb},
    };
    for (Case &c : cases) {
        SCOPED_TRACE(c.what);
        if (c.want.empty()) /* palette entry of each index */
            for (uint8_t i : indices) c.want.insert(c.want.end(), &palette[4 * i], &palette[4 * i + 4]);
        for (bool compress : {false, true}) {
            Loaded l;
            load(l, make_file(cat({c.obj, group_obj(3)}), compress));
            ASSERT_EQ(l.st, M3G_OK) << l.err;
            ASSERT_EQ(l.count, 2);
            m3g_image2d *img = m3g_as_image2d(l.roots[0]);
            ASSERT_NE(img, nullptr);
            EXPECT_FALSE(m3g_image2d_is_mutable(img));
            EXPECT_EQ(m3g_image2d_get_format(img), c.format);
            ASSERT_EQ(m3g_image2d_get_width(img), c.w);
            ASSERT_EQ(m3g_image2d_get_height(img), c.h);
            const uint8_t *px = m3g_image2d_get_pixels(img);
            EXPECT_TRUE(std::equal(c.want.begin(), c.want.end(), px)) << "compressed " << compress;
            EXPECT_EQ(m3g_object_get_user_id(l.roots[1]), 3);
        }
    }
    /* still wrong when streamed: pixels past the object, bytes after them */
    Bytes short_px = obj3d();
    short_px.u8(M3G_RGB).u8(0).u32(128).u32(128).u32(0).u32((uint32_t)rgb.size());
    short_px.raw(std::vector<uint8_t>(rgb.begin(), rgb.end() - 1));
    Bytes trailing = obj3d();
    trailing.u8(M3G_RGB).u8(0).u32(128).u32(128).u32(0).u32((uint32_t)rgb.size()).raw(rgb).u8(0);
    struct Bad {
        const char *what;
        std::vector<uint8_t> obj;
        const char *msg;
    } bad[] = {
        {"pixels past the object", object(10, short_px), "object data ends early"},
        {"a byte after the pixels", object(10, trailing), "its fields take"},
    };
    for (const Bad &b : bad) {
        SCOPED_TRACE(b.what);
        for (bool compress : {false, true}) {
            Loaded l;
            load(l, make_file(cat({b.obj, group_obj(3)}), compress));
            EXPECT_EQ(l.st, M3G_IO);
            EXPECT_NE(std::string(l.err).find(b.msg), std::string::npos) << l.err;
            EXPECT_NE(std::string(l.err).find("object 2 (Image2D)"), std::string::npos) << l.err;
        }
    }
}

TEST_F(Loader, AStreamFailureIsReportedBeforeAnObjectFailure) {
    /* The section used to be inflated whole before any object was read, so
     * a bad stream was what a file with both was refused for; it still is. */
    std::vector<uint8_t> objs = cat({group_obj(1), object(250, Bytes()), group_obj(2)});
    std::vector<uint8_t> z = zlib_stream(objs);
    std::vector<uint8_t> cut(z.begin(), z.end() - 4); /* no Adler-32 */
    Loaded a;
    load(a, make_file_of_sections({raw_section(1, cut, (uint32_t)objs.size())}));
    EXPECT_EQ(a.st, M3G_IO);
    EXPECT_NE(std::string(a.err).find("corrupt or truncated"), std::string::npos) << a.err;
    EXPECT_EQ(std::string(a.err).find("object"), std::string::npos) << a.err;
    Loaded more; /* declares one byte less than it inflates to */
    load(more, make_file_of_sections({raw_section(1, z, (uint32_t)objs.size() - 1)}));
    EXPECT_EQ(more.st, M3G_IO);
    EXPECT_NE(std::string(more.err).find("UncompressedLength"), std::string::npos) << more.err;
    /* with a whole stream, the object's failure */
    Loaded b;
    load(b, make_file(objs, true));
    EXPECT_EQ(b.st, M3G_IO);
    EXPECT_NE(std::string(b.err).find("unknown object type 250"), std::string::npos) << b.err;
}

/* kitune-miko.m3g with its zlib section's stream changed by `edit` (the
 * lengths, checksum and TotalFileSize fixed up), and what the section declares. */
std::vector<uint8_t> edit_zlib_section(const std::vector<uint8_t> &d,
                                       const std::function<void(std::vector<uint8_t> &, uint32_t &)> &edit) {
    size_t pos = 12;
    std::vector<std::vector<uint8_t>> sections;
    while (pos + 13 <= d.size()) {
        uint32_t total = d[pos + 1] | d[pos + 2] << 8 | d[pos + 3] << 16 | (uint32_t)d[pos + 4] << 24;
        uint32_t ulen = d[pos + 5] | d[pos + 6] << 8 | d[pos + 7] << 16 | (uint32_t)d[pos + 8] << 24;
        std::vector<uint8_t> stored(&d[pos + 9], &d[pos + total - 4]);
        if (d[pos] == 1) {
            edit(stored, ulen);
            sections.push_back(raw_section(1, stored, ulen));
        } else if (pos > 12) {
            sections.push_back(raw_section(0, stored, ulen));
        }
        pos += total;
    }
    return make_file_of_sections(sections);
}

TEST_F(Loader, TruncatedOrCorruptZlibStreamsOfARealFileFailWithTheirReasons) {
    std::vector<uint8_t> d = read_bytes("kitune-miko.m3g");
    /* the real file's header (not the test's) is lost by make_file_of_sections;
     * its objects are the same: it loads */
    {
        Loaded ok;
        load(ok, edit_zlib_section(d, [](std::vector<uint8_t> &, uint32_t &) {}));
        ASSERT_EQ(ok.st, M3G_OK) << ok.err;
    }
    struct Bad {
        std::string what;
        std::vector<uint8_t> file;
        const char *msg;
    };
    std::vector<Bad> bad;
    for (double at : {0.001, 0.3, 0.6, 0.9, 0.9999}) /* the image is in the middle */
        bad.push_back({"cut at " + std::to_string(at),
                       edit_zlib_section(d, [at](std::vector<uint8_t> &s, uint32_t &) {
                           s.resize((size_t)(s.size() * at));
                       }),
                       "zlib data is corrupt or truncated"});
    for (double at : {0.01, 0.35, 0.7})
        bad.push_back({"garbage at " + std::to_string(at),
                       edit_zlib_section(d, [at](std::vector<uint8_t> &s, uint32_t &) {
                           size_t i = (size_t)(s.size() * at);
                           for (size_t k = i; k < i + 64; k++) s[k] = (uint8_t)(k * 37);
                       }),
                       /* corrupt, or inflating to another length: a stream's reason */
                       "section 1, field "});
    bad.push_back({"declares a byte more",
                   edit_zlib_section(d, [](std::vector<uint8_t> &, uint32_t &u) { u++; }),
                   "UncompressedLength"});
    bad.push_back({"declares a byte less",
                   edit_zlib_section(d, [](std::vector<uint8_t> &, uint32_t &u) { u--; }),
                   "UncompressedLength"});
    bad.push_back({"a byte after the stream",
                   edit_zlib_section(d, [](std::vector<uint8_t> &s, uint32_t &) { s.push_back(0); }),
                   "after the end of the zlib stream"});
    for (const Bad &b : bad) {
        SCOPED_TRACE(b.what);
        std::string reason;
        {
            Loaded l;
            load(l, b.file);
            ASSERT_EQ(l.st, M3G_IO);
            ASSERT_NE(std::string(l.err).find(b.msg), std::string::npos) << l.err;
            EXPECT_EQ(std::string(l.err).find("object"), std::string::npos) << l.err;
            EXPECT_EQ(l.roots, nullptr);
            reason = l.err;
        }
        /* Every allocation failing in turn: out of memory, or the same
         * refusal when the failure came after it; never a leak. */
        const long baseline = alloc_stats().live_blocks;
        long n = 0, ran_out = 0;
        for (;; n++) {
            const long failed_before = failed_allocations();
            Loaded l;
            fail_allocation_after(n);
            load(l, b.file);
            stop_failing_allocations();
            bool hit = failed_allocations() > failed_before;
            if (hit && l.st == M3G_NO_MEMORY) {
                ran_out++;
                EXPECT_NE(std::string(l.err).find("out of memory while"), std::string::npos) << l.err;
            } else {
                ASSERT_EQ(l.st, M3G_IO) << "allocation " << n;
                ASSERT_EQ(std::string(l.err), reason) << "allocation " << n;
            }
            EXPECT_EQ(l.roots, nullptr);
            m3g_loader_free_roots(l.roots, l.count);
            l.roots = nullptr;
            l.count = 0;
            ASSERT_EQ(alloc_stats().live_blocks, baseline) << "allocation " << n << " leaked";
            if (!hit) break;
        }
        EXPECT_GT(ran_out, 0);
    }
}

} // namespace
