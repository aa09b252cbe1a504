/*
 * The documented mapping (docs/GLTF.md) on small hand-written glTF files
 * with embedded data: buffers: materials, textures, cameras, lights and the
 * defaults the importer adds. Every expected number is worked by hand from
 * the formulas in docs/GLTF.md (shown next to each check).
 */
#include "gltf_test_util.h"

using namespace m3gtest;

namespace {

/* One triangle (0,0,0) (1,0,0) (0,1,0), optionally with RGBA float colours
 * (0.5, 1, 1, 1) per vertex and texture coordinates. */
std::string triangle_buffers(bool colors) {
    std::vector<uint8_t> b;
    put_floats(&b, {0, 0, 0, 1, 0, 0, 0, 1, 0});
    put_floats(&b, {0, 0, 1, 0, 0, 1}); /* uv at 36 */
    if (colors) put_floats(&b, {0.5f, 1, 1, 1, 0.5f, 1, 1, 1, 0.5f, 1, 1, 1}); /* at 60 */
    std::string s = R"("buffers":[{"byteLength":)" + std::to_string(b.size()) + R"(,"uri":")" + data_uri(b) +
                    R"("}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":24})";
    if (colors) s += R"(,{"buffer":0,"byteOffset":60,"byteLength":48})";
    s += R"(],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
      {"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"})";
    if (colors) s += R"(,{"bufferView":2,"componentType":5126,"count":3,"type":"VEC4"})";
    s += "]";
    return s;
}

/* A file with the triangle as mesh 0 on node 0, plus `extra` top-level
 * members (e.g. "materials":[...]) and `nodes` after node 0. */
std::string file(const std::string &primitive_extra, const std::string &extra,
                 const std::string &more_nodes = "", bool colors = false) {
    std::string attrs = R"("POSITION":0,"TEXCOORD_0":1)";
    if (colors) attrs += R"(,"COLOR_0":2)";
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0)" +
           std::string(more_nodes.empty() ? "" : ",1") + R"(]}],"nodes":[{"mesh":0})" + more_nodes +
           R"(],"meshes":[{"primitives":[{"attributes":{)" + attrs + "}" + primitive_extra + "}]}]," +
           triangle_buffers(colors) + (extra.empty() ? "" : "," + extra) + "}";
}

class GltfMapping : public M3GTest {
protected:
    m3g_appearance *appearance(const Import &im) {
        m3g_mesh *m = m3g_as_mesh(im.find(1));
        EXPECT_NE(m, nullptr);
        m3g_appearance *ap = nullptr;
        if (m) {
            EXPECT_EQ(m3g_mesh_get_appearance(m, 0, &ap), M3G_OK);
        }
        return ap;
    }
    uint32_t color(m3g_material *mt, int target) {
        uint32_t c = 0;
        EXPECT_EQ(m3g_material_get_color(mt, target, &c), M3G_OK);
        return c;
    }
};

TEST_F(GltfMapping, PbrMaterialBecomesTheStatedFixedFunctionMaterial) {
    Import im;
    import_text(file(R"(,"material":0)", R"("materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,0.8],
        "metallicFactor":0,"roughnessFactor":0.5},"emissiveFactor":[0.2,0,0]}])"), &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_appearance *ap = appearance(im);
    ASSERT_NE(ap, nullptr);
    m3g_material *mt = m3g_appearance_get_material(ap);
    ASSERT_NE(mt, nullptr);
    /* diffuse = base colour with alpha: A 0.8*255 = 204 (CC), R 127.5 -> 128
     * (80), G 63.75 -> 64 (40), B FF; ambient its RGB */
    EXPECT_EQ(color(mt, M3G_DIFFUSE), 0xCC8040FFu);
    EXPECT_EQ(color(mt, M3G_MATERIAL_AMBIENT), 0x008040FFu);
    EXPECT_EQ(color(mt, M3G_EMISSIVE), 0x00330000u); /* 0.2 * 255 = 51 */
    /* specular = (0.04 (1 - m) + base m) (1 - r) = 0.04 * 0.5 = 0.02 -> 5 */
    EXPECT_EQ(color(mt, M3G_SPECULAR), 0x00050505u);
    /* shininess = 2 / a^2 - 2, a = r^2 = 0.25: 2 / 0.0625 - 2 = 30 */
    EXPECT_NEAR(m3g_material_get_shininess(mt), 30.0f, 1e-4f);
    EXPECT_EQ(m3g_material_is_vertex_color_tracking_enabled(mt), 0);
    m3g_polygon_mode *pm = m3g_appearance_get_polygon_mode(ap);
    ASSERT_NE(pm, nullptr);
    EXPECT_EQ(m3g_polygon_mode_get_culling(pm), M3G_CULL_BACK);
    EXPECT_EQ(m3g_polygon_mode_get_winding(pm), M3G_WINDING_CCW); /* glTF front faces are CCW */
    EXPECT_EQ(m3g_appearance_get_compositing_mode(ap), nullptr);
}

