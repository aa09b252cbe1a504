/*
 * Object3D (include/m3g/object3d.h; spec semantics §2.3 for the track
 * rules, §9 "Adding tracks"): reference counts, classes, user ID, user object
 * hooks, peer slot, find, getReferences, duplicate of every class, animation
 * track add/remove/order rules.
 */
#include "m3g_test_util.h"

#include <algorithm>
#include <map>

using namespace m3gtest;

namespace {

/* ---- user-object hooks ---------------------------------------------------- */

struct Token {
    int id;
};
Token g_tok_a = {1};
Token g_tok_b = {2};
Token g_twin = {3}; /* what retain() hands out for g_tok_a */
int g_ctx_marker = 0;

struct HookLog {
    std::map<const void *, int> retains;
    std::map<const void *, int> releases;
    int bad_ctx = 0;
    void clear() {
        retains.clear();
        releases.clear();
        bad_ctx = 0;
    }
};
HookLog &hook_log() {
    static HookLog l;
    return l;
}

void *test_retain(void *user, void *ctx) {
    if (ctx != &g_ctx_marker) hook_log().bad_ctx++;
    hook_log().retains[user]++;
    if (user == &g_tok_a) return &g_twin;
    return user;
}
void test_release(void *user, void *ctx) {
    if (ctx != &g_ctx_marker) hook_log().bad_ctx++;
    if (user) hook_log().releases[user]++;
}

class HooksEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        m3g_user_object_hooks h;
        h.retain = test_retain;
        h.release = test_release;
        h.ctx = &g_ctx_marker;
        m3g_set_user_object_hooks(&h);
    }
};
::testing::Environment *const g_hooks_env =
    ::testing::AddGlobalTestEnvironment(new HooksEnvironment);

class Object3DTest : public M3GTest {
protected:
    void SetUp() override {
        M3GTest::SetUp();
        hook_log().clear();
    }
    void TearDown() override {
        EXPECT_EQ(hook_log().bad_ctx, 0) << "hooks called with a ctx other than the installed one";
        M3GTest::TearDown();
    }
};

int releases_of(const void *p) {
    auto it = hook_log().releases.find(p);
    return it == hook_log().releases.end() ? 0 : it->second;
}
int retains_of(const void *p) {
    auto it = hook_log().retains.find(p);
    return it == hook_log().retains.end() ? 0 : it->second;
}

m3g_node *nd(m3g_group *g) { return m3g_as_node(M3G_OBJECT(g)); }
m3g_transformable *tf(m3g_group *g) { return m3g_as_transformable(M3G_OBJECT(g)); }

/* A sequence with a component count that the property accepts. */
int comps_for(int property) {
    switch (property) {
    case M3G_AMBIENT_COLOR:
    case M3G_COLOR:
    case M3G_DIFFUSE_COLOR:
    case M3G_EMISSIVE_COLOR:
    case M3G_SPECULAR_COLOR:
    case M3G_TRANSLATION:
    case M3G_SCALE:
        return 3;
    case M3G_CROP:
        return 2;
    case M3G_ORIENTATION:
        return 4;
    default:
        return 1;
    }
}

Ref<m3g_animation_track> track_for(int property) {
    Ref<m3g_keyframe_sequence> s = make_seq(1, comps_for(property), M3G_LINEAR);
    return make_track(s, property);
}

int track_property(m3g_object *o, int index) {
    m3g_animation_track *t = nullptr;
    EXPECT_EQ(m3g_object_get_animation_track(o, index, &t), M3G_OK);
    return t ? m3g_animation_track_get_target_property(t) : -1;
}

/* ---- reference counts, classes -------------------------------------------- */

TEST_F(Object3DTest, CreateGivesOneReference) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_world> w = make_world();
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 3, M3G_LINEAR);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t = make_track(ks, M3G_TRANSLATION);
    EXPECT_EQ(m3g_object_get_ref_count(g.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(w.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(c.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(t.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(ks.obj()), 2); // ours + the track's
}

TEST_F(Object3DTest, RefUnref) {
    m3g_group *g = nullptr;
    ASSERT_EQ(m3g_group_create(&g), M3G_OK);
    EXPECT_EQ(m3g_object_ref(M3G_OBJECT(g)), M3G_OBJECT(g));
    EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(g)), 2);
    m3g_object_unref(M3G_OBJECT(g));
    EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(g)), 1);
    EXPECT_GT(live_blocks(), 0);
    m3g_object_unref(M3G_OBJECT(g));
    EXPECT_EQ(live_blocks(), 0); // destroyed at zero
    EXPECT_EQ(m3g_object_ref(nullptr), nullptr);
    m3g_object_unref(nullptr); // allowed
}

