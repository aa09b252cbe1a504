/*
 * Deep scene graphs: every walk over the scene graph (animate, render,
 * align, duplicate, find, write + load, destruction) on a Group chain of
 * kDepth levels, run on a thread with a 1 MB stack (what `ulimit -s 1024`
 * gives a process; a Java thread has the same). A recursive walk needs tens
 * to hundreds of bytes of stack per level, so at this depth it overflows
 * (SIGSEGV), whatever the frame size. Also: allocation failures inside the
 * walks, and the cost of Group.addChild's ancestor check when a chain is
 * built top-down (counted in parent steps, not timed; the timing is in
 * bench/).
 *
 * The chains are built with m3g_group_add_child from the top down (each new
 * Group is added to the deepest one), as the slow case of the tracker item.
 */
#include "m3g_render_test_util.h"

#include <pthread.h>

#include <cmath>
#include <functional>

using namespace m3gtest;

/* The internal check m3g_group_add_child makes (scene_internal.h): the
 * parent steps it walks are what makes top-down chain building quadratic. */
extern "C" int m3g_group_ancestor_check(const m3g_group *g, const m3g_node *child, int *steps);

namespace {

#if defined(__SANITIZE_ADDRESS__)
#define M3G_DEEP_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define M3G_DEEP_SANITIZED 1
#endif
#endif

/* A million levels; under AddressSanitizer every block is several times
 * dearer, so a sanitizer build uses 200,000 (still 200 times what a 1 MB
 * stack holds for a recursive walk). */
#ifdef M3G_DEEP_SANITIZED
const int kDepth = 200000;
#else
const int kDepth = 1000000;
#endif

const size_t kSmallStack = 1024 * 1024;

/* Runs fn on a new thread with a 1 MB stack and waits for it. */
void on_small_stack(const std::function<void()> &fn) {
    pthread_attr_t attr;
    pthread_t th;
    ASSERT_EQ(pthread_attr_init(&attr), 0);
    ASSERT_EQ(pthread_attr_setstacksize(&attr, kSmallStack), 0);
    auto body = [](void *p) -> void * {
        (*static_cast<const std::function<void()> *>(p))();
        return nullptr;
    };
    ASSERT_EQ(pthread_create(&th, &attr, body, const_cast<std::function<void()> *>(&fn)), 0);
    pthread_attr_destroy(&attr);
    ASSERT_EQ(pthread_join(th, nullptr), 0);
}

m3g_node *nd(m3g_object *o) { return m3g_as_node(o); }
m3g_group *grp(m3g_object *o) { return m3g_as_group(o); }

/* The single child of a chain link, or NULL. */
m3g_node *only_child(m3g_group *g) {
    m3g_node *c = nullptr;
    if (m3g_group_get_child_count(g) != 1) return nullptr;
    EXPECT_EQ(m3g_group_get_child(g, 0, &c), M3G_OK);
    return c;
}

/* Appends `levels` new Groups below `top`, each the only child of the one
 * before; returns the deepest (borrowed). The user ID of each is its level
 * (top's child is 1). */
m3g_group *build_chain(m3g_group *top, int levels) {
    m3g_group *last = top;
    for (int i = 1; i <= levels; i++) {
        m3g_group *g = nullptr;
        if (m3g_group_create(&g) != M3G_OK) {
            ADD_FAILURE() << "no memory at level " << i;
            return last;
        }
        m3g_object_set_user_id(M3G_OBJECT(g), i);
        m3g_status st = m3g_group_add_child(last, M3G_NODE(g));
        m3g_object_unref(M3G_OBJECT(g)); /* the parent holds it */
        if (st != M3G_OK) {
            ADD_FAILURE() << "addChild failed at level " << i;
            return last;
        }
        last = g;
    }
    return last;
}

/* Levels below top down to the deepest Group, following only children. */
int chain_depth(m3g_group *top, m3g_group **deepest = nullptr) {
    int depth = 0;
    m3g_group *g = top;
    for (;;) {
        m3g_node *c = only_child(g);
        if (!c || !grp(M3G_OBJECT(c))) break;
        g = grp(M3G_OBJECT(c));
        depth++;
    }
    if (deepest) *deepest = g;
    return depth;
}

/* A SkinnedMesh over one triangle whose skeleton is a chain of `levels`
 * with the deepest node, *bone, the bone of vertices 0..2; *skeleton is
 * borrowed (sm holds it). */
void deep_skinned_mesh(int levels, Ref<m3g_skinned_mesh> &sm, m3g_group **skeleton,
                       m3g_group **bone) {
    Ref<m3g_vertex_buffer> vb = vb_with_positions(shorts(3, {0, 0, 0, 1, 0, 0, 0, 1, 0}));
    Ref<m3g_triangle_strip_array> t = make_tsa(0, {3});
    Ref<m3g_group> sk;
    ASSERT_EQ(m3g_group_create(sk.out()), M3G_OK);
    *bone = build_chain(sk, levels);
    m3g_index_buffer *ib = ibuf(t);
    m3g_appearance *ap = nullptr;
    ASSERT_EQ(m3g_skinned_mesh_create(vb, &ib, 1, &ap, 1, sk, sm.out()), M3G_OK);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(sm, M3G_NODE(*bone), 1, 0, 3), M3G_OK);
    *skeleton = sk.get();
}

