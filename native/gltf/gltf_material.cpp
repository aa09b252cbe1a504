/*
 * gltf_material.cpp - glTF PBR materials as fixed-function M3G Appearances,
 * a documented approximation (docs/GLTF.md, "Materials"), and their base
 * colour textures: PNG/JPEG decoded by stb_image (what tinygltf uses) after
 * the declared size is checked against the allocation limit, resampled to
 * powers of two (stb_image_resize) no larger than M3G_MAX_TEXTURE_DIMENSION.
 */
#include "gltf_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <stb_image.h>
#include <stb_image_resize.h>

namespace gltf {

namespace {

uint32_t argb(const float c[4])
{
    auto b = [](float x) { return (uint32_t)std::lround(std::min(1.0f, std::max(0.0f, x)) * 255.0f); };
    return (b(c[3]) << 24) | (b(c[0]) << 16) | (b(c[1]) << 8) | b(c[2]);
}

const tinygltf::Material *material_of(const context &ctx, int material)
{
    if (material < 0)
        return nullptr;
    if ((size_t)material >= ctx.model.materials.size())
        fail("materials[" + std::to_string(material) + "] does not exist");
    return &ctx.model.materials[material];
}

/* The power of two nearest to n (ties up), at most the M3G maximum. */
int pot(int n)
{
    int p = 1;
    while (p < n && p < M3G_MAX_TEXTURE_DIMENSION)
        p <<= 1;
    if (p > n && p / 2 >= 1 && (n - p / 2) < (p - n))
        p /= 2;
    return p;
}

ref<m3g_image2d> decode_image(context &ctx, int index)
{
    std::string who = obj_name("images", index);
    const tinygltf::Image &im = ctx.model.images[index];
    const unsigned char *data = im.image.data();
    size_t size = im.image.size();
    if (im.bufferView >= 0)
        data = buffer_view_bytes(ctx, im.bufferView, &size, who);
    if (size == 0)
        fail(who + ": no image data");
    if (size > 0x7FFFFFFF)
        fail(who + ": larger than 2 GB");
    int w = 0, h = 0, comp = 0;
    if (!stbi_info_from_memory(data, (int)size, &w, &h, &comp))
        fail(who + ": not a PNG or JPEG image stb_image can read (" +
             std::string(stbi_failure_reason() ? stbi_failure_reason() : "?") + ")");
    if (w < 1 || h < 1 || comp < 1 || comp > 4)
        fail(who + ": bad image size " + std::to_string(w) + " x " + std::to_string(h));
    /* decode nothing beyond the limit: the declared size is charged first */
    ctx.charge((size_t)w * (size_t)h * (size_t)comp, who + " (" + std::to_string(w) + " x " +
                                                         std::to_string(h) + ")");
    int got_w, got_h, got_comp;
    unsigned char *px = stbi_load_from_memory(data, (int)size, &got_w, &got_h, &got_comp, comp);
    if (!px)
        fail(who + ": cannot be decoded (" +
             std::string(stbi_failure_reason() ? stbi_failure_reason() : "?") + ")");
    std::vector<unsigned char> pixels(px, px + (size_t)w * h * comp);
    stbi_image_free(px);
    int pw = pot(w), ph = pot(h);
    if (pw != w || ph != h) {
        ctx.charge((size_t)pw * ph * comp, who + " resampled");
        std::vector<unsigned char> out((size_t)pw * ph * comp);
        if (!stbir_resize_uint8(pixels.data(), w, h, 0, out.data(), pw, ph, 0, comp))
            fail(who + ": cannot be resampled to " + std::to_string(pw) + " x " + std::to_string(ph));
        pixels.swap(out);
        ctx.warn(who + ": resampled from " + std::to_string(w) + " x " + std::to_string(h) + " to " +
                 std::to_string(pw) + " x " + std::to_string(ph) + " (M3G needs powers of two)");
    }
    static const int formats[5] = {0, M3G_LUMINANCE, M3G_LUMINANCE_ALPHA, M3G_RGB, M3G_RGBA};
    ref<m3g_image2d> img;
    check(m3g_image2d_create_from_pixels(formats[comp], pw, ph, pixels.data(), (int)pixels.size(),
                                         img.out()),
          who);
    return img;
}

m3g_image2d *image_for(context &ctx, int index)
{
    auto it = ctx.images.find(index);
    if (it != ctx.images.end())
        return it->second;
    ref<m3g_image2d> img = decode_image(ctx, index);
    m3g_image2d *p = img;
    ctx.images[index] = std::move(img);
    return p;
}

} // namespace

void decode_images(context &ctx)
{
    const tinygltf::Model &m = ctx.model;
    std::vector<int> wanted;
    std::vector<char> seen(m.images.size(), 0);
    for (size_t i = 0; i < m.nodes.size() && i < ctx.in_scene.size(); i++) {
        int mi = m.nodes[i].mesh;
        if (!ctx.in_scene[i] || mi < 0 || (size_t)mi >= m.meshes.size())
            continue;
        for (const tinygltf::Primitive &p : m.meshes[mi].primitives) {
            int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
            if ((mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                 mode != TINYGLTF_MODE_TRIANGLE_FAN) ||
                p.material < 0 || (size_t)p.material >= m.materials.size())
                continue;
            const tinygltf::TextureInfo &info =
                m.materials[p.material].pbrMetallicRoughness.baseColorTexture;
            if (info.index < 0 || (size_t)info.index >= m.textures.size() || info.texCoord < 0 ||
                info.texCoord > 1)
                continue;
            int src = m.textures[info.index].source;
            if (src < 0 || (size_t)src >= m.images.size() || seen[src])
                continue;
            seen[src] = 1;
            wanted.push_back(src);
        }
    }
    int n = (int)wanted.size();
    ctx.progress("images", 0, n);
    for (int k = 0; k < n; k++) {
        image_for(ctx, wanted[k]);
        ctx.progress("images", k + 1, n);
    }
}

namespace {

double ext_number(const tinygltf::Value &o, const char *key, double dflt)
{
    if (!o.IsObject() || !o.Has(key))
        return dflt;
    const tinygltf::Value &v = o.Get(key);
    return v.IsNumber() ? v.GetNumberAsDouble() : dflt;
}

/* A Texture2D for textures[index] as a material's base colour (MODULATE);
 * KHR_texture_transform of the texture info becomes its transform. */
ref<m3g_texture2d> make_texture(context &ctx, const tinygltf::TextureInfo &info)
{
    const tinygltf::Model &m = ctx.model;
    std::string who = obj_name("textures", info.index);
    if (info.index < 0 || (size_t)info.index >= m.textures.size())
        fail(who + " does not exist");
    const tinygltf::Texture &t = m.textures[info.index];
    if (t.source < 0 || (size_t)t.source >= m.images.size())
        fail(who + ": source image " + std::to_string(t.source) + " does not exist");
    ref<m3g_texture2d> tex;
    check(m3g_texture2d_create(image_for(ctx, t.source), tex.out()), who);
    check(m3g_texture2d_set_blending(tex, M3G_FUNC_MODULATE), who);
    int wrap_s = M3G_WRAP_REPEAT, wrap_t = M3G_WRAP_REPEAT;
    int level = M3G_FILTER_BASE_LEVEL, image = M3G_FILTER_LINEAR;
    if (t.sampler >= 0) {
        if ((size_t)t.sampler >= m.samplers.size())
            fail(who + ": sampler " + std::to_string(t.sampler) + " does not exist");
        const tinygltf::Sampler &s = m.samplers[t.sampler];
        auto wrap = [&](int w) {
            if (w == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE)
                return M3G_WRAP_CLAMP;
            if (w == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT)
                ctx.warn(obj_name("samplers", t.sampler) + ": MIRRORED_REPEAT becomes REPEAT");
            return M3G_WRAP_REPEAT;
        };
        wrap_s = wrap(s.wrapS);
        wrap_t = wrap(s.wrapT);
        if (s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST)
            image = M3G_FILTER_NEAREST;
        switch (s.minFilter) {
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: level = M3G_FILTER_NEAREST; break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: level = M3G_FILTER_LINEAR; break;
        default: level = M3G_FILTER_BASE_LEVEL; break;
        }
    }
    check(m3g_texture2d_set_wrapping(tex, wrap_s, wrap_t), who);
    check(m3g_texture2d_set_filtering(tex, level, image), who);
    auto tt = info.extensions.find("KHR_texture_transform");
    if (tt != info.extensions.end()) {
        /* uv' = T(offset) R(rotation) S(scale) uv, with glTF's rotation
         * matrix [cos sin; -sin cos] (counter-clockwise in UV space) */
        const tinygltf::Value &e = tt->second;
        double ox = 0, oy = 0, sx = 1, sy = 1, r = ext_number(e, "rotation", 0.0);
        if (e.Has("offset") && e.Get("offset").IsArray() && e.Get("offset").ArrayLen() == 2) {
            ox = e.Get("offset").Get(0).GetNumberAsDouble();
            oy = e.Get("offset").Get(1).GetNumberAsDouble();
        }
        if (e.Has("scale") && e.Get("scale").IsArray() && e.Get("scale").ArrayLen() == 2) {
            sx = e.Get("scale").Get(0).GetNumberAsDouble();
            sy = e.Get("scale").Get(1).GetNumberAsDouble();
        }
        double c = std::cos(r), s = std::sin(r);
        float rows[16] = {(float)(c * sx), (float)(s * sy), 0, (float)ox,
                          (float)(-s * sx), (float)(c * sy), 0, (float)oy,
                          0, 0, 1, 0,
                          0, 0, 0, 1};
        m3g_transform tr;
        check(m3g_transform_set_matrix(&tr, rows, 16), who);
        check(m3g_transformable_set_transform(M3G_TRANSFORMABLE(tex.get()), &tr),
              who + " KHR_texture_transform");
        if (e.Has("texCoord") && e.Get("texCoord").IsInt() && e.Get("texCoord").GetNumberAsInt() != info.texCoord)
            ctx.warn(who + ": KHR_texture_transform texCoord is not supported");
    }
    return tex;
}

} // namespace

void base_color(const context &ctx, int material, float out[4])
{
    const tinygltf::Material *mat = material_of(ctx, material);
    for (int k = 0; k < 4; k++)
        out[k] = 1.0f;
    if (mat && mat->pbrMetallicRoughness.baseColorFactor.size() == 4)
        for (int k = 0; k < 4; k++)
            out[k] = (float)mat->pbrMetallicRoughness.baseColorFactor[k];
}

bool material_is_unlit(const context &ctx, int material)
{
    const tinygltf::Material *mat = material_of(ctx, material);
    return mat && mat->extensions.count("KHR_materials_unlit");
}

m3g_appearance *appearance_for(context &ctx, int material, bool vertex_colors)
{
    auto key = std::make_pair(material, vertex_colors ? 1 : 0);
    auto it = ctx.appearances.find(key);
    if (it != ctx.appearances.end())
        return it->second;
    std::string who = material < 0 ? std::string("the default material")
                                   : obj_name("materials", material);
    const tinygltf::Material *mat = material_of(ctx, material);
    ref<m3g_appearance> ap;
    check(m3g_appearance_create(ap.out()), who);
    float bc[4];
    base_color(ctx, material, bc);
    double metallic = mat ? mat->pbrMetallicRoughness.metallicFactor : 1.0;
    double roughness = mat ? mat->pbrMetallicRoughness.roughnessFactor : 1.0;
    metallic = std::min(1.0, std::max(0.0, metallic));
    roughness = std::min(1.0, std::max(0.0, roughness));
    if (!material_is_unlit(ctx, material)) {
        ref<m3g_material> mt;
        check(m3g_material_create(mt.out()), who);
        /* diffuse and ambient: the base colour (with its alpha) */
        check(m3g_material_set_color(mt, M3G_DIFFUSE | M3G_MATERIAL_AMBIENT, argb(bc)), who);
        float em[4] = {0, 0, 0, 1};
        if (mat && mat->emissiveFactor.size() == 3)
            for (int k = 0; k < 3; k++)
                em[k] = (float)mat->emissiveFactor[k];
        check(m3g_material_set_color(mt, M3G_EMISSIVE, argb(em)), who);
        /* specular: F0 = mix(0.04, base, metallic), faded by (1 - roughness);
         * shininess: the Blinn-Phong exponent 2 / a^2 - 2 of the GGX a =
         * roughness^2, clamped to M3G's [0, 128] */
        float sp[4] = {0, 0, 0, 1};
        for (int k = 0; k < 3; k++)
            sp[k] = (float)((0.04 * (1 - metallic) + bc[k] * metallic) * (1 - roughness));
        check(m3g_material_set_color(mt, M3G_SPECULAR, argb(sp)), who);
        double a = roughness * roughness;
        double shin = a > 0 ? 2.0 / (a * a) - 2.0 : 128.0;
        check(m3g_material_set_shininess(mt, (float)std::min(128.0, std::max(0.0, shin))), who);
        m3g_material_set_vertex_color_tracking_enable(mt, vertex_colors);
        check(m3g_appearance_set_material(ap, mt), who);
    }
    /* culling and two-sided lighting; perspective correction for textures */
    ref<m3g_polygon_mode> pm;
    check(m3g_polygon_mode_create(pm.out()), who);
    if (mat && mat->doubleSided) {
        check(m3g_polygon_mode_set_culling(pm, M3G_CULL_NONE), who);
        m3g_polygon_mode_set_two_sided_lighting_enable(pm, 1);
    }
    m3g_polygon_mode_set_perspective_correction_enable(pm, 1);
    check(m3g_appearance_set_polygon_mode(ap, pm), who);
    if (mat && (mat->alphaMode == "BLEND" || mat->alphaMode == "MASK")) {
        ref<m3g_compositing_mode> cm;
        check(m3g_compositing_mode_create(cm.out()), who);
        if (mat->alphaMode == "BLEND") {
            check(m3g_compositing_mode_set_blending(cm, M3G_COMPOSITING_MODE_ALPHA), who);
            m3g_compositing_mode_set_depth_write_enable(cm, 0);
            check(m3g_appearance_set_layer(ap, 1), who); /* after the opaque ones */
        } else {
            double cut = std::min(1.0, std::max(0.0, mat->alphaCutoff));
            check(m3g_compositing_mode_set_alpha_threshold(cm, (float)cut), who);
        }
        check(m3g_appearance_set_compositing_mode(ap, cm), who);
    }
    if (mat && mat->pbrMetallicRoughness.baseColorTexture.index >= 0) {
        const tinygltf::TextureInfo &info = mat->pbrMetallicRoughness.baseColorTexture;
        if (info.texCoord < 0 || info.texCoord > 1) {
            ctx.warn(who + ": baseColorTexture uses TEXCOORD_" + std::to_string(info.texCoord) +
                     ", skipped (M3G has 2 units)");
        } else {
            ref<m3g_texture2d> tex = make_texture(ctx, info);
            check(m3g_appearance_set_texture(ap, info.texCoord, tex), who);
        }
    }
    if (mat && (mat->normalTexture.index >= 0 || mat->occlusionTexture.index >= 0 ||
                mat->emissiveTexture.index >= 0 ||
                mat->pbrMetallicRoughness.metallicRoughnessTexture.index >= 0))
        ctx.warn(who + ": normal, occlusion, emissive and metallic-roughness textures are skipped");
    m3g_appearance *p = ap;
    ctx.appearances[key] = std::move(ap);
    return p;
}

} // namespace gltf
