/*
 * Node, Group and World (spec semantics §5.3-5.5; include/m3g/node.h,
 * group.h, world.h).
 */
#include "m3g_test_util.h"

using namespace m3gtest;

namespace {

class NodeGroupTest : public M3GTest {};

m3g_node *nd(m3g_group *g) { return m3g_as_node(M3G_OBJECT(g)); }
m3g_node *nd(m3g_world *w) { return m3g_as_node(M3G_OBJECT(w)); }
m3g_transformable *tf(m3g_group *g) { return m3g_as_transformable(M3G_OBJECT(g)); }

/* ---- casts and classes ---------------------------------------------------- */

TEST_F(NodeGroupTest, CastsAndClasses) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_world> w = make_world();
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 1, M3G_STEP);
    EXPECT_EQ((void *)m3g_as_node(g.obj()), (void *)g.get());
    EXPECT_EQ((void *)m3g_as_group(g.obj()), (void *)g.get());
    EXPECT_EQ(m3g_as_world(g.obj()), nullptr);
    EXPECT_EQ((void *)m3g_as_group(w.obj()), (void *)w.get()); // a World is a Group
    EXPECT_EQ((void *)m3g_as_world(w.obj()), (void *)w.get());
    EXPECT_EQ(m3g_as_node(ks.obj()), nullptr);
    EXPECT_EQ(m3g_as_group(ks.obj()), nullptr);
    EXPECT_EQ(m3g_object_get_class(g.obj()), M3G_CLASS_GROUP);
    EXPECT_EQ(m3g_object_get_class(w.obj()), M3G_CLASS_WORLD);
}

TEST_F(NodeGroupTest, WorldDefaults) {
    Ref<m3g_world> w = make_world();
    EXPECT_EQ(m3g_world_get_active_camera(w), nullptr);
    EXPECT_EQ(m3g_world_get_background(w), nullptr);
    EXPECT_EQ(m3g_group_get_child_count(m3g_as_group(w.obj())), 0);
    EXPECT_EQ(m3g_world_set_active_camera(w, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_world_set_background(w, nullptr), M3G_OK); // NULL clears
    EXPECT_EQ(m3g_world_get_background(w), nullptr);
}

TEST_F(NodeGroupTest, WorldRefusesObjectsOfTheWrongClass) {
    // A Group passed where a Camera/Background is expected (the handle types
    // are opaque, so a binding could do this) is refused with INVALID_VALUE.
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_world_set_active_camera(w, (m3g_camera *)g.get()), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_world_set_background(w, (m3g_background *)g.get()), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_world_get_active_camera(w), nullptr);
    EXPECT_EQ(m3g_world_get_background(w), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(g.obj()), 1);
}

/* ---- alpha, enables, scope ------------------------------------------------ */

TEST_F(NodeGroupTest, AlphaDefaultAndRange) {
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_node_get_alpha_factor(nd(g)), 1.0f);
    EXPECT_EQ(m3g_node_set_alpha_factor(nd(g), 0.0f), M3G_OK);
    EXPECT_EQ(m3g_node_get_alpha_factor(nd(g)), 0.0f);
    EXPECT_EQ(m3g_node_set_alpha_factor(nd(g), 1.0f), M3G_OK);
    EXPECT_EQ(m3g_node_get_alpha_factor(nd(g)), 1.0f);
    EXPECT_EQ(m3g_node_set_alpha_factor(nd(g), 0.25f), M3G_OK);
    EXPECT_EQ(m3g_node_set_alpha_factor(nd(g), -0.01f), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_node_set_alpha_factor(nd(g), 1.01f), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_node_set_alpha_factor(nd(g), std::nanf("")), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_node_set_alpha_factor(nd(g), INFINITY), M3G_INVALID_VALUE);
    // unchanged by the refused calls: 0.25 * 65535 = 16383.75 -> 16384 -> 16384/65535
    EXPECT_NEAR(m3g_node_get_alpha_factor(nd(g)), 16384.0 / 65535.0, 1e-7);
}