class DeepGraphTest : public M3GTest {};

/* ---- destruction ------------------------------------------------------------ */

TEST_F(DeepGraphTest, DroppingTheTopOfADeepChainFreesEveryLevel) {
    Ref<m3g_group> top;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    m3g_group *deepest = build_chain(top, kDepth);
    ASSERT_EQ(m3g_object_get_user_id(M3G_OBJECT(deepest)), kDepth);
    ASSERT_GT(live_blocks(), kDepth); /* at least one block per level */
    on_small_stack([&] { top.reset(); });
    EXPECT_EQ(live_blocks(), 0); /* and the fixture checks sizes */
}

TEST_F(DeepGraphTest, AHeldNodeInsideADyingChainKeepsItsSubtree) {
    Ref<m3g_group> top;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    m3g_group *middle = build_chain(top, kDepth / 2);
    m3g_object_ref(M3G_OBJECT(middle));
    Ref<m3g_group> held(middle);
    build_chain(middle, kDepth / 2);
    on_small_stack([&] { top.reset(); });
    /* The levels above `middle` are gone, middle is a root with its chain. */
    EXPECT_EQ(m3g_node_get_parent(M3G_NODE(held.get())), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(held.get())), 1);
    m3g_group *deepest = nullptr;
    EXPECT_EQ(chain_depth(held, &deepest), kDepth / 2);
    EXPECT_EQ(m3g_object_get_user_id(M3G_OBJECT(deepest)), kDepth / 2);
    on_small_stack([&] { held.reset(); });
}

TEST_F(DeepGraphTest, ADeepSkeletonDiesWithItsSkinnedMesh) {
    Ref<m3g_skinned_mesh> sm;
    m3g_group *skeleton = nullptr, *bone = nullptr;
    ASSERT_NO_FATAL_FAILURE(deep_skinned_mesh(kDepth, sm, &skeleton, &bone));
    on_small_stack([&] { sm.reset(); });
    EXPECT_EQ(live_blocks(), 0);
}

/* ---- animate ------------------------------------------------------------------ */

TEST_F(DeepGraphTest, AnimateReachesTheDeepestNodeOfAWorld) {
    Ref<m3g_world> w;
    ASSERT_EQ(m3g_world_create(w.out()), M3G_OK);
    m3g_group *deepest = build_chain(M3G_GROUP(w.get()), kDepth);
    Ref<m3g_animation_controller> c = make_controller();
    hold(M3G_OBJECT(deepest), M3G_TRANSLATION, {1.0f, 2.0f, 3.0f}, c);
    m3g_status st = M3G_NULL_POINTER;
    int32_t validity = 0;
    on_small_stack([&] { st = m3g_object_animate(M3G_OBJECT(w.get()), 10, &validity); });
    ASSERT_EQ(st, M3G_OK);
    float tr[3] = {0, 0, 0};
    ASSERT_EQ(m3g_transformable_get_translation(M3G_TRANSFORMABLE(deepest), tr, 3), M3G_OK);
    EXPECT_EQ(tr[0], 1.0f);
    EXPECT_EQ(tr[1], 2.0f);
    EXPECT_EQ(tr[2], 3.0f);
    /* One STEP key, a controller active forever: nothing ever changes. */
    EXPECT_EQ(validity, M3G_VALIDITY_INFINITE);
    on_small_stack([&] { w.reset(); });
}

