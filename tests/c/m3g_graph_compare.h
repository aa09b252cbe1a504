/*
 * m3g_graph_compare.h - compares two object graphs field by field through
 * the public API (for the writer's round trips: load(write(x)) against x).
 *
 * GraphCompare walks both graphs in parallel from a pair of objects. Each
 * mismatch is one gtest failure naming the path to the field, e.g.
 * "World/children[1](Mesh)/appearance[0](Appearance)/layer: 3 vs 4".
 * Sharing is part of the graph: an object met again on side A must pair
 * with the same object on side B as the first time.
 *
 * Floats compare exactly except where the file format itself rounds
 * (`quantum`: Node alpha and CompositingMode threshold are stored as bytes)
 * or a float conversion sits between object and file (`angle_tol`:
 * orientation as angle/axis, normalised quaternion keys, the at-rest
 * transforms a SkinnedMesh recaptures on load).
 */
#ifndef M3G_GRAPH_COMPARE_H
#define M3G_GRAPH_COMPARE_H

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

extern "C" {
#include <m3g/m3g.h>
}

namespace m3gtest {

inline const char *class_label(m3g_object *o) {
    static const char *const names[] = {
        "?", "AnimationController", "AnimationTrack", "Appearance", "Background", "Camera",
        "CompositingMode", "Fog", "PolygonMode", "Group", "Image2D", "TriangleStripArray",
        "Light", "Material", "Mesh", "MorphingMesh", "SkinnedMesh", "Texture2D", "Sprite3D",
        "KeyframeSequence", "VertexArray", "VertexBuffer", "World"};
    int c = o ? (int)m3g_object_get_class(o) : 0;
    return c >= 1 && c <= 22 ? names[c] : "?";
}

class GraphCompare {
public:
    /* Tolerance of values the format stores as bytes (value * 255). */
    float quantum = 0.5f / 255.0f + 1e-6f;
    /* Tolerance of values behind a float conversion (quaternions, matrices). */
    float angle_tol = 2e-5f;
    /* Mutable images: the format keeps no pixels, so compare them only when set. */
    bool mutable_pixels = false;
    int failures = 0;
    int objects = 0; /* distinct pairs compared */

    void compare(m3g_object *a, m3g_object *b, const std::string &where) { obj(a, b, where); }

private:
    std::map<m3g_object *, m3g_object *> pairs_;

    void fail(const std::string &path, const std::string &msg) {
        failures++;
        ADD_FAILURE() << path << ": " << msg;
    }
    template <class T> void eq(const std::string &path, const char *field, T a, T b) {
        if (!(a == b)) {
            std::ostringstream s;
            s << a << " vs " << b;
            fail(path + "/" + field, s.str());
        }
    }
    void feq(const std::string &path, const char *field, float a, float b, float tol = 0.0f) {
        bool ok = tol == 0.0f ? (a == b || (a != a && b != b)) : std::fabs(a - b) <= tol;
        if (!ok) {
            std::ostringstream s;
            s.precision(9);
            s << a << " vs " << b;
            if (tol) s << " (tolerance " << tol << ")";
            fail(path + "/" + field, s.str());
        }
    }
    void fveq(const std::string &path, const char *field, const float *a, const float *b, int n,
              float tol = 0.0f) {
        for (int i = 0; i < n; i++) {
            std::string f = std::string(field) + "[" + std::to_string(i) + "]";
            feq(path, f.c_str(), a[i], b[i], tol);
        }
    }
    void heq(const std::string &path, const char *field, uint32_t a, uint32_t b) {
        if (a != b) {
            std::ostringstream s;
            s << std::hex << "0x" << a << " vs 0x" << b;
            fail(path + "/" + field, s.str());
        }
    }
    void ref(m3g_object *a, m3g_object *b, const std::string &path, const std::string &field) {
        obj(a, b, path + "/" + field);
    }

