/*
 * SkinnedMesh (include/m3g/skinned_mesh.h; spec semantics 6.2, 5.4
 * "Removing a node that is a SkinnedMesh bone (or has bones under it) -> IAE",
 * 4 "SkinnedMesh: as Mesh, then the skeleton Group"). The skinning arithmetic
 * itself is in test_deform.cpp.
 */
#include "m3g_geometry_test_util.h"

using namespace m3gtest;

namespace {

class SkinnedMeshTest : public M3GTest {};

m3g_node *nd(m3g_group *g) { return M3G_NODE(g); }
m3g_node *nd(m3g_skinned_mesh *s) { return M3G_NODE(s); }

/* A skinned mesh over `positions` with a fresh skeleton. */
struct Skin {
    Ref<m3g_vertex_array> pos;
    Ref<m3g_vertex_buffer> vb;
    Ref<m3g_triangle_strip_array> ib = make_tsa(0, {3});
    Ref<m3g_group> skeleton = make_group();
    Ref<m3g_skinned_mesh> mesh;
    explicit Skin(std::initializer_list<int> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0})
        : pos(shorts(3, positions)), vb(vb_with_positions(pos)) {
        m3g_index_buffer *i = ibuf(ib);
        m3g_appearance *a = nullptr;
        EXPECT_EQ(m3g_skinned_mesh_create(vb, &i, 1, &a, 1, skeleton, mesh.out()), M3G_OK);
    }
    /* A new Group under `parent` (the skeleton by default). */
    Ref<m3g_group> bone(m3g_group *parent = nullptr) {
        Ref<m3g_group> b = make_group();
        EXPECT_EQ(m3g_group_add_child(parent ? parent : skeleton.get(), nd(b)), M3G_OK);
        return b;
    }
    std::vector<float> positions() {
        m3g_mesh_vertices v;
        EXPECT_EQ(m3g_mesh_get_vertices(M3G_MESH(mesh.get()), M3G_MESH_POSITIONS, &v), M3G_OK);
        return vec(v.positions, 3 * v.vertex_count);
    }
};

int bone_count_of(m3g_skinned_mesh *sm, m3g_node *bone) {
    int n = -1;
    EXPECT_EQ(m3g_skinned_mesh_get_bone_vertices(sm, bone, nullptr, 0, nullptr, 0, &n), M3G_OK);
    return n;
}

TEST_F(SkinnedMeshTest, CreateMakesTheSkeletonItsChild) {
    Skin s;
    EXPECT_EQ(m3g_object_get_class(s.mesh.obj()), M3G_CLASS_SKINNED_MESH);
    EXPECT_EQ((void *)m3g_as_skinned_mesh(s.mesh.obj()), (void *)s.mesh.get());
    EXPECT_EQ((void *)m3g_as_mesh(s.mesh.obj()), (void *)s.mesh.get());
    EXPECT_EQ(m3g_skinned_mesh_get_skeleton(s.mesh), s.skeleton.get());
    EXPECT_EQ((void *)m3g_node_get_parent(nd(s.skeleton)), (void *)s.mesh.get());
    EXPECT_EQ(m3g_object_get_ref_count(s.skeleton.obj()), 2);
    // The skeleton has a parent now: no Group may take it.
    Ref<m3g_group> other = make_group();
    EXPECT_EQ(m3g_group_add_child(other, nd(s.skeleton)), M3G_INVALID_VALUE);
    // Nor another SkinnedMesh.
    m3g_index_buffer *i = ibuf(s.ib);
    Ref<m3g_skinned_mesh> second;
    EXPECT_EQ(m3g_skinned_mesh_create(s.vb, &i, 1, nullptr, 0, s.skeleton, second.out()),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_mesh_get_submesh_count(M3G_MESH(s.mesh.get())), 1);
}

TEST_F(SkinnedMeshTest, DestroyingTheMeshFreesTheSkeleton) {
    Skin s;
    s.mesh.reset();
    EXPECT_EQ(m3g_node_get_parent(nd(s.skeleton)), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(s.skeleton.obj()), 1);
    Ref<m3g_group> other = make_group();
    EXPECT_EQ(m3g_group_add_child(other, nd(s.skeleton)), M3G_OK);
}