TEST_F(Object3DTest, ClassesAndInstanceOf) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_world> w = make_world();
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 1, M3G_STEP);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t = make_track(ks, M3G_ALPHA);

    EXPECT_EQ(m3g_object_get_class(g.obj()), M3G_CLASS_GROUP);
    EXPECT_EQ(m3g_object_get_class(w.obj()), M3G_CLASS_WORLD);
    EXPECT_EQ(m3g_object_get_class(ks.obj()), M3G_CLASS_KEYFRAME_SEQUENCE);
    EXPECT_EQ(m3g_object_get_class(c.obj()), M3G_CLASS_ANIMATION_CONTROLLER);
    EXPECT_EQ(m3g_object_get_class(t.obj()), M3G_CLASS_ANIMATION_TRACK);

    for (m3g_class_id cls : {M3G_CLASS_GROUP, M3G_CLASS_NODE, M3G_CLASS_TRANSFORMABLE,
                             M3G_CLASS_OBJECT3D})
        EXPECT_TRUE(m3g_object_is_instance(g.obj(), cls)) << cls;
    EXPECT_FALSE(m3g_object_is_instance(g.obj(), M3G_CLASS_WORLD));
    EXPECT_FALSE(m3g_object_is_instance(g.obj(), M3G_CLASS_KEYFRAME_SEQUENCE));
    for (m3g_class_id cls : {M3G_CLASS_WORLD, M3G_CLASS_GROUP, M3G_CLASS_NODE,
                             M3G_CLASS_TRANSFORMABLE, M3G_CLASS_OBJECT3D})
        EXPECT_TRUE(m3g_object_is_instance(w.obj(), cls)) << cls;
    EXPECT_TRUE(m3g_object_is_instance(ks.obj(), M3G_CLASS_KEYFRAME_SEQUENCE));
    EXPECT_TRUE(m3g_object_is_instance(ks.obj(), M3G_CLASS_OBJECT3D));
    EXPECT_FALSE(m3g_object_is_instance(ks.obj(), M3G_CLASS_NODE));
    EXPECT_FALSE(m3g_object_is_instance(ks.obj(), M3G_CLASS_TRANSFORMABLE));
    EXPECT_TRUE(m3g_object_is_instance(c.obj(), M3G_CLASS_ANIMATION_CONTROLLER));
    EXPECT_FALSE(m3g_object_is_instance(c.obj(), M3G_CLASS_ANIMATION_TRACK));
    EXPECT_TRUE(m3g_object_is_instance(t.obj(), M3G_CLASS_ANIMATION_TRACK));
    EXPECT_TRUE(m3g_object_is_instance(t.obj(), M3G_CLASS_OBJECT3D));

    EXPECT_EQ((void *)m3g_as_keyframe_sequence(ks.obj()), (void *)ks.get());
    EXPECT_EQ(m3g_as_keyframe_sequence(g.obj()), nullptr);
    EXPECT_EQ((void *)m3g_as_animation_controller(c.obj()), (void *)c.get());
    EXPECT_EQ(m3g_as_animation_controller(t.obj()), nullptr);
    EXPECT_EQ((void *)m3g_as_animation_track(t.obj()), (void *)t.get());
    EXPECT_EQ(m3g_as_animation_track(c.obj()), nullptr);
}

/* ---- user ID, user object, peer ------------------------------------------- */

TEST_F(Object3DTest, UserId) {
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_object_get_user_id(g.obj()), 0); // JSR 184 default
    m3g_object_set_user_id(g.obj(), 1234);
    EXPECT_EQ(m3g_object_get_user_id(g.obj()), 1234);
    m3g_object_set_user_id(g.obj(), -5);
    EXPECT_EQ(m3g_object_get_user_id(g.obj()), -5);
    m3g_object_set_user_id(g.obj(), INT32_MIN);
    EXPECT_EQ(m3g_object_get_user_id(g.obj()), INT32_MIN);
}

TEST_F(Object3DTest, UserObjectReplaceAndDestroyCallRelease) {
    m3g_group *g = nullptr;
    ASSERT_EQ(m3g_group_create(&g), M3G_OK);
    EXPECT_EQ(m3g_object_get_user_object(M3G_OBJECT(g)), nullptr);
    m3g_object_set_user_object(M3G_OBJECT(g), &g_tok_a);
    EXPECT_EQ(m3g_object_get_user_object(M3G_OBJECT(g)), &g_tok_a);
    EXPECT_EQ(releases_of(&g_tok_a), 0);
    m3g_object_set_user_object(M3G_OBJECT(g), &g_tok_b); // replaced: A released
    EXPECT_EQ(m3g_object_get_user_object(M3G_OBJECT(g)), &g_tok_b);
    EXPECT_EQ(releases_of(&g_tok_a), 1);
    EXPECT_EQ(releases_of(&g_tok_b), 0);
    m3g_object_unref(M3G_OBJECT(g)); // destroyed: B released
    EXPECT_EQ(releases_of(&g_tok_a), 1);
    EXPECT_EQ(releases_of(&g_tok_b), 1);
    EXPECT_EQ(retains_of(&g_tok_a) + retains_of(&g_tok_b), 0); // set does not retain
}

TEST_F(Object3DTest, UserObjectSetNullReleasesOld) {
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 1, M3G_LINEAR);
    m3g_object_set_user_object(ks.obj(), &g_tok_b);
    m3g_object_set_user_object(ks.obj(), nullptr);
    EXPECT_EQ(m3g_object_get_user_object(ks.obj()), nullptr);
    EXPECT_EQ(releases_of(&g_tok_b), 1);
    ks.reset();
    EXPECT_EQ(releases_of(&g_tok_b), 1); // not released twice
}

TEST_F(Object3DTest, DuplicateRetainsUserObject) {
    Ref<m3g_group> g = make_group();
    m3g_object_set_user_object(g.obj(), &g_tok_a);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(g.obj(), d.out()), M3G_OK);
    EXPECT_EQ(retains_of(&g_tok_a), 1);
    // the duplicate holds what retain() returned; the original keeps its own
    EXPECT_EQ(m3g_object_get_user_object(d.get()), &g_twin);
    EXPECT_EQ(m3g_object_get_user_object(g.obj()), &g_tok_a);
    d.reset();
    EXPECT_EQ(releases_of(&g_twin), 1);
    EXPECT_EQ(releases_of(&g_tok_a), 0);
    g.reset();
    EXPECT_EQ(releases_of(&g_tok_a), 1);
}

TEST_F(Object3DTest, PeerSlotNotCopied) {
    Ref<m3g_animation_controller> c = make_controller();
    int peer = 0;
    EXPECT_EQ(m3g_object_get_peer(c.obj()), nullptr);
    m3g_object_set_peer(c.obj(), &peer);
    EXPECT_EQ(m3g_object_get_peer(c.obj()), &peer);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(c.obj(), d.out()), M3G_OK);
    EXPECT_EQ(m3g_object_get_peer(d.get()), nullptr);
    EXPECT_EQ(m3g_object_get_peer(c.obj()), &peer);
    // the peer is not a user object: no hook calls
    EXPECT_EQ(releases_of(&peer) + retains_of(&peer), 0);
}