    void obj(m3g_object *a, m3g_object *b, const std::string &path) {
        if (!a || !b) {
            if (a != b) fail(path, std::string(a ? "object" : "null") + " vs " + (b ? "object" : "null"));
            return;
        }
        std::string p = path + "(" + class_label(a) + ")";
        auto it = pairs_.find(a);
        if (it != pairs_.end()) {
            if (it->second != b) fail(p, "sharing differs: this object was paired with another one before");
            return;
        }
        pairs_[a] = b;
        objects++;
        if (m3g_object_get_class(a) != m3g_object_get_class(b)) {
            fail(p, std::string("class ") + class_label(a) + " vs " + class_label(b));
            return;
        }
        object3d(a, b, p);
        switch (m3g_object_get_class(a)) {
        case M3G_CLASS_ANIMATION_CONTROLLER: controller(a, b, p); break;
        case M3G_CLASS_ANIMATION_TRACK: track(a, b, p); break;
        case M3G_CLASS_APPEARANCE: appearance(a, b, p); break;
        case M3G_CLASS_BACKGROUND: background(a, b, p); break;
        case M3G_CLASS_CAMERA: camera(a, b, p); break;
        case M3G_CLASS_COMPOSITING_MODE: compositing(a, b, p); break;
        case M3G_CLASS_FOG: fog(a, b, p); break;
        case M3G_CLASS_POLYGON_MODE: polygon(a, b, p); break;
        case M3G_CLASS_GROUP: group(a, b, p); break;
        case M3G_CLASS_WORLD: world(a, b, p); break;
        case M3G_CLASS_IMAGE2D: image(a, b, p); break;
        case M3G_CLASS_TRIANGLE_STRIP_ARRAY: index_buffer(a, b, p); break;
        case M3G_CLASS_LIGHT: light(a, b, p); break;
        case M3G_CLASS_MATERIAL: material(a, b, p); break;
        case M3G_CLASS_MESH: mesh(a, b, p); break;
        case M3G_CLASS_MORPHING_MESH: morphing(a, b, p); break;
        case M3G_CLASS_SKINNED_MESH: skinned(a, b, p); break;
        case M3G_CLASS_TEXTURE2D: texture(a, b, p); break;
        case M3G_CLASS_SPRITE3D: sprite(a, b, p); break;
        case M3G_CLASS_KEYFRAME_SEQUENCE: sequence(a, b, p); break;
        case M3G_CLASS_VERTEX_ARRAY: vertex_array(a, b, p); break;
        case M3G_CLASS_VERTEX_BUFFER: vertex_buffer(a, b, p); break;
        default: fail(p, "unknown class"); break;
        }
    }

    void object3d(m3g_object *a, m3g_object *b, const std::string &p) {
        eq(p, "userID", m3g_object_get_user_id(a), m3g_object_get_user_id(b));
        int n = m3g_object_get_animation_track_count(a);
        eq(p, "animationTrackCount", n, m3g_object_get_animation_track_count(b));
        if (n != m3g_object_get_animation_track_count(b)) return;
        for (int i = 0; i < n; i++) {
            m3g_animation_track *ta = nullptr, *tb = nullptr;
            m3g_object_get_animation_track(a, i, &ta);
            m3g_object_get_animation_track(b, i, &tb);
            ref(M3G_OBJECT(ta), M3G_OBJECT(tb), p, "animationTracks[" + std::to_string(i) + "]");
        }
    }

    /* Rotations compare as quaternions up to sign (q and -q are one rotation). */
    void transformable(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_transformable *ta = m3g_as_transformable(a), *tb = m3g_as_transformable(b);
        float va[16], vb[16];
        m3g_transformable_get_translation(ta, va, 3);
        m3g_transformable_get_translation(tb, vb, 3);
        fveq(p, "translation", va, vb, 3);
        m3g_transformable_get_scale(ta, va, 3);
        m3g_transformable_get_scale(tb, vb, 3);
        fveq(p, "scale", va, vb, 3);
        m3g_transformable_get_orientation_quat(ta, va);
        m3g_transformable_get_orientation_quat(tb, vb);
        float dot = va[0] * vb[0] + va[1] * vb[1] + va[2] * vb[2] + va[3] * vb[3];
        if (dot < 0)
            for (int i = 0; i < 4; i++) vb[i] = -vb[i];
        fveq(p, "orientation(quaternion)", va, vb, 4, angle_tol);
        m3g_transform ma, mb;
        m3g_transformable_get_transform(ta, &ma);
        m3g_transformable_get_transform(tb, &mb);
        m3g_transform_get(&ma, va, 16);
        m3g_transform_get(&mb, vb, 16);
        fveq(p, "transform", va, vb, 16);
    }

    void node(m3g_object *a, m3g_object *b, const std::string &p) {
        transformable(a, b, p);
        m3g_node *na = m3g_as_node(a), *nb = m3g_as_node(b);
        eq(p, "renderingEnabled", m3g_node_is_rendering_enabled(na), m3g_node_is_rendering_enabled(nb));
        eq(p, "pickingEnabled", m3g_node_is_picking_enabled(na), m3g_node_is_picking_enabled(nb));
        feq(p, "alphaFactor", m3g_node_get_alpha_factor(na), m3g_node_get_alpha_factor(nb), quantum);
        eq(p, "scope", m3g_node_get_scope(na), m3g_node_get_scope(nb));
        const int axes[2] = {M3G_Z_AXIS, M3G_Y_AXIS};
        for (int i = 0; i < 2; i++) {
            int ta = 0, tb = 0;
            m3g_node *ra = nullptr, *rb = nullptr;
            m3g_node_get_alignment_target(na, axes[i], &ta);
            m3g_node_get_alignment_target(nb, axes[i], &tb);
            eq(p, i ? "yTarget" : "zTarget", ta, tb);
            m3g_node_get_alignment_reference(na, axes[i], &ra);
            m3g_node_get_alignment_reference(nb, axes[i], &rb);
            ref(M3G_OBJECT(ra), M3G_OBJECT(rb), p, i ? "yReference" : "zReference");
        }
    }

