/*
 * gltf_scene.cpp - the node hierarchy (docs/GLTF.md, "Nodes"): glTF node i
 * becomes an M3G Node with userID i + 1 and the glTF local TRS (a `matrix`
 * decomposed by GLM); cameras, KHR_lights_punctual lights, the active camera
 * (a framing one when the file has none), default lights and a Background.
 */
#include "gltf_internal.hpp"

#include <algorithm>
#include <cmath>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/matrix_decompose.hpp>

namespace gltf {

namespace {

const double kPi = 3.14159265358979323846;
/* far plane of a glTF camera with an infinite far: znear times this */
const double kInfiniteFarRatio = 10000.0;
const uint32_t kBackgroundColor = 0xFF404040u;

std::string node_name(int i)
{
    return obj_name("nodes", i);
}

/* Unit quaternion (x, y, z, w) into M3G's angle-axis setter. */
void set_quat(m3g_transformable *t, double x, double y, double z, double w, const std::string &who)
{
    double len = std::sqrt(x * x + y * y + z * z + w * w);
    if (!(len > 0))
        fail(who + ": rotation is not a unit quaternion");
    x /= len, y /= len, z /= len, w /= len;
    double s = std::sqrt(x * x + y * y + z * z);
    if (s < 1e-12) {
        check(m3g_transformable_set_orientation(t, 0, 0, 0, 1), who);
        return;
    }
    double angle = 2.0 * std::atan2(s, w) * 180.0 / kPi;
    check(m3g_transformable_set_orientation(t, (float)angle, (float)(x / s), (float)(y / s),
                                            (float)(z / s)),
          who);
}

void set_trs(context &ctx, m3g_node *n, const tinygltf::Node &g, int i)
{
    std::string who = node_name(i);
    m3g_transformable *t = M3G_TRANSFORMABLE(n);
    if (g.matrix.size() == 16) {
        glm::dmat4 m = glm::make_mat4(g.matrix.data());
        glm::dvec3 scale, trans, skew;
        glm::dquat rot;
        glm::dvec4 persp;
        bool ok = glm::decompose(m, scale, rot, trans, skew, persp);
        if (ok) { /* does TRS give the matrix back? (no shear, no projection) */
            glm::dmat4 back = glm::translate(glm::dmat4(1.0), trans) * glm::mat4_cast(rot) *
                              glm::scale(glm::dmat4(1.0), scale);
            double big = 1e-30;
            for (int c = 0; c < 4; c++)
                for (int r = 0; r < 4; r++)
                    big = std::max(big, std::fabs(m[c][r]));
            for (int c = 0; c < 4 && ok; c++)
                for (int r = 0; r < 4 && ok; r++)
                    ok = std::fabs(back[c][r] - m[c][r]) <= 1e-5 * big;
        }
        if (ok) {
            m3g_transformable_set_translation(t, (float)trans.x, (float)trans.y, (float)trans.z);
            set_quat(t, rot.x, rot.y, rot.z, rot.w, who);
            m3g_transformable_set_scale(t, (float)scale.x, (float)scale.y, (float)scale.z);
        } else {
            float f[16];
            for (int k = 0; k < 16; k++)
                f[k] = (float)g.matrix[k];
            if (f[3] != 0 || f[7] != 0 || f[11] != 0 || f[15] != 1)
                fail(who + ": matrix is not affine");
            m3g_transform tr;
            to_m3g(f, &tr);
            check(m3g_transformable_set_transform(t, &tr), who + " matrix");
            ctx.warn(who + ": matrix is not translation-rotation-scale; kept as a general matrix");
        }
        return;
    }
    if (!g.matrix.empty())
        fail(who + ": matrix has " + std::to_string(g.matrix.size()) + " elements");
    if (g.translation.size() == 3)
        m3g_transformable_set_translation(t, (float)g.translation[0], (float)g.translation[1],
                                          (float)g.translation[2]);
    else if (!g.translation.empty())
        fail(who + ": translation has " + std::to_string(g.translation.size()) + " elements");
    if (g.rotation.size() == 4)
        set_quat(t, g.rotation[0], g.rotation[1], g.rotation[2], g.rotation[3], who);
    else if (!g.rotation.empty())
        fail(who + ": rotation has " + std::to_string(g.rotation.size()) + " elements");
    if (g.scale.size() == 3)
        m3g_transformable_set_scale(t, (float)g.scale[0], (float)g.scale[1], (float)g.scale[2]);
    else if (!g.scale.empty())
        fail(who + ": scale has " + std::to_string(g.scale.size()) + " elements");
}

ref<m3g_node> make_camera(context &ctx, int ci)
{
    const tinygltf::Model &m = ctx.model;
    std::string who = obj_name("cameras", ci);
    if (ci < 0 || (size_t)ci >= m.cameras.size())
        fail(who + " does not exist");
    const tinygltf::Camera &c = m.cameras[ci];
    ref<m3g_camera> cam;
    check(m3g_camera_create(cam.out()), who);
    if (c.type == "perspective") {
        const tinygltf::PerspectiveCamera &p = c.perspective;
        double fovy = p.yfov * 180.0 / kPi;
        double aspect = p.aspectRatio > 0 ? p.aspectRatio : 1.0;
        double far = p.zfar > 0 ? p.zfar : p.znear * kInfiniteFarRatio;
        if (!(fovy > 0 && fovy < 180 && p.znear > 0 && far > p.znear))
            fail(who + ": perspective yfov " + std::to_string(p.yfov) + ", znear " +
                 std::to_string(p.znear) + ", zfar " + std::to_string(p.zfar) + " out of range");
        check(m3g_camera_set_perspective(cam, (float)fovy, (float)aspect, (float)p.znear, (float)far),
              who);
    } else if (c.type == "orthographic") {
        const tinygltf::OrthographicCamera &o = c.orthographic;
        double xm = std::fabs(o.xmag), ym = std::fabs(o.ymag);
        if (!(xm > 0 && ym > 0 && o.zfar > o.znear && std::isfinite(o.zfar)))
            fail(who + ": orthographic xmag/ymag/znear/zfar out of range");
        check(m3g_camera_set_parallel(cam, (float)(2 * ym), (float)(xm / ym), (float)o.znear,
                                      (float)o.zfar),
              who);
    } else {
        fail(who + ": type \"" + c.type + "\" is neither perspective nor orthographic");
    }
    return ref<m3g_node>(M3G_NODE(cam.release()));
}

ref<m3g_node> make_light(context &ctx, int li)
{
    const tinygltf::Model &m = ctx.model;
    std::string who = "KHR_lights_punctual.lights[" + std::to_string(li) + "]";
    if (li < 0 || (size_t)li >= m.lights.size())
        fail(who + " does not exist");
    const tinygltf::Light &l = m.lights[li];
    ref<m3g_light> light;
    check(m3g_light_create(light.out()), who);
    float rgb[3] = {1, 1, 1};
    if (l.color.size() == 3)
        for (int k = 0; k < 3; k++)
            rgb[k] = (float)l.color[k];
    auto byte = [](float x) { return (uint32_t)std::lround(std::min(1.0f, std::max(0.0f, x)) * 255.0f); };
    m3g_light_set_color(light, (byte(rgb[0]) << 16) | (byte(rgb[1]) << 8) | byte(rgb[2]));
    m3g_light_set_intensity(light, (float)l.intensity);
    if (l.type == "directional") {
        check(m3g_light_set_mode(light, M3G_DIRECTIONAL), who);
    } else if (l.type == "point" || l.type == "spot") {
        check(m3g_light_set_mode(light, l.type == "point" ? M3G_OMNI : M3G_SPOT), who);
        /* inverse square as glTF; with a range, 1 / (1 + 4.5 d/r + 75 (d/r)^2),
         * about 1/80 at the range */
        if (l.range > 0)
            check(m3g_light_set_attenuation(light, 1.0f, (float)(4.5 / l.range),
                                            (float)(75.0 / (l.range * l.range))),
                  who);
        else
            check(m3g_light_set_attenuation(light, 0.0f, 0.0f, 1.0f), who);
        if (l.type == "spot") {
            double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
            if (!(inner >= 0 && inner < outer && outer <= kPi / 2))
                fail(who + ": spot cone angles out of range");
            check(m3g_light_set_spot_angle(light, (float)(outer * 180.0 / kPi)), who);
            /* cos^e equals glTF's falloff (1/4) at the angle whose cosine is
             * midway between the cone's cosines */
            double cmid = (std::cos(inner) + std::cos(outer)) / 2;
            double e = cmid < 1 ? std::log(0.25) / std::log(cmid) : 128.0;
            check(m3g_light_set_spot_exponent(light, (float)std::min(128.0, std::max(0.0, e))), who);
        }
    } else {
        fail(who + ": type \"" + l.type + "\" is not directional, point or spot");
    }
    ctx.light_count++;
    return ref<m3g_node>(M3G_NODE(light.release()));
}

int light_of(const tinygltf::Node &g)
{
    auto it = g.extensions.find("KHR_lights_punctual");
    if (it == g.extensions.end() || !it->second.IsObject() || !it->second.Has("light"))
        return -1;
    const tinygltf::Value &v = it->second.Get("light");
    if (!v.IsInt())
        fail("KHR_lights_punctual: light is not an integer");
    int li = v.GetNumberAsInt();
    return li < 0 ? INT32_MAX : li; /* a negative index fails as "does not exist" */
}

/* The Mesh objects of node i's mesh. */
void make_meshes(context &ctx, int i, std::vector<ref<m3g_node>> *contents)
{
    const tinygltf::Node &g = ctx.model.nodes[i];
    std::string who = node_name(i);
    if (g.mesh < 0 || (size_t)g.mesh >= ctx.model.meshes.size())
        fail(who + ": mesh " + std::to_string(g.mesh) + " does not exist");
    mesh_data &md = build_mesh(ctx, g.mesh);
    bool skin = g.skin >= 0;
    if (skin && (size_t)g.skin >= ctx.model.skins.size())
        fail(who + ": skin " + std::to_string(g.skin) + " does not exist");
    if (skin)
        for (const auto &s : ctx.skins)
            if (s.skin == g.skin) {
                ctx.warn(who + ": skins[" + std::to_string(g.skin) +
                         "] is already used by another node: drawn unskinned in bind pose");
                skin = false;
                break;
            }
    std::vector<float> weights = md.default_weights;
    if (!g.weights.empty()) {
        if (g.weights.size() != (size_t)md.target_count)
            fail(who + ": " + std::to_string(g.weights.size()) + " weights for " +
                 std::to_string(md.target_count) + " morph targets");
        for (size_t t = 0; t < g.weights.size(); t++)
            weights[t] = (float)g.weights[t];
    }
    bool skinned_done = false;
    for (const mesh_part &part : md.parts) {
        std::vector<m3g_index_buffer *> ibs;
        std::vector<m3g_appearance *> aps;
        for (size_t k = 0; k < part.submeshes.size(); k++) {
            ibs.push_back(part.submeshes[k]);
            aps.push_back(part.appearances[k]);
        }
        if (ibs.empty())
            continue;
        ref<m3g_mesh> mesh;
        if (skin && part.skinned && !skinned_done) {
            if (md.target_count)
                ctx.warn(who + ": a skinned mesh with morph targets: the targets are skipped");
            ref<m3g_group> skeleton;
            check(m3g_group_create(skeleton.out()), who + " skeleton");
            ref<m3g_skinned_mesh> sm;
            check(m3g_skinned_mesh_create(part.vb, ibs.data(), (int)ibs.size(), aps.data(),
                                          (int)aps.size(), skeleton, sm.out()),
                  who + " SkinnedMesh");
            ctx.skins.push_back({i, g.skin, sm.get(), &part});
            mesh = ref<m3g_mesh>(M3G_MESH(sm.release()));
            skinned_done = true;
        } else if (md.target_count && !part.targets.empty()) {
            std::vector<m3g_vertex_buffer *> tg;
            for (const auto &t : part.targets)
                tg.push_back(t);
            ref<m3g_morphing_mesh> mm;
            check(m3g_morphing_mesh_create(part.vb, tg.data(), (int)tg.size(), ibs.data(),
                                           (int)ibs.size(), aps.data(), (int)aps.size(), mm.out()),
                  who + " MorphingMesh");
            check(m3g_morphing_mesh_set_weights(mm, weights.data(), (int)weights.size()), who);
            mesh = ref<m3g_mesh>(M3G_MESH(mm.release()));
        } else {
            if (skin && part.skinned)
                ctx.warn(who + ": a skinned mesh in several vertex buffers: only the first is skinned");
            check(m3g_mesh_create(part.vb, ibs.data(), (int)ibs.size(), aps.data(), (int)aps.size(),
                                  mesh.out()),
                  who + " Mesh");
        }
        ctx.summary.meshes++;
        ctx.summary.submeshes += (int)ibs.size();
        ctx.node_meshes[i].push_back(mesh.get());
        contents->push_back(ref<m3g_node>(M3G_NODE(mesh.release())));
    }
}

void check_hierarchy(context &ctx)
{
    const std::vector<tinygltf::Node> &nodes = ctx.model.nodes;
    int n = (int)nodes.size();
    ctx.parent.assign(n, -1);
    for (int i = 0; i < n; i++)
        for (int c : nodes[i].children) {
            if (c < 0 || c >= n)
                fail(node_name(i) + ": child " + std::to_string(c) + " does not exist");
            if (c == i)
                fail(node_name(i) + ": is its own child (a cycle in the node graph)");
            if (ctx.parent[c] >= 0)
                fail(node_name(c) + ": has two parents (" + node_name(ctx.parent[c]) + " and " +
                     node_name(i) + ")");
            ctx.parent[c] = i;
        }
    /* one parent each: a cycle is a walk up that does not end */
    std::vector<char> state(n, 0); /* 0 unknown, 1 on the walk, 2 reaches a root */
    for (int i = 0; i < n; i++) {
        std::vector<int> walk;
        int k = i;
        while (k >= 0 && state[k] == 0) {
            state[k] = 1;
            walk.push_back(k);
            k = ctx.parent[k];
        }
        if (k >= 0 && state[k] == 1)
            fail(node_name(k) + ": the node graph has a cycle through it");
        for (int w : walk)
            state[w] = 2;
    }
}

} // namespace

void build_scene(context &ctx)
{
    const tinygltf::Model &m = ctx.model;
    int n = (int)m.nodes.size();
    check_hierarchy(ctx);
    ctx.nodes.resize(n);
    ctx.node_meshes.assign(n, {});
    ctx.meshes.resize(m.meshes.size());
    ctx.in_scene.assign(n, 0);
    check_skins(ctx);
    /* the default scene, or scene 0; with no scene, every root node */
    std::vector<int> roots;
    if (!m.scenes.empty()) {
        int si = m.defaultScene >= 0 ? m.defaultScene : 0;
        if ((size_t)si >= m.scenes.size())
            fail("scene " + std::to_string(si) + " does not exist");
        for (int r : m.scenes[si].nodes) {
            if (r < 0 || r >= n)
                fail(obj_name("scenes", si) + ": node " + std::to_string(r) + " does not exist");
            if (ctx.parent[r] >= 0)
                fail(obj_name("scenes", si) + ": " + node_name(r) + " is not a root node");
            roots.push_back(r);
        }
        if (m.scenes.size() > 1)
            ctx.warn("only scene " + std::to_string(si) + " of " + std::to_string(m.scenes.size()) +
                     " is imported");
    } else {
        for (int i = 0; i < n; i++)
            if (ctx.parent[i] < 0)
                roots.push_back(i);
    }
    std::vector<int> stack(roots.begin(), roots.end());
    while (!stack.empty()) {
        int k = stack.back();
        stack.pop_back();
        if (ctx.in_scene[k])
            fail("scene: " + node_name(k) + " is listed twice");
        ctx.in_scene[k] = 1;
        for (int c : m.nodes[k].children)
            stack.push_back(c);
    }
    decode_images(ctx);
    check(m3g_world_create(ctx.world.out()), "the World");
    int made = 0, total = 0;
    for (int i = 0; i < n; i++)
        total += ctx.in_scene[i];
    for (int i = 0; i < n; i++) {
        if (!ctx.in_scene[i])
            continue;
        const tinygltf::Node &g = m.nodes[i];
        std::string who = node_name(i);
        std::vector<ref<m3g_node>> contents;
        if (g.mesh >= 0)
            make_meshes(ctx, i, &contents);
        if (g.camera >= 0) {
            contents.push_back(make_camera(ctx, g.camera));
            if (!ctx.active_camera)
                ctx.active_camera = ref<m3g_camera>((m3g_camera *)m3g_object_ref(contents.back().obj()));
        }
        int li = light_of(g);
        if (li >= 0)
            contents.push_back(make_light(ctx, li));
        ref<m3g_node> node;
        if (g.children.empty() && contents.size() == 1) {
            node = std::move(contents[0]);
        } else {
            ref<m3g_group> grp;
            check(m3g_group_create(grp.out()), who);
            for (auto &c : contents)
                check(m3g_group_add_child(grp, c), who);
            node = ref<m3g_node>(M3G_NODE(grp.release()));
        }
        m3g_object_set_user_id(node.obj(), i + 1);
        set_trs(ctx, node, g, i);
        if (!g.name.empty())
            ctx.names.push_back({node.obj(), g.name});
        ctx.nodes[i] = std::move(node);
        ctx.summary.nodes++;
        ctx.progress("nodes", ++made, total);
    }
    for (int i = 0; i < n; i++) {
        if (!ctx.in_scene[i])
            continue;
        for (int c : m.nodes[i].children)
            check(m3g_group_add_child(m3g_as_group(ctx.nodes[i].obj()), ctx.nodes[c]), node_name(i));
    }
    for (int r : roots)
        check(m3g_group_add_child(M3G_GROUP(ctx.world.get()), ctx.nodes[r]), "the World");
    for (int i = 0; i < n; i++)
        if (!ctx.in_scene[i]) {
            ctx.warn(node_name(i) + " is not in the scene: not imported");
            break;
        }
}

void finish_scene(context &ctx)
{
    m3g_group *world = M3G_GROUP(ctx.world.get());
    if (!ctx.active_camera) {
        /* frame the bounds of everything drawn, as it is at import */
        m3g_camera *cam = nullptr;
        check(m3g_world_add_framing_camera(ctx.world, 1.0f, &cam), "the framing camera");
        ctx.active_camera = ref<m3g_camera>((m3g_camera *)m3g_object_ref(M3G_OBJECT(cam)));
    }
    check(m3g_world_set_active_camera(ctx.world, ctx.active_camera), "the active camera");
    if (ctx.light_count == 0) {
        /* so that lit materials show: a dim ambient light and a white
         * directional one shining down -Z (the framing camera's view) */
        ref<m3g_light> amb, dir;
        check(m3g_light_create(amb.out()), "the default lights");
        check(m3g_light_set_mode(amb, M3G_LIGHT_AMBIENT), "the default lights");
        m3g_light_set_color(amb, 0x404040);
        check(m3g_light_create(dir.out()), "the default lights");
        check(m3g_group_add_child(world, M3G_NODE(amb.get())), "the default lights");
        check(m3g_group_add_child(world, M3G_NODE(dir.get())), "the default lights");
    }
    ref<m3g_background> bg;
    check(m3g_background_create(bg.out()), "the Background");
    m3g_background_set_color(bg, kBackgroundColor);
    check(m3g_world_set_background(ctx.world, bg), "the Background");
}

} // namespace gltf