TEST_F(NodeGroupTest, AlphaIsQuantisedTo16Bits) {
    Ref<m3g_group> g = make_group();
    // 0.5 * 65535 = 32767.5 -> round half away -> 32768 -> 32768/65535 = 0.5000076
    ASSERT_EQ(m3g_node_set_alpha_factor(nd(g), 0.5f), M3G_OK);
    EXPECT_NEAR(m3g_node_get_alpha_factor(nd(g)), 32768.0 / 65535.0, 1e-7);
    // 1e-5 * 65535 = 0.65535 -> 1 -> 1/65535 = 1.5259e-5 (the unquantised value is 1e-5)
    ASSERT_EQ(m3g_node_set_alpha_factor(nd(g), 1e-5f), M3G_OK);
    EXPECT_NEAR(m3g_node_get_alpha_factor(nd(g)), 1.0 / 65535.0, 1e-9);
    // 5e-6 * 65535 = 0.3277 -> 0
    ASSERT_EQ(m3g_node_set_alpha_factor(nd(g), 5e-6f), M3G_OK);
    EXPECT_NEAR(m3g_node_get_alpha_factor(nd(g)), 0.0, 1e-9);
    // 0.2 * 65535 = 13107 exactly -> 13107/65535 = 0.2
    ASSERT_EQ(m3g_node_set_alpha_factor(nd(g), 0.2f), M3G_OK);
    EXPECT_NEAR(m3g_node_get_alpha_factor(nd(g)), 0.2, 1e-6);
}

TEST_F(NodeGroupTest, EnablesDefaultTrue) {
    Ref<m3g_group> g = make_group();
    EXPECT_TRUE(m3g_node_is_rendering_enabled(nd(g)));
    EXPECT_TRUE(m3g_node_is_picking_enabled(nd(g)));
    m3g_node_set_rendering_enable(nd(g), 0);
    EXPECT_FALSE(m3g_node_is_rendering_enabled(nd(g)));
    EXPECT_TRUE(m3g_node_is_picking_enabled(nd(g)));
    m3g_node_set_picking_enable(nd(g), 0);
    EXPECT_FALSE(m3g_node_is_picking_enabled(nd(g)));
    m3g_node_set_rendering_enable(nd(g), 7); // any non-zero is true
    EXPECT_TRUE(m3g_node_is_rendering_enabled(nd(g)));
    m3g_node_set_picking_enable(nd(g), 1);
    EXPECT_TRUE(m3g_node_is_picking_enabled(nd(g)));
}

TEST_F(NodeGroupTest, ScopeDefaultMinusOne) {
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_node_get_scope(nd(g)), -1);
    m3g_node_set_scope(nd(g), 0x1234);
    EXPECT_EQ(m3g_node_get_scope(nd(g)), 0x1234);
    m3g_node_set_scope(nd(g), INT32_MIN);
    EXPECT_EQ(m3g_node_get_scope(nd(g)), INT32_MIN);
    m3g_node_set_scope(nd(g), 0);
    EXPECT_EQ(m3g_node_get_scope(nd(g)), 0);
}

/* ---- addChild / removeChild / getChild ------------------------------------ */

TEST_F(NodeGroupTest, AddChildSetsParentAndTakesReference) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_group> c = make_group();
    EXPECT_EQ(m3g_node_get_parent(nd(c)), nullptr);
    ASSERT_EQ(m3g_group_add_child(g, nd(c)), M3G_OK);
    EXPECT_EQ((void *)m3g_node_get_parent(nd(c)), (void *)g.get());
    EXPECT_EQ(m3g_group_get_child_count(g), 1);
    EXPECT_EQ(m3g_object_get_ref_count(c.obj()), 2); // ours + the group's
    EXPECT_EQ(m3g_object_get_ref_count(g.obj()), 1); // the child does not own its parent
    m3g_node *got = nullptr;
    ASSERT_EQ(m3g_group_get_child(g, 0, &got), M3G_OK);
    EXPECT_EQ((void *)got, (void *)c.get());
    EXPECT_EQ(m3g_object_get_ref_count(c.obj()), 2); // getChild is borrowed
}

TEST_F(NodeGroupTest, AddChildNull) {
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_group_add_child(g, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_group_get_child_count(g), 0);
}