    void group(m3g_object *a, m3g_object *b, const std::string &p) {
        node(a, b, p);
        m3g_group *ga = m3g_as_group(a), *gb = m3g_as_group(b);
        int n = m3g_group_get_child_count(ga);
        eq(p, "childCount", n, m3g_group_get_child_count(gb));
        if (n != m3g_group_get_child_count(gb)) return;
        for (int i = 0; i < n; i++) {
            m3g_node *ca = nullptr, *cb = nullptr;
            m3g_group_get_child(ga, i, &ca);
            m3g_group_get_child(gb, i, &cb);
            ref(M3G_OBJECT(ca), M3G_OBJECT(cb), p, "children[" + std::to_string(i) + "]");
        }
    }

    void world(m3g_object *a, m3g_object *b, const std::string &p) {
        group(a, b, p);
        m3g_world *wa = m3g_as_world(a), *wb = m3g_as_world(b);
        ref(M3G_OBJECT(m3g_world_get_active_camera(wa)), M3G_OBJECT(m3g_world_get_active_camera(wb)), p,
            "activeCamera");
        ref(M3G_OBJECT(m3g_world_get_background(wa)), M3G_OBJECT(m3g_world_get_background(wb)), p,
            "background");
    }

    void camera(m3g_object *a, m3g_object *b, const std::string &p) {
        node(a, b, p);
        m3g_camera *ca = m3g_as_camera(a), *cb = m3g_as_camera(b);
        float pa[4] = {0}, pb[4] = {0};
        int ta = 0, tb = 0;
        m3g_camera_get_projection_params(ca, pa, 4, &ta);
        m3g_camera_get_projection_params(cb, pb, 4, &tb);
        eq(p, "projectionType", ta, tb);
        if (ta != M3G_GENERIC) fveq(p, "projectionParams", pa, pb, 4);
        m3g_transform ma, mb;
        float va[16], vb[16];
        m3g_camera_get_projection(ca, &ma, &ta);
        m3g_camera_get_projection(cb, &mb, &tb);
        m3g_transform_get(&ma, va, 16);
        m3g_transform_get(&mb, vb, 16);
        fveq(p, "projection", va, vb, 16);
    }

    void light(m3g_object *a, m3g_object *b, const std::string &p) {
        node(a, b, p);
        m3g_light *la = m3g_as_light(a), *lb = m3g_as_light(b);
        eq(p, "mode", m3g_light_get_mode(la), m3g_light_get_mode(lb));
        heq(p, "color", m3g_light_get_color(la), m3g_light_get_color(lb));
        feq(p, "intensity", m3g_light_get_intensity(la), m3g_light_get_intensity(lb));
        feq(p, "attenuationConstant", m3g_light_get_constant_attenuation(la), m3g_light_get_constant_attenuation(lb));
        feq(p, "attenuationLinear", m3g_light_get_linear_attenuation(la), m3g_light_get_linear_attenuation(lb));
        feq(p, "attenuationQuadratic", m3g_light_get_quadratic_attenuation(la), m3g_light_get_quadratic_attenuation(lb));
        feq(p, "spotAngle", m3g_light_get_spot_angle(la), m3g_light_get_spot_angle(lb));
        feq(p, "spotExponent", m3g_light_get_spot_exponent(la), m3g_light_get_spot_exponent(lb));
    }

    void mesh_part(m3g_object *a, m3g_object *b, const std::string &p) {
        node(a, b, p);
        m3g_mesh *ma = m3g_as_mesh(a), *mb = m3g_as_mesh(b);
        ref(M3G_OBJECT(m3g_mesh_get_vertex_buffer(ma)), M3G_OBJECT(m3g_mesh_get_vertex_buffer(mb)), p, "vertexBuffer");
        int n = m3g_mesh_get_submesh_count(ma);
        eq(p, "submeshCount", n, m3g_mesh_get_submesh_count(mb));
        if (n != m3g_mesh_get_submesh_count(mb)) return;
        for (int i = 0; i < n; i++) {
            m3g_index_buffer *ia = nullptr, *ib = nullptr;
            m3g_appearance *aa = nullptr, *ab = nullptr;
            m3g_mesh_get_index_buffer(ma, i, &ia);
            m3g_mesh_get_index_buffer(mb, i, &ib);
            m3g_mesh_get_appearance(ma, i, &aa);
            m3g_mesh_get_appearance(mb, i, &ab);
            ref(M3G_OBJECT(ia), M3G_OBJECT(ib), p, "indexBuffer[" + std::to_string(i) + "]");
            ref(M3G_OBJECT(aa), M3G_OBJECT(ab), p, "appearance[" + std::to_string(i) + "]");
        }
    }
    void mesh(m3g_object *a, m3g_object *b, const std::string &p) { mesh_part(a, b, p); }

