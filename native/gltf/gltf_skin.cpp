/*
 * gltf_skin.cpp - glTF skins as SkinnedMeshes (docs/GLTF.md, "Skins").
 *
 * M3G keeps the bones under the SkinnedMesh's skeleton Group; glTF puts them
 * anywhere (usually beside the mesh node). Each top joint (a joint without a
 * joint above it) moves, with everything below it, under the skeleton; the
 * Group that takes the place of its old parent P gets the transform from P
 * to the mesh as it is at import, so the joints' placement relative to the
 * mesh does not change (exact unless a node between P and the mesh is
 * animated: a warning says so). Nodes hanging below joints move with them.
 *
 * Bind pose: M3G captures B (mesh -> bone) at a bone's first addTransform;
 * glTF's is the inverse bind matrix IBM. Each bone is posed for that call
 * so that its transform to the mesh is IBM^-1 (with its general matrix),
 * then given its own TRS back: v' = sum w M_i IBM_i v, glTF's skinning.
 */
#include "gltf_internal.hpp"

#include <cmath>
#include <cstring>
#include <set>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace gltf {

namespace {

std::string skin_name(int s)
{
    return obj_name("skins", s);
}

std::set<int> animated_nodes(const tinygltf::Model &m)
{
    std::set<int> out;
    for (const auto &a : m.animations)
        for (const auto &c : a.channels)
            if (c.target_path != "weights")
                out.insert(c.target_node);
    return out;
}

/* The glTF ancestors of i, i first, up to its root. */
std::vector<int> chain(const context &ctx, int i)
{
    std::vector<int> out;
    for (int k = i; k >= 0; k = ctx.parent[k])
        out.push_back(k);
    return out;
}

void attach(context &ctx, const context::skin_instance &si, const std::set<int> &animated)
{
    const tinygltf::Skin &skin = ctx.model.skins[si.skin];
    std::string who = skin_name(si.skin);
    int nj = (int)skin.joints.size();
    std::vector<char> is_joint(ctx.model.nodes.size(), 0);
    for (int k = 0; k < nj; k++) {
        int j = skin.joints[k];
        if (!ctx.in_scene[j])
            fail(who + ".joints[" + std::to_string(k) + "]: " + obj_name("nodes", j) +
                 " is not in the scene");
        is_joint[j] = 1;
    }
    /* inverse bind matrices (identity when absent) */
    std::vector<glm::mat4> ibm((size_t)nj, glm::mat4(1.0f));
    if (skin.inverseBindMatrices >= 0) {
        accessor_floats a = read_floats(ctx, skin.inverseBindMatrices, {TINYGLTF_TYPE_MAT4}, CT_FLOAT,
                                        who + " inverseBindMatrices");
        if (a.count < nj)
            fail(obj_name("accessors", skin.inverseBindMatrices) + ": " + std::to_string(a.count) +
                 " inverse bind matrices for " + std::to_string(nj) + " joints of " + who);
        for (int k = 0; k < nj; k++)
            ibm[k] = glm::make_mat4(&a.v[(size_t)k * 16]);
    }
    /* the mesh node may not hang below a joint of its own skin */
    for (int k : chain(ctx, si.node))
        if (is_joint[k])
            fail(obj_name("nodes", si.node) + ": the skinned mesh lies below " + obj_name("nodes", k) +
                 ", a joint of its own " + who + " (not supported)");
    /* top joints, grouped by their old parent */
    std::map<int, std::vector<int>> tops; /* parent (-1: the World) -> joints */
    for (int k = 0; k < nj; k++) {
        int j = skin.joints[k];
        bool top = true;
        for (int a = ctx.parent[j]; a >= 0; a = ctx.parent[a])
            top &= !is_joint[a];
        if (top)
            tops[ctx.parent[j]].push_back(j);
    }
    m3g_node *mesh = M3G_NODE(si.mesh);
    m3g_group *skeleton = m3g_skinned_mesh_get_skeleton(si.mesh);
    std::vector<int> mesh_chain = chain(ctx, si.node);
    for (auto &entry : tops) {
        int p = entry.first;
        m3g_node *pn = p >= 0 ? ctx.nodes[p].get() : M3G_NODE(ctx.world.get());
        m3g_transform t;
        int found = 0;
        check(m3g_node_get_transform_to(pn, mesh, &t, &found), who + " skeleton placement");
        if (!found)
            fail(who + ": its joints and the mesh are not in one scene graph");
        /* exact only while nothing between P and the mesh moves */
        std::vector<int> pc = p >= 0 ? chain(ctx, p) : std::vector<int>();
        std::set<int> common(pc.begin(), pc.end());
        bool moving = false;
        for (int k : mesh_chain)
            if (!common.count(k))
                moving |= animated.count(k) > 0;
        std::set<int> mc(mesh_chain.begin(), mesh_chain.end());
        for (int k : pc)
            if (!mc.count(k))
                moving |= animated.count(k) > 0;
        if (moving)
            ctx.warn(who + ": a node between the joints' parent and the mesh is animated; the "
                           "skeleton follows its pose at import");
        ref<m3g_group> holder;
        m3g_group *h = skeleton;
        if (tops.size() > 1) {
            check(m3g_group_create(holder.out()), who + " skeleton");
            check(m3g_group_add_child(skeleton, M3G_NODE(holder.get())), who + " skeleton");
            h = holder;
        }
        check(m3g_transformable_set_transform(M3G_TRANSFORMABLE(h), &t), who + " skeleton");
        for (int j : entry.second) {
            m3g_node *jn = ctx.nodes[j];
            m3g_node *old = m3g_node_get_parent(jn);
            if (old)
                check(m3g_group_remove_child(m3g_as_group(M3G_OBJECT(old)), jn), who);
            check(m3g_group_add_child(h, jn), who + " skeleton");
        }
    }
    /* the ranges of each bone, the bone posed at IBM^-1 for its first one */
    std::vector<std::vector<const mesh_part::run *>> by_joint((size_t)nj);
    for (const mesh_part::run &r : si.part->runs) {
        int k = r.influences[0].first;
        if (k < 0 || k >= nj)
            fail(obj_name("meshes", ctx.model.nodes[si.node].mesh) + ": joint index " +
                 std::to_string(k) + " >= the " + std::to_string(nj) + " joints of " + who);
        by_joint[k].push_back(&r);
    }
    for (int k = 0; k < nj; k++) {
        if (by_joint[k].empty())
            continue;
        std::string bw = who + ".joints[" + std::to_string(k) + "]";
        m3g_node *bone = ctx.nodes[skin.joints[k]];
        m3g_transformable *bt = M3G_TRANSFORMABLE(bone);
        m3g_transform to_mesh;
        int found = 0;
        check(m3g_node_get_transform_to(m3g_node_get_parent(bone), mesh, &to_mesh, &found), bw);
        if (!found)
            fail(bw + ": not below the mesh's skeleton");
        if (m3g_transform_invert(&to_mesh) != M3G_OK)
            fail(bw + ": the transform from its parent to the mesh is singular");
        glm::mat4 inv_ibm = glm::inverse(ibm[k]);
        if (!(std::isfinite(inv_ibm[0][0]) && glm::determinant(ibm[k]) != 0.0f))
            fail(who + ".inverseBindMatrices[" + std::to_string(k) + "] is singular");
        glm::mat4 local = glm::make_mat4(to_mesh.m) * inv_ibm;
        local[0][3] = local[1][3] = local[2][3] = 0.0f; /* affine, exactly */
        local[3][3] = 1.0f;
        m3g_transform pose, saved_m;
        std::memcpy(pose.m, glm::value_ptr(local), sizeof pose.m);
        float tr[3], sc[3], q[4];
        check(m3g_transformable_get_translation(bt, tr, 3), bw);
        check(m3g_transformable_get_scale(bt, sc, 3), bw);
        m3g_transformable_get_orientation_quat(bt, q);
        check(m3g_transformable_get_transform(bt, &saved_m), bw);
        m3g_transformable_set_translation(bt, 0, 0, 0);
        m3g_transformable_set_scale(bt, 1, 1, 1);
        check(m3g_transformable_set_orientation(bt, 0, 0, 0, 1), bw);
        m3g_status st = m3g_transformable_set_transform(bt, &pose);
        for (size_t r = 0; st == M3G_OK && r < by_joint[k].size(); r++) {
            const mesh_part::run *run = by_joint[k][r];
            st = m3g_skinned_mesh_add_transform(si.mesh, bone, run->influences[0].second, run->first,
                                                run->count);
            ctx.summary.skin_ranges++;
        }
        /* back to the joint's own TRS (also when a call failed) */
        m3g_transformable_set_translation(bt, tr[0], tr[1], tr[2]);
        m3g_transformable_set_scale(bt, sc[0], sc[1], sc[2]);
        double s = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
        double angle = 2.0 * std::atan2(s, (double)q[3]) * 180.0 / 3.14159265358979323846;
        if (s > 1e-12)
            m3g_transformable_set_orientation(bt, (float)angle, (float)(q[0] / s), (float)(q[1] / s),
                                              (float)(q[2] / s));
        m3g_transformable_set_transform(bt, &saved_m);
        check(st, bw + " addTransform");
    }
}

} // namespace

