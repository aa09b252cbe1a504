/*
 * test_writer.cpp - the .m3g writer: for every class an object with
 * non-default values in every field, built through the public API, written
 * (raw and zlib), loaded back and compared field by field
 * (m3g_graph_compare.h); every real file of tests/data/m3g through
 * load -> write -> load; byte-for-byte determinism; the file structure
 * (header fields, section checksums) read back independently; external image
 * references; user parameters; and the error paths, including an
 * out-of-memory sweep over every allocation. Expected values are what the
 * test set or what the real files hold.
 */
#include "m3g_test_util.h"
#include "m3g_graph_compare.h"

extern "C" {
#include <m3g/writer.h>
#include <zlib.h>
}

#include <cstdio>
#include <fstream>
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
    Loaded() = default;
    Loaded(const Loaded &) = delete;
    ~Loaded() { m3g_loader_free_roots(roots, count); }
    std::vector<m3g_object *> list() const { return std::vector<m3g_object *>(roots, roots + count); }
};

struct Written {
    uint8_t *data = nullptr;
    size_t size = 0;
    m3g_status st = M3G_OK;
    char err[512] = {0};
    Written() = default;
    Written(const Written &) = delete;
    ~Written() { m3g_writer_free(data, size); }
    std::vector<uint8_t> bytes() const { return std::vector<uint8_t>(data, data + size); }
};

/* Supplies tests/data/m3g files, and "image.m3g"-style blobs from a map. */
struct Resolver {
    std::map<std::string, std::vector<uint8_t>> blobs;
    std::map<std::string, std::string> files; /* uri -> file in tests/data/m3g */
    std::map<std::string, int> asked;
    static m3g_status resolve(void *ctx, const char *uri, m3g_loader_blob *out) {
        Resolver *r = static_cast<Resolver *>(ctx);
        r->asked[uri]++;
        auto b = r->blobs.find(uri);
        if (b == r->blobs.end()) {
            auto f = r->files.find(uri);
            std::string name = f != r->files.end() ? f->second : uri;
            std::ifstream in(data_dir() + name, std::ios::binary);
            if (!in.good()) return M3G_IO;
            r->blobs[uri] = std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            b = r->blobs.find(uri);
        }
        out->data = b->second.data();
        out->size = b->second.size();
        return M3G_OK;
    }
    m3g_loader_options options() {
        m3g_loader_options o;
        m3g_loader_options_init(&o);
        o.resolve = resolve;
        o.resolve_ctx = this;
        return o;
    }
};

void write(Written &w, const std::vector<m3g_object *> &roots, const m3g_writer_options *o = nullptr) {
    w.st = m3g_writer_write(roots.data(), (int)roots.size(), o, &w.data, &w.size, w.err, sizeof w.err);
}

void load(Loaded &l, const uint8_t *d, size_t n, const m3g_loader_options *o = nullptr) {
    l.st = m3g_loader_load(d, n, o, &l.roots, &l.count, l.err, sizeof l.err);
}

m3g_writer_options opts(m3g_writer_compression c, int level = -1) {
    m3g_writer_options o;
    m3g_writer_options_init(&o);
    o.compression = c;
    o.zlib_level = level;
    return o;
}

void compare_roots(const std::vector<m3g_object *> &a, const std::vector<m3g_object *> &b,
                   GraphCompare *cmp = nullptr) {
    ASSERT_EQ(a.size(), b.size()) << "root count";
    GraphCompare local;
    GraphCompare &c = cmp ? *cmp : local;
    for (size_t i = 0; i < a.size(); i++) c.compare(a[i], b[i], "root[" + std::to_string(i) + "]");
}

/* write (raw and zlib) -> load -> compare with the originals. */
void round_trip(const std::vector<m3g_object *> &roots, const m3g_loader_options *lo = nullptr,
                const m3g_writer_options *base = nullptr) {
    for (m3g_writer_compression c : {M3G_WRITER_RAW, M3G_WRITER_ZLIB}) {
        SCOPED_TRACE(c == M3G_WRITER_RAW ? "raw" : "zlib");
        m3g_writer_options o = base ? *base : opts(c);
        o.compression = c;
        Written w;
        write(w, roots, &o);
        ASSERT_EQ(w.st, M3G_OK) << w.err;
        EXPECT_STREQ(w.err, "");
        Loaded l;
        load(l, w.data, w.size, lo);
        ASSERT_EQ(l.st, M3G_OK) << l.err;
        compare_roots(roots, l.list());
    }
}

uint32_t le32(const uint8_t *p) {
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

/* ---- the file read back with an independent parser ------------------------- */

struct Section {
    int scheme;
    std::vector<uint8_t> objects; /* decompressed */
};
struct ObjectRec {
    int type;
    std::vector<uint8_t> data;
};

/* Checks identifier, section lengths and Adler-32s; returns the sections. */
std::vector<Section> parse_sections(const std::vector<uint8_t> &f) {
    static const uint8_t ident[12] = {0xAB, 0x4A, 0x53, 0x52, 0x31, 0x38, 0x34, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
    std::vector<Section> out;
    EXPECT_GE(f.size(), 12u);
    EXPECT_EQ(memcmp(f.data(), ident, 12), 0);
    size_t pos = 12;
    while (pos + 13 <= f.size()) {
        Section s;
        s.scheme = f[pos];
        uint32_t total = le32(&f[pos + 1]), ulen = le32(&f[pos + 5]);
        EXPECT_LE(pos + total, f.size());
        if (pos + total > f.size()) return out;
        uint32_t sum = le32(&f[pos + total - 4]);
        EXPECT_EQ(adler32(adler32(0, Z_NULL, 0), &f[pos], total - 4), sum) << "section at " << pos;
        const uint8_t *stored = &f[pos + 9];
        size_t n = total - 13;
        if (s.scheme == 0) {
            EXPECT_EQ(ulen, n);
            s.objects.assign(stored, stored + n);
        } else {
            EXPECT_EQ(s.scheme, 1);
            s.objects.resize(ulen);
            uLongf dn = ulen;
            EXPECT_EQ(uncompress(s.objects.data(), &dn, stored, n), Z_OK);
            EXPECT_EQ(dn, ulen);
        }
        out.push_back(s);
        pos += total;
    }
    EXPECT_EQ(pos, f.size()) << "bytes after the last section";
    return out;
}

std::vector<ObjectRec> objects_of(const Section &s) {
    std::vector<ObjectRec> r;
    size_t pos = 0;
    while (pos + 5 <= s.objects.size()) {
        ObjectRec o;
        o.type = s.objects[pos];
        uint32_t len = le32(&s.objects[pos + 1]);
        o.data.assign(s.objects.begin() + pos + 5, s.objects.begin() + pos + 5 + len);
        r.push_back(o);
        pos += 5 + len;
    }
    EXPECT_EQ(pos, s.objects.size());
    return r;
}

class Writer : public M3GTest {};

/* ---- builders --------------------------------------------------------------- */

Ref<m3g_image2d> rgb_image(int w = 4, int h = 2, int seed = 0) {
    std::vector<uint8_t> px((size_t)w * h * 3);
    for (size_t i = 0; i < px.size(); i++) px[i] = (uint8_t)(i * 37 + seed);
    Ref<m3g_image2d> img;
    EXPECT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, w, h, px.data(), (int)px.size(), img.out()), M3G_OK);
    return img;
}

Ref<m3g_vertex_array> positions(int n = 4) {
    Ref<m3g_vertex_array> va;
    EXPECT_EQ(m3g_vertex_array_create(n, 3, 2, va.out()), M3G_OK);
    std::vector<int16_t> v((size_t)n * 3);
    for (size_t i = 0; i < v.size(); i++) v[i] = (int16_t)(i * 1000 - 7000);
    EXPECT_EQ(m3g_vertex_array_set_shorts(va, 0, n, v.data(), (int)v.size()), M3G_OK);
    return va;
}