    void morphing(m3g_object *a, m3g_object *b, const std::string &p) {
        mesh_part(a, b, p);
        m3g_morphing_mesh *ma = m3g_as_morphing_mesh(a), *mb = m3g_as_morphing_mesh(b);
        int n = m3g_morphing_mesh_get_morph_target_count(ma);
        eq(p, "morphTargetCount", n, m3g_morphing_mesh_get_morph_target_count(mb));
        if (n != m3g_morphing_mesh_get_morph_target_count(mb)) return;
        std::vector<float> wa(n), wb(n);
        m3g_morphing_mesh_get_weights(ma, wa.data(), n);
        m3g_morphing_mesh_get_weights(mb, wb.data(), n);
        fveq(p, "weights", wa.data(), wb.data(), n);
        for (int i = 0; i < n; i++) {
            m3g_vertex_buffer *ta = nullptr, *tb = nullptr;
            m3g_morphing_mesh_get_morph_target(ma, i, &ta);
            m3g_morphing_mesh_get_morph_target(mb, i, &tb);
            ref(M3G_OBJECT(ta), M3G_OBJECT(tb), p, "morphTargets[" + std::to_string(i) + "]");
        }
    }

    /* The bones of a skin: every node of the skeleton, walked in parallel,
     * with the vertices it influences, their weights and its at-rest
     * transform. */
    void bones(m3g_skinned_mesh *sa, m3g_skinned_mesh *sb, m3g_node *na, m3g_node *nb, const std::string &p) {
        int ca = 0, cb = 0;
        m3g_skinned_mesh_get_bone_vertices(sa, na, nullptr, 0, nullptr, 0, &ca);
        m3g_skinned_mesh_get_bone_vertices(sb, nb, nullptr, 0, nullptr, 0, &cb);
        eq(p, "boneVertexCount", ca, cb);
        if (ca == cb && ca > 0) {
            std::vector<int32_t> ia(ca), ib(cb);
            std::vector<float> wa(ca), wb(cb);
            m3g_skinned_mesh_get_bone_vertices(sa, na, ia.data(), ca, wa.data(), ca, &ca);
            m3g_skinned_mesh_get_bone_vertices(sb, nb, ib.data(), cb, wb.data(), cb, &cb);
            for (int i = 0; i < ca; i++) {
                if (ia[i] != ib[i]) {
                    fail(p + "/boneVertices[" + std::to_string(i) + "]",
                         std::to_string(ia[i]) + " vs " + std::to_string(ib[i]));
                    break;
                }
            }
            fveq(p, "boneWeights", wa.data(), wb.data(), ca);
            m3g_transform ta, tb;
            float va[16], vb[16];
            m3g_transform_set_identity(&ta);
            m3g_transform_set_identity(&tb);
            m3g_skinned_mesh_get_bone_transform(sa, na, &ta);
            m3g_skinned_mesh_get_bone_transform(sb, nb, &tb);
            m3g_transform_get(&ta, va, 16);
            m3g_transform_get(&tb, vb, 16);
            fveq(p, "boneAtRestTransform", va, vb, 16, angle_tol * 10);
        }
        m3g_group *ga = m3g_as_group(M3G_OBJECT(na)), *gb = m3g_as_group(M3G_OBJECT(nb));
        if (!ga || !gb) return;
        int n = m3g_group_get_child_count(ga);
        if (n != m3g_group_get_child_count(gb)) return; /* reported by the group compare */
        for (int i = 0; i < n; i++) {
            m3g_node *xa = nullptr, *xb = nullptr;
            m3g_group_get_child(ga, i, &xa);
            m3g_group_get_child(gb, i, &xb);
            bones(sa, sb, xa, xb, p + "/" + std::to_string(i));
        }
    }

    void skinned(m3g_object *a, m3g_object *b, const std::string &p) {
        mesh_part(a, b, p);
        m3g_skinned_mesh *sa = m3g_as_skinned_mesh(a), *sb = m3g_as_skinned_mesh(b);
        m3g_group *ka = m3g_skinned_mesh_get_skeleton(sa), *kb = m3g_skinned_mesh_get_skeleton(sb);
        ref(M3G_OBJECT(ka), M3G_OBJECT(kb), p, "skeleton");
        bones(sa, sb, M3G_NODE(ka), M3G_NODE(kb), p + "/skeletonBones");
    }