TEST_F(SkinnedMeshTest, CreateErrors) {
    Skin s;
    m3g_index_buffer *i = ibuf(s.ib);
    m3g_skinned_mesh *m = (m3g_skinned_mesh *)0x1;
    Ref<m3g_group> free_group = make_group();
    EXPECT_EQ(m3g_skinned_mesh_create(s.vb, &i, 1, nullptr, 0, nullptr, &m), M3G_NULL_POINTER);
    EXPECT_EQ(m, nullptr);
    EXPECT_EQ(m3g_skinned_mesh_create(nullptr, &i, 1, nullptr, 0, free_group, &m),
              M3G_NULL_POINTER);
    EXPECT_EQ(m3g_skinned_mesh_create(s.vb, nullptr, 1, nullptr, 0, free_group, &m),
              M3G_NULL_POINTER);
    EXPECT_EQ(m3g_skinned_mesh_create(s.vb, &i, 0, nullptr, 0, free_group, &m),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_skinned_mesh_create(s.vb, &i, 1, nullptr, 0, free_group, nullptr),
              M3G_NULL_POINTER);
    // A skeleton with a parent, a World, or not a Group at all.
    Ref<m3g_group> owner = make_group();
    Ref<m3g_group> owned = make_group();
    ASSERT_EQ(m3g_group_add_child(owner, nd(owned)), M3G_OK);
    EXPECT_EQ(m3g_skinned_mesh_create(s.vb, &i, 1, nullptr, 0, owned, &m), M3G_INVALID_VALUE);
    Ref<m3g_world> w = make_world();
    EXPECT_EQ(m3g_skinned_mesh_create(s.vb, &i, 1, nullptr, 0, m3g_as_group(w.obj()), &m),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_skinned_mesh_create(s.vb, &i, 1, nullptr, 0, (m3g_group *)s.vb.get(), &m),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_node_get_parent(nd(free_group)), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(free_group.obj()), 1);
    EXPECT_EQ((void *)m3g_node_get_parent(nd(owned)), (void *)owner.get());
    EXPECT_EQ(m3g_object_get_ref_count(s.vb.obj()), 2); // only the Skin's mesh
}

TEST_F(SkinnedMeshTest, CreateOutOfMemory) {
    Skin s;
    Ref<m3g_group> sk = make_group();
    m3g_index_buffer *i = ibuf(s.ib);
    for (long n = 0; n < 16; n++) {
        fail_allocation_after(n);
        m3g_skinned_mesh *m = nullptr;
        m3g_status st = m3g_skinned_mesh_create(s.vb, &i, 1, nullptr, 0, sk, &m);
        stop_failing_allocations();
        if (st == M3G_OK) {
            m3g_object_unref(M3G_OBJECT(m));
            break;
        }
        EXPECT_EQ(st, M3G_NO_MEMORY);
        EXPECT_EQ(m3g_node_get_parent(nd(sk)), nullptr);
        EXPECT_EQ(m3g_object_get_ref_count(sk.obj()), 1);
    }
}

TEST_F(SkinnedMeshTest, AddTransformErrorsInOrder) {
    Skin s;
    Ref<m3g_group> b = s.bone();
    Ref<m3g_group> outside = make_group();
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nullptr, 0, -1, 0), M3G_NULL_POINTER);
    // not below the mesh (before the other value checks and the range)
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(outside), 1, -1, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(s.mesh.get()), 1, 0, 1),
              M3G_INVALID_VALUE); // the mesh itself is not a descendant
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 0, -1, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), -3, 0, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, -1, 0), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 0, -2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, -1, 1), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 65535, 1), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 1, 65535), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, INT32_MAX, 2), M3G_INVALID_INDEX);
    EXPECT_EQ(bone_count_of(s.mesh, nd(b)), 0); // nothing added
    // The limits: the skeleton itself is a bone candidate, and vertex 65534 the last.
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(s.skeleton), 1, 0, 1), M3G_OK);
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 65534, 1), M3G_OK);
    EXPECT_EQ(bone_count_of(s.mesh, nd(b)), 1);
}