TEST_F(GltfMapping, DefaultMaterialIsWhiteMetallicRough) {
    Import im;
    import_text(file("", ""), &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_material *mt = m3g_appearance_get_material(appearance(im));
    ASSERT_NE(mt, nullptr);
    EXPECT_EQ(color(mt, M3G_DIFFUSE), 0xFFFFFFFFu);
    /* metallic 1, roughness 1: specular (base * 1) * (1 - 1) = 0; a = 1: shininess 0 */
    EXPECT_EQ(color(mt, M3G_SPECULAR), 0u);
    EXPECT_NEAR(m3g_material_get_shininess(mt), 0.0f, 1e-6f);
}

TEST_F(GltfMapping, DoubleSidedBlendAndMask) {
    Import a, b;
    import_text(file(R"(,"material":0)", R"("materials":[{"doubleSided":true,"alphaMode":"BLEND"}])"), &a);
    import_text(file(R"(,"material":0)", R"("materials":[{"alphaMode":"MASK","alphaCutoff":0.3}])"), &b);
    ASSERT_EQ(a.status, M3G_OK) << a.error;
    ASSERT_EQ(b.status, M3G_OK) << b.error;
    m3g_appearance *ap = appearance(a);
    EXPECT_EQ(m3g_polygon_mode_get_culling(m3g_appearance_get_polygon_mode(ap)), M3G_CULL_NONE);
    EXPECT_EQ(m3g_polygon_mode_is_two_sided_lighting_enabled(m3g_appearance_get_polygon_mode(ap)), 1);
    m3g_compositing_mode *cm = m3g_appearance_get_compositing_mode(ap);
    ASSERT_NE(cm, nullptr);
    EXPECT_EQ(m3g_compositing_mode_get_blending(cm), M3G_COMPOSITING_MODE_ALPHA);
    EXPECT_EQ(m3g_compositing_mode_is_depth_write_enabled(cm), 0);
    EXPECT_EQ(m3g_appearance_get_layer(ap), 1);
    m3g_compositing_mode *mask = m3g_appearance_get_compositing_mode(appearance(b));
    ASSERT_NE(mask, nullptr);
    EXPECT_EQ(m3g_compositing_mode_get_blending(mask), M3G_REPLACE);
    EXPECT_FLOAT_EQ(m3g_compositing_mode_get_alpha_threshold(mask), 0.3f);
}

TEST_F(GltfMapping, VertexColoursTrackWithTheBaseColourBakedIn) {
    Import im;
    import_text(file(R"(,"material":0)", R"("materials":[{"pbrMetallicRoughness":{"baseColorFactor":[1,0.5,1,1]}}])",
                     "", true),
                &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_material *mt = m3g_appearance_get_material(appearance(im));
    ASSERT_NE(mt, nullptr);
    EXPECT_EQ(m3g_material_is_vertex_color_tracking_enabled(mt), 1);
    m3g_vertex_array *ca = m3g_vertex_buffer_get_colors(m3g_mesh_get_vertex_buffer(m3g_as_mesh(im.find(1))));
    ASSERT_NE(ca, nullptr);
    int8_t c[12];
    ASSERT_EQ(m3g_vertex_array_get_bytes(ca, 0, 3, c, 12), M3G_OK);
    /* COLOR_0 (0.5, 1, 1, 1) times (1, 0.5, 1, 1): (0.5, 0.5, 1, 1) -> 128, 128, 255, 255 */
    EXPECT_EQ((uint8_t)c[0], 128);
    EXPECT_EQ((uint8_t)c[1], 128);
    EXPECT_EQ((uint8_t)c[2], 255);
    EXPECT_EQ((uint8_t)c[3], 255);
}

TEST_F(GltfMapping, UnlitHasNoMaterialAndItsBaseColourAsVertexColours) {
    Import im;
    import_text(file(R"(,"material":0)", R"("extensionsUsed":["KHR_materials_unlit"],"extensionsRequired":["KHR_materials_unlit"],
        "materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0,1,0,1]},"extensions":{"KHR_materials_unlit":{}}}])"),
                &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    EXPECT_EQ(m3g_appearance_get_material(appearance(im)), nullptr);
    m3g_vertex_array *ca = m3g_vertex_buffer_get_colors(m3g_mesh_get_vertex_buffer(m3g_as_mesh(im.find(1))));
    ASSERT_NE(ca, nullptr);
    int8_t c[4];
    ASSERT_EQ(m3g_vertex_array_get_bytes(ca, 0, 1, c, 4), M3G_OK);
    EXPECT_EQ((uint8_t)c[0], 0);
    EXPECT_EQ((uint8_t)c[1], 255);
    EXPECT_EQ((uint8_t)c[2], 0);
}

const char *kPng2x2 = "iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAYAAABytg0kAAAAE0lEQVR4nGP4z8DwHwyBNAg0AABJSQl4KKDbdwAAAABJRU5ErkJggg==";
const char *kPng3x2 = "iVBORw0KGgoAAAANSUhEUgAAAAMAAAACCAIAAAASFvFNAAAAF0lEQVR4nGP4z8DAAMFcInIaRjZuAVEAM1kEwOQkmMsAAAAASUVORK5CYII=";

TEST_F(GltfMapping, BaseColourTextureWithSamplerAndTransform) {
    Import im;
    import_text(file(R"(,"material":0)",
                     std::string(R"("extensionsUsed":["KHR_texture_transform"],
        "materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0,
          "extensions":{"KHR_texture_transform":{"offset":[0.5,0],"scale":[2,2]}}}}}],
        "textures":[{"source":0,"sampler":0}],
        "samplers":[{"magFilter":9728,"minFilter":9987,"wrapS":33071,"wrapT":10497}],
        "images":[{"uri":"data:image/png;base64,)") + kPng2x2 + R"("}])"),
                &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_texture2d *tex = nullptr;
    ASSERT_EQ(m3g_appearance_get_texture(appearance(im), 0, &tex), M3G_OK);
    ASSERT_NE(tex, nullptr);
    EXPECT_EQ(m3g_texture2d_get_blending(tex), M3G_FUNC_MODULATE);
    EXPECT_EQ(m3g_texture2d_get_wrapping_s(tex), M3G_WRAP_CLAMP);
    EXPECT_EQ(m3g_texture2d_get_wrapping_t(tex), M3G_WRAP_REPEAT);
    EXPECT_EQ(m3g_texture2d_get_image_filter(tex), M3G_FILTER_NEAREST);
    EXPECT_EQ(m3g_texture2d_get_level_filter(tex), M3G_FILTER_LINEAR); /* LINEAR_MIPMAP_LINEAR */
    m3g_image2d *img = m3g_texture2d_get_image(tex);
    EXPECT_EQ(m3g_image2d_get_format(img), M3G_RGBA);
    EXPECT_EQ(m3g_image2d_get_width(img), 2);
    const uint8_t *px = m3g_image2d_get_pixels(img);
    EXPECT_EQ(px[0], 255); /* top-left red, as the PNG was written */
    EXPECT_EQ(px[15], 128); /* bottom-right alpha */
    /* T(0.5, 0) S(2, 2): rows [2 0 0 0.5; 0 2 0 0; 0 0 1 0; 0 0 0 1] */
    m3g_transform t;
    ASSERT_EQ(m3g_transformable_get_transform(M3G_TRANSFORMABLE(tex), &t), M3G_OK);
    EXPECT_MAT_NEAR(t, 1e-6f, 2, 0, 0, 0.5f, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

TEST_F(GltfMapping, NonPowerOfTwoImageIsResampled) {
    Import im;
    import_text(file(R"(,"material":0)", std::string(R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],
        "textures":[{"source":0}],"images":[{"uri":"data:image/png;base64,)") + kPng3x2 + R"("}])"),
                &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_texture2d *tex = nullptr;
    ASSERT_EQ(m3g_appearance_get_texture(appearance(im), 0, &tex), M3G_OK);
    m3g_image2d *img = m3g_texture2d_get_image(tex);
    /* 3 -> the nearest power of two, ties up: 4; 2 stays */
    EXPECT_EQ(m3g_image2d_get_width(img), 4);
    EXPECT_EQ(m3g_image2d_get_height(img), 2);
    EXPECT_EQ(m3g_image2d_get_format(img), M3G_RGB);
    EXPECT_GE(im.summary.warnings, 1);
}

TEST_F(GltfMapping, CamerasBecomeM3GCamerasAndTheFirstIsActive) {
    Import im;
    import_text(file("", R"("cameras":[{"type":"perspective","perspective":{"yfov":0.5,"aspectRatio":1.5,"znear":0.1,"zfar":100}},
        {"type":"perspective","perspective":{"yfov":1.0,"znear":0.5}},
        {"type":"orthographic","orthographic":{"xmag":2,"ymag":1,"znear":0.1,"zfar":10}}])",
                     R"(,{"children":[2,3]},{"camera":1},{"camera":0,"translation":[0,0,5]})"),
                &im);
    /* node 1 holds nodes 2 (camera 1) and 3 (camera 0); the first camera
     * node by index, node 2, is active */
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_camera *c1 = m3g_as_camera(im.find(3)), *c0 = m3g_as_camera(im.find(4));
    ASSERT_NE(c1, nullptr);
    ASSERT_NE(c0, nullptr);
    EXPECT_EQ(m3g_world_get_active_camera(m3g_as_world(im.world())), c1);
    float p[4];
    int type;
    ASSERT_EQ(m3g_camera_get_projection_params(c0, p, 4, &type), M3G_OK);
    EXPECT_EQ(type, M3G_PERSPECTIVE);
    EXPECT_NEAR(p[0], 28.647890f, 1e-4f); /* 0.5 rad in degrees */
    EXPECT_FLOAT_EQ(p[1], 1.5f);
    EXPECT_FLOAT_EQ(p[2], 0.1f);
    EXPECT_FLOAT_EQ(p[3], 100.0f);
    ASSERT_EQ(m3g_camera_get_projection_params(c1, p, 4, &type), M3G_OK);
    EXPECT_NEAR(p[0], 57.29578f, 1e-4f);
    EXPECT_FLOAT_EQ(p[1], 1.0f);       /* no aspectRatio: 1 (docs/GLTF.md) */
    EXPECT_FLOAT_EQ(p[3], 5000.0f);    /* infinite: 10,000 znear */
}