void check_skins(context &ctx)
{
    const tinygltf::Model &m = ctx.model;
    ctx.joint_skin.assign(m.nodes.size(), -1);
    for (size_t s = 0; s < m.skins.size(); s++) {
        const tinygltf::Skin &skin = m.skins[s];
        if (skin.joints.empty())
            fail(skin_name((int)s) + ": no joints");
        for (size_t k = 0; k < skin.joints.size(); k++) {
            int j = skin.joints[k];
            std::string jw = skin_name((int)s) + ".joints[" + std::to_string(k) + "]";
            if (j < 0 || (size_t)j >= m.nodes.size())
                fail(jw + ": node " + std::to_string(j) + " does not exist");
            if (ctx.joint_skin[j] == (int)s)
                fail(jw + ": " + obj_name("nodes", j) + " is listed twice");
            if (ctx.joint_skin[j] >= 0)
                fail(obj_name("nodes", j) + ": a joint of " + skin_name(ctx.joint_skin[j]) + " and " +
                     skin_name((int)s) + " (M3G bones belong to one skeleton)");
            ctx.joint_skin[j] = (int)s;
        }
    }
}

void attach_skins(context &ctx)
{
    std::set<int> animated = animated_nodes(ctx.model);
    for (const context::skin_instance &si : ctx.skins)
        attach(ctx, si, animated);
}

} // namespace gltf