TEST_F(SkinnedMeshTest, AddTransformSingularBoneIsArithmetic) {
    Skin s;
    Ref<m3g_group> b = s.bone();
    m3g_transformable_set_scale(M3G_TRANSFORMABLE(b.get()), 0, 1, 1); // no inverse
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 0, 1), M3G_ARITHMETIC);
    EXPECT_EQ(bone_count_of(s.mesh, nd(b)), 0);
    m3g_transformable_set_scale(M3G_TRANSFORMABLE(b.get()), 1, 1, 1);
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 0, 1), M3G_OK);
    // Once captured, a singular bone later is no error (B is kept).
    m3g_transformable_set_scale(M3G_TRANSFORMABLE(b.get()), 0, 1, 1);
    EXPECT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 1, 1), M3G_OK);
}

TEST_F(SkinnedMeshTest, BoneTransformIsCapturedOnFirstUse) {
    Skin s;
    Ref<m3g_group> b = s.bone();
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(b.get()), 1, 2, 3);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 0, 1), M3G_OK);
    // The bone moves, then is added again: B stays the first capture,
    // mesh -> bone = inverse of translate(1, 2, 3) = translate(-1, -2, -3).
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(b.get()), 5, 5, 5);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 1, 2), M3G_OK);
    m3g_transform t;
    m3g_transform_set_identity(&t);
    ASSERT_EQ(m3g_skinned_mesh_get_bone_transform(s.mesh, nd(b), &t), M3G_OK);
    EXPECT_MAT_NEAR(t, 1e-6f, 1, 0, 0, -1, 0, 1, 0, -2, 0, 0, 1, -3, 0, 0, 0, 1);
}

TEST_F(SkinnedMeshTest, BoneTransformOfAHierarchy) {
    // skeleton translate(0, 0, 4) -> b1 scale(2, 2, 2) -> b2 translate(1, 0, 0):
    // b2 -> mesh = T(0,0,4) S(2) T(1,0,0), i.e. x -> 2x + (2, 0, 4).
    // B = its inverse: x -> (x - (2, 0, 4)) / 2: rows [0.5 0 0 -1; 0 0.5 0 0; 0 0 0.5 -2].
    Skin s;
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(s.skeleton.get()), 0, 0, 4);
    Ref<m3g_group> b1 = s.bone();
    m3g_transformable_set_scale(M3G_TRANSFORMABLE(b1.get()), 2, 2, 2);
    Ref<m3g_group> b2 = s.bone(b1);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(b2.get()), 1, 0, 0);
    // The mesh's own transform is not part of it (it is the frame).
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(s.mesh.get()), 100, 100, 100);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b2), 1, 0, 1), M3G_OK);
    m3g_transform t;
    ASSERT_EQ(m3g_skinned_mesh_get_bone_transform(s.mesh, nd(b2), &t), M3G_OK);
    EXPECT_MAT_NEAR(t, 1e-6f, 0.5f, 0, 0, -1, 0, 0.5f, 0, 0, 0, 0, 0.5f, -2, 0, 0, 0, 1);
}

TEST_F(SkinnedMeshTest, BoneTransformErrorsAndUnknownBone) {
    Skin s;
    Ref<m3g_group> b = s.bone();
    Ref<m3g_group> outside = make_group();
    m3g_transform t = from_rows({2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1});
    // In the skeleton but never added: unchanged.
    ASSERT_EQ(m3g_skinned_mesh_get_bone_transform(s.mesh, nd(b), &t), M3G_OK);
    EXPECT_MAT_NEAR(t, 0.0f, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1);
    EXPECT_EQ(m3g_skinned_mesh_get_bone_transform(s.mesh, nd(outside), &t), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_skinned_mesh_get_bone_transform(s.mesh, nd(s.mesh.get()), &t),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_skinned_mesh_get_bone_transform(s.mesh, nullptr, &t), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_skinned_mesh_get_bone_transform(s.mesh, nd(b), nullptr), M3G_NULL_POINTER);
}