/* ---- find ------------------------------------------------------------------ */

TEST_F(Object3DTest, FindSelfChildrenAndTrackReferences) {
    Ref<m3g_group> root = make_group();
    Ref<m3g_group> child = make_group();
    Ref<m3g_group> grand = make_group();
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 3, M3G_LINEAR);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t = make_track(ks, M3G_TRANSLATION, c);
    ASSERT_EQ(m3g_group_add_child(root, nd(child)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(child, nd(grand)), M3G_OK);
    ASSERT_EQ(m3g_object_add_animation_track(root.obj(), t), M3G_OK);
    m3g_object_set_user_id(root.obj(), 1);
    m3g_object_set_user_id(child.obj(), 2);
    m3g_object_set_user_id(grand.obj(), 3);
    m3g_object_set_user_id(t.obj(), 4);
    m3g_object_set_user_id(ks.obj(), 5);
    m3g_object_set_user_id(c.obj(), 6);

    EXPECT_EQ(find_object(root.obj(), 1), root.obj());
    EXPECT_EQ(find_object(root.obj(), 2), child.obj());
    EXPECT_EQ(find_object(root.obj(), 3), grand.obj());
    EXPECT_EQ(find_object(root.obj(), 4), t.obj());
    EXPECT_EQ(find_object(root.obj(), 5), ks.obj());
    EXPECT_EQ(find_object(root.obj(), 6), c.obj());
    EXPECT_EQ(find_object(root.obj(), 7), nullptr);
    // parents are not references
    EXPECT_EQ(find_object(grand.obj(), 1), nullptr);
    EXPECT_EQ(find_object(t.obj(), 6), c.obj());
    // borrowed: no reference added
    EXPECT_EQ(m3g_object_get_ref_count(grand.obj()), 2);
}

TEST_F(Object3DTest, FindIsDepthFirst) {
    // root -> [x -> [x1], y]; x1 and y share the id. Depth first (references in
    // order) reaches x1 before y; breadth first would return y.
    Ref<m3g_group> root = make_group();
    Ref<m3g_group> x = make_group();
    Ref<m3g_group> x1 = make_group();
    Ref<m3g_group> y = make_group();
    ASSERT_EQ(m3g_group_add_child(root, nd(x)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(root, nd(y)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(x, nd(x1)), M3G_OK);
    m3g_object_set_user_id(x1.obj(), 9);
    m3g_object_set_user_id(y.obj(), 9);
    EXPECT_EQ(find_object(root.obj(), 9), x1.obj());
    // the object itself comes first
    m3g_object_set_user_id(root.obj(), 9);
    EXPECT_EQ(find_object(root.obj(), 9), root.obj());
}

TEST_F(Object3DTest, FindTracksBeforeChildren) {
    // References are "animation tracks first": a track and a child with the
    // same id -> the track.
    Ref<m3g_group> root = make_group();
    Ref<m3g_group> child = make_group();
    Ref<m3g_animation_track> t = track_for(M3G_ALPHA);
    ASSERT_EQ(m3g_group_add_child(root, nd(child)), M3G_OK);
    ASSERT_EQ(m3g_object_add_animation_track(root.obj(), t), M3G_OK);
    m3g_object_set_user_id(child.obj(), 42);
    m3g_object_set_user_id(t.obj(), 42);
    EXPECT_EQ(find_object(root.obj(), 42), t.obj());
}

/* ---- getReferences ---------------------------------------------------------- */

TEST_F(Object3DTest, ReferencesOfLeafObjects) {
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    Ref<m3g_animation_controller> c = make_controller();
    int count = -1;
    ASSERT_EQ(m3g_object_get_references(ks.obj(), nullptr, 0, &count), M3G_OK);
    EXPECT_EQ(count, 0);
    count = -1;
    ASSERT_EQ(m3g_object_get_references(c.obj(), nullptr, 0, &count), M3G_OK);
    EXPECT_EQ(count, 0);
    Ref<m3g_group> g = make_group();
    count = -1;
    ASSERT_EQ(m3g_object_get_references(g.obj(), nullptr, 0, &count), M3G_OK);
    EXPECT_EQ(count, 0);
}

TEST_F(Object3DTest, ReferencesOfTrack) {
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t = make_track(ks, M3G_ALPHA);
    int count = -1;
    m3g_object *refs[4] = {nullptr, nullptr, nullptr, nullptr};
    ASSERT_EQ(m3g_object_get_references(t.obj(), refs, 4, &count), M3G_OK);
    ASSERT_EQ(count, 1); // no controller yet
    EXPECT_EQ(refs[0], ks.obj());
    m3g_animation_track_set_controller(t, c);
    ASSERT_EQ(m3g_object_get_references(t.obj(), refs, 4, &count), M3G_OK);
    ASSERT_EQ(count, 2);
    EXPECT_TRUE(std::find(refs, refs + 2, ks.obj()) != refs + 2);
    EXPECT_TRUE(std::find(refs, refs + 2, c.obj()) != refs + 2);
}

TEST_F(Object3DTest, ReferencesOfGroupTracksFirstThenChildren) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_group> a = make_group();
    Ref<m3g_group> b = make_group();
    Ref<m3g_animation_track> t = track_for(M3G_TRANSLATION);
    ASSERT_EQ(m3g_group_add_child(g, nd(a)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(g, nd(b)), M3G_OK);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), t), M3G_OK);

    int count = -1;
    ASSERT_EQ(m3g_object_get_references(g.obj(), nullptr, 0, &count), M3G_OK);
    EXPECT_EQ(count, 3);
    m3g_object *refs[3] = {nullptr, nullptr, nullptr};
    ASSERT_EQ(m3g_object_get_references(g.obj(), refs, 3, &count), M3G_OK); // exact capacity
    ASSERT_EQ(count, 3);
    EXPECT_EQ(refs[0], t.obj());
    EXPECT_EQ(refs[1], a.obj());
    EXPECT_EQ(refs[2], b.obj());
    // borrowed
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 2);
    EXPECT_EQ(m3g_object_get_ref_count(t.obj()), 2);
}