Ref<m3g_vertex_buffer> vbuffer(m3g_vertex_array *pos) {
    Ref<m3g_vertex_buffer> vb;
    EXPECT_EQ(m3g_vertex_buffer_create(vb.out()), M3G_OK);
    const float bias[3] = {0.5f, -1.25f, 3.0f};
    EXPECT_EQ(m3g_vertex_buffer_set_positions(vb, pos, 0.125f, bias, 3), M3G_OK);
    m3g_vertex_buffer_set_default_color(vb, 0x80112233u);
    return vb;
}

Ref<m3g_triangle_strip_array> strip(int first = 0) {
    const int32_t lens[1] = {4};
    Ref<m3g_triangle_strip_array> t;
    EXPECT_EQ(m3g_triangle_strip_array_create_implicit(first, lens, 1, t.out()), M3G_OK);
    return t;
}

/* Non-default Node fields (and Transformable, Object3D user ID). */
void set_node(m3g_node *n, int32_t user_id) {
    m3g_object_set_user_id(M3G_OBJECT(n), user_id);
    m3g_transformable *t = M3G_TRANSFORMABLE(n);
    m3g_transformable_set_translation(t, 1.5f, -2.0f, 300.25f);
    m3g_transformable_set_scale(t, 2.0f, 0.5f, -3.0f);
    ASSERT_EQ(m3g_transformable_set_orientation(t, 33.0f, 0.2f, 1.0f, -0.5f), M3G_OK);
    m3g_transform m = from_rows({1, 0.5f, 0, 4, 0, 2, 0.25f, -5, 0, 0, 1, 6, 0, 0, 0, 1});
    ASSERT_EQ(m3g_transformable_set_transform(t, &m), M3G_OK);
    m3g_node_set_rendering_enable(n, 0);
    m3g_node_set_picking_enable(n, 0);
    ASSERT_EQ(m3g_node_set_alpha_factor(n, 51.0f / 255.0f), M3G_OK);
    m3g_node_set_scope(n, 0x12345678);
}

/* ---- one test per class ---------------------------------------------------- */

TEST_F(Writer, AnimationControllerEveryField) {
    Ref<m3g_animation_controller> c = make_controller();
    m3g_object_set_user_id(c.obj(), 11);
    ASSERT_EQ(m3g_animation_controller_set_weight(c, 0.75f), M3G_OK);
    ASSERT_EQ(m3g_animation_controller_set_active_interval(c, -100, 5000), M3G_OK);
    m3g_animation_controller_set_position(c, 3.25f, 1234);
    m3g_animation_controller_set_speed(c, -2.5f, 1234);
    round_trip({c.obj()});
    Written w;
    write(w, {c.obj()});
    Loaded l;
    load(l, w.data, w.size);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    m3g_animation_controller *b = m3g_as_animation_controller(l.roots[0]);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(m3g_animation_controller_get_speed(b), -2.5f);
    EXPECT_EQ(m3g_animation_controller_get_weight(b), 0.75f);
    EXPECT_EQ(m3g_animation_controller_get_active_interval_start(b), -100);
    EXPECT_EQ(m3g_animation_controller_get_active_interval_end(b), 5000);
    EXPECT_EQ(m3g_animation_controller_get_ref_world_time(b), 1234);
    EXPECT_EQ(m3g_animation_controller_get_position(b, 1234), 3.25f);
    EXPECT_EQ(m3g_object_get_user_id(l.roots[0]), 11);
}

TEST_F(Writer, AnimationTrackAndObject3DTracks) {
    Ref<m3g_group> g = make_group();
    m3g_object_set_user_id(g.obj(), -7);
    Ref<m3g_keyframe_sequence> s = make_seq(3, 3, M3G_LINEAR);
    key(s, 0, 0, {1, 2, 3});
    key(s, 1, 40, {-4, 5.5f, 6});
    key(s, 2, 90, {7, 8, -9.75f});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, 100), M3G_OK);
    Ref<m3g_keyframe_sequence> q = make_seq(2, 4, M3G_SLERP);
    key(q, 0, 0, {0, 0, 0, 1});
    key(q, 1, 50, {0.1f, 0.7f, -0.2f, 0.5f});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(q, 60), M3G_OK);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t1 = make_track(s, M3G_TRANSLATION, c);
    Ref<m3g_animation_track> t2 = make_track(q, M3G_ORIENTATION, nullptr); /* no controller */
    Ref<m3g_animation_track> t3 = make_track(s, M3G_SCALE, c);              /* shared sequence */
    m3g_object_set_user_id(t1.obj(), 1001);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), t1), M3G_OK);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), t2), M3G_OK);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), t3), M3G_OK);
    round_trip({g.obj()});
}

TEST_F(Writer, KeyframeSequenceEveryInterpolation) {
    std::vector<Ref<m3g_keyframe_sequence>> seqs;
    std::vector<m3g_object *> roots;
    int n = 0;
    for (int interp : {M3G_LINEAR, M3G_SLERP, M3G_SPLINE, M3G_SQUAD, M3G_STEP}) {
        int comps = interp == M3G_SLERP || interp == M3G_SQUAD ? 4 : 2;
        Ref<m3g_keyframe_sequence> s = make_seq(4, comps, interp);
        for (int k = 0; k < 4; k++) {
            std::vector<float> v;
            for (int c = 0; c < comps; c++) v.push_back((float)(k * 3 + c) * 0.37f - 1.0f);
            ASSERT_EQ(m3g_keyframe_sequence_set_keyframe(s, k, 10 * k + 5, v.data(), comps), M3G_OK);
        }
        ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(s, n % 2 ? M3G_CONSTANT : M3G_LOOP), M3G_OK);
        ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, 77 + n), M3G_OK);
        ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(s, 1, 3 - (n % 2)), M3G_OK);
        m3g_object_set_user_id(s.obj(), 500 + n++);
        roots.push_back(s.obj());
        seqs.push_back(std::move(s));
    }
    round_trip(roots);
}