TEST_F(SkinnedMeshTest, BoneVertices) {
    Skin s;
    Ref<m3g_group> a = s.bone(), b = s.bone(), never = s.bone();
    // a: weight 1 on vertices 2..5; b: weight 3 on 4..6; a again +1 on 5.
    // v2, v3: a only -> 1. v4: a 1, b 3 -> a 0.25, b 0.75. v5: a 2, b 3 -> a 0.4, b 0.6.
    // v6: b only -> 1.
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(a), 1, 2, 4), M3G_OK);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 3, 4, 3), M3G_OK);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(a), 1, 5, 1), M3G_OK);
    int32_t idx[8];
    float w[8];
    int n = -1;
    ASSERT_EQ(m3g_skinned_mesh_get_bone_vertices(s.mesh, nd(a), idx, 8, w, 8, &n), M3G_OK);
    ASSERT_EQ(n, 4);
    EXPECT_EQ(std::vector<int32_t>(idx, idx + 4), (std::vector<int32_t>{2, 3, 4, 5}));
    EXPECT_VEC_NEAR(vec(w, 4), 1e-6f, 1, 1, 0.25f, 0.4f);
    ASSERT_EQ(m3g_skinned_mesh_get_bone_vertices(s.mesh, nd(b), idx, 3, w, 3, &n), M3G_OK);
    ASSERT_EQ(n, 3);
    EXPECT_EQ(std::vector<int32_t>(idx, idx + 3), (std::vector<int32_t>{4, 5, 6}));
    EXPECT_VEC_NEAR(vec(w, 3), 1e-6f, 0.75f, 0.6f, 1);
    EXPECT_EQ(bone_count_of(s.mesh, nd(never)), 0);
    EXPECT_EQ(bone_count_of(s.mesh, nd(s.skeleton)), 0);
    // Arrays too short (both given) -> bad value, nothing written; only one -> count only.
    idx[0] = -1;
    EXPECT_EQ(m3g_skinned_mesh_get_bone_vertices(s.mesh, nd(a), idx, 3, w, 8, &n),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_skinned_mesh_get_bone_vertices(s.mesh, nd(a), idx, 8, w, 3, &n),
              M3G_INVALID_VALUE);
    EXPECT_EQ(idx[0], -1);
    ASSERT_EQ(m3g_skinned_mesh_get_bone_vertices(s.mesh, nd(a), idx, 0, nullptr, 0, &n), M3G_OK);
    EXPECT_EQ(n, 4);
    EXPECT_EQ(idx[0], -1);
    Ref<m3g_group> outside = make_group();
    EXPECT_EQ(m3g_skinned_mesh_get_bone_vertices(s.mesh, nd(outside), idx, 8, w, 8, &n),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_skinned_mesh_get_bone_vertices(s.mesh, nullptr, idx, 8, w, 8, &n),
              M3G_NULL_POINTER);
    EXPECT_EQ(m3g_skinned_mesh_get_bone_vertices(s.mesh, nd(a), idx, 8, w, 8, nullptr),
              M3G_NULL_POINTER);
}

TEST_F(SkinnedMeshTest, AtMostFourInfluencesLowestReplaced) {
    Skin s;
    Ref<m3g_group> b[6] = {s.bone(), s.bone(), s.bone(), s.bone(), s.bone(), s.bone()};
    // Weights 2, 3, 4, 5 fill vertex 0; a fifth with weight 6 replaces the lowest (2).
    for (int i = 0; i < 4; i++)
        ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b[i]), i + 2, 0, 1), M3G_OK);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b[4]), 6, 0, 1), M3G_OK);
    EXPECT_EQ(bone_count_of(s.mesh, nd(b[0])), 0);
    int32_t idx[1];
    float w[1];
    int n = 0;
    // Weights now 3, 4, 5, 6: sum 18, bone 4 -> 6/18 = 1/3.
    ASSERT_EQ(m3g_skinned_mesh_get_bone_vertices(s.mesh, nd(b[4]), idx, 1, w, 1, &n), M3G_OK);
    ASSERT_EQ(n, 1);
    EXPECT_NEAR(w[0], 6.0 / 18.0, 1e-6);
    // A sixth with weight 3 ties the lowest (3): not higher, so dropped.
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b[5]), 3, 0, 1), M3G_OK);
    EXPECT_EQ(bone_count_of(s.mesh, nd(b[5])), 0);
    EXPECT_EQ(bone_count_of(s.mesh, nd(b[1])), 1);
    // Adding to an existing bone still works when full: bone 1 3 + 10 = 13.
    // Sum 13 + 4 + 5 + 6 = 28.
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b[1]), 10, 0, 1), M3G_OK);
    ASSERT_EQ(m3g_skinned_mesh_get_bone_vertices(s.mesh, nd(b[1]), idx, 1, w, 1, &n), M3G_OK);
    EXPECT_NEAR(w[0], 13.0 / 28.0, 1e-6);
}