TEST_F(Object3DTest, ReferencesCapacityError) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_group> a = make_group();
    Ref<m3g_group> b = make_group();
    ASSERT_EQ(m3g_group_add_child(g, nd(a)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(g, nd(b)), M3G_OK);
    m3g_object *refs[2] = {nullptr, nullptr};
    int count = -1;
    EXPECT_EQ(m3g_object_get_references(g.obj(), refs, 1, &count), M3G_INVALID_VALUE);
    EXPECT_EQ(refs[1], nullptr); // no write past the capacity
    EXPECT_EQ(m3g_object_get_references(g.obj(), refs, 0, &count), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_object_get_references(g.obj(), refs, 2, &count), M3G_OK);
    EXPECT_EQ(count, 2);
}

TEST_F(Object3DTest, ReferencesOfWorld) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> a = make_group();
    ASSERT_EQ(m3g_group_add_child(m3g_as_group(w.obj()), nd(a)), M3G_OK);
    m3g_object *refs[4] = {nullptr, nullptr, nullptr, nullptr};
    int count = -1;
    ASSERT_EQ(m3g_object_get_references(w.obj(), refs, 4, &count), M3G_OK);
    ASSERT_EQ(count, 1); // no camera, no background
    EXPECT_EQ(refs[0], a.obj());
}

/* ---- duplicate ---------------------------------------------------------- */

TEST_F(Object3DTest, DuplicateGroupRecursively) {
    Ref<m3g_group> parent = make_group();
    Ref<m3g_group> g = make_group();
    Ref<m3g_group> c1 = make_group();
    Ref<m3g_group> c2 = make_group();
    Ref<m3g_group> gc = make_group();
    ASSERT_EQ(m3g_group_add_child(parent, nd(g)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(g, nd(c1)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(g, nd(c2)), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(c1, nd(gc)), M3G_OK);
    m3g_object_set_user_id(g.obj(), 10);
    m3g_object_set_user_id(c1.obj(), 11);
    m3g_object_set_user_id(c2.obj(), 12);
    m3g_object_set_user_id(gc.obj(), 13);
    m3g_transformable_set_translation(tf(c1), 1, 2, 3);

    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(g.obj(), d.out()), M3G_OK);
    ASSERT_NE(d.get(), nullptr);
    EXPECT_NE(d.get(), g.obj());
    EXPECT_EQ(m3g_object_get_ref_count(d.get()), 1);
    EXPECT_EQ(m3g_object_get_class(d.get()), M3G_CLASS_GROUP);
    EXPECT_EQ(m3g_object_get_user_id(d.get()), 10);
    EXPECT_EQ(m3g_node_get_parent(m3g_as_node(d.get())), nullptr); // parent NULL
    m3g_group *dg = m3g_as_group(d.get());
    ASSERT_NE(dg, nullptr);
    ASSERT_EQ(m3g_group_get_child_count(dg), 2);

    m3g_node *d1 = nullptr, *d2 = nullptr, *dgc = nullptr;
    ASSERT_EQ(m3g_group_get_child(dg, 0, &d1), M3G_OK);
    ASSERT_EQ(m3g_group_get_child(dg, 1, &d2), M3G_OK);
    EXPECT_NE((void *)d1, (void *)c1.get()); // children are copies ...
    EXPECT_NE((void *)d2, (void *)c2.get());
    EXPECT_EQ(m3g_object_get_user_id(M3G_OBJECT(d1)), 11); // ... in the same order
    EXPECT_EQ(m3g_object_get_user_id(M3G_OBJECT(d2)), 12);
    EXPECT_EQ((void *)m3g_node_get_parent(d1), (void *)dg);
    EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(d1)), 1); // owned by the copy only
    EXPECT_VEC_NEAR(translation(M3G_OBJECT(d1)), 0.0f, 1, 2, 3);
    ASSERT_EQ(m3g_group_get_child_count(m3g_as_group(M3G_OBJECT(d1))), 1);
    ASSERT_EQ(m3g_group_get_child(m3g_as_group(M3G_OBJECT(d1)), 0, &dgc), M3G_OK);
    EXPECT_NE((void *)dgc, (void *)gc.get());
    EXPECT_EQ(m3g_object_get_user_id(M3G_OBJECT(dgc)), 13);

    // the original is untouched
    EXPECT_EQ(m3g_group_get_child_count(g), 2);
    EXPECT_EQ((void *)m3g_node_get_parent(nd(c1)), (void *)g.get());
    EXPECT_EQ((void *)m3g_node_get_parent(nd(g)), (void *)parent.get());
    EXPECT_EQ(m3g_object_get_ref_count(c1.obj()), 2);
}