TEST_F(DeepGraphTest, AnimateReportsNoMemoryWhenItsWalkCannotGrow) {
    Ref<m3g_group> top;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    m3g_group *deepest = build_chain(top, 100); /* deeper than any inline walk buffer */
    Ref<m3g_animation_controller> c = make_controller();
    hold(M3G_OBJECT(deepest), M3G_TRANSLATION, {4.0f, 0.0f, 0.0f}, c);
    /* The first call gathers the plan (the walk): it needs memory. */
    fail_allocation_after(0);
    EXPECT_EQ(m3g_object_animate(M3G_OBJECT(top.get()), 0, nullptr), M3G_NO_MEMORY);
    EXPECT_EQ(failed_allocations() > 0, true);
    float tr[3] = {9, 9, 9};
    ASSERT_EQ(m3g_transformable_get_translation(M3G_TRANSFORMABLE(deepest), tr, 3), M3G_OK);
    EXPECT_EQ(tr[0], 0.0f); /* not reached */
    /* and nothing was left half done: the next call works */
    EXPECT_EQ(m3g_object_animate(M3G_OBJECT(top.get()), 0, nullptr), M3G_OK);
    ASSERT_EQ(m3g_transformable_get_translation(M3G_TRANSFORMABLE(deepest), tr, 3), M3G_OK);
    EXPECT_EQ(tr[0], 4.0f);
}

TEST_F(DeepGraphTest, AnimateOnAnUnchangedDeepGraphAllocatesNothing) {
    Ref<m3g_group> top;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    m3g_group *deepest = build_chain(top, 100);
    Ref<m3g_animation_controller> c = make_controller();
    hold(M3G_OBJECT(deepest), M3G_TRANSLATION, {4.0f, 0.0f, 0.0f}, c);
    ASSERT_EQ(m3g_object_animate(M3G_OBJECT(top.get()), 0, nullptr), M3G_OK); /* plan gathered */
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(deepest), 0, 0, 0);
    long before = failed_allocations();
    fail_allocation_after(0); /* any allocation now fails */
    EXPECT_EQ(m3g_object_animate(M3G_OBJECT(top.get()), 0, nullptr), M3G_OK);
    EXPECT_EQ(failed_allocations(), before); /* none was attempted */
    stop_failing_allocations();
    float tr[3] = {9, 9, 9};
    ASSERT_EQ(m3g_transformable_get_translation(M3G_TRANSFORMABLE(deepest), tr, 3), M3G_OK);
    EXPECT_EQ(tr[0], 4.0f);
    /* A change below the root is seen: a new leaf under the deepest joint is animated. */
    Ref<m3g_group> leaf;
    ASSERT_EQ(m3g_group_create(leaf.out()), M3G_OK);
    hold(M3G_OBJECT(leaf.get()), M3G_TRANSLATION, {5.0f, 0.0f, 0.0f}, c);
    ASSERT_EQ(m3g_group_add_child(deepest, M3G_NODE(leaf.get())), M3G_OK);
    EXPECT_EQ(m3g_object_animate(M3G_OBJECT(top.get()), 0, nullptr), M3G_OK);
    ASSERT_EQ(m3g_transformable_get_translation(M3G_TRANSFORMABLE(leaf.get()), tr, 3), M3G_OK);
    EXPECT_EQ(tr[0], 5.0f);
}

TEST_F(DeepGraphTest, AnimateSeesEveryChangeBetweenTwoCalls) {
    Ref<m3g_group> top;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    m3g_group *middle = build_chain(top, 30);
    m3g_group *deepest = build_chain(middle, 30);
    Ref<m3g_animation_controller> c = make_controller();
    hold(M3G_OBJECT(deepest), M3G_TRANSLATION, {4.0f, 0.0f, 0.0f}, c);
    hold(M3G_OBJECT(middle), M3G_TRANSLATION, {2.0f, 0.0f, 0.0f}, c);
    ASSERT_EQ(m3g_object_animate(M3G_OBJECT(top.get()), 0, nullptr), M3G_OK);
    float tr[3] = {9, 9, 9};
    ASSERT_EQ(m3g_transformable_get_translation(M3G_TRANSFORMABLE(middle), tr, 3), M3G_OK);
    EXPECT_EQ(tr[0], 2.0f);

    /* A track removed: the property keeps the value it has. */
    m3g_animation_track *t = nullptr;
    ASSERT_EQ(m3g_object_get_animation_track(M3G_OBJECT(middle), 0, &t), M3G_OK);
    m3g_object_remove_animation_track(M3G_OBJECT(middle), t);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(middle), 7, 0, 0);
    ASSERT_EQ(m3g_object_animate(M3G_OBJECT(top.get()), 0, nullptr), M3G_OK);
    ASSERT_EQ(m3g_transformable_get_translation(M3G_TRANSFORMABLE(middle), tr, 3), M3G_OK);
    EXPECT_EQ(tr[0], 7.0f);

    /* The lower half cut off and destroyed (the plan listed it): the next
     * call must not visit it (ASan checks the freed nodes are not read). */
    m3g_node *below = nullptr;
    ASSERT_EQ(m3g_group_get_child(middle, 0, &below), M3G_OK);
    ASSERT_EQ(m3g_group_remove_child(middle, below), M3G_OK);
    EXPECT_EQ(m3g_object_animate(M3G_OBJECT(top.get()), 0, nullptr), M3G_OK);
}