TEST_F(NodeGroupTest, AddChildSelf) {
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_group_add_child(g, nd(g)), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_group_get_child_count(g), 0);
    EXPECT_EQ(m3g_node_get_parent(nd(g)), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(g.obj()), 1);
}

TEST_F(NodeGroupTest, AddChildAncestor) {
    // a -> b -> c; adding a (or b) under c would make a cycle.
    Ref<m3g_group> a = make_group();
    Ref<m3g_group> b = make_group();
    Ref<m3g_group> c = make_group();
    ASSERT_EQ(m3g_group_add_child(a, nd(b)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(b, nd(c)), M3G_OK);
    EXPECT_EQ(m3g_group_add_child(c, nd(a)), M3G_INVALID_VALUE); // a is a root ancestor
    EXPECT_EQ(m3g_group_get_child_count(c), 0);
    EXPECT_EQ(m3g_node_get_parent(nd(a)), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 1);
    // b is an ancestor of c, but it also has another parent; still INVALID_VALUE
    EXPECT_EQ(m3g_group_add_child(c, nd(b)), M3G_INVALID_VALUE);
    EXPECT_EQ((void *)m3g_node_get_parent(nd(b)), (void *)a.get());
}

TEST_F(NodeGroupTest, AddChildWorld) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_world> w = make_world();
    Ref<m3g_world> w2 = make_world();
    EXPECT_EQ(m3g_group_add_child(g, nd(w)), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_group_add_child(m3g_as_group(w2.obj()), nd(w)), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_group_get_child_count(g), 0);
    EXPECT_EQ(m3g_node_get_parent(nd(w)), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(w.obj()), 1);
    // a World can have children
    EXPECT_EQ(m3g_group_add_child(m3g_as_group(w.obj()), nd(g)), M3G_OK);
    EXPECT_EQ((void *)m3g_node_get_parent(nd(g)), (void *)w.get());
}

TEST_F(NodeGroupTest, AddChildWithOtherParent) {
    Ref<m3g_group> p1 = make_group();
    Ref<m3g_group> p2 = make_group();
    Ref<m3g_group> c = make_group();
    ASSERT_EQ(m3g_group_add_child(p1, nd(c)), M3G_OK);
    EXPECT_EQ(m3g_group_add_child(p2, nd(c)), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_group_get_child_count(p2), 0);
    EXPECT_EQ((void *)m3g_node_get_parent(nd(c)), (void *)p1.get());
    EXPECT_EQ(m3g_object_get_ref_count(c.obj()), 2);
}

TEST_F(NodeGroupTest, ReAddIsNoOp) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_group> a = make_group();
    Ref<m3g_group> b = make_group();
    ASSERT_EQ(m3g_group_add_child(g, nd(a)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(g, nd(b)), M3G_OK);
    EXPECT_EQ(m3g_group_add_child(g, nd(a)), M3G_OK);
    EXPECT_EQ(m3g_group_get_child_count(g), 2);
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 2); // no second reference
    // order is unchanged: a, b
    m3g_node *n = nullptr;
    ASSERT_EQ(m3g_group_get_child(g, 0, &n), M3G_OK);
    EXPECT_EQ((void *)n, (void *)a.get());
    ASSERT_EQ(m3g_group_get_child(g, 1, &n), M3G_OK);
    EXPECT_EQ((void *)n, (void *)b.get());
}