    void sprite(m3g_object *a, m3g_object *b, const std::string &p) {
        node(a, b, p);
        m3g_sprite3d *sa = m3g_as_sprite3d(a), *sb = m3g_as_sprite3d(b);
        eq(p, "scaled", m3g_sprite3d_is_scaled(sa), m3g_sprite3d_is_scaled(sb));
        eq(p, "cropX", m3g_sprite3d_get_crop_x(sa), m3g_sprite3d_get_crop_x(sb));
        eq(p, "cropY", m3g_sprite3d_get_crop_y(sa), m3g_sprite3d_get_crop_y(sb));
        eq(p, "cropWidth", m3g_sprite3d_get_crop_width(sa), m3g_sprite3d_get_crop_width(sb));
        eq(p, "cropHeight", m3g_sprite3d_get_crop_height(sa), m3g_sprite3d_get_crop_height(sb));
        ref(M3G_OBJECT(m3g_sprite3d_get_image(sa)), M3G_OBJECT(m3g_sprite3d_get_image(sb)), p, "image");
        ref(M3G_OBJECT(m3g_sprite3d_get_appearance(sa)), M3G_OBJECT(m3g_sprite3d_get_appearance(sb)), p, "appearance");
    }

    void appearance(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_appearance *aa = m3g_as_appearance(a), *ab = m3g_as_appearance(b);
        eq(p, "layer", m3g_appearance_get_layer(aa), m3g_appearance_get_layer(ab));
        ref(M3G_OBJECT(m3g_appearance_get_compositing_mode(aa)), M3G_OBJECT(m3g_appearance_get_compositing_mode(ab)), p, "compositingMode");
        ref(M3G_OBJECT(m3g_appearance_get_fog(aa)), M3G_OBJECT(m3g_appearance_get_fog(ab)), p, "fog");
        ref(M3G_OBJECT(m3g_appearance_get_polygon_mode(aa)), M3G_OBJECT(m3g_appearance_get_polygon_mode(ab)), p, "polygonMode");
        ref(M3G_OBJECT(m3g_appearance_get_material(aa)), M3G_OBJECT(m3g_appearance_get_material(ab)), p, "material");
        for (int i = 0; i < M3G_NUM_TEXTURE_UNITS; i++) {
            m3g_texture2d *ta = nullptr, *tb = nullptr;
            m3g_appearance_get_texture(aa, i, &ta);
            m3g_appearance_get_texture(ab, i, &tb);
            ref(M3G_OBJECT(ta), M3G_OBJECT(tb), p, "texture[" + std::to_string(i) + "]");
        }
    }

    void compositing(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_compositing_mode *ca = m3g_as_compositing_mode(a), *cb = m3g_as_compositing_mode(b);
        eq(p, "blending", m3g_compositing_mode_get_blending(ca), m3g_compositing_mode_get_blending(cb));
        feq(p, "alphaThreshold", m3g_compositing_mode_get_alpha_threshold(ca), m3g_compositing_mode_get_alpha_threshold(cb), quantum);
        feq(p, "depthOffsetFactor", m3g_compositing_mode_get_depth_offset_factor(ca), m3g_compositing_mode_get_depth_offset_factor(cb));
        feq(p, "depthOffsetUnits", m3g_compositing_mode_get_depth_offset_units(ca), m3g_compositing_mode_get_depth_offset_units(cb));
        eq(p, "depthTest", m3g_compositing_mode_is_depth_test_enabled(ca), m3g_compositing_mode_is_depth_test_enabled(cb));
        eq(p, "depthWrite", m3g_compositing_mode_is_depth_write_enabled(ca), m3g_compositing_mode_is_depth_write_enabled(cb));
        eq(p, "colorWrite", m3g_compositing_mode_is_color_write_enabled(ca), m3g_compositing_mode_is_color_write_enabled(cb));
        eq(p, "alphaWrite", m3g_compositing_mode_is_alpha_write_enabled(ca), m3g_compositing_mode_is_alpha_write_enabled(cb));
    }

    void polygon(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_polygon_mode *pa = m3g_as_polygon_mode(a), *pb = m3g_as_polygon_mode(b);
        eq(p, "culling", m3g_polygon_mode_get_culling(pa), m3g_polygon_mode_get_culling(pb));
        eq(p, "shading", m3g_polygon_mode_get_shading(pa), m3g_polygon_mode_get_shading(pb));
        eq(p, "winding", m3g_polygon_mode_get_winding(pa), m3g_polygon_mode_get_winding(pb));
        eq(p, "twoSidedLighting", m3g_polygon_mode_is_two_sided_lighting_enabled(pa), m3g_polygon_mode_is_two_sided_lighting_enabled(pb));
        eq(p, "localCameraLighting", m3g_polygon_mode_is_local_camera_lighting_enabled(pa), m3g_polygon_mode_is_local_camera_lighting_enabled(pb));
        eq(p, "perspectiveCorrection", m3g_polygon_mode_is_perspective_correction_enabled(pa), m3g_polygon_mode_is_perspective_correction_enabled(pb));
    }