TEST_F(Object3DTest, DuplicateCopiesNodeAndTransformableState) {
    Ref<m3g_group> g = make_group();
    ASSERT_EQ(m3g_node_set_alpha_factor(nd(g), 0.25f), M3G_OK);
    m3g_node_set_rendering_enable(nd(g), 0);
    m3g_node_set_picking_enable(nd(g), 0);
    m3g_node_set_scope(nd(g), 0x55);
    m3g_transformable_set_translation(tf(g), 1, 2, 3);
    m3g_transformable_set_scale(tf(g), 4, 5, 6);
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 90, 0, 1, 0), M3G_OK);
    m3g_transform m = from_rows({1, 2, 0, 4, 0, 1, 0, 5, 0, 3, 1, 6, 0, 0, 0, 1});
    ASSERT_EQ(m3g_transformable_set_transform(tf(g), &m), M3G_OK);

    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(g.obj(), d.out()), M3G_OK);
    m3g_node *dn = m3g_as_node(d.get());
    ASSERT_NE(dn, nullptr);
    EXPECT_EQ(m3g_node_get_alpha_factor(dn), m3g_node_get_alpha_factor(nd(g)));
    EXPECT_FALSE(m3g_node_is_rendering_enabled(dn));
    EXPECT_FALSE(m3g_node_is_picking_enabled(dn));
    EXPECT_EQ(m3g_node_get_scope(dn), 0x55);
    EXPECT_VEC_NEAR(translation(d.get()), 0.0f, 1, 2, 3);
    EXPECT_VEC_NEAR(scale_of(d.get()), 0.0f, 4, 5, 6);
    EXPECT_VEC_NEAR(orientation(d.get()), 1e-3f, 90, 0, 1, 0);
    m3g_transform out;
    ASSERT_EQ(m3g_transformable_get_transform(m3g_as_transformable(d.get()), &out), M3G_OK);
    EXPECT_MAT_NEAR(out, 0.0f, 1, 2, 0, 4, 0, 1, 0, 5, 0, 3, 1, 6, 0, 0, 0, 1);
    // independent afterwards
    m3g_transformable_set_translation(m3g_as_transformable(d.get()), 9, 9, 9);
    EXPECT_VEC_NEAR(translation(g.obj()), 0.0f, 1, 2, 3);
}

TEST_F(Object3DTest, DuplicateSharesAnimationTracks) {
    // Duplicate copies references to other objects (here the tracks); only a
    // Group's children are duplicated.
    Ref<m3g_group> g = make_group();
    Ref<m3g_animation_track> t = track_for(M3G_TRANSLATION);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), t), M3G_OK);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(g.obj(), d.out()), M3G_OK);
    ASSERT_EQ(m3g_object_get_animation_track_count(d.get()), 1);
    m3g_animation_track *dt = nullptr;
    ASSERT_EQ(m3g_object_get_animation_track(d.get(), 0, &dt), M3G_OK);
    EXPECT_EQ(dt, t.get());
    EXPECT_EQ(m3g_object_get_ref_count(t.obj()), 3); // ours, g's, the copy's
    d.reset();
    EXPECT_EQ(m3g_object_get_ref_count(t.obj()), 2);
}

TEST_F(Object3DTest, DuplicateWorld) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> a = make_group();
    m3g_object_set_user_id(a.obj(), 77);
    m3g_object_set_user_id(w.obj(), 78);
    ASSERT_EQ(m3g_group_add_child(m3g_as_group(w.obj()), nd(a)), M3G_OK);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(w.obj(), d.out()), M3G_OK);
    EXPECT_EQ(m3g_object_get_class(d.get()), M3G_CLASS_WORLD);
    EXPECT_EQ(m3g_object_get_user_id(d.get()), 78);
    m3g_world *dw = m3g_as_world(d.get());
    ASSERT_NE(dw, nullptr);
    EXPECT_EQ(m3g_world_get_active_camera(dw), nullptr);
    EXPECT_EQ(m3g_world_get_background(dw), nullptr);
    ASSERT_EQ(m3g_group_get_child_count(m3g_as_group(d.get())), 1);
    m3g_node *c = nullptr;
    ASSERT_EQ(m3g_group_get_child(m3g_as_group(d.get()), 0, &c), M3G_OK);
    EXPECT_NE((void *)c, (void *)a.get());
    EXPECT_EQ(m3g_object_get_user_id(M3G_OBJECT(c)), 77);
}

TEST_F(Object3DTest, DuplicateKeyframeSequenceIsDeep) {
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 2, M3G_SPLINE);
    key(ks, 0, 0, {1, 2});
    key(ks, 1, 10, {3, 4});
    key(ks, 2, 20, {5, 6});
    ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 1, 2), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 30), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    m3g_object_set_user_id(ks.obj(), 5);

    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(ks.obj(), d.out()), M3G_OK);
    m3g_keyframe_sequence *dk = m3g_as_keyframe_sequence(d.get());
    ASSERT_NE(dk, nullptr);
    EXPECT_EQ(m3g_object_get_user_id(d.get()), 5);
    EXPECT_EQ(m3g_keyframe_sequence_get_keyframe_count(dk), 3);
    EXPECT_EQ(m3g_keyframe_sequence_get_component_count(dk), 2);
    EXPECT_EQ(m3g_keyframe_sequence_get_interpolation_type(dk), M3G_SPLINE);
    EXPECT_EQ(m3g_keyframe_sequence_get_valid_range_first(dk), 1);
    EXPECT_EQ(m3g_keyframe_sequence_get_valid_range_last(dk), 2);
    EXPECT_EQ(m3g_keyframe_sequence_get_duration(dk), 30);
    EXPECT_EQ(m3g_keyframe_sequence_get_repeat_mode(dk), M3G_LOOP);
    for (int i = 0; i < 3; ++i) {
        float v[2] = {-1, -1};
        int t = -1;
        ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(dk, i, v, 2, &t), M3G_OK);
        EXPECT_EQ(t, 10 * i);
        EXPECT_EQ(v[0], (float)(2 * i + 1));
        EXPECT_EQ(v[1], (float)(2 * i + 2));
    }
    // deep: changing the copy leaves the original alone
    key(dk, 1, 15, {30, 40});
    float v[2];
    int t = -1;
    ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 1, v, 2, &t), M3G_OK);
    EXPECT_EQ(t, 10);
    EXPECT_EQ(v[0], 3.0f);
    EXPECT_EQ(v[1], 4.0f);
}