TEST_F(NodeGroupTest, ChildOrderAndRemove) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_group> a = make_group();
    Ref<m3g_group> b = make_group();
    Ref<m3g_group> c = make_group();
    ASSERT_EQ(m3g_group_add_child(g, nd(a)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(g, nd(b)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(g, nd(c)), M3G_OK);
    m3g_node *n = nullptr;
    ASSERT_EQ(m3g_group_get_child(g, 2, &n), M3G_OK);
    EXPECT_EQ((void *)n, (void *)c.get());

    EXPECT_EQ(m3g_group_remove_child(g, nd(b)), M3G_OK);
    EXPECT_EQ(m3g_group_get_child_count(g), 2);
    EXPECT_EQ(m3g_node_get_parent(nd(b)), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(b.obj()), 1); // the group's reference is gone
    ASSERT_EQ(m3g_group_get_child(g, 0, &n), M3G_OK);
    EXPECT_EQ((void *)n, (void *)a.get());
    ASSERT_EQ(m3g_group_get_child(g, 1, &n), M3G_OK);
    EXPECT_EQ((void *)n, (void *)c.get());

    // the removed node can be added elsewhere
    Ref<m3g_group> other = make_group();
    EXPECT_EQ(m3g_group_add_child(other, nd(b)), M3G_OK);
    EXPECT_EQ((void *)m3g_node_get_parent(nd(b)), (void *)other.get());
}

TEST_F(NodeGroupTest, RemoveNullOrNonChildDoesNothing) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_group> a = make_group();
    Ref<m3g_group> stranger = make_group();
    Ref<m3g_group> elsewhere_parent = make_group();
    Ref<m3g_group> elsewhere = make_group();
    ASSERT_EQ(m3g_group_add_child(g, nd(a)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(elsewhere_parent, nd(elsewhere)), M3G_OK);
    EXPECT_EQ(m3g_group_remove_child(g, nullptr), M3G_OK);
    EXPECT_EQ(m3g_group_remove_child(g, nd(stranger)), M3G_OK);
    EXPECT_EQ(m3g_group_remove_child(g, nd(elsewhere)), M3G_OK);
    EXPECT_EQ(m3g_group_remove_child(g, nd(g)), M3G_OK);
    EXPECT_EQ(m3g_group_get_child_count(g), 1);
    EXPECT_EQ((void *)m3g_node_get_parent(nd(elsewhere)), (void *)elsewhere_parent.get());
    EXPECT_EQ(m3g_object_get_ref_count(elsewhere.obj()), 2);
    EXPECT_EQ(m3g_object_get_ref_count(stranger.obj()), 1);
}

TEST_F(NodeGroupTest, GetChildIndexErrors) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_group> a = make_group();
    m3g_node *n = (m3g_node *)0x1;
    EXPECT_EQ(m3g_group_get_child(g, 0, &n), M3G_INVALID_INDEX);
    ASSERT_EQ(m3g_group_add_child(g, nd(a)), M3G_OK);
    EXPECT_EQ(m3g_group_get_child(g, -1, &n), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_group_get_child(g, 1, &n), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_group_get_child(g, INT32_MAX, &n), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_group_get_child(g, INT32_MIN, &n), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_group_get_child(g, 0, &n), M3G_OK);
    EXPECT_EQ((void *)n, (void *)a.get());
}

TEST_F(NodeGroupTest, UnrefParentClearsChildParent) {
    m3g_group *g = nullptr;
    ASSERT_EQ(m3g_group_create(&g), M3G_OK);
    Ref<m3g_group> c = make_group();
    ASSERT_EQ(m3g_group_add_child(g, nd(c)), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(c.obj()), 2);
    m3g_object_unref(M3G_OBJECT(g)); // destroys g
    EXPECT_EQ(m3g_node_get_parent(nd(c)), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(c.obj()), 1);
    // and c is free to get a new parent
    Ref<m3g_group> g2 = make_group();
    EXPECT_EQ(m3g_group_add_child(g2, nd(c)), M3G_OK);
}

TEST_F(NodeGroupTest, UnrefRootReleasesWholeTree) {
    // Only the root reference is kept: unref must free the whole tree
    // (the fixture checks that every block was released).
    m3g_group *root = nullptr;
    ASSERT_EQ(m3g_group_create(&root), M3G_OK);
    m3g_group *parent = root;
    for (int i = 0; i < 50; ++i) {
        m3g_group *c = nullptr;
        ASSERT_EQ(m3g_group_create(&c), M3G_OK);
        ASSERT_EQ(m3g_group_add_child(parent, nd(c)), M3G_OK);
        m3g_object_unref(M3G_OBJECT(c)); // now owned by parent only
        parent = c;
    }
    EXPECT_GT(live_blocks(), 0);
    m3g_object_unref(M3G_OBJECT(root));
    EXPECT_EQ(live_blocks(), 0);
}

/* ---- getTransformTo ------------------------------------------------------- */