TEST_F(Writer, AppearanceAndItsParts) {
    Ref<m3g_appearance> a;
    ASSERT_EQ(m3g_appearance_create(a.out()), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_layer(a, -5), M3G_OK);
    Ref<m3g_compositing_mode> cm;
    ASSERT_EQ(m3g_compositing_mode_create(cm.out()), M3G_OK);
    ASSERT_EQ(m3g_compositing_mode_set_blending(cm, M3G_MODULATE_X2), M3G_OK);
    ASSERT_EQ(m3g_compositing_mode_set_alpha_threshold(cm, 100.0f / 255.0f), M3G_OK);
    m3g_compositing_mode_set_depth_offset(cm, -1.5f, 2.25f);
    m3g_compositing_mode_set_depth_test_enable(cm, 0);
    m3g_compositing_mode_set_depth_write_enable(cm, 0);
    m3g_compositing_mode_set_color_write_enable(cm, 0);
    m3g_compositing_mode_set_alpha_write_enable(cm, 0);
    Ref<m3g_fog> fog;
    ASSERT_EQ(m3g_fog_create(fog.out()), M3G_OK);
    ASSERT_EQ(m3g_fog_set_mode(fog, M3G_EXPONENTIAL), M3G_OK);
    ASSERT_EQ(m3g_fog_set_density(fog, 0.375f), M3G_OK);
    m3g_fog_set_color(fog, 0x00ABCDEFu);
    Ref<m3g_polygon_mode> pm;
    ASSERT_EQ(m3g_polygon_mode_create(pm.out()), M3G_OK);
    ASSERT_EQ(m3g_polygon_mode_set_culling(pm, M3G_CULL_FRONT), M3G_OK);
    ASSERT_EQ(m3g_polygon_mode_set_shading(pm, M3G_SHADE_FLAT), M3G_OK);
    ASSERT_EQ(m3g_polygon_mode_set_winding(pm, M3G_WINDING_CW), M3G_OK);
    m3g_polygon_mode_set_two_sided_lighting_enable(pm, 1);
    m3g_polygon_mode_set_local_camera_lighting_enable(pm, 1);
    m3g_polygon_mode_set_perspective_correction_enable(pm, 1);
    Ref<m3g_material> mat;
    ASSERT_EQ(m3g_material_create(mat.out()), M3G_OK);
    ASSERT_EQ(m3g_material_set_color(mat, M3G_MATERIAL_AMBIENT, 0x00102030u), M3G_OK);
    ASSERT_EQ(m3g_material_set_color(mat, M3G_DIFFUSE, 0x40506070u), M3G_OK);
    ASSERT_EQ(m3g_material_set_color(mat, M3G_EMISSIVE, 0x008090A0u), M3G_OK);
    ASSERT_EQ(m3g_material_set_color(mat, M3G_SPECULAR, 0x00B0C0D0u), M3G_OK);
    ASSERT_EQ(m3g_material_set_shininess(mat, 12.5f), M3G_OK);
    m3g_material_set_vertex_color_tracking_enable(mat, 1);
    Ref<m3g_image2d> img = rgb_image();
    Ref<m3g_texture2d> t0, t1;
    ASSERT_EQ(m3g_texture2d_create(img, t0.out()), M3G_OK);
    ASSERT_EQ(m3g_texture2d_create(img, t1.out()), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_compositing_mode(a, cm), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_fog(a, fog), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_polygon_mode(a, pm), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(a, mat), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_texture(a, 0, t0), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_texture(a, 1, t1), M3G_OK);
    int uid = 1;
    for (m3g_object *o : {a.obj(), cm.obj(), fog.obj(), pm.obj(), mat.obj(), img.obj(), t0.obj(), t1.obj()})
        m3g_object_set_user_id(o, uid++);
    round_trip({a.obj()});
    /* only the second unit: the count covers it, unit 0 stays empty */
    ASSERT_EQ(m3g_appearance_set_texture(a, 0, nullptr), M3G_OK);
    round_trip({a.obj()});
}

TEST_F(Writer, FogLinear) {
    Ref<m3g_fog> fog;
    ASSERT_EQ(m3g_fog_create(fog.out()), M3G_OK);
    ASSERT_EQ(m3g_fog_set_mode(fog, M3G_FOG_LINEAR), M3G_OK);
    m3g_fog_set_linear(fog, 2.5f, 99.0f);
    m3g_fog_set_color(fog, 0x00010203u);
    round_trip({fog.obj()});
}

TEST_F(Writer, BackgroundEveryField) {
    Ref<m3g_background> b;
    ASSERT_EQ(m3g_background_create(b.out()), M3G_OK);
    Ref<m3g_image2d> img = rgb_image(8, 8);
    m3g_background_set_color(b, 0x7F102030u);
    ASSERT_EQ(m3g_background_set_image(b, img), M3G_OK);
    ASSERT_EQ(m3g_background_set_image_mode(b, M3G_REPEAT, M3G_BORDER), M3G_OK);
    ASSERT_EQ(m3g_background_set_crop(b, -3, 4, 50, 60), M3G_OK);
    m3g_background_set_color_clear_enable(b, 0);
    m3g_background_set_depth_clear_enable(b, 1);
    round_trip({b.obj()});
    /* the two clear flags are not swapped (ambiguity 1) */
    m3g_background_set_color_clear_enable(b, 1);
    m3g_background_set_depth_clear_enable(b, 0);
    round_trip({b.obj()});
}

TEST_F(Writer, CamerasOfEveryProjection) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_camera> persp, par, gen;
    ASSERT_EQ(m3g_camera_create(persp.out()), M3G_OK);
    ASSERT_EQ(m3g_camera_create(par.out()), M3G_OK);
    ASSERT_EQ(m3g_camera_create(gen.out()), M3G_OK);
    ASSERT_EQ(m3g_camera_set_perspective(persp, 55.0f, 1.25f, 0.5f, 250.0f), M3G_OK);
    ASSERT_EQ(m3g_camera_set_parallel(par, 12.0f, 0.75f, -5.0f, 5.0f), M3G_OK);
    m3g_transform m = from_rows({2, 0, 0.5f, 0, 0, 3, 0, 0, 0, 0, -1, -2, 0, 0, -1, 0});
    ASSERT_EQ(m3g_camera_set_generic(gen, &m), M3G_OK);
    set_node(M3G_NODE(persp.get()), 1);
    set_node(M3G_NODE(par.get()), 2);
    set_node(M3G_NODE(gen.get()), 3);
    ASSERT_EQ(m3g_group_add_child(g, M3G_NODE(persp.get())), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(g, M3G_NODE(par.get())), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(g, M3G_NODE(gen.get())), M3G_OK);
    round_trip({g.obj()});
}