/* ---- find ------------------------------------------------------------------------ */

TEST_F(DeepGraphTest, FindReturnsTheDeepestUserId) {
    Ref<m3g_world> w;
    ASSERT_EQ(m3g_world_create(w.out()), M3G_OK);
    m3g_group *deepest = build_chain(M3G_GROUP(w.get()), kDepth);
    m3g_object *found = nullptr, *missing = M3G_OBJECT(w.get());
    on_small_stack([&] {
        found = find_object(M3G_OBJECT(w.get()), kDepth);
        missing = find_object(M3G_OBJECT(w.get()), -5);
    });
    EXPECT_EQ(found, M3G_OBJECT(deepest));
    EXPECT_EQ(missing, nullptr);
    on_small_stack([&] { w.reset(); });
}

TEST_F(DeepGraphTest, FindKeepsDepthFirstReferenceOrderAcrossBranches) {
    /* top -> a (id 7) -> a1 (id 9); top -> b (id 9): depth first finds a1,
     * the first 9 in getReferences order, not b, which is nearer. */
    Ref<m3g_group> top, a, a1, b;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    ASSERT_EQ(m3g_group_create(a.out()), M3G_OK);
    ASSERT_EQ(m3g_group_create(a1.out()), M3G_OK);
    ASSERT_EQ(m3g_group_create(b.out()), M3G_OK);
    m3g_object_set_user_id(M3G_OBJECT(a.get()), 7);
    m3g_object_set_user_id(M3G_OBJECT(a1.get()), 9);
    m3g_object_set_user_id(M3G_OBJECT(b.get()), 9);
    ASSERT_EQ(m3g_group_add_child(a, M3G_NODE(a1.get())), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(top, M3G_NODE(a.get())), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(top, M3G_NODE(b.get())), M3G_OK);
    EXPECT_EQ(find_object(M3G_OBJECT(top.get()), 9), M3G_OBJECT(a1.get()));
}

TEST_F(DeepGraphTest, FindOutOfMemoryIsNoMemoryNotNotFound) {
    /* A chain keeps one entry on find's stack; 200 children of one Group
     * need 200 at once, more than the inline buffer. */
    Ref<m3g_group> top;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    for (int i = 1; i <= 200; i++) {
        Ref<m3g_group> c;
        ASSERT_EQ(m3g_group_create(c.out()), M3G_OK);
        m3g_object_set_user_id(M3G_OBJECT(c.get()), i);
        ASSERT_EQ(m3g_group_add_child(top, M3G_NODE(c.get())), M3G_OK);
    }
    fail_allocation_after(0);
    m3g_object *found = M3G_OBJECT(top.get());
    long failed_before = failed_allocations();
    EXPECT_EQ(m3g_object_find(M3G_OBJECT(top.get()), 200, &found), M3G_NO_MEMORY);
    EXPECT_EQ(found, nullptr);
    EXPECT_GT(failed_allocations(), failed_before);
    m3g_node *last = nullptr;
    ASSERT_EQ(m3g_group_get_child(top, 199, &last), M3G_OK);
    EXPECT_EQ(find_object(M3G_OBJECT(top.get()), 200), M3G_OBJECT(last));
}

/* ---- duplicate --------------------------------------------------------------------- */