    void material(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_material *ma = m3g_as_material(a), *mb = m3g_as_material(b);
        const int targets[4] = {M3G_MATERIAL_AMBIENT, M3G_DIFFUSE, M3G_EMISSIVE, M3G_SPECULAR};
        const char *names[4] = {"ambientColor", "diffuseColor", "emissiveColor", "specularColor"};
        for (int i = 0; i < 4; i++) {
            uint32_t ca = 0, cb = 0;
            m3g_material_get_color(ma, targets[i], &ca);
            m3g_material_get_color(mb, targets[i], &cb);
            heq(p, names[i], ca, cb);
        }
        feq(p, "shininess", m3g_material_get_shininess(ma), m3g_material_get_shininess(mb));
        eq(p, "vertexColorTracking", m3g_material_is_vertex_color_tracking_enabled(ma), m3g_material_is_vertex_color_tracking_enabled(mb));
    }

    /* Only the parameters of the mode in use are in the file. */
    void fog(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_fog *fa = m3g_as_fog(a), *fb = m3g_as_fog(b);
        eq(p, "mode", m3g_fog_get_mode(fa), m3g_fog_get_mode(fb));
        heq(p, "color", m3g_fog_get_color(fa), m3g_fog_get_color(fb));
        if (m3g_fog_get_mode(fa) == M3G_EXPONENTIAL) {
            feq(p, "density", m3g_fog_get_density(fa), m3g_fog_get_density(fb));
        } else {
            feq(p, "near", m3g_fog_get_near_distance(fa), m3g_fog_get_near_distance(fb));
            feq(p, "far", m3g_fog_get_far_distance(fa), m3g_fog_get_far_distance(fb));
        }
    }

    void background(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_background *ba = m3g_as_background(a), *bb = m3g_as_background(b);
        heq(p, "color", m3g_background_get_color(ba), m3g_background_get_color(bb));
        ref(M3G_OBJECT(m3g_background_get_image(ba)), M3G_OBJECT(m3g_background_get_image(bb)), p, "image");
        eq(p, "imageModeX", m3g_background_get_image_mode_x(ba), m3g_background_get_image_mode_x(bb));
        eq(p, "imageModeY", m3g_background_get_image_mode_y(ba), m3g_background_get_image_mode_y(bb));
        eq(p, "cropX", m3g_background_get_crop_x(ba), m3g_background_get_crop_x(bb));
        eq(p, "cropY", m3g_background_get_crop_y(ba), m3g_background_get_crop_y(bb));
        eq(p, "cropWidth", m3g_background_get_crop_width(ba), m3g_background_get_crop_width(bb));
        eq(p, "cropHeight", m3g_background_get_crop_height(ba), m3g_background_get_crop_height(bb));
        eq(p, "colorClear", m3g_background_is_color_clear_enabled(ba), m3g_background_is_color_clear_enabled(bb));
        eq(p, "depthClear", m3g_background_is_depth_clear_enabled(ba), m3g_background_is_depth_clear_enabled(bb));
    }

    void image(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_image2d *ia = m3g_as_image2d(a), *ib = m3g_as_image2d(b);
        eq(p, "format", m3g_image2d_get_format(ia), m3g_image2d_get_format(ib));
        eq(p, "width", m3g_image2d_get_width(ia), m3g_image2d_get_width(ib));
        eq(p, "height", m3g_image2d_get_height(ia), m3g_image2d_get_height(ib));
        eq(p, "mutable", m3g_image2d_is_mutable(ia), m3g_image2d_is_mutable(ib));
        if (m3g_image2d_get_format(ia) != m3g_image2d_get_format(ib) ||
            m3g_image2d_get_width(ia) != m3g_image2d_get_width(ib) ||
            m3g_image2d_get_height(ia) != m3g_image2d_get_height(ib))
            return;
        if (m3g_image2d_is_mutable(ia) && !mutable_pixels) return;
        size_t n = (size_t)m3g_image2d_get_width(ia) * m3g_image2d_get_height(ia) * m3g_image2d_get_bytes_per_pixel(ia);
        const uint8_t *pa = m3g_image2d_get_pixels(ia), *pb = m3g_image2d_get_pixels(ib);
        for (size_t i = 0; i < n; i++)
            if (pa[i] != pb[i]) {
                fail(p + "/pixels", "byte " + std::to_string(i) + ": " + std::to_string(pa[i]) + " vs " + std::to_string(pb[i]));
                break;
            }
    }