TEST_F(Writer, GroupNodeFieldsAndAlignment) {
    Ref<m3g_group> root = make_group(), a = make_group(), b = make_group();
    set_node(M3G_NODE(root.get()), 10);
    set_node(M3G_NODE(a.get()), 11);
    m3g_node_set_alpha_factor(M3G_NODE(b.get()), 1.0f);
    ASSERT_EQ(m3g_group_add_child(root, M3G_NODE(a.get())), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(root, M3G_NODE(b.get())), M3G_OK);
    /* a aligns to its sibling b (z) and to nothing on y */
    ASSERT_EQ(m3g_node_set_alignment(M3G_NODE(a.get()), M3G_NODE(b.get()), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    /* b aligns both axes to a node outside the tree: it is written too */
    Ref<m3g_group> outside = make_group();
    m3g_object_set_user_id(outside.obj(), 99);
    ASSERT_EQ(m3g_node_set_alignment(M3G_NODE(b.get()), M3G_NODE(outside.get()), M3G_Z_AXIS, M3G_NODE(outside.get()), M3G_Y_AXIS), M3G_OK);
    /* the outsider is written before b; held by nobody (alignment is a weak
     * reference), it comes back as a root of its own */
    round_trip({outside.obj(), root.obj()});
}

TEST_F(Writer, LoaderKeepsANodeReferencedOnlyByAlignment) {
    /* loader bug found by the round trip: a node referenced only as an
     * alignment target was marked referenced, so it was no root and no one
     * held it: it was released at the end of the load and the alignment
     * silently cleared */
    Ref<m3g_group> a = make_group(), target = make_group();
    m3g_object_set_user_id(target.obj(), 4);
    ASSERT_EQ(m3g_node_set_alignment(M3G_NODE(a.get()), M3G_NODE(target.get()), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    Written w;
    write(w, {a.obj()});
    ASSERT_EQ(w.st, M3G_OK) << w.err;
    Loaded l;
    load(l, w.data, w.size);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    ASSERT_EQ(l.count, 2); /* file order: the target, then the aligned node */
    EXPECT_EQ(m3g_object_get_user_id(l.roots[0]), 4);
    m3g_node *ref = nullptr;
    int target_axis = 0;
    ASSERT_EQ(m3g_node_get_alignment_reference(m3g_as_node(l.roots[1]), M3G_Z_AXIS, &ref), M3G_OK);
    ASSERT_EQ(m3g_node_get_alignment_target(m3g_as_node(l.roots[1]), M3G_Z_AXIS, &target_axis), M3G_OK);
    EXPECT_EQ(M3G_OBJECT(ref), l.roots[0]);
    EXPECT_EQ(target_axis, M3G_ORIGIN);
}

TEST_F(Writer, Image2DEveryFormatPaletteAndMutable) {
    std::vector<Ref<m3g_image2d>> imgs;
    std::vector<m3g_object *> roots;
    for (int fmt : {M3G_IMAGE2D_ALPHA, M3G_LUMINANCE, M3G_LUMINANCE_ALPHA, M3G_RGB, M3G_RGBA}) {
        int bpp = m3g_image2d_format_bytes_per_pixel(fmt);
        std::vector<uint8_t> px((size_t)3 * 5 * bpp);
        for (size_t i = 0; i < px.size(); i++) px[i] = (uint8_t)(i * 29 + fmt);
        Ref<m3g_image2d> img;
        ASSERT_EQ(m3g_image2d_create_from_pixels(fmt, 3, 5, px.data(), (int)px.size(), img.out()), M3G_OK);
        roots.push_back(img.obj());
        imgs.push_back(std::move(img));
    }
    /* paletted: kept as the expanded pixels */
    const uint8_t pal[6] = {10, 20, 30, 200, 210, 220};
    const uint8_t idx[4] = {0, 1, 1, 0};
    Ref<m3g_image2d> p;
    ASSERT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 2, 2, pal, 6, idx, 4, p.out()), M3G_OK);
    roots.push_back(p.obj());
    /* mutable: size and format only (the format has no pixels for it) */
    Ref<m3g_image2d> m;
    ASSERT_EQ(m3g_image2d_create(M3G_RGBA, 16, 8, m.out()), M3G_OK);
    m3g_object_set_user_id(m.obj(), 77);
    roots.push_back(m.obj());
    round_trip(roots);
}

TEST_F(Writer, TriangleStripArrayEveryEncoding) {
    const int32_t lens[2] = {3, 5};
    std::vector<Ref<m3g_triangle_strip_array>> ts;
    std::vector<m3g_object *> roots;
    for (int first : {0, 200, 1000, 70000 - 8}) {
        Ref<m3g_triangle_strip_array> t;
        if (first <= 65536 - 8) {
            ASSERT_EQ(m3g_triangle_strip_array_create_implicit(first, lens, 2, t.out()), M3G_OK);
            roots.push_back(t.obj());
            ts.push_back(std::move(t));
        }
    }
    const int32_t small[8] = {0, 1, 2, 9, 8, 7, 255, 3};
    const int32_t big[8] = {0, 65535, 2, 300, 8, 7, 255, 3};
    for (const int32_t *ix : {small, big}) {
        Ref<m3g_triangle_strip_array> t;
        ASSERT_EQ(m3g_triangle_strip_array_create_explicit(ix, 8, lens, 2, t.out()), M3G_OK);
        roots.push_back(t.obj());
        ts.push_back(std::move(t));
    }
    round_trip(roots);
}

TEST_F(Writer, LightEveryField) {
    Ref<m3g_light> l;
    ASSERT_EQ(m3g_light_create(l.out()), M3G_OK);
    set_node(M3G_NODE(l.get()), 5);
    ASSERT_EQ(m3g_light_set_mode(l, M3G_SPOT), M3G_OK);
    m3g_light_set_color(l, 0x00FF8001u);
    m3g_light_set_intensity(l, 2.75f);
    ASSERT_EQ(m3g_light_set_attenuation(l, 0.5f, 0.25f, 0.125f), M3G_OK);
    ASSERT_EQ(m3g_light_set_spot_angle(l, 30.0f), M3G_OK);
    ASSERT_EQ(m3g_light_set_spot_exponent(l, 64.0f), M3G_OK);
    round_trip({l.obj()});
}

TEST_F(Writer, MeshSubmeshesVertexBufferAndArrays) {
    Ref<m3g_vertex_array> pos = positions(4);
    Ref<m3g_vertex_array> nrm, col, tc0, tc1;
    ASSERT_EQ(m3g_vertex_array_create(4, 3, 1, nrm.out()), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_create(4, 4, 1, col.out()), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_create(4, 2, 2, tc0.out()), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_create(4, 3, 1, tc1.out()), M3G_OK);
    const int8_t nb[12] = {127, 0, 0, -128, 0, 0, 0, 127, 0, 0, 0, -1};
    const int8_t cb[16] = {-1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, -14};
    const int16_t tb[8] = {-32768, 32767, 0, 1, 2, 3, 4, -5};
    const int8_t t1b[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    ASSERT_EQ(m3g_vertex_array_set_bytes(nrm, 0, 4, nb, 12), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_set_bytes(col, 0, 4, cb, 16), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_set_shorts(tc0, 0, 4, tb, 8), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_set_bytes(tc1, 0, 4, t1b, 12), M3G_OK);
    Ref<m3g_vertex_buffer> vb = vbuffer(pos);
    ASSERT_EQ(m3g_vertex_buffer_set_normals(vb, nrm), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(vb, col), M3G_OK);
    const float b0[2] = {0.25f, -0.5f}, b1[3] = {1, 2, 3};
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 0, tc0, 0.001f, b0, 2), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 1, tc1, 4.0f, b1, 3), M3G_OK);
    Ref<m3g_triangle_strip_array> s0 = strip(0);
    const int32_t ix[4] = {3, 2, 1, 0};
    const int32_t len[1] = {4};
    Ref<m3g_triangle_strip_array> s1;
    ASSERT_EQ(m3g_triangle_strip_array_create_explicit(ix, 4, len, 1, s1.out()), M3G_OK);
    Ref<m3g_appearance> ap;
    ASSERT_EQ(m3g_appearance_create(ap.out()), M3G_OK);
    m3g_index_buffer *ibs[3] = {M3G_INDEX_BUFFER(s0.get()), M3G_INDEX_BUFFER(s1.get()), M3G_INDEX_BUFFER(s0.get())};
    m3g_appearance *aps[3] = {ap.get(), nullptr, ap.get()};
    Ref<m3g_mesh> mesh;
    ASSERT_EQ(m3g_mesh_create(vb, ibs, 3, aps, 3, mesh.out()), M3G_OK);
    set_node(M3G_NODE(mesh.get()), 42);
    int uid = 100;
    for (m3g_object *o : {pos.obj(), nrm.obj(), col.obj(), tc0.obj(), tc1.obj(), vb.obj(), s0.obj(), s1.obj(), ap.obj()})
        m3g_object_set_user_id(o, uid++);
    round_trip({mesh.obj()});
}

TEST_F(Writer, MorphingMeshTargetsAndWeights) {
    Ref<m3g_vertex_array> p0 = positions(4), p1 = positions(4), p2 = positions(4);
    Ref<m3g_vertex_buffer> base = vbuffer(p0), t1 = vbuffer(p1), t2 = vbuffer(p2);
    Ref<m3g_triangle_strip_array> s = strip(0);
    m3g_index_buffer *ib = M3G_INDEX_BUFFER(s.get());
    m3g_vertex_buffer *targets[2] = {t1.get(), t2.get()};
    Ref<m3g_morphing_mesh> mm;
    ASSERT_EQ(m3g_morphing_mesh_create(base, targets, 2, &ib, 1, nullptr, 0, mm.out()), M3G_OK);
    const float w[2] = {0.25f, -1.5f};
    ASSERT_EQ(m3g_morphing_mesh_set_weights(mm, w, 2), M3G_OK);
    set_node(M3G_NODE(mm.get()), 8);
    round_trip({mm.obj()});
}