TEST_F(SkinnedMeshTest, RemovingABoneOrItsAncestorIsRefused) {
    Skin s;
    Ref<m3g_group> arm = s.bone();
    Ref<m3g_group> hand = s.bone(arm);
    Ref<m3g_group> loose = s.bone();
    Ref<m3g_group> leaf = s.bone(hand);
    // No bones yet: any removal is fine.
    ASSERT_EQ(m3g_group_remove_child(hand, nd(leaf)), M3G_OK);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(hand), 1, 0, 1), M3G_OK);
    EXPECT_EQ(m3g_group_remove_child(arm, nd(hand)), M3G_INVALID_VALUE);       // the bone
    EXPECT_EQ(m3g_group_remove_child(s.skeleton, nd(arm)), M3G_INVALID_VALUE); // its ancestor
    EXPECT_EQ((void *)m3g_node_get_parent(nd(hand)), (void *)arm.get());
    EXPECT_EQ(m3g_group_get_child_count(s.skeleton), 2);
    // Unrelated nodes still go.
    ASSERT_EQ(m3g_group_remove_child(s.skeleton, nd(loose)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(hand, nd(leaf)), M3G_OK);
    ASSERT_EQ(m3g_group_remove_child(hand, nd(leaf)), M3G_OK); // below a bone, not a bone
}

TEST_F(SkinnedMeshTest, ANestedMeshIsNotGuardedByItsInnerBones) {
    // The outer mesh's skeleton holds a group with an inner SkinnedMesh whose
    // own skeleton has a bone. Removing that group takes no bone of an
    // ancestor mesh away (the inner mesh leaves with its bones): allowed.
    Skin outer;
    Ref<m3g_group> holder = outer.bone();
    Skin inner;
    ASSERT_EQ(m3g_group_add_child(holder, nd(inner.mesh.get())), M3G_OK);
    Ref<m3g_group> ib = inner.bone();
    ASSERT_EQ(m3g_skinned_mesh_add_transform(inner.mesh, nd(ib), 1, 0, 1), M3G_OK);
    EXPECT_EQ(m3g_group_remove_child(inner.skeleton, nd(ib)), M3G_INVALID_VALUE);
    ASSERT_EQ(m3g_group_remove_child(outer.skeleton, nd(holder)), M3G_OK);
    // A bone of the outer mesh inside the inner skeleton guards both levels.
    Skin outer2;
    Ref<m3g_group> holder2 = outer2.bone();
    Skin inner2;
    ASSERT_EQ(m3g_group_add_child(holder2, nd(inner2.mesh.get())), M3G_OK);
    Ref<m3g_group> deep = inner2.bone();
    ASSERT_EQ(m3g_skinned_mesh_add_transform(outer2.mesh, nd(deep), 1, 0, 1), M3G_OK);
    EXPECT_EQ(m3g_group_remove_child(inner2.skeleton, nd(deep)), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_group_remove_child(holder2, nd(inner2.mesh.get())), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_group_remove_child(outer2.skeleton, nd(holder2)), M3G_INVALID_VALUE);
}

TEST_F(SkinnedMeshTest, ReferencesEndWithTheSkeleton) {
    Skin s;
    std::vector<m3g_object *> r = refs_of(s.mesh.obj());
    ASSERT_EQ(r.size(), 3u); // vertex buffer, index buffer, skeleton (appearance NULL)
    EXPECT_EQ(r[0], s.vb.obj());
    EXPECT_EQ(r[1], s.ib.obj());
    EXPECT_EQ(r[2], s.skeleton.obj());
    Ref<m3g_group> b = s.bone();
    m3g_object_set_user_id(b.obj(), 42);
    EXPECT_EQ(find_object(s.mesh.obj(), 42), b.obj());
}

TEST_F(SkinnedMeshTest, AnimateFollowsMeshThenSkeleton) {
    Skin s({0, 0, 0});
    Ref<m3g_group> b = s.bone();
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 0, 1), M3G_OK);
    Ref<m3g_animation_controller> c = make_controller();
    hold(b.obj(), M3G_TRANSLATION, {4, 5, 6}, c);        // in the skeleton
    hold(s.vb.obj(), M3G_ALPHA, {0.0f}, c);              // the vertex buffer
    hold(s.mesh.obj(), M3G_SCALE, {2.0f}, c);            // the mesh itself
    Ref<m3g_group> root = make_group();
    ASSERT_EQ(m3g_group_add_child(root, nd(s.mesh.get())), M3G_OK);
    ASSERT_EQ(m3g_object_animate(root.obj(), 0, nullptr), M3G_OK);
    EXPECT_VEC_NEAR(translation(b.obj()), 0.0f, 4, 5, 6);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(s.vb) >> 24, 0u);
    EXPECT_VEC_NEAR(scale_of(s.mesh.obj()), 0.0f, 2, 2, 2);
    // The vertex followed the bone: B = identity (rest at 0), M = T(4,5,6).
    EXPECT_VEC_NEAR(s.positions(), 1e-6f, 4, 5, 6);
}