TEST_F(Object3DTest, DuplicateAnimationController) {
    Ref<m3g_animation_controller> c = make_controller();
    ASSERT_EQ(m3g_animation_controller_set_active_interval(c, 10, 20), M3G_OK);
    ASSERT_EQ(m3g_animation_controller_set_weight(c, 0.75f), M3G_OK);
    m3g_animation_controller_set_position(c, 5.0f, 100);
    m3g_animation_controller_set_speed(c, 2.0f, 100); // s_ref = 5, w_ref = 100
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(c.obj(), d.out()), M3G_OK);
    m3g_animation_controller *dc = m3g_as_animation_controller(d.get());
    ASSERT_NE(dc, nullptr);
    EXPECT_EQ(m3g_animation_controller_get_active_interval_start(dc), 10);
    EXPECT_EQ(m3g_animation_controller_get_active_interval_end(dc), 20);
    EXPECT_EQ(m3g_animation_controller_get_weight(dc), 0.75f);
    EXPECT_EQ(m3g_animation_controller_get_speed(dc), 2.0f);
    EXPECT_EQ(m3g_animation_controller_get_ref_world_time(dc), 100);
    // t(110) = 5 + 2 * 10 = 25
    EXPECT_NEAR(m3g_animation_controller_get_position(dc, 110), 25.0f, kEps);
}

TEST_F(Object3DTest, DuplicateAnimationTrackSharesSequenceAndController) {
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 3, M3G_LINEAR);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t = make_track(ks, M3G_SCALE, c);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(t.obj(), d.out()), M3G_OK);
    m3g_animation_track *dt = m3g_as_animation_track(d.get());
    ASSERT_NE(dt, nullptr);
    EXPECT_NE(dt, t.get());
    EXPECT_EQ(m3g_animation_track_get_keyframe_sequence(dt), ks.get());
    EXPECT_EQ(m3g_animation_track_get_controller(dt), c.get());
    EXPECT_EQ(m3g_animation_track_get_target_property(dt), M3G_SCALE);
    EXPECT_EQ(m3g_object_get_ref_count(ks.obj()), 3); // ours, t's, the copy's
    EXPECT_EQ(m3g_object_get_ref_count(c.obj()), 3);
}

TEST_F(Object3DTest, DuplicateAnimatesIndependently) {
    // g -> c, c has a TRANSLATION track (0@0 -> 0, 10@10 -> (10,0,0)).
    // Animating the copy at 5 moves the copied child to (5,0,0) and leaves the
    // original child alone (the shared track only says what to animate).
    Ref<m3g_group> g = make_group();
    Ref<m3g_group> c = make_group();
    ASSERT_EQ(m3g_group_add_child(g, nd(c)), M3G_OK);
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 3, M3G_LINEAR);
    key(ks, 0, 0, {0, 0, 0});
    key(ks, 1, 10, {10, 0, 0});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    Ref<m3g_animation_controller> ac = make_controller();
    Ref<m3g_animation_track> t = make_track(ks, M3G_TRANSLATION, ac);
    ASSERT_EQ(m3g_object_add_animation_track(c.obj(), t), M3G_OK);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(g.obj(), d.out()), M3G_OK);
    ASSERT_EQ(m3g_object_animate(d.get(), 5, nullptr), M3G_OK);
    m3g_node *dc = nullptr;
    ASSERT_EQ(m3g_group_get_child(m3g_as_group(d.get()), 0, &dc), M3G_OK);
    EXPECT_VEC_NEAR(translation(M3G_OBJECT(dc)), kEps, 5, 0, 0);
    EXPECT_VEC_NEAR(translation(c.obj()), 0.0f, 0, 0, 0);
    EXPECT_EQ(m3g_object_get_animation_track_count(M3G_OBJECT(dc)), 1);
}

/* ---- animation tracks ------------------------------------------------------ */

TEST_F(Object3DTest, AddTrackNull) {
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_object_add_animation_track(g.obj(), nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_object_get_animation_track_count(g.obj()), 0);
}

TEST_F(Object3DTest, GroupAcceptsOnlyNodeAndTransformableProperties) {
    const int accepted[] = {M3G_ALPHA, M3G_ORIENTATION, M3G_PICKABILITY,
                            M3G_SCALE, M3G_TRANSLATION, M3G_VISIBILITY};
    Ref<m3g_group> g = make_group();
    Ref<m3g_world> w = make_world();
    for (int p = M3G_ALPHA; p <= M3G_VISIBILITY; ++p) {
        bool ok = std::find(std::begin(accepted), std::end(accepted), p) != std::end(accepted);
        Ref<m3g_animation_track> t = track_for(p);
        EXPECT_EQ(m3g_object_add_animation_track(g.obj(), t), ok ? M3G_OK : M3G_INVALID_VALUE)
            << "property " << p;
        EXPECT_EQ(m3g_object_add_animation_track(w.obj(), t), ok ? M3G_OK : M3G_INVALID_VALUE)
            << "property " << p << " on a World";
    }
    EXPECT_EQ(m3g_object_get_animation_track_count(g.obj()), 6);
    EXPECT_EQ(m3g_object_get_animation_track_count(w.obj()), 6);
}