TEST_F(Writer, SkinnedMeshBonesAndWeights) {
    Ref<m3g_vertex_array> pos = positions(6);
    Ref<m3g_vertex_buffer> vb = vbuffer(pos);
    Ref<m3g_triangle_strip_array> s = strip(0);
    m3g_index_buffer *ib = M3G_INDEX_BUFFER(s.get());
    Ref<m3g_group> skel = make_group(), b1 = make_group(), b2 = make_group();
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(b1.get()), 1, 2, 3);
    m3g_transformable_set_orientation(M3G_TRANSFORMABLE(b2.get()), 45, 0, 0, 1);
    ASSERT_EQ(m3g_group_add_child(skel, M3G_NODE(b1.get())), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(b1, M3G_NODE(b2.get())), M3G_OK);
    Ref<m3g_skinned_mesh> sm;
    ASSERT_EQ(m3g_skinned_mesh_create(vb, &ib, 1, nullptr, 0, skel, sm.out()), M3G_OK);
    set_node(M3G_NODE(sm.get()), 16);
    /* overlapping ranges, a bone added twice (weights add up), the skeleton root as a bone */
    ASSERT_EQ(m3g_skinned_mesh_add_transform(sm, M3G_NODE(b1.get()), 3, 0, 4), M3G_OK);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(sm, M3G_NODE(b2.get()), 5, 2, 4), M3G_OK);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(sm, M3G_NODE(b1.get()), 2, 1, 2), M3G_OK);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(sm, M3G_NODE(skel.get()), 7, 5, 1), M3G_OK);
    round_trip({sm.obj()});
}

TEST_F(Writer, Sprite3DEveryField) {
    Ref<m3g_image2d> img = rgb_image(16, 16);
    Ref<m3g_appearance> ap;
    ASSERT_EQ(m3g_appearance_create(ap.out()), M3G_OK);
    Ref<m3g_sprite3d> s;
    ASSERT_EQ(m3g_sprite3d_create(1, img, ap, s.out()), M3G_OK);
    ASSERT_EQ(m3g_sprite3d_set_crop(s, 2, -3, -10, 12), M3G_OK);
    set_node(M3G_NODE(s.get()), 18);
    round_trip({s.obj()});
}

TEST_F(Writer, Texture2DEveryField) {
    Ref<m3g_image2d> img = rgb_image(8, 4);
    Ref<m3g_texture2d> t;
    ASSERT_EQ(m3g_texture2d_create(img, t.out()), M3G_OK);
    m3g_texture2d_set_blend_color(t, 0x00123456u);
    ASSERT_EQ(m3g_texture2d_set_blending(t, M3G_FUNC_DECAL), M3G_OK);
    ASSERT_EQ(m3g_texture2d_set_wrapping(t, M3G_WRAP_CLAMP, M3G_WRAP_REPEAT), M3G_OK);
    ASSERT_EQ(m3g_texture2d_set_filtering(t, M3G_FILTER_LINEAR, M3G_FILTER_NEAREST), M3G_OK);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(t.get()), 0.5f, 0.25f, 0);
    m3g_transformable_set_scale(M3G_TRANSFORMABLE(t.get()), 2, 2, 1);
    ASSERT_EQ(m3g_transformable_set_orientation(M3G_TRANSFORMABLE(t.get()), 90, 0, 0, 1), M3G_OK);
    m3g_object_set_user_id(t.obj(), 17);
    round_trip({t.obj()});
}

TEST_F(Writer, WorldCameraBackgroundChildren) {
    Ref<m3g_world> w = make_world();
    set_node(M3G_NODE(w.get()), 22);
    Ref<m3g_camera> cam;
    ASSERT_EQ(m3g_camera_create(cam.out()), M3G_OK);
    Ref<m3g_light> light;
    ASSERT_EQ(m3g_light_create(light.out()), M3G_OK);
    Ref<m3g_background> bg;
    ASSERT_EQ(m3g_background_create(bg.out()), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), M3G_NODE(light.get())), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), M3G_NODE(cam.get())), M3G_OK);
    ASSERT_EQ(m3g_world_set_active_camera(w, cam), M3G_OK);
    ASSERT_EQ(m3g_world_set_background(w, bg), M3G_OK);
    round_trip({w.obj()});
    /* an active camera outside the world's tree is written as well */
    Ref<m3g_camera> other;
    ASSERT_EQ(m3g_camera_create(other.out()), M3G_OK);
    ASSERT_EQ(m3g_world_set_active_camera(w, other), M3G_OK);
    round_trip({w.obj()});
}

/* ---- user parameters ----------------------------------------------------------- */

struct Params {
    std::map<m3g_object *, std::map<uint32_t, std::vector<uint8_t>>> by_obj;
    /* serving side */
    std::vector<uint32_t> ids, lengths;
    std::vector<const uint8_t *> data;
    static m3g_status serve(void *ctx, m3g_object *obj, int *count, const uint32_t **ids,
                            const uint8_t *const **data, const uint32_t **lengths) {
        Params *p = static_cast<Params *>(ctx);
        *count = 0;
        auto it = p->by_obj.find(obj);
        if (it == p->by_obj.end()) return M3G_OK;
        p->ids.clear();
        p->lengths.clear();
        p->data.clear();
        for (auto &kv : it->second) {
            p->ids.push_back(kv.first);
            p->lengths.push_back((uint32_t)kv.second.size());
            p->data.push_back(kv.second.empty() ? nullptr : kv.second.data());
        }
        *count = (int)p->ids.size();
        *ids = p->ids.data();
        *lengths = p->lengths.data();
        *data = p->data.data();
        return M3G_OK;
    }
    /* receiving side (the loader's callback): keyed by user ID */
    std::map<int32_t, std::map<uint32_t, std::vector<uint8_t>>> got;
    static m3g_status receive(void *ctx, m3g_object *obj, int count, const uint32_t *ids,
                              const uint8_t *const *data, const uint32_t *lengths) {
        Params *p = static_cast<Params *>(ctx);
        for (int i = 0; i < count; i++)
            p->got[m3g_object_get_user_id(obj)][ids[i]] = std::vector<uint8_t>(data[i], data[i] + lengths[i]);
        return M3G_OK;
    }
};

TEST_F(Writer, UserParametersRoundTrip) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_material> m;
    ASSERT_EQ(m3g_material_create(m.out()), M3G_OK);
    Ref<m3g_appearance> a;
    ASSERT_EQ(m3g_appearance_create(a.out()), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(a, m), M3G_OK);
    m3g_object_set_user_id(g.obj(), 1);
    m3g_object_set_user_id(m.obj(), 2);
    m3g_object_set_user_id(a.obj(), 3);
    Params in;
    in.by_obj[g.obj()][7] = {1, 2, 3};
    in.by_obj[g.obj()][0xFFFFFFFFu] = {};
    in.by_obj[m.obj()][42] = std::vector<uint8_t>(1000, 0xAB);
    m3g_writer_options o = opts(M3G_WRITER_ZLIB);
    o.user_parameters = Params::serve;
    o.user_parameters_ctx = &in;
    Written w;
    write(w, {g.obj(), a.obj()}, &o);
    ASSERT_EQ(w.st, M3G_OK) << w.err;
    Params out;
    m3g_loader_options lo;
    m3g_loader_options_init(&lo);
    lo.user_parameters = Params::receive;
    lo.user_parameters_ctx = &out;
    Loaded l;
    load(l, w.data, w.size, &lo);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    std::map<int32_t, std::map<uint32_t, std::vector<uint8_t>>> want;
    want[1] = in.by_obj[g.obj()];
    want[2] = in.by_obj[m.obj()];
    EXPECT_EQ(out.got, want);
    compare_roots({g.obj(), a.obj()}, l.list());
}

TEST_F(Writer, DuplicateUserParameterIdsAreRefused) {
    Ref<m3g_group> g = make_group();
    struct Dup {
        static m3g_status serve(void *, m3g_object *, int *count, const uint32_t **ids,
                                const uint8_t *const **data, const uint32_t **lengths) {
            static const uint32_t i[2] = {5, 5}, n[2] = {0, 0};
            static const uint8_t *const d[2] = {nullptr, nullptr};
            *count = 2;
            *ids = i;
            *lengths = n;
            *data = d;
            return M3G_OK;
        }
        static m3g_status failing(void *, m3g_object *, int *, const uint32_t **,
                                  const uint8_t *const **, const uint32_t **) {
            return M3G_NO_MEMORY;
        }
    };
    m3g_writer_options o = opts(M3G_WRITER_RAW);
    o.user_parameters = Dup::serve;
    Written w;
    write(w, {g.obj()}, &o);
    EXPECT_EQ(w.st, M3G_INVALID_VALUE);
    EXPECT_NE(std::string(w.err).find("duplicate user parameter id 5"), std::string::npos) << w.err;
    EXPECT_EQ(w.data, nullptr);
    o.user_parameters = Dup::failing;
    Written f;
    write(f, {g.obj()}, &o);
    EXPECT_EQ(f.st, M3G_NO_MEMORY);
}