TEST_F(SkinnedMeshTest, DuplicateHasItsOwnSkeletonAndBones) {
    Skin s({0, 0, 0, 10, 0, 0});
    Ref<m3g_group> arm = s.bone();
    Ref<m3g_group> hand = s.bone(arm);
    m3g_object_set_user_id(hand.obj(), 7);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(hand.get()), 10, 0, 0);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(hand), 1, 1, 1), M3G_OK);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(arm), 1, 0, 1), M3G_OK);
    Ref<m3g_object> copy;
    ASSERT_EQ(m3g_object_duplicate(s.mesh.obj(), copy.out()), M3G_OK);
    m3g_skinned_mesh *c = m3g_as_skinned_mesh(copy);
    ASSERT_NE(c, nullptr);
    m3g_group *csk = m3g_skinned_mesh_get_skeleton(c);
    EXPECT_NE(csk, s.skeleton.get());
    EXPECT_EQ((void *)m3g_node_get_parent(M3G_NODE(csk)), (void *)c);
    EXPECT_EQ(m3g_mesh_get_vertex_buffer(M3G_MESH(c)), s.vb.get()); // shared
    m3g_node *chand = M3G_NODE(find_object(M3G_OBJECT(csk), 7));
    ASSERT_NE(chand, nullptr);
    EXPECT_NE((void *)chand, (void *)hand.get());
    // The copy's bones are its own nodes, with the original's at-rest transform.
    EXPECT_EQ(bone_count_of(c, chand), 1);
    m3g_transform t;
    ASSERT_EQ(m3g_skinned_mesh_get_bone_transform(c, chand, &t), M3G_OK);
    EXPECT_MAT_NEAR(t, 1e-6f, 1, 0, 0, -10, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    int n = 0;
    EXPECT_EQ(m3g_skinned_mesh_get_bone_vertices(c, nd(hand), nullptr, 0, nullptr, 0, &n),
              M3G_INVALID_VALUE); // the original's node is not in the copy's skeleton
    // Moving the copy's hand moves the copy's vertex 1 only:
    // B = T(-10,0,0), M = T(10,0,3) -> MB = T(0,0,3): (10,0,0) -> (10,0,3).
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(chand), 10, 0, 3);
    m3g_mesh_vertices v;
    ASSERT_EQ(m3g_mesh_get_vertices(M3G_MESH(c), M3G_MESH_POSITIONS, &v), M3G_OK);
    EXPECT_VEC_NEAR(vec(v.positions, 6), 1e-6f, 0, 0, 0, 10, 0, 3);
    EXPECT_VEC_NEAR(s.positions(), 1e-6f, 0, 0, 0, 10, 0, 0);
    // Removing the copy's bone is refused too.
    m3g_group *carm = m3g_as_group(M3G_OBJECT(m3g_node_get_parent(chand)));
    ASSERT_NE(carm, nullptr);
    EXPECT_EQ(m3g_group_remove_child(carm, chand), M3G_INVALID_VALUE);
}