/*
 * Tree used below:
 *   r
 *   +- a   translation (1,0,0)
 *   |  +- c   orientation 90 about z
 *   +- b   scale (2,2,2)
 */
struct Tree {
    Ref<m3g_group> r, a, b, c;
    Tree() : r(make_group()), a(make_group()), b(make_group()), c(make_group()) {
        EXPECT_EQ(m3g_group_add_child(r, nd(a)), M3G_OK);
        EXPECT_EQ(m3g_group_add_child(r, nd(b)), M3G_OK);
        EXPECT_EQ(m3g_group_add_child(a, nd(c)), M3G_OK);
        m3g_transformable_set_translation(tf(a), 1, 0, 0);
        m3g_transformable_set_scale(tf(b), 2, 2, 2);
        EXPECT_EQ(m3g_transformable_set_orientation(tf(c), 90, 0, 0, 1), M3G_OK);
    }
};

TEST_F(NodeGroupTest, TransformToSelfIsIdentity) {
    Tree t;
    m3g_transform out;
    int found = -1;
    ASSERT_EQ(m3g_node_get_transform_to(nd(t.c), nd(t.c), &out, &found), M3G_OK);
    EXPECT_EQ(found, 1);
    EXPECT_MAT_NEAR(out, kEps, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

TEST_F(NodeGroupTest, TransformToParentAndChild) {
    Tree t;
    m3g_transform out;
    int found = 0;
    // a -> r is a's own transform: T(1,0,0)
    ASSERT_EQ(m3g_node_get_transform_to(nd(t.a), nd(t.r), &out, &found), M3G_OK);
    EXPECT_TRUE(found);
    EXPECT_MAT_NEAR(out, kEps, 1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    // r -> a is its inverse: T(-1,0,0)
    found = 0;
    ASSERT_EQ(m3g_node_get_transform_to(nd(t.r), nd(t.a), &out, &found), M3G_OK);
    EXPECT_TRUE(found);
    EXPECT_MAT_NEAR(out, kEps, 1, 0, 0, -1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

TEST_F(NodeGroupTest, TransformToAcrossBranches) {
    // c -> b = B^-1 * A * C = S(0.5) * T(1,0,0) * Rz(90).
    // Rz(90) with T: [[0,-1,0,1],[1,0,0,0],[0,0,1,0]]; times 0.5 on the first three rows:
    // rows [0,-0.5,0,0.5], [0.5,0,0,0], [0,0,0.5,0], [0,0,0,1].
    // Point check: (1,0,0) in c -> Rz (0,1,0) -> T (1,1,0) -> S^-1 (0.5,0.5,0).
    Tree t;
    m3g_transform out;
    int found = 0;
    ASSERT_EQ(m3g_node_get_transform_to(nd(t.c), nd(t.b), &out, &found), M3G_OK);
    EXPECT_TRUE(found);
    EXPECT_MAT_NEAR(out, kEps, 0, -0.5f, 0, 0.5f, 0.5f, 0, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 1);
    EXPECT_VEC_NEAR(apply(out, 1, 0, 0, 1), kEps, 0.5f, 0.5f, 0, 1);

    // b -> c = C^-1 A^-1 B: (1,0,0) -> S (2,0,0) -> T^-1 (1,0,0) -> Rz(-90) (0,-1,0).
    // Rows: Rz(-90) = [[0,1,0],[-1,0,0],[0,0,1]]; times S(2) -> [[0,2,0],[-2,0,0],[0,0,2]];
    // translation = Rz(-90) (-1,0,0) = (0,1,0).
    found = 0;
    ASSERT_EQ(m3g_node_get_transform_to(nd(t.b), nd(t.c), &out, &found), M3G_OK);
    EXPECT_TRUE(found);
    EXPECT_MAT_NEAR(out, kEps, 0, 2, 0, 0, -2, 0, 0, 1, 0, 0, 2, 0, 0, 0, 0, 1);
    EXPECT_VEC_NEAR(apply(out, 1, 0, 0, 1), kEps, 0, -1, 0, 1);
}

TEST_F(NodeGroupTest, TransformToUsesGeneralMatrixToo) {
    // a's composite = T(1,0,0) * M with M = scale x by 3 (bottom row 0 0 0 1):
    // a -> r maps (1,0,0) to (4,0,0).
    Tree t;
    m3g_transform m = from_rows({3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    ASSERT_EQ(m3g_transformable_set_transform(tf(t.a), &m), M3G_OK);
    m3g_transform out;
    int found = 0;
    ASSERT_EQ(m3g_node_get_transform_to(nd(t.a), nd(t.r), &out, &found), M3G_OK);
    EXPECT_TRUE(found);
    EXPECT_VEC_NEAR(apply(out, 1, 0, 0, 1), kEps, 4, 0, 0, 1);
}

TEST_F(NodeGroupTest, TransformToNoCommonAncestor) {
    Tree t;
    Ref<m3g_group> lone = make_group();
    m3g_transform out = from_rows({1, 2, 3, 4, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    int found = -1;
    ASSERT_EQ(m3g_node_get_transform_to(nd(t.c), nd(lone), &out, &found), M3G_OK);
    EXPECT_EQ(found, 0);
    EXPECT_MAT_NEAR(out, 0.0f, 1, 2, 3, 4, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1); // unchanged
    found = -1;
    ASSERT_EQ(m3g_node_get_transform_to(nd(lone), nd(t.r), &out, &found), M3G_OK);
    EXPECT_EQ(found, 0);
}

TEST_F(NodeGroupTest, TransformToNullArguments) {
    Tree t;
    m3g_transform out;
    int found = 0;
    EXPECT_EQ(m3g_node_get_transform_to(nd(t.a), nullptr, &out, &found), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_node_get_transform_to(nd(t.a), nd(t.b), nullptr, &found), M3G_NULL_POINTER);
}

TEST_F(NodeGroupTest, TransformToSingularTargetPathIsArithmetic) {
    // b has scale (0,1,1): c -> b needs B^-1, which does not exist.
    Tree t;
    m3g_transformable_set_scale(tf(t.b), 0, 1, 1);
    m3g_transform out;
    m3g_transform_set_identity(&out);
    int found = 0;
    EXPECT_EQ(m3g_node_get_transform_to(nd(t.c), nd(t.b), &out, &found), M3G_ARITHMETIC);
    // The other direction only needs (A C)^-1, which exists: b -> c is singular
    // but is not an error. (1,0,0) -> B (0,0,0) -> T^-1 (-1,0,0) -> Rz(-90) (0,1,0).
    found = 0;
    ASSERT_EQ(m3g_node_get_transform_to(nd(t.b), nd(t.c), &out, &found), M3G_OK);
    EXPECT_TRUE(found);
    EXPECT_VEC_NEAR(apply(out, 1, 0, 0, 1), kEps, 0, 1, 0, 1);
}

TEST_F(NodeGroupTest, TransformToSingularAncestorIsArithmetic) {
    // r -> c: the path from c up to r is C, A (both fine) -- but put the zero
    // scale on a, which is on the target path.
    Tree t;
    m3g_transformable_set_scale(tf(t.a), 1, 1, 0);
    m3g_transform out;
    int found = 0;
    EXPECT_EQ(m3g_node_get_transform_to(nd(t.r), nd(t.c), &out, &found), M3G_ARITHMETIC);
    EXPECT_EQ(m3g_node_get_transform_to(nd(t.b), nd(t.a), &out, &found), M3G_ARITHMETIC);
}

TEST_F(NodeGroupTest, TransformToFollowsReparenting) {
    Tree t;
    // move c from a to b: c -> r = B * C = S(2) Rz(90): (1,0,0) -> (0,2,0)
    ASSERT_EQ(m3g_group_remove_child(t.a, nd(t.c)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(t.b, nd(t.c)), M3G_OK);
    m3g_transform out;
    int found = 0;
    ASSERT_EQ(m3g_node_get_transform_to(nd(t.c), nd(t.r), &out, &found), M3G_OK);
    EXPECT_TRUE(found);
    EXPECT_VEC_NEAR(apply(out, 1, 0, 0, 1), kEps, 0, 2, 0, 1);
}

} // namespace