/* ---- file structure ---------------------------------------------------------- */

TEST_F(Writer, HeaderAndSectionsReadBackIndependently) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_group> c = make_group();
    ASSERT_EQ(m3g_group_add_child(g, M3G_NODE(c.get())), M3G_OK);
    for (m3g_writer_compression comp : {M3G_WRITER_RAW, M3G_WRITER_ZLIB}) {
        m3g_writer_options o = opts(comp, 9);
        o.authoring_field = "unit test \xC3\xA9";
        Written w;
        write(w, {g.obj()}, &o);
        ASSERT_EQ(w.st, M3G_OK) << w.err;
        std::vector<Section> secs = parse_sections(w.bytes());
        ASSERT_EQ(secs.size(), 2u);
        EXPECT_EQ(secs[0].scheme, 0); /* section 0 is never compressed */
        EXPECT_EQ(secs[1].scheme, comp == M3G_WRITER_ZLIB ? 1 : 0);
        std::vector<ObjectRec> h = objects_of(secs[0]);
        ASSERT_EQ(h.size(), 1u);
        EXPECT_EQ(h[0].type, 0);
        const std::vector<uint8_t> &d = h[0].data;
        ASSERT_GE(d.size(), 12u);
        EXPECT_EQ(d[0], 1);
        EXPECT_EQ(d[1], 0);
        EXPECT_EQ(d[2], 0); /* no external references */
        EXPECT_EQ(le32(&d[3]), w.size);
        EXPECT_EQ(le32(&d[7]), w.size);
        EXPECT_EQ(std::string((const char *)&d[11]), "unit test \xC3\xA9");
        std::vector<ObjectRec> objs = objects_of(secs[1]);
        ASSERT_EQ(objs.size(), 2u);
        EXPECT_EQ(objs[0].type, M3G_CLASS_GROUP); /* the child before its parent */
        EXPECT_EQ(objs[1].type, M3G_CLASS_GROUP);
        /* the parent's last 4 bytes are its only child's ObjectIndex: 2 */
        EXPECT_EQ(le32(&objs[1].data[objs[1].data.size() - 4]), 2u);
    }
}

TEST_F(Writer, EmptyRootListWritesAHeaderOnlyFile) {
    Written w;
    w.st = m3g_writer_write(nullptr, 0, nullptr, &w.data, &w.size, w.err, sizeof w.err);
    ASSERT_EQ(w.st, M3G_OK) << w.err;
    EXPECT_EQ(parse_sections(w.bytes()).size(), 1u);
    Loaded l;
    load(l, w.data, w.size);
    EXPECT_EQ(l.st, M3G_OK) << l.err;
    EXPECT_EQ(l.count, 0);
}

TEST_F(Writer, SharedObjectsAreWrittenOnce) {
    Ref<m3g_image2d> img = rgb_image();
    Ref<m3g_texture2d> t1, t2;
    ASSERT_EQ(m3g_texture2d_create(img, t1.out()), M3G_OK);
    ASSERT_EQ(m3g_texture2d_create(img, t2.out()), M3G_OK);
    Written w;
    write(w, {t1.obj(), t2.obj(), img.obj()}); /* a root referenced by other roots */
    ASSERT_EQ(w.st, M3G_OK) << w.err;
    std::vector<Section> secs = parse_sections(w.bytes());
    ASSERT_EQ(secs.size(), 2u);
    EXPECT_EQ(objects_of(secs[1]).size(), 3u);
    Loaded l;
    load(l, w.data, w.size);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    ASSERT_EQ(l.count, 2); /* the image is no root once loaded */
    compare_roots({t1.obj(), t2.obj()}, l.list());
    EXPECT_EQ(m3g_texture2d_get_image(m3g_as_texture2d(l.roots[0])), m3g_texture2d_get_image(m3g_as_texture2d(l.roots[1])));
}

TEST_F(Writer, DeepHierarchyNeedsNoDeepStack) {
    /* 20000 nested groups: the walk keeps its own stack */
    std::vector<Ref<m3g_group>> chain;
    chain.push_back(make_group());
    for (int i = 1; i < 20000; i++) {
        chain.push_back(make_group());
        ASSERT_EQ(m3g_group_add_child(chain[i - 1], M3G_NODE(chain[i].get())), M3G_OK);
    }
    Written w;
    write(w, {chain[0].obj()});
    ASSERT_EQ(w.st, M3G_OK) << w.err;
    Loaded l;
    load(l, w.data, w.size);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    ASSERT_EQ(l.count, 1);
    int depth = 1;
    m3g_group *g = m3g_as_group(l.roots[0]);
    while (m3g_group_get_child_count(g) == 1) {
        m3g_node *c = nullptr;
        m3g_group_get_child(g, 0, &c);
        g = m3g_as_group(M3G_OBJECT(c));
        depth++;
    }
    EXPECT_EQ(depth, 20000);
}

/* ---- real files -------------------------------------------------------------- */

const char *const kRealFiles[] = {"cube.m3g",     "simple.m3g",        "helloworld.m3g",   "monkey_step1.m3g",
                                  "viewer_teapot.m3g", "scene.m3g",    "kitune-miko.m3g",  "test.m3g",
                                  "m3x_teapot.m3g", "m3x_quad.m3g",    "robot.m3g",        "memory.m3g",
                                  "monkey_step3.m3g", "boy.m3g"};

Resolver real_resolver() {
    Resolver r;
    r.files["boy_128X128.png"] = "monkey_texture.png"; /* boy.m3g's PNG is not in the set */
    return r;
}

TEST_F(Writer, EveryRealFileRoundTripsFieldByField) {
    for (const char *name : kRealFiles) {
        SCOPED_TRACE(name);
        Resolver res = real_resolver();
        m3g_loader_options lo = res.options();
        std::vector<uint8_t> d = read_bytes(name);
        Loaded a;
        load(a, d.data(), d.size(), &lo);
        ASSERT_EQ(a.st, M3G_OK) << a.err;
        for (m3g_writer_compression c : {M3G_WRITER_RAW, M3G_WRITER_ZLIB}) {
            SCOPED_TRACE(c == M3G_WRITER_RAW ? "raw" : "zlib");
            m3g_writer_options o = opts(c);
            Written w;
            write(w, a.list(), &o);
            ASSERT_EQ(w.st, M3G_OK) << w.err;
            Loaded b;
            load(b, w.data, w.size); /* images are inline: no resolver needed */
            ASSERT_EQ(b.st, M3G_OK) << b.err;
            GraphCompare cmp;
            compare_roots(a.list(), b.list(), &cmp);
            EXPECT_GE(cmp.objects, 1);
            EXPECT_EQ(cmp.failures, 0);
        }
    }
}