    void texture(m3g_object *a, m3g_object *b, const std::string &p) {
        transformable(a, b, p);
        m3g_texture2d *ta = m3g_as_texture2d(a), *tb = m3g_as_texture2d(b);
        ref(M3G_OBJECT(m3g_texture2d_get_image(ta)), M3G_OBJECT(m3g_texture2d_get_image(tb)), p, "image");
        heq(p, "blendColor", m3g_texture2d_get_blend_color(ta), m3g_texture2d_get_blend_color(tb));
        eq(p, "blending", m3g_texture2d_get_blending(ta), m3g_texture2d_get_blending(tb));
        eq(p, "wrappingS", m3g_texture2d_get_wrapping_s(ta), m3g_texture2d_get_wrapping_s(tb));
        eq(p, "wrappingT", m3g_texture2d_get_wrapping_t(ta), m3g_texture2d_get_wrapping_t(tb));
        eq(p, "levelFilter", m3g_texture2d_get_level_filter(ta), m3g_texture2d_get_level_filter(tb));
        eq(p, "imageFilter", m3g_texture2d_get_image_filter(ta), m3g_texture2d_get_image_filter(tb));
    }

    void vertex_array(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_vertex_array *va = m3g_as_vertex_array(a), *vb = m3g_as_vertex_array(b);
        int n = m3g_vertex_array_get_vertex_count(va), c = m3g_vertex_array_get_component_count(va);
        int t = m3g_vertex_array_get_component_type(va);
        eq(p, "vertexCount", n, m3g_vertex_array_get_vertex_count(vb));
        eq(p, "componentCount", c, m3g_vertex_array_get_component_count(vb));
        eq(p, "componentType", t, m3g_vertex_array_get_component_type(vb));
        if (n != m3g_vertex_array_get_vertex_count(vb) || c != m3g_vertex_array_get_component_count(vb) ||
            t != m3g_vertex_array_get_component_type(vb))
            return;
        size_t k = (size_t)n * c;
        std::vector<int16_t> sa(k), sb(k);
        if (t == 1) {
            std::vector<int8_t> ba(k), bb(k);
            m3g_vertex_array_get_bytes(va, 0, n, ba.data(), (int)k);
            m3g_vertex_array_get_bytes(vb, 0, n, bb.data(), (int)k);
            for (size_t i = 0; i < k; i++) { sa[i] = ba[i]; sb[i] = bb[i]; }
        } else {
            m3g_vertex_array_get_shorts(va, 0, n, sa.data(), (int)k);
            m3g_vertex_array_get_shorts(vb, 0, n, sb.data(), (int)k);
        }
        for (size_t i = 0; i < k; i++)
            if (sa[i] != sb[i]) {
                fail(p + "/values", "value " + std::to_string(i) + ": " + std::to_string(sa[i]) + " vs " + std::to_string(sb[i]));
                break;
            }
    }

    void vertex_buffer(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_vertex_buffer *va = m3g_as_vertex_buffer(a), *vb = m3g_as_vertex_buffer(b);
        heq(p, "defaultColor", m3g_vertex_buffer_get_default_color(va), m3g_vertex_buffer_get_default_color(vb));
        eq(p, "vertexCount", m3g_vertex_buffer_get_vertex_count(va), m3g_vertex_buffer_get_vertex_count(vb));
        float sa[4] = {0}, sb[4] = {0};
        m3g_vertex_array *xa = nullptr, *xb = nullptr;
        m3g_vertex_buffer_get_positions(va, sa, 4, &xa);
        m3g_vertex_buffer_get_positions(vb, sb, 4, &xb);
        ref(M3G_OBJECT(xa), M3G_OBJECT(xb), p, "positions");
        if (xa && xb) fveq(p, "positionScaleBias", sa, sb, 4);
        ref(M3G_OBJECT(m3g_vertex_buffer_get_normals(va)), M3G_OBJECT(m3g_vertex_buffer_get_normals(vb)), p, "normals");
        ref(M3G_OBJECT(m3g_vertex_buffer_get_colors(va)), M3G_OBJECT(m3g_vertex_buffer_get_colors(vb)), p, "colors");
        for (int u = 0; u < M3G_NUM_TEXTURE_UNITS; u++) {
            float ta[4] = {0}, tb[4] = {0};
            xa = xb = nullptr;
            m3g_vertex_buffer_get_tex_coords(va, u, ta, 4, &xa);
            m3g_vertex_buffer_get_tex_coords(vb, u, tb, 4, &xb);
            std::string f = "texCoords[" + std::to_string(u) + "]";
            ref(M3G_OBJECT(xa), M3G_OBJECT(xb), p, f);
            if (xa && xb) fveq(p, (f + "ScaleBias").c_str(), ta, tb, 1 + m3g_vertex_array_get_component_count(xa));
        }
    }