TEST_F(DeepGraphTest, DuplicateCopiesEveryLevelAndRemapsADeepAlignment) {
    Ref<m3g_group> top;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    m3g_object_set_user_id(M3G_OBJECT(top.get()), -1);
    m3g_group *deepest = build_chain(top, kDepth);
    /* The deepest node aligned to the top (its ancestor): the copy's deepest
     * must point at the copy's top, kDepth levels up (far past any fixed
     * path buffer). */
    ASSERT_EQ(m3g_node_set_alignment(M3G_NODE(deepest), M3G_NODE(top.get()), M3G_ORIGIN, nullptr,
                                     M3G_NONE),
              M3G_OK);
    m3g_object *copy = nullptr;
    m3g_status st = M3G_NULL_POINTER;
    on_small_stack([&] { st = m3g_object_duplicate(M3G_OBJECT(top.get()), &copy); });
    ASSERT_EQ(st, M3G_OK);
    Ref<m3g_object> held(copy);
    m3g_group *copy_deepest = nullptr;
    EXPECT_EQ(chain_depth(grp(copy), &copy_deepest), kDepth);
    EXPECT_NE(copy_deepest, deepest);
    EXPECT_EQ(m3g_object_get_user_id(M3G_OBJECT(copy_deepest)), kDepth);
    EXPECT_EQ(m3g_object_get_user_id(copy), -1);
    EXPECT_EQ(m3g_node_get_parent(nd(copy)), nullptr);
    m3g_node *ref = nullptr;
    ASSERT_EQ(m3g_node_get_alignment_reference(M3G_NODE(copy_deepest), M3G_Z_AXIS, &ref), M3G_OK);
    EXPECT_EQ(ref, nd(copy));
    /* the original is untouched */
    ASSERT_EQ(m3g_node_get_alignment_reference(M3G_NODE(deepest), M3G_Z_AXIS, &ref), M3G_OK);
    EXPECT_EQ(ref, M3G_NODE(top.get()));
    EXPECT_EQ(m3g_group_get_child_count(top), 1);
    on_small_stack([&] {
        held.reset();
        top.reset();
    });
}

TEST_F(DeepGraphTest, DuplicateOfADeepSkeletonMapsTheBoneToTheCopy) {
    Ref<m3g_skinned_mesh> sm;
    m3g_group *skeleton = nullptr, *bone = nullptr;
    ASSERT_NO_FATAL_FAILURE(deep_skinned_mesh(kDepth, sm, &skeleton, &bone));
    m3g_object *copy = nullptr;
    m3g_status st = M3G_NULL_POINTER;
    on_small_stack([&] { st = m3g_object_duplicate(M3G_OBJECT(sm.get()), &copy); });
    ASSERT_EQ(st, M3G_OK);
    Ref<m3g_object> held(copy);
    m3g_skinned_mesh *csm = m3g_as_skinned_mesh(copy);
    ASSERT_NE(csm, nullptr);
    m3g_group *csk = m3g_skinned_mesh_get_skeleton(csm);
    ASSERT_NE(csk, skeleton);
    EXPECT_EQ(m3g_node_get_parent(M3G_NODE(csk)), nd(copy));
    m3g_group *cbone = nullptr;
    EXPECT_EQ(chain_depth(csk, &cbone), kDepth);
    /* the copy's bone is the copy's deepest node: its vertices are 0..2 */
    int32_t idx[3] = {-1, -1, -1};
    float wt[3] = {0, 0, 0};
    int n = -1;
    ASSERT_EQ(m3g_skinned_mesh_get_bone_vertices(csm, M3G_NODE(cbone), idx, 3, wt, 3, &n),
              M3G_OK);
    EXPECT_EQ(n, 3);
    EXPECT_EQ(idx[0], 0);
    EXPECT_EQ(idx[2], 2);
    EXPECT_EQ(m3g_skinned_mesh_get_bone_vertices(csm, M3G_NODE(bone), nullptr, 0, nullptr, 0, &n),
              M3G_INVALID_VALUE); /* the original bone is not in the copy's skeleton */
    on_small_stack([&] {
        held.reset();
        sm.reset();
    });
}