TEST_F(Writer, OutputIsDeterministic) {
    /* write(load(write(x))) == write(load(x)), byte for byte, raw and zlib */
    for (const char *name : kRealFiles) {
        SCOPED_TRACE(name);
        Resolver res = real_resolver();
        m3g_loader_options lo = res.options();
        std::vector<uint8_t> d = read_bytes(name);
        Loaded a;
        load(a, d.data(), d.size(), &lo);
        ASSERT_EQ(a.st, M3G_OK) << a.err;
        for (m3g_writer_compression c : {M3G_WRITER_RAW, M3G_WRITER_ZLIB}) {
            m3g_writer_options o = opts(c, 6);
            Written w1, again;
            write(w1, a.list(), &o);
            write(again, a.list(), &o);
            ASSERT_EQ(w1.st, M3G_OK) << w1.err;
            EXPECT_EQ(w1.bytes(), again.bytes()) << "the same graph twice";
            Loaded b;
            load(b, w1.data, w1.size);
            ASSERT_EQ(b.st, M3G_OK) << b.err;
            Written w2;
            write(w2, b.list(), &o);
            ASSERT_EQ(w2.st, M3G_OK) << w2.err;
            EXPECT_EQ(w1.size, w2.size);
            EXPECT_TRUE(w1.bytes() == w2.bytes()) << "write(load(write(x))) differs from write(load(x))";
        }
    }
}

TEST_F(Writer, RealFilesKeepTheirObjectCounts) {
    /* the writer writes each reachable object once: the counts of
     * test_loader's table survive (m3x_quad's single VertexArray, test.m3g's
     * 40 Groups, ...) */
    const std::map<std::string, std::map<int, int>> counts = {
        {"m3x_quad.m3g", {{20, 1}}},
        {"test.m3g", {{1, 23}, {2, 23}, {3, 3}, {5, 1}, {8, 1}, {9, 40}, {10, 2}, {11, 3}, {12, 1}, {13, 3}, {14, 2}, {16, 1}, {17, 2}, {19, 23}, {20, 9}, {21, 3}, {22, 1}}},
        {"robot.m3g", {{1, 1}, {2, 14}, {3, 1}, {4, 1}, {5, 1}, {8, 1}, {9, 15}, {10, 1}, {11, 1}, {12, 1}, {13, 1}, {16, 1}, {17, 1}, {19, 14}, {20, 3}, {21, 1}, {22, 1}}},
    };
    for (auto &f : counts) {
        SCOPED_TRACE(f.first);
        Resolver res = real_resolver();
        m3g_loader_options lo = res.options();
        std::vector<uint8_t> d = read_bytes(f.first);
        Loaded a;
        load(a, d.data(), d.size(), &lo);
        ASSERT_EQ(a.st, M3G_OK) << a.err;
        Written w;
        write(w, a.list());
        ASSERT_EQ(w.st, M3G_OK) << w.err;
        std::vector<Section> secs = parse_sections(w.bytes());
        std::map<int, int> got;
        for (size_t s = 1; s < secs.size(); s++)
            for (const ObjectRec &o : objects_of(secs[s])) got[o.type]++;
        EXPECT_EQ(got, f.second);
    }
}

/* ---- external image references ---------------------------------------------- */

struct ExtNames {
    std::map<m3g_image2d *, std::string> names;
    int asked = 0;
    static const char *name(void *ctx, m3g_image2d *img) {
        ExtNames *e = static_cast<ExtNames *>(ctx);
        e->asked++;
        auto it = e->names.find(img);
        return it == e->names.end() ? nullptr : it->second.c_str();
    }
};

TEST_F(Writer, ExternalImageReferencesLoadBackThroughAResolver) {
    /* robot.m3g holds its texture as an external PNG: load it, write the
     * image as a reference to that PNG again, load with a resolver */
    Resolver res = real_resolver();
    m3g_loader_options lo = res.options();
    std::vector<uint8_t> d = read_bytes("robot.m3g");
    Loaded a;
    load(a, d.data(), d.size(), &lo);
    ASSERT_EQ(a.st, M3G_OK) << a.err;
    ASSERT_EQ(res.asked.size(), 1u);
    std::string uri = res.asked.begin()->first;
    /* find the image */
    std::set<m3g_object *> seen;
    std::vector<m3g_object *> todo = a.list();
    m3g_image2d *img = nullptr;
    while (!todo.empty()) {
        m3g_object *o = todo.back();
        todo.pop_back();
        if (!seen.insert(o).second) continue;
        if (m3g_as_image2d(o)) img = m3g_as_image2d(o);
        int n = 0;
        m3g_object_get_references(o, nullptr, 0, &n);
        std::vector<m3g_object *> refs(n ? n : 1);
        m3g_object_get_references(o, refs.data(), n, &n);
        for (int i = 0; i < n; i++) todo.push_back(refs[i]);
    }
    ASSERT_NE(img, nullptr);
    ExtNames ext;
    ext.names[img] = uri;
    for (m3g_writer_compression c : {M3G_WRITER_RAW, M3G_WRITER_ZLIB}) {
        m3g_writer_options o = opts(c);
        o.external_image = ExtNames::name;
        o.external_image_ctx = &ext;
        ext.asked = 0;
        Written w;
        write(w, a.list(), &o);
        ASSERT_EQ(w.st, M3G_OK) << w.err;
        EXPECT_EQ(ext.asked, 1); /* once per distinct image */
        std::vector<Section> secs = parse_sections(w.bytes());
        ASSERT_EQ(secs.size(), 3u); /* header, external references, scene */
        EXPECT_EQ(objects_of(secs[0])[0].data[2], 1); /* hasExternalReferences */
        std::vector<ObjectRec> ex = objects_of(secs[1]);
        ASSERT_EQ(ex.size(), 1u);
        EXPECT_EQ(ex[0].type, 255);
        EXPECT_EQ(std::string(ex[0].data.begin(), ex[0].data.end() - 1), uri);
        EXPECT_EQ(ex[0].data.back(), 0);
        for (const ObjectRec &r : objects_of(secs[2])) EXPECT_NE(r.type, M3G_CLASS_IMAGE2D);
        Loaded none;
        load(none, w.data, w.size); /* no resolver: the reference fails */
        EXPECT_EQ(none.st, M3G_IO);
        Resolver res2 = real_resolver();
        m3g_loader_options lo2 = res2.options();
        Loaded b;
        load(b, w.data, w.size, &lo2);
        ASSERT_EQ(b.st, M3G_OK) << b.err;
        EXPECT_EQ(res2.asked[uri], 1);
        compare_roots(a.list(), b.list());
    }
}

TEST_F(Writer, ExternalImageServedAsAnM3GFile) {
    /* an image built in memory, written as a reference; the resolver hands
     * back a .m3g holding just that image (written by the writer too) */
    Ref<m3g_image2d> img = rgb_image(4, 4, 9);
    Ref<m3g_texture2d> tex;
    ASSERT_EQ(m3g_texture2d_create(img, tex.out()), M3G_OK);
    Ref<m3g_background> bg;
    ASSERT_EQ(m3g_background_create(bg.out()), M3G_OK);
    ASSERT_EQ(m3g_background_set_image(bg, img), M3G_OK);
    Written image_file;
    write(image_file, {img.obj()});
    ASSERT_EQ(image_file.st, M3G_OK);
    ExtNames ext;
    ext.names[img.get()] = "textures/img.m3g";
    m3g_writer_options o = opts(M3G_WRITER_ZLIB);
    o.external_image = ExtNames::name;
    o.external_image_ctx = &ext;
    Written w;
    write(w, {tex.obj(), bg.obj()}, &o);
    ASSERT_EQ(w.st, M3G_OK) << w.err;
    Resolver res;
    res.blobs["textures/img.m3g"] = image_file.bytes();
    m3g_loader_options lo = res.options();
    Loaded l;
    load(l, w.data, w.size, &lo);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    EXPECT_EQ(res.asked["textures/img.m3g"], 1);
    compare_roots({tex.obj(), bg.obj()}, l.list());
}

TEST_F(Writer, EmptyExternalUriIsRefused) {
    Ref<m3g_image2d> img = rgb_image();
    struct Empty {
        static const char *name(void *, m3g_image2d *) { return ""; }
    };
    m3g_writer_options o = opts(M3G_WRITER_RAW);
    o.external_image = Empty::name;
    Written w;
    write(w, {img.obj()}, &o);
    EXPECT_EQ(w.st, M3G_INVALID_VALUE);
    EXPECT_NE(std::string(w.err).find("empty URI"), std::string::npos) << w.err;
}