TEST_F(GltfMapping, OrthographicCameraIsParallel) {
    Import im;
    import_text(file("", R"("cameras":[{"type":"orthographic","orthographic":{"xmag":2,"ymag":1,"znear":0.1,"zfar":10}}])",
                     R"(,{"camera":0})"),
                &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    float p[4];
    int type;
    ASSERT_EQ(m3g_camera_get_projection_params(m3g_as_camera(im.find(2)), p, 4, &type), M3G_OK);
    EXPECT_EQ(type, M3G_PARALLEL);
    EXPECT_FLOAT_EQ(p[0], 2.0f); /* height 2 ymag */
    EXPECT_FLOAT_EQ(p[1], 2.0f); /* xmag / ymag */
    EXPECT_FLOAT_EQ(p[2], 0.1f);
    EXPECT_FLOAT_EQ(p[3], 10.0f);
}

TEST_F(GltfMapping, WithoutACameraOneFramesTheScene) {
    Import im;
    import_text(file("", ""), &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_camera *cam = m3g_world_get_active_camera(m3g_as_world(im.world()));
    ASSERT_NE(cam, nullptr);
    EXPECT_EQ(m3g_object_get_user_id(M3G_OBJECT(cam)), 0);
    /* bounds (0,0,0)-(1,1,0): centre (0.5, 0.5, 0), radius sqrt(2)/2; the
     * camera 2r = sqrt(2) in front, looking down -Z, fovy 60 */
    EXPECT_VEC_NEAR(translation(M3G_OBJECT(cam)), 1e-4f, 0.5f, 0.5f, 1.41421f);
    float p[4];
    int type;
    ASSERT_EQ(m3g_camera_get_projection_params(cam, p, 4, &type), M3G_OK);
    EXPECT_FLOAT_EQ(p[0], 60.0f);
    EXPECT_LT(p[2], 1.41421f - 0.70711f); /* near in front of the bounds */
    EXPECT_GT(p[3], 1.41421f + 0.70711f); /* far behind them */
    /* default lights (none in the file) and Background */
    m3g_background *bg = m3g_world_get_background(m3g_as_world(im.world()));
    ASSERT_NE(bg, nullptr);
    EXPECT_EQ(m3g_background_get_color(bg), 0xFF404040u);
    int lights = 0;
    m3g_group *w = M3G_GROUP(im.world());
    for (int c = 0; c < m3g_group_get_child_count(w); c++) {
        m3g_node *n;
        m3g_group_get_child(w, c, &n);
        lights += m3g_as_light(M3G_OBJECT(n)) != nullptr;
    }
    EXPECT_EQ(lights, 2);
}

TEST_F(GltfMapping, PunctualLightsByTheStatedFormulas) {
    Import im;
    import_text(file("", R"("extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[
        {"type":"directional","color":[1,0.5,0],"intensity":2},
        {"type":"point","range":10},
        {"type":"spot","intensity":3,"spot":{"innerConeAngle":0.2,"outerConeAngle":0.5}}]}})",
                     R"(,{"children":[2,3,4]},{"extensions":{"KHR_lights_punctual":{"light":0}}},
        {"extensions":{"KHR_lights_punctual":{"light":1}}},{"extensions":{"KHR_lights_punctual":{"light":2}}})"),
                &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_light *d = m3g_as_light(im.find(3)), *pt = m3g_as_light(im.find(4)), *sp = m3g_as_light(im.find(5));
    ASSERT_NE(d, nullptr);
    ASSERT_NE(pt, nullptr);
    ASSERT_NE(sp, nullptr);
    EXPECT_EQ(m3g_light_get_mode(d), M3G_DIRECTIONAL);
    EXPECT_EQ(m3g_light_get_color(d), 0xFF8000u); /* 0.5 * 255 = 127.5 -> 128 */
    EXPECT_FLOAT_EQ(m3g_light_get_intensity(d), 2.0f);
    EXPECT_EQ(m3g_light_get_mode(pt), M3G_OMNI);
    /* range 10: 1, 4.5 / 10, 75 / 100 */
    EXPECT_FLOAT_EQ(m3g_light_get_constant_attenuation(pt), 1.0f);
    EXPECT_FLOAT_EQ(m3g_light_get_linear_attenuation(pt), 0.45f);
    EXPECT_FLOAT_EQ(m3g_light_get_quadratic_attenuation(pt), 0.75f);
    EXPECT_EQ(m3g_light_get_mode(sp), M3G_SPOT);
    /* no range: inverse square */
    EXPECT_FLOAT_EQ(m3g_light_get_constant_attenuation(sp), 0.0f);
    EXPECT_FLOAT_EQ(m3g_light_get_quadratic_attenuation(sp), 1.0f);
    EXPECT_NEAR(m3g_light_get_spot_angle(sp), 28.647890f, 1e-4f);
    /* ln 0.25 / ln((cos 0.2 + cos 0.5) / 2) = 18.77547 */
    EXPECT_NEAR(m3g_light_get_spot_exponent(sp), 18.77547f, 1e-3f);
    /* the file's lights: no default ones added */
    int lights = 0;
    m3g_group *w = M3G_GROUP(im.world());
    for (int c = 0; c < m3g_group_get_child_count(w); c++) {
        m3g_node *n;
        m3g_group_get_child(w, c, &n);
        lights += m3g_as_light(M3G_OBJECT(n)) != nullptr;
    }
    EXPECT_EQ(lights, 0);
}