TEST_F(DeepGraphTest, DuplicateOutOfMemoryAtEveryStepLeaksNothing) {
    Ref<m3g_group> top;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    m3g_group *deepest = build_chain(top, 40);
    ASSERT_EQ(m3g_node_set_alignment(M3G_NODE(deepest), M3G_NODE(top.get()), M3G_ORIGIN, nullptr,
                                     M3G_NONE),
              M3G_OK);
    long before = live_blocks();
    int failures = 0;
    for (long n = 0;; n++) {
        m3g_object *copy = nullptr;
        fail_allocation_after(n);
        long failed = failed_allocations();
        m3g_status st = m3g_object_duplicate(M3G_OBJECT(top.get()), &copy);
        stop_failing_allocations();
        if (failed_allocations() == failed) {
            ASSERT_EQ(st, M3G_OK);
            EXPECT_EQ(chain_depth(grp(copy)), 40);
            m3g_object_unref(copy);
            break;
        }
        ASSERT_EQ(st, M3G_NO_MEMORY) << "allocation " << n;
        EXPECT_EQ(copy, nullptr);
        EXPECT_EQ(live_blocks(), before) << "allocation " << n;
        failures++;
    }
    EXPECT_GT(failures, 40); /* one block per level at least */
    EXPECT_EQ(chain_depth(top), 40);
}

/* ---- align ---------------------------------------------------------------------- */

TEST_F(DeepGraphTest, AlignTurnsTheDeepestNodeTowardsTheTop) {
    /* top at the origin; level 1 moved by (0, 5, 0), the rest identity; the
     * deepest node at (3, 0, 0) in its parent's space, Z aligned to the top's
     * origin. Every level below 1 is identity, so the top's origin is at
     * (0, -5, 0) in the deepest node's parent space, and the Z axis must
     * point along (0, -5, 0) - (3, 0, 0) = (-3, -5, 0) / sqrt(34). */
    Ref<m3g_group> top;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    m3g_group *deepest = build_chain(top, kDepth);
    m3g_node *level1 = only_child(top);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(level1), 0, 5, 0);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(deepest), 3, 0, 0);
    ASSERT_EQ(m3g_node_set_alignment(M3G_NODE(deepest), M3G_NODE(top.get()), M3G_ORIGIN, nullptr,
                                     M3G_NONE),
              M3G_OK);
    m3g_status st = M3G_NULL_POINTER;
    on_small_stack([&] { st = m3g_node_align(M3G_NODE(top.get()), nullptr); });
    ASSERT_EQ(st, M3G_OK);
    m3g_transform c;
    ASSERT_EQ(m3g_transformable_get_composite_transform(M3G_TRANSFORMABLE(deepest), &c), M3G_OK);
    float out[4] = {0, 0, 1, 0}; /* the Z axis, a direction */
    ASSERT_EQ(m3g_transform_transform(&c, out, 4), M3G_OK);
    const float s = std::sqrt(34.0f);
    EXPECT_NEAR(out[0], -3.0f / s, 1e-5f);
    EXPECT_NEAR(out[1], -5.0f / s, 1e-5f);
    EXPECT_NEAR(out[2], 0.0f, 1e-5f);
    on_small_stack([&] { top.reset(); });
}

TEST_F(DeepGraphTest, AlignOutOfMemoryIsReported) {
    Ref<m3g_group> top;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    build_chain(top, 100);
    fail_allocation_after(0);
    EXPECT_EQ(m3g_node_align(M3G_NODE(top.get()), nullptr), M3G_NO_MEMORY);
    EXPECT_GT(failed_allocations(), 0);
    EXPECT_EQ(m3g_node_align(M3G_NODE(top.get()), nullptr), M3G_OK);
}

/* ---- write + load ------------------------------------------------------------------- */

TEST_F(DeepGraphTest, ADeepChainIsWrittenAndLoadedBack) {
    Ref<m3g_world> w;
    ASSERT_EQ(m3g_world_create(w.out()), M3G_OK);
    build_chain(M3G_GROUP(w.get()), kDepth);
    uint8_t *data = nullptr;
    size_t size = 0;
    m3g_status wst = M3G_NULL_POINTER, lst = M3G_NULL_POINTER;
    m3g_object **roots = nullptr;
    int nroots = 0;
    char err[256] = "";
    on_small_stack([&] {
        m3g_object *root = M3G_OBJECT(w.get());
        wst = m3g_writer_write(&root, 1, nullptr, &data, &size, err, sizeof err);
        if (wst != M3G_OK) return;
        m3g_loader_options opts;
        m3g_loader_options_init(&opts);
        opts.allocation_limit = (size_t)1 << 31;
        lst = m3g_loader_load(data, size, &opts, &roots, &nroots, err, sizeof err);
    });
    ASSERT_EQ(wst, M3G_OK) << err;
    m3g_writer_free(data, size);
    ASSERT_EQ(lst, M3G_OK) << err;
    ASSERT_EQ(nroots, 1);
    ASSERT_NE(m3g_as_world(roots[0]), nullptr);
    m3g_group *deepest = nullptr;
    EXPECT_EQ(chain_depth(grp(roots[0]), &deepest), kDepth);
    EXPECT_EQ(m3g_object_get_user_id(M3G_OBJECT(deepest)), kDepth);
    on_small_stack([&] {
        m3g_loader_free_roots(roots, nroots);
        w.reset();
    });
}