    void index_buffer(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_index_buffer *ia = m3g_as_index_buffer(a), *ib = m3g_as_index_buffer(b);
        int n = m3g_index_buffer_get_index_count(ia);
        eq(p, "indexCount", n, m3g_index_buffer_get_index_count(ib));
        if (n != m3g_index_buffer_get_index_count(ib) || n == 0) return;
        std::vector<int32_t> xa(n), xb(n);
        m3g_index_buffer_get_indices(ia, xa.data(), n);
        m3g_index_buffer_get_indices(ib, xb.data(), n);
        for (int i = 0; i < n; i++)
            if (xa[i] != xb[i]) {
                fail(p + "/indices", "index " + std::to_string(i) + ": " + std::to_string(xa[i]) + " vs " + std::to_string(xb[i]));
                break;
            }
    }

    void sequence(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_keyframe_sequence *sa = m3g_as_keyframe_sequence(a), *sb = m3g_as_keyframe_sequence(b);
        int keys = m3g_keyframe_sequence_get_keyframe_count(sa), comps = m3g_keyframe_sequence_get_component_count(sa);
        int interp = m3g_keyframe_sequence_get_interpolation_type(sa);
        eq(p, "keyframeCount", keys, m3g_keyframe_sequence_get_keyframe_count(sb));
        eq(p, "componentCount", comps, m3g_keyframe_sequence_get_component_count(sb));
        eq(p, "interpolation", interp, m3g_keyframe_sequence_get_interpolation_type(sb));
        eq(p, "repeatMode", m3g_keyframe_sequence_get_repeat_mode(sa), m3g_keyframe_sequence_get_repeat_mode(sb));
        eq(p, "duration", m3g_keyframe_sequence_get_duration(sa), m3g_keyframe_sequence_get_duration(sb));
        eq(p, "validRangeFirst", m3g_keyframe_sequence_get_valid_range_first(sa), m3g_keyframe_sequence_get_valid_range_first(sb));
        eq(p, "validRangeLast", m3g_keyframe_sequence_get_valid_range_last(sa), m3g_keyframe_sequence_get_valid_range_last(sb));
        if (keys != m3g_keyframe_sequence_get_keyframe_count(sb) || comps != m3g_keyframe_sequence_get_component_count(sb))
            return;
        float tol = interp == M3G_SLERP || interp == M3G_SQUAD ? angle_tol : 0.0f;
        std::vector<float> va(comps), vb(comps);
        for (int k = 0; k < keys; k++) {
            int ta = 0, tb = 0;
            m3g_keyframe_sequence_get_keyframe(sa, k, va.data(), comps, &ta);
            m3g_keyframe_sequence_get_keyframe(sb, k, vb.data(), comps, &tb);
            std::string f = "keyframe[" + std::to_string(k) + "]";
            eq(p, (f + ".time").c_str(), ta, tb);
            fveq(p, (f + ".value").c_str(), va.data(), vb.data(), comps, tol);
            if (failures > 50) return; /* one broken sequence need not flood the log */
        }
    }

    void controller(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_animation_controller *ca = m3g_as_animation_controller(a), *cb = m3g_as_animation_controller(b);
        feq(p, "speed", m3g_animation_controller_get_speed(ca), m3g_animation_controller_get_speed(cb));
        feq(p, "weight", m3g_animation_controller_get_weight(ca), m3g_animation_controller_get_weight(cb));
        eq(p, "activeIntervalStart", m3g_animation_controller_get_active_interval_start(ca), m3g_animation_controller_get_active_interval_start(cb));
        eq(p, "activeIntervalEnd", m3g_animation_controller_get_active_interval_end(ca), m3g_animation_controller_get_active_interval_end(cb));
        int32_t ra = m3g_animation_controller_get_ref_world_time(ca);
        eq(p, "referenceWorldTime", ra, m3g_animation_controller_get_ref_world_time(cb));
        feq(p, "referenceSequenceTime", m3g_animation_controller_get_position(ca, ra), m3g_animation_controller_get_position(cb, ra));
        feq(p, "position(ref + 1000)", m3g_animation_controller_get_position(ca, ra + 1000), m3g_animation_controller_get_position(cb, ra + 1000));
    }

    void track(m3g_object *a, m3g_object *b, const std::string &p) {
        m3g_animation_track *ta = m3g_as_animation_track(a), *tb = m3g_as_animation_track(b);
        eq(p, "property", m3g_animation_track_get_target_property(ta), m3g_animation_track_get_target_property(tb));
        ref(M3G_OBJECT(m3g_animation_track_get_keyframe_sequence(ta)), M3G_OBJECT(m3g_animation_track_get_keyframe_sequence(tb)), p, "keyframeSequence");
        ref(M3G_OBJECT(m3g_animation_track_get_controller(ta)), M3G_OBJECT(m3g_animation_track_get_controller(tb)), p, "controller");
    }
};

} // namespace m3gtest

#endif