/* ---- what the format cannot express ---------------------------------------------- */

TEST_F(Writer, NodeAlignedToItsAncestorIsRefused) {
    Ref<m3g_group> parent = make_group(), child = make_group();
    ASSERT_EQ(m3g_group_add_child(parent, M3G_NODE(child.get())), M3G_OK);
    ASSERT_EQ(m3g_node_set_alignment(M3G_NODE(child.get()), M3G_NODE(parent.get()), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    m3g_object_set_user_id(child.obj(), 5);
    Written w;
    write(w, {parent.obj()});
    EXPECT_EQ(w.st, M3G_INVALID_VALUE);
    EXPECT_EQ(w.data, nullptr);
    EXPECT_EQ(w.size, 0u);
    EXPECT_NE(std::string(w.err).find("Group (user ID 5)"), std::string::npos) << w.err;
    EXPECT_NE(std::string(w.err).find("earlier object"), std::string::npos) << w.err;
}

TEST_F(Writer, NonFiniteFloatsAreRefusedAndNegativeZeroBecomesZero) {
    Ref<m3g_group> g = make_group();
    m3g_object_set_user_id(g.obj(), 3);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(g.get()), INFINITY, 0, 0);
    Written w;
    write(w, {g.obj()});
    EXPECT_EQ(w.st, M3G_INVALID_VALUE);
    EXPECT_NE(std::string(w.err).find("Group (user ID 3), field translation"), std::string::npos) << w.err;
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(g.get()), -0.0f, 1e-42f, NAN);
    Written n;
    write(n, {g.obj()});
    EXPECT_EQ(n.st, M3G_INVALID_VALUE);
    EXPECT_NE(std::string(n.err).find("NaN"), std::string::npos) << n.err;
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(g.get()), -0.0f, 1e-42f, 2.0f);
    Written z;
    write(z, {g.obj()});
    ASSERT_EQ(z.st, M3G_OK) << z.err; /* the loader would refuse -0 and denormals: written as +0 */
    Loaded l;
    load(l, z.data, z.size);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    EXPECT_VEC_NEAR(translation(l.roots[0]), 0.0f, 0.0f, 0.0f, 2.0f);
}

TEST_F(Writer, SequenceWithoutDurationIsRefused) {
    Ref<m3g_keyframe_sequence> s = make_seq(1, 1, M3G_STEP);
    Written w;
    write(w, {s.obj()});
    EXPECT_EQ(w.st, M3G_INVALID_VALUE);
    EXPECT_NE(std::string(w.err).find("KeyframeSequence (user ID 0), field duration"), std::string::npos) << w.err;
}

/* ---- argument errors ---------------------------------------------------------------- */

TEST_F(Writer, NullAndBadArguments) {
    Ref<m3g_group> g = make_group();
    m3g_object *roots[2] = {g.obj(), nullptr};
    uint8_t *data = (uint8_t *)1;
    size_t size = 5;
    char err[256];
    EXPECT_EQ(m3g_writer_write(roots, 1, nullptr, nullptr, &size, err, sizeof err), M3G_NULL_POINTER);
    EXPECT_EQ(size, 0u);
    EXPECT_EQ(m3g_writer_write(roots, 1, nullptr, &data, nullptr, err, sizeof err), M3G_NULL_POINTER);
    EXPECT_EQ(data, nullptr);
    EXPECT_EQ(m3g_writer_write(nullptr, 1, nullptr, &data, &size, err, sizeof err), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_writer_write(roots, 2, nullptr, &data, &size, err, sizeof err), M3G_NULL_POINTER);
    EXPECT_NE(std::string(err).find("root 1 is NULL"), std::string::npos) << err;
    EXPECT_EQ(m3g_writer_write(roots, -1, nullptr, &data, &size, err, sizeof err), M3G_INVALID_VALUE);
    m3g_writer_options o = opts(M3G_WRITER_ZLIB, 10);
    EXPECT_EQ(m3g_writer_write(roots, 1, &o, &data, &size, err, sizeof err), M3G_INVALID_VALUE);
    o = opts((m3g_writer_compression)7);
    EXPECT_EQ(m3g_writer_write(roots, 1, &o, &data, &size, err, sizeof err), M3G_INVALID_VALUE);
    EXPECT_EQ(data, nullptr);
    /* no error buffer is fine */
    EXPECT_EQ(m3g_writer_write(roots, 1, nullptr, &data, &size, nullptr, 0), M3G_OK);
    m3g_writer_free(data, size);
    m3g_writer_free(nullptr, 0);
    m3g_writer_options_init(nullptr);
    EXPECT_EQ(m3g_writer_write_file(nullptr, roots, 1, nullptr, err, sizeof err), M3G_NULL_POINTER);
}

TEST_F(Writer, WriteFileAndItsFailure) {
    Ref<m3g_group> g = make_group();
    m3g_object_set_user_id(g.obj(), 31);
    m3g_object *roots[1] = {g.obj()};
    std::string path = ::testing::TempDir() + "m3g_writer_test.m3g";
    char err[256];
    ASSERT_EQ(m3g_writer_write_file(path.c_str(), roots, 1, nullptr, err, sizeof err), M3G_OK) << err;
    Loaded l;
    l.st = m3g_loader_load_file(path.c_str(), nullptr, &l.roots, &l.count, l.err, sizeof l.err);
    ASSERT_EQ(l.st, M3G_OK) << l.err;
    EXPECT_EQ(m3g_object_get_user_id(l.roots[0]), 31);
    std::remove(path.c_str());
    EXPECT_EQ(m3g_writer_write_file("/nonexistent-dir/x/y.m3g", roots, 1, nullptr, err, sizeof err), M3G_IO);
    EXPECT_NE(std::string(err).find("cannot open"), std::string::npos) << err;
}

/* ---- out of memory ------------------------------------------------------------------- */

TEST_F(Writer, OutOfMemoryAtEveryAllocationFailsCleanly) {
    /* a scene with every kind of buffer the writer grows, with zlib (its
     * allocations go through the same hooks) and an external reference */
    Resolver res = real_resolver();
    m3g_loader_options lo = res.options();
    std::vector<uint8_t> d = read_bytes("robot.m3g");
    Loaded a;
    load(a, d.data(), d.size(), &lo);
    ASSERT_EQ(a.st, M3G_OK) << a.err;
    ExtNames ext;
    struct AllImages {
        static const char *name(void *, m3g_image2d *) { return "robot_texture.png"; }
    };
    for (int variant = 0; variant < 2; variant++) {
        SCOPED_TRACE(variant ? "zlib + external" : "raw");
        m3g_writer_options o = opts(variant ? M3G_WRITER_ZLIB : M3G_WRITER_RAW);
        if (variant) o.external_image = AllImages::name;
        Written ok;
        write(ok, a.list(), &o);
        ASSERT_EQ(ok.st, M3G_OK) << ok.err;
        long n;
        for (n = 0; n < 100000; n++) {
            fail_allocation_after(n);
            long before = failed_allocations();
            Written w;
            write(w, a.list(), &o);
            bool failed = failed_allocations() > before;
            stop_failing_allocations();
            if (!failed) {
                ASSERT_EQ(w.st, M3G_OK) << w.err;
                EXPECT_EQ(w.bytes(), ok.bytes());
                break;
            }
            ASSERT_EQ(w.st, M3G_NO_MEMORY) << "allocation " << n << ": " << w.err;
            ASSERT_EQ(w.data, nullptr);
            ASSERT_EQ(w.size, 0u);
            ASSERT_NE(std::string(w.err).find("out of memory"), std::string::npos) << w.err;
        }
        EXPECT_GT(n, 5) << "the sweep went through the writer's allocations";
        EXPECT_LT(n, 100000);
    }
}

} // namespace