TEST_F(GltfMapping, MatrixNodeIsDecomposedIntoTrs) {
    Import im;
    /* T(1, 2, 3) R(90 deg about Z) S(2, 2, 2), column-major:
     * columns (0, 2, 0, 0), (-2, 0, 0, 0), (0, 0, 2, 0), (1, 2, 3, 1) */
    import_text(file("", "", R"(,{"matrix":[0,2,0,0, -2,0,0,0, 0,0,2,0, 1,2,3,1]})"), &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_object *n = im.find(2);
    EXPECT_VEC_NEAR(translation(n), 1e-6f, 1, 2, 3);
    EXPECT_VEC_NEAR(scale_of(n), 1e-6f, 2, 2, 2);
    EXPECT_VEC_NEAR(orientation(n), 1e-4f, 90, 0, 0, 1);
}

TEST_F(GltfMapping, StripsAreRealStrips) {
    /* a 2 x 1 grid of quads as 4 triangles: one strip of 6 indices */
    std::vector<uint8_t> b;
    put_floats(&b, {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0});
    put_u16(&b, {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4});
    std::string json = R"({"asset":{"version":"2.0"},"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
      "buffers":[{"byteLength":96,"uri":")" + data_uri(b) + R"("}],
      "bufferViews":[{"buffer":0,"byteLength":72},{"buffer":0,"byteOffset":72,"byteLength":24}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":6,"type":"VEC3","min":[0,0,0],"max":[2,1,0]},
                   {"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"}]})";
    Import im;
    import_text(json, &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_index_buffer *ib;
    ASSERT_EQ(m3g_mesh_get_index_buffer(m3g_as_mesh(im.find(1)), 0, &ib), M3G_OK);
    ASSERT_EQ(m3g_index_buffer_get_index_count(ib), 12);
    int32_t tri[12];
    ASSERT_EQ(m3g_index_buffer_get_indices(ib, tri, 12), M3G_OK);
    /* the same 4 triangles with the same winding (as rotations of the input) */
    std::vector<std::vector<int>> want = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
    for (int t = 0; t < 4; t++) {
        std::vector<int> got = {tri[t * 3], tri[t * 3 + 1], tri[t * 3 + 2]};
        bool found = false;
        for (auto &w : want)
            for (int r = 0; r < 3; r++)
                found |= got[0] == w[r] && got[1] == w[(r + 1) % 3] && got[2] == w[(r + 2) % 3];
        EXPECT_TRUE(found) << "triangle " << t;
    }
    /* one strip (a chain of 4 triangles walked from an end): as a strip,
     * each triangle shares two vertices with the one before */
    int shared = 0;
    for (int t = 1; t < 4; t++) {
        int s = 0;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) s += tri[t * 3 + i] == tri[(t - 1) * 3 + j];
        shared += s == 2;
    }
    EXPECT_EQ(shared, 3);
}