/* ---- addChild's ancestor check -------------------------------------------------------- */

TEST_F(DeepGraphTest, BuildingAChainTopDownWalksNoAncestors) {
    /* Each new Group has no children, so it cannot be an ancestor of the
     * deepest node it is added to: no parent step at any depth, so building
     * n levels is linear (the old check walked to the root: n^2 / 2 steps). */
    Ref<m3g_group> top;
    ASSERT_EQ(m3g_group_create(top.out()), M3G_OK);
    m3g_group *last = top;
    long total_steps = 0;
    for (int i = 0; i < 100000; i++) {
        m3g_group *g = nullptr;
        ASSERT_EQ(m3g_group_create(&g), M3G_OK);
        int steps = -1;
        EXPECT_EQ(m3g_group_ancestor_check(last, M3G_NODE(g), &steps), 0);
        total_steps += steps;
        ASSERT_EQ(m3g_group_add_child(last, M3G_NODE(g)), M3G_OK);
        m3g_object_unref(M3G_OBJECT(g));
        last = g;
    }
    EXPECT_EQ(total_steps, 0);
    /* The top, which has the whole chain below it, may not go under its own
     * deepest node: that check walks all the way up (100,000 steps). */
    int steps = -1;
    Ref<m3g_group> root;
    ASSERT_EQ(m3g_group_create(root.out()), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(root, M3G_NODE(top.get())), M3G_OK);
    EXPECT_EQ(m3g_group_ancestor_check(last, M3G_NODE(root.get()), &steps), 1);
    EXPECT_EQ(steps, 100001);
    EXPECT_EQ(m3g_group_add_child(last, M3G_NODE(root.get())), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_node_get_parent(M3G_NODE(root.get())), nullptr);
    /* Bottom-up (a chain under a new parent): the parent is a root, 0 steps. */
    Ref<m3g_group> above;
    ASSERT_EQ(m3g_group_create(above.out()), M3G_OK);
    EXPECT_EQ(m3g_group_ancestor_check(above, M3G_NODE(root.get()), &steps), 0);
    EXPECT_EQ(steps, 0);
    /* A Group with children below an unrelated deep node: walked, not found. */
    Ref<m3g_group> other_top;
    ASSERT_EQ(m3g_group_create(other_top.out()), M3G_OK);
    m3g_group *other_deep = build_chain(other_top, 10);
    EXPECT_EQ(m3g_group_ancestor_check(other_deep, M3G_NODE(root.get()), &steps), 0);
    EXPECT_EQ(steps, 10);
    EXPECT_EQ(m3g_group_add_child(other_deep, M3G_NODE(root.get())), M3G_OK);
    on_small_stack([&] {
        other_top.reset();
        root.reset();
        above.reset();
        top.reset();
    });
}

/* ---- render ------------------------------------------------------------------------------ */

class DeepRenderTest : public M3GTest, public ::testing::WithParamInterface<m3g_backend> {};

/* A 16 x 16 target; a PARALLEL camera of height 2 at z = 5 looking down -Z
 * (world x, y in [-1, 1] over the 16 pixels); a red quad of half size 0.5 at
 * the deepest level (pixels 4..11). Level 1 is moved by (10, 0, 0), far out
 * of view, the deepest node back by (-10, 0, 0): the quad is in view only if
 * the walk composes every level's transform. Level 2 has alpha factor 0.5
 * and the quad's blending is ALPHA: red at half alpha over a black
 * background gives 0x80 red (127.5 rounds either way: +-1), so the inherited
 * alpha reaches the deepest node too. */