TEST_F(SkinnedMeshTest, DuplicateFindsABoneInsideANestedSkeleton) {
    // outer skeleton -> holder -> inner SkinnedMesh -> inner skeleton -> deep,
    // and deep is a bone of the outer mesh: the copy's bone is the copy of
    // deep, reached through the copy of the inner mesh's skeleton.
    Skin outer({0, 0, 0});
    Ref<m3g_group> holder = outer.bone();
    Skin inner;
    ASSERT_EQ(m3g_group_add_child(holder, nd(inner.mesh.get())), M3G_OK);
    Ref<m3g_group> deep = inner.bone();
    m3g_object_set_user_id(deep.obj(), 9);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(outer.mesh, nd(deep), 1, 0, 1), M3G_OK);
    Ref<m3g_object> copy;
    ASSERT_EQ(m3g_object_duplicate(outer.mesh.obj(), copy.out()), M3G_OK);
    m3g_skinned_mesh *c = m3g_as_skinned_mesh(copy);
    ASSERT_NE(c, nullptr);
    m3g_object *found = nullptr;
    ASSERT_EQ(m3g_object_find(copy.get(), 9, &found), M3G_OK);
    m3g_node *cdeep = M3G_NODE(found);
    ASSERT_NE(cdeep, nullptr);
    EXPECT_NE((void *)cdeep, (void *)deep.get());
    EXPECT_EQ(bone_count_of(c, cdeep), 1);
    // Every node at rest is at the identity: B = I. Moving the copy's deep
    // by (0, 0, 5) gives M B = T(0, 0, 5): the copy's vertex follows, the
    // original's does not.
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(cdeep), 0, 0, 5);
    m3g_mesh_vertices v;
    ASSERT_EQ(m3g_mesh_get_vertices(M3G_MESH(c), M3G_MESH_POSITIONS, &v), M3G_OK);
    EXPECT_VEC_NEAR(vec(v.positions, 3), 1e-6f, 0, 0, 5);
    EXPECT_VEC_NEAR(outer.positions(), 1e-6f, 0, 0, 0);
    // The copy's outer mesh guards its bone inside the copied inner skeleton.
    m3g_group *cinner_skeleton = m3g_as_group(M3G_OBJECT(m3g_node_get_parent(cdeep)));
    ASSERT_NE(cinner_skeleton, nullptr);
    EXPECT_EQ(m3g_group_remove_child(cinner_skeleton, cdeep), M3G_INVALID_VALUE);
}

TEST_F(SkinnedMeshTest, DuplicateOutOfMemory) {
    Skin s;
    Ref<m3g_group> a = s.bone(), b = s.bone(a);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 0, 3), M3G_OK);
    int failures = 0;
    for (long n = 0; n < 64; n++) {
        fail_allocation_after(n);
        Ref<m3g_object> copy;
        m3g_status st = m3g_object_duplicate(s.mesh.obj(), copy.out());
        stop_failing_allocations();
        if (st == M3G_OK) break;
        failures++;
        EXPECT_EQ(st, M3G_NO_MEMORY);
        EXPECT_EQ(copy.get(), nullptr);
    }
    EXPECT_GE(failures, 5);
    EXPECT_EQ(m3g_object_get_ref_count(s.vb.obj()), 2);
}

TEST_F(SkinnedMeshTest, AddTransformOutOfMemoryChangesNothing) {
    Skin s;
    Ref<m3g_group> b = s.bone();
    for (long n = 0; n < 16; n++) {
        fail_allocation_after(n);
        m3g_status st = m3g_skinned_mesh_add_transform(s.mesh, nd(b), 2, 0, 2);
        stop_failing_allocations();
        if (st == M3G_OK) break;
        EXPECT_EQ(st, M3G_NO_MEMORY);
        EXPECT_EQ(bone_count_of(s.mesh, nd(b)), 0);
    }
    EXPECT_EQ(bone_count_of(s.mesh, nd(b)), 2);
}

TEST_F(SkinnedMeshTest, WeightsPastTheVertexCountAreAnInvalidState) {
    Skin s; // 3 vertices
    Ref<m3g_group> b = s.bone();
    ASSERT_EQ(m3g_skinned_mesh_add_transform(s.mesh, nd(b), 1, 2, 2), M3G_OK); // 2..3
    m3g_mesh_vertices v;
    EXPECT_EQ(m3g_mesh_get_vertices(M3G_MESH(s.mesh.get()), M3G_MESH_POSITIONS, &v),
              M3G_INVALID_OPERATION);
    EXPECT_EQ(v.positions, nullptr);
    // Arrays that are not skinned are still available.
    Ref<m3g_vertex_array> col = bytes(3, {1, 2, 3, 4, 5, 6, 7, 8, 9});
    ASSERT_EQ(m3g_vertex_buffer_set_colors(s.vb, col), M3G_OK);
    ASSERT_EQ(m3g_mesh_get_vertices(M3G_MESH(s.mesh.get()), M3G_MESH_COLORS, &v), M3G_OK);
    EXPECT_NE(v.colors, nullptr);
}

} // namespace