TEST_F(Object3DTest, NonAnimatableClassesRefuseEveryTrack) {
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 1, M3G_LINEAR);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> host = track_for(M3G_ALPHA);
    for (int p = M3G_ALPHA; p <= M3G_VISIBILITY; ++p) {
        Ref<m3g_animation_track> t = track_for(p);
        EXPECT_EQ(m3g_object_add_animation_track(ks.obj(), t), M3G_INVALID_VALUE) << p;
        EXPECT_EQ(m3g_object_add_animation_track(c.obj(), t), M3G_INVALID_VALUE) << p;
        EXPECT_EQ(m3g_object_add_animation_track(host.obj(), t), M3G_INVALID_VALUE) << p;
    }
    EXPECT_EQ(m3g_object_get_animation_track_count(ks.obj()), 0);
    EXPECT_EQ(m3g_object_get_animation_track_count(c.obj()), 0);
    EXPECT_EQ(m3g_object_get_animation_track_count(host.obj()), 0);
}

TEST_F(Object3DTest, AddSameTrackTwiceRefused) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_animation_track> t = track_for(M3G_TRANSLATION);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), t), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(t.obj()), 2);
    EXPECT_EQ(m3g_object_add_animation_track(g.obj(), t), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_object_get_animation_track_count(g.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(t.obj()), 2);
}

TEST_F(Object3DTest, ScaleComponentCountsMustAgree) {
    Ref<m3g_keyframe_sequence> s1 = make_seq(1, 1, M3G_LINEAR);
    Ref<m3g_keyframe_sequence> s3 = make_seq(1, 3, M3G_LINEAR);
    Ref<m3g_animation_track> t1 = make_track(s1, M3G_SCALE);
    Ref<m3g_animation_track> t3 = make_track(s3, M3G_SCALE);
    Ref<m3g_animation_track> t1b = make_track(s1, M3G_SCALE);
    Ref<m3g_group> g = make_group();
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), t1), M3G_OK);
    EXPECT_EQ(m3g_object_add_animation_track(g.obj(), t3), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_object_add_animation_track(g.obj(), t1b), M3G_OK); // same count: fine
    EXPECT_EQ(m3g_object_get_animation_track_count(g.obj()), 2);
    // the other way round on a fresh object
    Ref<m3g_group> h = make_group();
    ASSERT_EQ(m3g_object_add_animation_track(h.obj(), t3), M3G_OK);
    EXPECT_EQ(m3g_object_add_animation_track(h.obj(), t1), M3G_INVALID_VALUE);
    // after removing the 3-component track, a 1-component one is accepted
    m3g_object_remove_animation_track(h.obj(), t3);
    EXPECT_EQ(m3g_object_add_animation_track(h.obj(), t1), M3G_OK);
}

TEST_F(Object3DTest, TracksOrderedByProperty) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_animation_track> tr = track_for(M3G_TRANSLATION); // 275
    Ref<m3g_animation_track> orr = track_for(M3G_ORIENTATION); // 268
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), tr), M3G_OK);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), orr), M3G_OK);
    m3g_animation_track *t0 = nullptr;
    ASSERT_EQ(m3g_object_get_animation_track(g.obj(), 0, &t0), M3G_OK);
    EXPECT_EQ(t0, orr.get()); // §9: ORIENTATION comes first
    EXPECT_EQ(track_property(g.obj(), 1), M3G_TRANSLATION);

    Ref<m3g_animation_track> vis = track_for(M3G_VISIBILITY); // 276
    Ref<m3g_animation_track> alpha = track_for(M3G_ALPHA);    // 256
    Ref<m3g_animation_track> sc = track_for(M3G_SCALE);       // 270
    Ref<m3g_animation_track> pick = track_for(M3G_PICKABILITY); // 269
    Ref<m3g_animation_track> tr2 = track_for(M3G_TRANSLATION);
    for (m3g_animation_track *t : {vis.get(), alpha.get(), sc.get(), pick.get(), tr2.get()})
        ASSERT_EQ(m3g_object_add_animation_track(g.obj(), t), M3G_OK);
    const int expect[] = {M3G_ALPHA,  M3G_ORIENTATION, M3G_PICKABILITY, M3G_SCALE,
                          M3G_TRANSLATION, M3G_TRANSLATION, M3G_VISIBILITY};
    ASSERT_EQ(m3g_object_get_animation_track_count(g.obj()), 7);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(track_property(g.obj(), i), expect[i]) << i;
}

TEST_F(Object3DTest, GetTrackIndexErrors) {
    Ref<m3g_group> g = make_group();
    m3g_animation_track *t = nullptr;
    EXPECT_EQ(m3g_object_get_animation_track(g.obj(), 0, &t), M3G_INVALID_INDEX);
    Ref<m3g_animation_track> a = track_for(M3G_ALPHA);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), a), M3G_OK);
    EXPECT_EQ(m3g_object_get_animation_track(g.obj(), -1, &t), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_object_get_animation_track(g.obj(), 1, &t), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_object_get_animation_track(g.obj(), 0, &t), M3G_OK);
    EXPECT_EQ(t, a.get());
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 2); // borrowed
}

TEST_F(Object3DTest, RemoveTrack) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_animation_track> a = track_for(M3G_TRANSLATION);
    Ref<m3g_animation_track> b = track_for(M3G_TRANSLATION);
    Ref<m3g_animation_track> stranger = track_for(M3G_TRANSLATION);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), a), M3G_OK);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), b), M3G_OK);
    m3g_object_remove_animation_track(g.obj(), nullptr);
    m3g_object_remove_animation_track(g.obj(), stranger);
    EXPECT_EQ(m3g_object_get_animation_track_count(g.obj()), 2);
    EXPECT_EQ(m3g_object_get_ref_count(stranger.obj()), 1);

    m3g_object_remove_animation_track(g.obj(), a);
    EXPECT_EQ(m3g_object_get_animation_track_count(g.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 1);
    m3g_animation_track *t = nullptr;
    ASSERT_EQ(m3g_object_get_animation_track(g.obj(), 0, &t), M3G_OK);
    EXPECT_EQ(t, b.get());
    m3g_object_remove_animation_track(g.obj(), a); // again: nothing
    EXPECT_EQ(m3g_object_get_animation_track_count(g.obj()), 1);
    // can be re-added
    EXPECT_EQ(m3g_object_add_animation_track(g.obj(), a), M3G_OK);
    EXPECT_EQ(m3g_object_get_animation_track_count(g.obj()), 2);
}