TEST_P(DeepRenderTest, RenderWorldDrawsTheDeepestMesh) {
    const int W = 16, H = 16;
    Ref<m3g_world> w;
    ASSERT_EQ(m3g_world_create(w.out()), M3G_OK);
    Ref<m3g_camera> cam;
    ASSERT_EQ(m3g_camera_create(cam.out()), M3G_OK);
    ASSERT_EQ(m3g_camera_set_parallel(cam, 2.0f, 1.0f, 1.0f, 10.0f), M3G_OK);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(cam.get()), 0, 0, 5);
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), M3G_NODE(cam.get())), M3G_OK);
    ASSERT_EQ(m3g_world_set_active_camera(w, cam), M3G_OK);
    Ref<m3g_background> bg;
    ASSERT_EQ(m3g_background_create(bg.out()), M3G_OK);
    m3g_background_set_color(bg, 0xFF000000u);
    ASSERT_EQ(m3g_world_set_background(w, bg), M3G_OK);

    Ref<m3g_group> chain;
    ASSERT_EQ(m3g_group_create(chain.out()), M3G_OK);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(chain.get()), 10, 0, 0);
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), M3G_NODE(chain.get())), M3G_OK);
    m3g_group *deepest = build_chain(chain, kDepth - 1);
    m3g_node *level2 = only_child(chain);
    ASSERT_EQ(m3g_node_set_alpha_factor(level2, 0.5f), M3G_OK);

    Ref<m3g_vertex_buffer> vb = vb_with_positions(
        shorts(3, {-1, -1, 0, 1, -1, 0, -1, 1, 0, 1, 1, 0}), 0.5f);
    m3g_vertex_buffer_set_default_color(vb, 0xFFFF0000u);
    Ref<m3g_triangle_strip_array> strip = make_tsa(0, {4});
    Ref<m3g_compositing_mode> cm;
    ASSERT_EQ(m3g_compositing_mode_create(cm.out()), M3G_OK);
    ASSERT_EQ(m3g_compositing_mode_set_blending(cm, M3G_COMPOSITING_MODE_ALPHA), M3G_OK);
    Ref<m3g_appearance> ap;
    ASSERT_EQ(m3g_appearance_create(ap.out()), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_compositing_mode(ap, cm), M3G_OK);
    Ref<m3g_mesh> quad = make_mesh(vb, ibuf(strip), ap);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(quad.get()), -10, 0, 0);
    ASSERT_EQ(m3g_group_add_child(deepest, M3G_NODE(quad.get())), M3G_OK);

    std::vector<uint32_t> pixels(W * H, 0x11223344u);
    bool skipped = false;
    m3g_status st = M3G_NULL_POINTER, nomem = M3G_OK;
    on_small_stack([&] {
        /* the context lives on the thread that renders */
        m3g_graphics3d *g = nullptr;
        open_backend_or_skip(GetParam(), &g);
        if (!g) {
            skipped = true;
            return;
        }
        if (m3g_graphics3d_bind_pixels(g, pixels.data(), W, H, W, 0, 0, W, H, 1, 0) == M3G_OK) {
            st = m3g_graphics3d_render_world(g, w);
            /* a deep graph's walk needs a stack block: failing it is
             * M3G_NO_MEMORY, not a crash or a partial frame left behind */
            fail_allocation_after(0);
            nomem = m3g_graphics3d_render_world(g, w);
            stop_failing_allocations();
            m3g_graphics3d_release_target(g);
        }
        m3g_graphics3d_destroy(g);
    });
    if (skipped || ::testing::Test::IsSkipped() || ::testing::Test::HasFailure()) {
        on_small_stack([&] { w.reset(); chain.reset(); });
        return;
    }
    ASSERT_EQ(st, M3G_OK);
    EXPECT_EQ(nomem, M3G_NO_MEMORY);
    uint32_t center = pixels[8 * W + 8];
    EXPECT_NEAR((int)((center >> 16) & 0xFF), 0x80, 1) << std::hex << center;
    EXPECT_EQ(center & 0xFFFF, 0u) << std::hex << center;
    EXPECT_EQ(pixels[0] & 0xFFFFFF, 0u) << "outside the quad: background";
    on_small_stack([&] {
        w.reset();
        chain.reset();
    });
}

INSTANTIATE_TEST_SUITE_P(Backends, DeepRenderTest,
                         ::testing::Values(M3G_BACKEND_OSMESA, M3G_BACKEND_EGL),
                         [](const ::testing::TestParamInfo<m3g_backend> &i) {
                             return std::string(backend_name(i.param));
                         });

} // namespace