TEST_F(GltfMapping, PrimitivesOverTheVertexLimitAreSplit) {
    /* a TRIANGLE_STRIP of 70,002 vertices (i / 2, i % 2, 0): 70,000 triangles */
    const int n = 70002;
    std::vector<uint8_t> b;
    for (int i = 0; i < n; i++) put_floats(&b, {(float)(i / 2), (float)(i % 2), 0});
    std::string json = R"({"asset":{"version":"2.0"},"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"mode":5}]}],
      "buffers":[{"byteLength":)" + std::to_string(b.size()) + R"(,"uri":")" + data_uri(b) + R"("}],
      "bufferViews":[{"buffer":0,"byteLength":)" + std::to_string(b.size()) + R"(}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":70002,"type":"VEC3","min":[0,0,0],"max":[35000,1,0]}]})";
    Import im;
    import_text(json, &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_group *g = m3g_as_group(im.find(1));
    ASSERT_NE(g, nullptr) << "a mesh in two Meshes hangs under the node's Group";
    ASSERT_EQ(m3g_group_get_child_count(g), 2);
    int triangles = 0;
    for (int c = 0; c < 2; c++) {
        m3g_node *ch;
        ASSERT_EQ(m3g_group_get_child(g, c, &ch), M3G_OK);
        m3g_mesh *m = m3g_as_mesh(M3G_OBJECT(ch));
        ASSERT_NE(m, nullptr);
        EXPECT_LE(m3g_vertex_buffer_get_vertex_count(m3g_mesh_get_vertex_buffer(m)), 65535);
        m3g_index_buffer *ib;
        ASSERT_EQ(m3g_mesh_get_index_buffer(m, 0, &ib), M3G_OK);
        triangles += m3g_index_buffer_get_index_count(ib) / 3;
    }
    EXPECT_EQ(triangles, 70000);
    /* the first piece takes vertices 0..65534 (65,533 triangles), the second
     * the rest from 65,533 on: 70,002 - 65,533 = 4,469 */
    EXPECT_EQ(im.summary.vertices, 65535 + 4469);
    EXPECT_EQ(im.summary.meshes, 2);
}

} // namespace