TEST_F(Object3DTest, OneTrackManyTargets) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_group> h = make_group();
    Ref<m3g_animation_track> t = track_for(M3G_ALPHA);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), t), M3G_OK);
    ASSERT_EQ(m3g_object_add_animation_track(h.obj(), t), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(t.obj()), 3);
    g.reset(); // destroying a target releases its track references
    EXPECT_EQ(m3g_object_get_ref_count(t.obj()), 2);
}

TEST_F(Object3DTest, TrackKeepsSequenceAndControllerAlive) {
    m3g_keyframe_sequence *ks = nullptr;
    m3g_animation_controller *c = nullptr;
    ASSERT_EQ(m3g_keyframe_sequence_create(1, 1, M3G_LINEAR, &ks), M3G_OK);
    ASSERT_EQ(m3g_animation_controller_create(&c), M3G_OK);
    Ref<m3g_animation_track> t = make_track(ks, M3G_ALPHA, c);
    m3g_object_unref(M3G_OBJECT(ks));
    m3g_object_unref(M3G_OBJECT(c));
    // still reachable through the track
    EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(m3g_animation_track_get_keyframe_sequence(t))), 1);
    EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(m3g_animation_track_get_controller(t))), 1);
    EXPECT_EQ(m3g_keyframe_sequence_get_keyframe_count(m3g_animation_track_get_keyframe_sequence(t)),
              1);
}


/* ---- out of memory ---------------------------------------------------------- */

/* Builds g -> c with a track on c, duplicates g and animates the copy, with
 * whatever allocation the test made fail. Every call must return M3G_OK or
 * M3G_NO_MEMORY, a failed call must leave its objects as they were, and
 * everything is released at the end. Returns true when no allocation failed. */
bool build_scene_under_oom() {
    const long failed_before = failed_allocations();
    m3g_group *g = nullptr, *c = nullptr;
    m3g_keyframe_sequence *ks = nullptr;
    m3g_animation_controller *ac = nullptr;
    m3g_animation_track *t = nullptr;
    m3g_object *d = nullptr;
    auto ok = [](m3g_status st) {
        EXPECT_TRUE(st == M3G_OK || st == M3G_NO_MEMORY) << "status " << st;
        return st == M3G_OK;
    };
    bool good = ok(m3g_group_create(&g));
    if (good) good = ok(m3g_group_create(&c));
    if (good) {
        good = ok(m3g_group_add_child(g, nd(c)));
        if (!good) {
            EXPECT_EQ(m3g_group_get_child_count(g), 0);
            EXPECT_EQ(m3g_node_get_parent(nd(c)), nullptr);
            EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(c)), 1);
        }
    }
    if (good) good = ok(m3g_keyframe_sequence_create(2, 3, M3G_LINEAR, &ks));
    if (good) {
        const float v0[3] = {0, 0, 0}, v1[3] = {10, 0, 0};
        EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 0, 0, v0, 3), M3G_OK);
        EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 1, 10, v1, 3), M3G_OK);
        EXPECT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
        good = ok(m3g_animation_controller_create(&ac));
    }
    if (good) good = ok(m3g_animation_track_create(ks, M3G_TRANSLATION, &t));
    if (good) {
        m3g_animation_track_set_controller(t, ac);
        good = ok(m3g_object_add_animation_track(M3G_OBJECT(c), t));
        if (!good) {
            EXPECT_EQ(m3g_object_get_animation_track_count(M3G_OBJECT(c)), 0);
            EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(t)), 1);
        }
    }
    if (good) {
        good = ok(m3g_object_duplicate(M3G_OBJECT(g), &d));
        if (!good) {
            EXPECT_EQ(m3g_group_get_child_count(g), 1); // original intact
        }
    }
    if (good) {
        // the header lists no M3G_NO_MEMORY for animate(); lazily built caches
        // may still need memory, so it is accepted here (see the report)
        good = ok(m3g_object_animate(d, 5, nullptr));
        if (good) {
            m3g_node *dc = nullptr;
            EXPECT_EQ(m3g_group_get_child(m3g_as_group(d), 0, &dc), M3G_OK);
            if (dc) {
                EXPECT_VEC_NEAR(translation(M3G_OBJECT(dc)), kEps, 5, 0, 0);
            }
        }
    }
    m3g_object_unref(d);
    m3g_object_unref(M3G_OBJECT(t));
    m3g_object_unref(M3G_OBJECT(ac));
    m3g_object_unref(M3G_OBJECT(ks));
    m3g_object_unref(M3G_OBJECT(c));
    m3g_object_unref(M3G_OBJECT(g));
    return failed_allocations() == failed_before;
}

TEST_F(Object3DTest, OutOfMemoryAtEveryAllocation) {
    // Fail the 1st, 2nd, ... allocation in turn until the whole build runs
    // through without hitting the failure. The fixture checks for leaks.
    bool completed = false;
    long n = 0;
    for (; n < 500 && !completed; ++n) {
        SCOPED_TRACE(::testing::Message() << "failing allocation #" << n);
        fail_allocation_after(n);
        completed = build_scene_under_oom();
        stop_failing_allocations();
        EXPECT_EQ(live_blocks(), 0);
        if (::testing::Test::HasFatalFailure()) return;
    }
    EXPECT_TRUE(completed);
    EXPECT_GT(n, 5); // the build needs several allocations
}

} // namespace
