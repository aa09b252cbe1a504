/*
 * Node alignment: setAlignment, getAlignmentReference/Target, align
 * (include/m3g/node.h; spec semantics 5.3). Expected orientations are worked
 * out by hand from the rotation matrices in the comments:
 *   R_x(a) (x,y,z) = (x, y cos a - z sin a, y sin a + z cos a)
 *   R_y(a) (x,y,z) = (x cos a + z sin a, y, -x sin a + z cos a)
 *   R_z(a) (x,y,z) = (x cos a - y sin a, x sin a + y cos a, z)
 */
#include "m3g_test_util.h"

using namespace m3gtest;

namespace {

class AlignmentTest : public M3GTest {};

m3g_node *nd(m3g_group *g) { return m3g_as_node(M3G_OBJECT(g)); }
m3g_node *nd(m3g_world *w) { return m3g_as_node(M3G_OBJECT(w)); }
m3g_transformable *tf(m3g_group *g) { return m3g_as_transformable(M3G_OBJECT(g)); }

void add(m3g_group *parent, m3g_group *child) {
    ASSERT_EQ(m3g_group_add_child(parent, nd(child)), M3G_OK);
}
void add(m3g_world *parent, m3g_group *child) {
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(parent), nd(child)), M3G_OK);
}

void at(m3g_group *g, float x, float y, float z) {
    m3g_transformable_set_translation(tf(g), x, y, z);
}

/* Where the node's orientation takes direction (x, y, z). */
std::vector<float> rotated(m3g_group *g, float x, float y, float z) {
    float q[4];
    m3g_transformable_get_orientation_quat(tf(g), q);
    // q = (v, w): v' = v + 2w (q_v x v) + 2 q_v x (q_v x v)
    float cx = q[1] * z - q[2] * y, cy = q[2] * x - q[0] * z, cz = q[0] * y - q[1] * x;
    float ccx = q[1] * cz - q[2] * cy, ccy = q[2] * cx - q[0] * cz, ccz = q[0] * cy - q[1] * cx;
    return {x + 2 * (q[3] * cx + ccx), y + 2 * (q[3] * cy + ccy), z + 2 * (q[3] * cz + ccz)};
}

int target(m3g_node *n, int axis) {
    int t = -1;
    EXPECT_EQ(m3g_node_get_alignment_target(n, axis, &t), M3G_OK);
    return t;
}

m3g_node *reference(m3g_node *n, int axis) {
    m3g_node *r = reinterpret_cast<m3g_node *>(1);
    EXPECT_EQ(m3g_node_get_alignment_reference(n, axis, &r), M3G_OK);
    return r;
}

/* ---- setAlignment / getters ------------------------------------------------ */

TEST_F(AlignmentTest, Defaults) {
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(target(nd(g), M3G_Z_AXIS), M3G_NONE);
    EXPECT_EQ(target(nd(g), M3G_Y_AXIS), M3G_NONE);
    EXPECT_EQ(reference(nd(g), M3G_Z_AXIS), nullptr);
    EXPECT_EQ(reference(nd(g), M3G_Y_AXIS), nullptr);
    EXPECT_EQ(M3G_NONE, 144);
    EXPECT_EQ(M3G_ORIGIN, 145);
    EXPECT_EQ(M3G_X_AXIS, 146);
    EXPECT_EQ(M3G_Y_AXIS, 147);
    EXPECT_EQ(M3G_Z_AXIS, 148);
}

TEST_F(AlignmentTest, GetterArgumentChecks) {
    Ref<m3g_group> g = make_group();
    int t = -5;
    m3g_node *r = nullptr;
    for (int axis : {M3G_X_AXIS, M3G_ORIGIN, M3G_NONE, 0, 149}) {
        EXPECT_EQ(m3g_node_get_alignment_target(nd(g), axis, &t), M3G_INVALID_VALUE) << axis;
        EXPECT_EQ(m3g_node_get_alignment_reference(nd(g), axis, &r), M3G_INVALID_VALUE) << axis;
    }
    EXPECT_EQ(t, -5);
    EXPECT_EQ(m3g_node_get_alignment_target(nd(g), M3G_Z_AXIS, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_node_get_alignment_reference(nd(g), M3G_Y_AXIS, nullptr), M3G_NULL_POINTER);
}

TEST_F(AlignmentTest, SetAndGet) {
    Ref<m3g_group> n = make_group(), a = make_group(), b = make_group();
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(a), M3G_ORIGIN, nd(b), M3G_X_AXIS), M3G_OK);
    EXPECT_EQ(target(nd(n), M3G_Z_AXIS), M3G_ORIGIN);
    EXPECT_EQ(target(nd(n), M3G_Y_AXIS), M3G_X_AXIS);
    EXPECT_EQ(reference(nd(n), M3G_Z_AXIS), nd(a));
    EXPECT_EQ(reference(nd(n), M3G_Y_AXIS), nd(b));
    // the same reference with different targets is fine
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(a), M3G_Z_AXIS, nd(a), M3G_Y_AXIS), M3G_OK);
    EXPECT_EQ(reference(nd(n), M3G_Y_AXIS), nd(a));
    // NULL references are allowed
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nullptr, M3G_Y_AXIS, nullptr, M3G_Z_AXIS), M3G_OK);
    EXPECT_EQ(reference(nd(n), M3G_Z_AXIS), nullptr);
    EXPECT_EQ(target(nd(n), M3G_Z_AXIS), M3G_Y_AXIS);
    // with NONE the reference is not stored
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(a), M3G_NONE, nd(b), M3G_ORIGIN), M3G_OK);
    EXPECT_EQ(reference(nd(n), M3G_Z_AXIS), nullptr);
    EXPECT_EQ(target(nd(n), M3G_Z_AXIS), M3G_NONE);
    EXPECT_EQ(reference(nd(n), M3G_Y_AXIS), nd(b));
    // NONE for both with the same reference is fine
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(a), M3G_NONE, nd(a), M3G_NONE), M3G_OK);
    EXPECT_EQ(reference(nd(n), M3G_Y_AXIS), nullptr);
}

TEST_F(AlignmentTest, SetErrorsChangeNothing) {
    Ref<m3g_group> n = make_group(), a = make_group(), b = make_group();
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(a), M3G_ORIGIN, nd(b), M3G_Y_AXIS), M3G_OK);
    EXPECT_EQ(m3g_node_set_alignment(nd(n), nd(a), 143, nd(b), M3G_NONE), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_node_set_alignment(nd(n), nd(a), M3G_NONE, nd(b), 149), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_node_set_alignment(nd(n), nd(a), 0, nd(b), M3G_NONE), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_node_set_alignment(nd(n), nd(n), M3G_ORIGIN, nd(b), M3G_NONE),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_node_set_alignment(nd(n), nd(a), M3G_ORIGIN, nd(n), M3G_X_AXIS),
              M3G_INVALID_VALUE);
    // a reference equal to the node is refused even with NONE
    EXPECT_EQ(m3g_node_set_alignment(nd(n), nd(n), M3G_NONE, nullptr, M3G_NONE),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_node_set_alignment(nd(n), nd(a), M3G_X_AXIS, nd(a), M3G_X_AXIS),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_node_set_alignment(nd(n), nullptr, M3G_ORIGIN, nullptr, M3G_ORIGIN),
              M3G_INVALID_VALUE);
    EXPECT_EQ(target(nd(n), M3G_Z_AXIS), M3G_ORIGIN);
    EXPECT_EQ(target(nd(n), M3G_Y_AXIS), M3G_Y_AXIS);
    EXPECT_EQ(reference(nd(n), M3G_Z_AXIS), nd(a));
    EXPECT_EQ(reference(nd(n), M3G_Y_AXIS), nd(b));
}

/* ---- weak references ------------------------------------------------------- */

TEST_F(AlignmentTest, ReferencesAreNotCountedNorListed) {
    Ref<m3g_group> n = make_group(), a = make_group();
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(a), M3G_ORIGIN, nd(a), M3G_Z_AXIS), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 1);
    int count = -1;
    EXPECT_EQ(m3g_object_get_references(n.obj(), nullptr, 0, &count), M3G_OK);
    EXPECT_EQ(count, 0);
    m3g_object_set_user_id(a.obj(), 5);
    EXPECT_EQ(find_object(n.obj(), 5), nullptr);
}

TEST_F(AlignmentTest, DestroyedReferenceDropsTheAxis) {
    Ref<m3g_group> n = make_group(), m = make_group(), keep = make_group();
    Ref<m3g_group> a = make_group();
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(a), M3G_ORIGIN, nd(a), M3G_Y_AXIS), M3G_OK);
    ASSERT_EQ(m3g_node_set_alignment(nd(m), nd(keep), M3G_X_AXIS, nd(a), M3G_Z_AXIS), M3G_OK);
    a.reset();
    EXPECT_EQ(reference(nd(n), M3G_Z_AXIS), nullptr);
    EXPECT_EQ(reference(nd(n), M3G_Y_AXIS), nullptr);
    EXPECT_EQ(target(nd(n), M3G_Z_AXIS), M3G_NONE);
    EXPECT_EQ(target(nd(n), M3G_Y_AXIS), M3G_NONE);
    EXPECT_EQ(reference(nd(m), M3G_Z_AXIS), nd(keep)); // the other axis stays
    EXPECT_EQ(target(nd(m), M3G_Z_AXIS), M3G_X_AXIS);
    EXPECT_EQ(reference(nd(m), M3G_Y_AXIS), nullptr);
    EXPECT_EQ(target(nd(m), M3G_Y_AXIS), M3G_NONE);
}

TEST_F(AlignmentTest, DestroyedAlignerLeavesTheReferenceClean) {
    Ref<m3g_group> a = make_group();
    {
        Ref<m3g_group> n1 = make_group(), n2 = make_group(), n3 = make_group();
        ASSERT_EQ(m3g_node_set_alignment(nd(n1), nd(a), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
        ASSERT_EQ(m3g_node_set_alignment(nd(n2), nd(a), M3G_ORIGIN, nd(a), M3G_X_AXIS), M3G_OK);
        ASSERT_EQ(m3g_node_set_alignment(nd(n3), nullptr, M3G_NONE, nd(a), M3G_ORIGIN), M3G_OK);
        n2.reset(); // middle of the referrer list first
    }
    // all aligners are gone: a new one links and unlinks cleanly (ASan checks)
    Ref<m3g_group> n4 = make_group();
    ASSERT_EQ(m3g_node_set_alignment(nd(n4), nd(a), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    a.reset();
    EXPECT_EQ(reference(nd(n4), M3G_Z_AXIS), nullptr);
}

TEST_F(AlignmentTest, ChangingTheReferenceUnlinksTheOldOne) {
    Ref<m3g_group> n = make_group(), a = make_group(), b = make_group();
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(a), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(b), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    a.reset(); // no longer a reference: n keeps b
    EXPECT_EQ(reference(nd(n), M3G_Z_AXIS), nd(b));
    EXPECT_EQ(target(nd(n), M3G_Z_AXIS), M3G_ORIGIN);
}

TEST_F(AlignmentTest, AligningToAnAncestorDoesNotLeak) {
    // A counted reference would make the cycle root -> child -> root; the leak
    // check of the fixture fails if anything stays alive.
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> child = make_group();
    add(w, child);
    ASSERT_EQ(m3g_node_set_alignment(nd(child), nd(w), M3G_Y_AXIS, nd(w), M3G_ORIGIN), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(w.obj()), 1);
}

/* Records the user objects released, i.e. the destructions of the objects
 * that carry one, while it is installed. */
class ReleaseLog {
public:
    ReleaseLog() {
        m3g_user_object_hooks h = {nullptr, &ReleaseLog::release, this};
        m3g_set_user_object_hooks(&h);
    }
    ~ReleaseLog() { m3g_set_user_object_hooks(nullptr); }
    int count(const void *user) const {
        int n = 0;
        for (const void *u : released_) n += u == user;
        return n;
    }

private:
    static void release(void *user, void *ctx) {
        static_cast<ReleaseLog *>(ctx)->released_.push_back(user);
    }
    std::vector<const void *> released_;
};

TEST_F(AlignmentTest, WorldAndItsChildrenDestroyedTogether) {
    // w holds a, b and c; a and b align to each other, b and c to w too. The
    // last reference to w goes: w, a and b die in that one call, one after
    // the other, each clearing the slots aimed at it. c, kept by the test,
    // is left with no parent and no alignment reference, and nothing of w,
    // a or b stays allocated.
    ReleaseLog log;
    static int tok_w, tok_a, tok_b, tok_c;
    Ref<m3g_group> c = make_group();
    const long c_blocks = live_blocks();
    m3g_object_set_user_object(c.obj(), &tok_c);
    Ref<m3g_world> w = make_world();
    m3g_object_set_user_object(w.obj(), &tok_w);
    {
        Ref<m3g_group> a = make_group(), b = make_group();
        m3g_object_set_user_object(a.obj(), &tok_a);
        m3g_object_set_user_object(b.obj(), &tok_b);
        add(w, a);
        add(w, b);
        add(w, c);
        ASSERT_EQ(m3g_node_set_alignment(nd(a), nd(b), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
        ASSERT_EQ(m3g_node_set_alignment(nd(b), nd(a), M3G_ORIGIN, nd(w), M3G_Y_AXIS), M3G_OK);
        ASSERT_EQ(m3g_node_set_alignment(nd(c), nd(a), M3G_X_AXIS, nd(w), M3G_Z_AXIS), M3G_OK);
    }
    EXPECT_EQ(log.count(&tok_a), 0); // the world still holds a and b
    w.reset();
    EXPECT_EQ(log.count(&tok_w), 1);
    EXPECT_EQ(log.count(&tok_a), 1);
    EXPECT_EQ(log.count(&tok_b), 1);
    EXPECT_EQ(log.count(&tok_c), 0);
    EXPECT_EQ(live_blocks(), c_blocks) << "a block of w, a or b is still allocated";
    EXPECT_EQ(m3g_node_get_parent(nd(c)), nullptr);
    EXPECT_EQ(reference(nd(c), M3G_Z_AXIS), nullptr);
    EXPECT_EQ(target(nd(c), M3G_Z_AXIS), M3G_NONE);
    EXPECT_EQ(reference(nd(c), M3G_Y_AXIS), nullptr);
    EXPECT_EQ(target(nd(c), M3G_Y_AXIS), M3G_NONE);
    c.reset();
    EXPECT_EQ(log.count(&tok_c), 1);
    EXPECT_EQ(live_blocks(), 0);
}

/* ---- align: Z axis ---------------------------------------------------------- */

TEST_F(AlignmentTest, ZToOrigin) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), r = make_group();
    add(w, n);
    add(w, r);
    at(r, 5, 0, 0);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(r), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    // +Z -> +X: R_y(90) (0,0,1) = (1, 0, 0)
    EXPECT_VEC_NEAR(orientation(n.obj()), 1e-4f, 90, 0, 1, 0);
    EXPECT_VEC_NEAR(rotated(n, 0, 0, 1), 1e-5f, 1, 0, 0);
}

TEST_F(AlignmentTest, ZToOriginIsRelativeToTheNodePosition) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), r = make_group();
    add(w, n);
    add(w, r);
    at(n, 2, 3, 0);
    at(r, 2, 3, -4); // straight behind: +Z must point at -Z (a half turn)
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(r), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(rotated(n, 0, 0, 1), 1e-5f, 0, 0, -1);
    EXPECT_NEAR(orientation(n.obj())[0], 180.0f, 1e-3f);
    EXPECT_VEC_NEAR(translation(n.obj()), 0.0f, 2, 3, 0); // translation kept
    // (3, 4, 0) away: direction (0.6, 0.8, 0)
    at(r, 5, 7, 0);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(rotated(n, 0, 0, 1), 1e-5f, 0.6f, 0.8f, 0);
}

TEST_F(AlignmentTest, ZToAnAxisOfTheReference) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), r = make_group();
    add(w, n);
    add(w, r);
    at(r, 100, -50, 7); // position is irrelevant for an axis target
    ASSERT_EQ(m3g_transformable_set_orientation(tf(r), 90, 0, 0, 1), M3G_OK);
    // r's X axis: R_z(90) (1,0,0) = (0, 1, 0)
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(r), M3G_X_AXIS, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    // +Z -> +Y: R_x(-90) (0,0,1) = (0, 1, 0), i.e. 90 degrees about -X
    EXPECT_VEC_NEAR(orientation(n.obj()), 1e-4f, 90, -1, 0, 0);
    // r's Z axis is +Z: identity
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(r), M3G_Z_AXIS, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    EXPECT_NEAR(orientation(n.obj())[0], 0.0f, 1e-3f);
    // r's Y axis: R_z(90) (0,1,0) = (-1, 0, 0)
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(r), M3G_Y_AXIS, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(rotated(n, 0, 0, 1), 1e-5f, -1, 0, 0);
}

TEST_F(AlignmentTest, ReplacesThePreviousOrientationAndKeepsScaleAndMatrix) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), r = make_group();
    add(w, n);
    add(w, r);
    at(r, 5, 0, 0);
    ASSERT_EQ(m3g_transformable_set_orientation(tf(n), 33, 1, 2, 3), M3G_OK);
    m3g_transformable_set_scale(tf(n), 2, 3, 4);
    m3g_transform m = from_rows({1, 0, 0, 7, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    ASSERT_EQ(m3g_transformable_set_transform(tf(n), &m), M3G_OK);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(r), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(orientation(n.obj()), 1e-4f, 90, 0, 1, 0); // as without them
    EXPECT_VEC_NEAR(scale_of(n.obj()), 0.0f, 2, 3, 4);
    m3g_transform back;
    ASSERT_EQ(m3g_transformable_get_transform(tf(n), &back), M3G_OK);
    EXPECT_MAT_NEAR(back, 0.0f, 1, 0, 0, 7, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

TEST_F(AlignmentTest, WorksInTheParentsCoordinates) {
    // W -> G (rotated R_y(90)) -> N; R is a child of W at (0, 0, -5).
    // In G's coordinates R is at R_y(-90) (0,0,-5) = (5, 0, 0), so N's +Z goes
    // to G's +X: N = R_y(90); in world terms N's +Z is R_y(180) (0,0,1) = -Z,
    // towards R.
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> g = make_group(), n = make_group(), r = make_group();
    add(w, g);
    add(g, n);
    add(w, r);
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 90, 0, 1, 0), M3G_OK);
    at(r, 0, 0, -5);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(r), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(w), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(orientation(n.obj()), 1e-4f, 90, 0, 1, 0);
    m3g_transform to_world;
    int found = 0;
    ASSERT_EQ(m3g_node_get_transform_to(nd(n), nd(w), &to_world, &found), M3G_OK);
    ASSERT_TRUE(found);
    EXPECT_VEC_NEAR(apply(to_world, 0, 0, 1, 0), 1e-5f, 0, 0, -1, 0);
}

/* ---- align: Y axis ---------------------------------------------------------- */

TEST_F(AlignmentTest, YAloneIsUnconstrained) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), r = make_group();
    add(w, n);
    add(w, r);
    at(r, 0, 0, 3);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nullptr, M3G_NONE, nd(r), M3G_ORIGIN), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    // +Y -> +Z: R_x(90) (0,1,0) = (0, 0, 1)
    EXPECT_VEC_NEAR(orientation(n.obj()), 1e-4f, 90, 1, 0, 0);
    EXPECT_VEC_NEAR(rotated(n, 0, 1, 0), 1e-5f, 0, 0, 1);
}

TEST_F(AlignmentTest, YWithZRotatesAboutZOnly) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), rz = make_group(), ry = make_group();
    add(w, n);
    add(w, rz);
    add(w, ry);
    at(rz, 0, 0, 5); // Z stays +Z
    at(ry, 3, 0, 0);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(rz), M3G_ORIGIN, nd(ry), M3G_ORIGIN), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    // +Y -> +X about Z: R_z(a) (0,1,0) = (-sin a, cos a, 0) = (1, 0, 0) -> a = -90
    EXPECT_VEC_NEAR(orientation(n.obj()), 1e-4f, 90, 0, 0, -1);
    // ry off the XY plane: only its projection counts, (3, 4)/5
    at(ry, 3, 4, 7);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(rotated(n, 0, 1, 0), 1e-5f, 0.6f, 0.8f, 0);
    EXPECT_VEC_NEAR(rotated(n, 0, 0, 1), 1e-5f, 0, 0, 1);
}

TEST_F(AlignmentTest, YWithZAfterATiltedZ) {
    // Z first: rz at (5, 0, 0) -> N = R_y(90): N's X is R_y(90)(1,0,0) = (0,0,-1),
    // N's Y stays (0,1,0). Then Y towards ry at (0, 0, -2): direction (0,0,-1)
    // equals N's X axis, so Y must turn to N's +X: a = -90 about N's Z.
    // Result: Y -> (0,0,-1), Z -> (1,0,0), X -> Y x Z... = (0,-1,0).
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), rz = make_group(), ry = make_group();
    add(w, n);
    add(w, rz);
    add(w, ry);
    at(rz, 5, 0, 0);
    at(ry, 0, 0, -2);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(rz), M3G_ORIGIN, nd(ry), M3G_ORIGIN), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(rotated(n, 0, 0, 1), 1e-5f, 1, 0, 0);
    EXPECT_VEC_NEAR(rotated(n, 0, 1, 0), 1e-5f, 0, 0, -1);
    EXPECT_VEC_NEAR(rotated(n, 1, 0, 0), 1e-5f, 0, -1, 0);
}

TEST_F(AlignmentTest, YParallelToZIsLeftOut) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), rz = make_group(), ry = make_group();
    add(w, n);
    add(w, rz);
    add(w, ry);
    at(rz, 0, 5, 0);  // Z -> +Y: R_x(-90)
    at(ry, 0, 9, 0);  // the same direction: no rotation about Z defined
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(rz), M3G_ORIGIN, nd(ry), M3G_ORIGIN), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(rotated(n, 0, 0, 1), 1e-5f, 0, 1, 0);
    EXPECT_VEC_NEAR(orientation(n.obj()), 1e-4f, 90, -1, 0, 0);
}

TEST_F(AlignmentTest, ZeroDirectionLeavesTheOrientation) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), r = make_group();
    add(w, n);
    add(w, r);
    at(n, 1, 1, 1);
    at(r, 1, 1, 1); // the reference's origin is where the node is
    ASSERT_EQ(m3g_transformable_set_orientation(tf(n), 30, 0, 0, 1), M3G_OK);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(r), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(orientation(n.obj()), 1e-4f, 30, 0, 0, 1);
}

/* ---- align: the reference argument, traversal ------------------------------- */

TEST_F(AlignmentTest, NullReferenceUsesTheAlignArgument) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), cam = make_group();
    add(w, n);
    add(w, cam);
    at(cam, 0, 5, 0);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nullptr, M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(w), nd(cam)), M3G_OK);
    // +Z -> +Y: R_x(-90)
    EXPECT_VEC_NEAR(rotated(n, 0, 0, 1), 1e-5f, 0, 1, 0);
}

TEST_F(AlignmentTest, NullAlignArgumentMeansTheNodeAlignIsCalledOn) {
    // W.align(NULL): n's NULL reference stands for W; n at (4, 0, 0) in W
    // looks at W's origin: +Z -> -X: R_y(-90) (0,0,1) = (-1, 0, 0)
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group();
    add(w, n);
    at(n, 4, 0, 0);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nullptr, M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(w), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(orientation(n.obj()), 1e-4f, 90, 0, -1, 0);
}

TEST_F(AlignmentTest, AlignsTheWholeSubtreeParentFirst) {
    // W -> A -> B. A looks at T (10, 0, 0): R_y(90). B, child of A, looks at
    // T too; it must use A's new orientation: in A's coordinates T is at
    // R_y(-90) (10,0,0) = (0, 0, 10) -> B stays identity (Z already there).
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> a = make_group(), b = make_group(), t = make_group();
    add(w, a);
    add(a, b);
    add(w, t);
    at(t, 10, 0, 0);
    ASSERT_EQ(m3g_transformable_set_orientation(tf(b), 45, 1, 0, 0), M3G_OK);
    ASSERT_EQ(m3g_node_set_alignment(nd(a), nd(t), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_set_alignment(nd(b), nd(t), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(w), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(orientation(a.obj()), 1e-4f, 90, 0, 1, 0);
    EXPECT_NEAR(orientation(b.obj())[0], 0.0f, 1e-3f);
    // align on a node only touches its subtree
    ASSERT_EQ(m3g_transformable_set_orientation(tf(a), 0, 0, 0, 1), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(b), nullptr), M3G_OK); // A not realigned
    EXPECT_NEAR(orientation(a.obj())[0], 0.0f, 1e-3f);
    EXPECT_VEC_NEAR(orientation(b.obj()), 1e-4f, 90, 0, 1, 0);
}

TEST_F(AlignmentTest, RootNodeAlignsInTheSpaceAboveIt) {
    // N is a root; its child K at (3, 0, 0) stands in for the NULL reference.
    Ref<m3g_group> n = make_group(), k = make_group();
    add(n, k);
    at(k, 3, 0, 0);
    at(n, 1, 0, 0); // K is at (4, 0, 0) above N; relative to N: (3, 0, 0)
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nullptr, M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_align(nd(n), nd(k)), M3G_OK);
    EXPECT_VEC_NEAR(orientation(n.obj()), 1e-4f, 90, 0, 1, 0);
}

TEST_F(AlignmentTest, AlignArgumentFromAnotherSceneIsRefused) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), r = make_group(), elsewhere = make_group();
    add(w, n);
    add(w, r);
    at(r, 5, 0, 0);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(r), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    EXPECT_EQ(m3g_node_align(nd(w), nd(elsewhere)), M3G_INVALID_VALUE);
    EXPECT_NEAR(orientation(n.obj())[0], 0.0f, 1e-6f); // nothing changed
    // a node of the same scene is fine, also n itself
    EXPECT_EQ(m3g_node_align(nd(w), nd(r)), M3G_OK);
    EXPECT_EQ(m3g_node_align(nd(n), nd(n)), M3G_OK); // its reference is set
}

TEST_F(AlignmentTest, StateErrors) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), below = make_group(), other = make_group();
    add(w, n);
    add(n, below);
    // reference below the node
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(below), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    EXPECT_EQ(m3g_node_align(nd(w), nullptr), M3G_INVALID_OPERATION);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nullptr, M3G_NONE, nd(below), M3G_Z_AXIS), M3G_OK);
    EXPECT_EQ(m3g_node_align(nd(w), nullptr), M3G_INVALID_OPERATION);
    // reference in another scene graph
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(other), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    EXPECT_EQ(m3g_node_align(nd(w), nullptr), M3G_INVALID_OPERATION);
    // NULL reference while the node itself is the align argument
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nullptr, M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    EXPECT_EQ(m3g_node_align(nd(n), nullptr), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_node_align(nd(n), nd(n)), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_node_align(nd(w), nullptr), M3G_OK); // W stands in: fine
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nullptr, M3G_NONE, nullptr, M3G_Y_AXIS), M3G_OK);
    EXPECT_EQ(m3g_node_align(nd(n), nullptr), M3G_INVALID_OPERATION);
    // nothing to do: no error even with strange arguments
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nullptr, M3G_NONE, nullptr, M3G_NONE), M3G_OK);
    EXPECT_EQ(m3g_node_align(nd(n), nullptr), M3G_OK);
}

TEST_F(AlignmentTest, ErrorKeepsWhatWasAlignedBefore) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> good = make_group(), bad = make_group(), t = make_group();
    Ref<m3g_group> other = make_group();
    add(w, good);
    add(w, bad);
    add(w, t);
    at(t, 5, 0, 0);
    ASSERT_EQ(m3g_node_set_alignment(nd(good), nd(t), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    ASSERT_EQ(m3g_node_set_alignment(nd(bad), nd(other), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    EXPECT_EQ(m3g_node_align(nd(w), nullptr), M3G_INVALID_OPERATION);
    EXPECT_VEC_NEAR(orientation(good.obj()), 1e-4f, 90, 0, 1, 0);
}

TEST_F(AlignmentTest, SingularPathIsArithmetic) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> g = make_group(), n = make_group(), r = make_group();
    add(w, g);
    add(g, n);
    add(w, r);
    m3g_transformable_set_scale(tf(g), 0, 1, 1); // W -> G is singular
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(r), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    EXPECT_EQ(m3g_node_align(nd(w), nullptr), M3G_ARITHMETIC);
}

TEST_F(AlignmentTest, AnimateDoesNotFollowAlignmentReferences) {
    Ref<m3g_group> n = make_group(), r = make_group();
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(r), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    Ref<m3g_keyframe_sequence> s = make_seq(1, 3, M3G_STEP);
    key(s, 0, 0, {1, 2, 3});
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t = make_track(s, M3G_TRANSLATION, c);
    ASSERT_EQ(m3g_object_add_animation_track(r.obj(), t), M3G_OK);
    ASSERT_EQ(m3g_object_animate(n.obj(), 0, nullptr), M3G_OK);
    EXPECT_VEC_NEAR(translation(r.obj()), 0.0f, 0, 0, 0);
}

/* ---- duplicate --------------------------------------------------------------- */

TEST_F(AlignmentTest, DuplicateRemapsReferencesInsideTheSubtree) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> g = make_group(), a = make_group(), sub = make_group(), b = make_group();
    Ref<m3g_group> outside = make_group();
    add(w, g);
    add(g, a);
    add(g, sub);
    add(sub, b);
    add(w, outside);
    ASSERT_EQ(m3g_node_set_alignment(nd(a), nd(b), M3G_ORIGIN, nd(outside), M3G_Y_AXIS), M3G_OK);
    ASSERT_EQ(m3g_node_set_alignment(nd(b), nd(g), M3G_Z_AXIS, nullptr, M3G_NONE), M3G_OK);
    Ref<m3g_group> copy;
    ASSERT_EQ(m3g_object_duplicate(g.obj(), (m3g_object **)copy.out()), M3G_OK);
    m3g_node *a2 = nullptr, *sub2 = nullptr, *b2 = nullptr;
    ASSERT_EQ(m3g_group_get_child(copy, 0, &a2), M3G_OK);
    ASSERT_EQ(m3g_group_get_child(copy, 1, &sub2), M3G_OK);
    ASSERT_EQ(m3g_group_get_child(m3g_as_group(M3G_OBJECT(sub2)), 0, &b2), M3G_OK);
    EXPECT_EQ(reference(a2, M3G_Z_AXIS), b2);           // inside: the copy
    EXPECT_EQ(reference(a2, M3G_Y_AXIS), nd(outside));  // outside: kept
    EXPECT_EQ(target(a2, M3G_Z_AXIS), M3G_ORIGIN);
    EXPECT_EQ(target(a2, M3G_Y_AXIS), M3G_Y_AXIS);
    EXPECT_EQ(reference(b2, M3G_Z_AXIS), nd(copy));     // the root of the copy
    // the originals are untouched
    EXPECT_EQ(reference(nd(a), M3G_Z_AXIS), nd(b));
    EXPECT_EQ(reference(nd(b), M3G_Z_AXIS), nd(g));
    // destroying the original target clears only the original's axis
    ASSERT_EQ(m3g_group_remove_child(sub, nd(b)), M3G_OK);
    b.reset();
    EXPECT_EQ(reference(nd(a), M3G_Z_AXIS), nullptr);
    EXPECT_EQ(reference(a2, M3G_Z_AXIS), b2);
    // the copies are linked to the outside reference too
    ASSERT_EQ(m3g_group_remove_child(M3G_GROUP(w.get()), nd(outside)), M3G_OK);
    outside.reset();
    EXPECT_EQ(reference(a2, M3G_Y_AXIS), nullptr);
    EXPECT_EQ(target(a2, M3G_Y_AXIS), M3G_NONE);
}

TEST_F(AlignmentTest, DuplicateOfALeafKeepsItsReferences) {
    Ref<m3g_group> g = make_group(), a = make_group(), b = make_group();
    add(g, a);
    add(g, b);
    ASSERT_EQ(m3g_node_set_alignment(nd(a), nd(b), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    Ref<m3g_group> a2;
    ASSERT_EQ(m3g_object_duplicate(a.obj(), (m3g_object **)a2.out()), M3G_OK);
    EXPECT_EQ(reference(nd(a2), M3G_Z_AXIS), nd(b));
    // a node that is a reference: its copy has no aligners
    Ref<m3g_group> b2;
    ASSERT_EQ(m3g_object_duplicate(b.obj(), (m3g_object **)b2.out()), M3G_OK);
    b2.reset();
    EXPECT_EQ(reference(nd(a), M3G_Z_AXIS), nd(b));
    EXPECT_EQ(reference(nd(a2), M3G_Z_AXIS), nd(b));
}

TEST_F(AlignmentTest, DuplicatedAlignmentAligns) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> n = make_group(), t = make_group();
    add(w, n);
    add(w, t);
    at(t, 0, 0, -3);
    ASSERT_EQ(m3g_node_set_alignment(nd(n), nd(t), M3G_ORIGIN, nullptr, M3G_NONE), M3G_OK);
    Ref<m3g_world> w2;
    ASSERT_EQ(m3g_object_duplicate(w.obj(), (m3g_object **)w2.out()), M3G_OK);
    m3g_node *n2 = nullptr, *t2 = nullptr;
    ASSERT_EQ(m3g_group_get_child(M3G_GROUP(w2.get()), 0, &n2), M3G_OK);
    ASSERT_EQ(m3g_group_get_child(M3G_GROUP(w2.get()), 1, &t2), M3G_OK);
    EXPECT_EQ(reference(n2, M3G_Z_AXIS), t2);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(t2), 0, 6, 0);
    ASSERT_EQ(m3g_node_align(nd(w2), nullptr), M3G_OK);
    // the copy looks at the copied target: +Z -> +Y
    std::vector<float> q(4);
    m3g_transformable_get_orientation_quat(M3G_TRANSFORMABLE(n2), q.data());
    // R_x(-90): q = (-sin 45, 0, 0, cos 45)
    EXPECT_VEC_NEAR(q, 1e-5f, -0.7071068f, 0, 0, 0.7071068f);
    ASSERT_EQ(m3g_node_align(nd(w), nullptr), M3G_OK);
    EXPECT_VEC_NEAR(rotated(n, 0, 0, 1), 1e-5f, 0, 0, -1); // original: towards (0,0,-3)
}

TEST_F(AlignmentTest, DuplicateOutOfMemoryLeavesNoLink) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> a = make_group(), b = make_group(), c = make_group();
    add(w, a);
    add(w, b);
    add(a, c);
    ASSERT_EQ(m3g_node_set_alignment(nd(a), nd(b), M3G_ORIGIN, nd(w), M3G_Y_AXIS), M3G_OK);
    ASSERT_EQ(m3g_node_set_alignment(nd(c), nd(b), M3G_Z_AXIS, nd(a), M3G_ORIGIN), M3G_OK);
    int failures = 0;
    for (long n = 0; n < 64; n++) {
        m3g_object *copy = nullptr;
        fail_allocation_after(n);
        m3g_status st = m3g_object_duplicate(w.obj(), &copy);
        stop_failing_allocations();
        if (st == M3G_OK) {
            m3g_object_unref(copy);
            break;
        }
        EXPECT_EQ(st, M3G_NO_MEMORY);
        EXPECT_EQ(copy, nullptr);
        failures++;
        // the originals' referrer lists hold no stale copies
        ASSERT_EQ(m3g_node_set_alignment(nd(c), nd(b), M3G_Z_AXIS, nd(a), M3G_ORIGIN), M3G_OK);
    }
    EXPECT_GT(failures, 2);
    ASSERT_EQ(m3g_group_remove_child(M3G_GROUP(w.get()), nd(b)), M3G_OK);
    b.reset(); // destroyed: walks b's referrer list
    EXPECT_EQ(target(nd(a), M3G_Z_AXIS), M3G_NONE);
    EXPECT_EQ(target(nd(c), M3G_Z_AXIS), M3G_NONE);
    EXPECT_EQ(reference(nd(a), M3G_Y_AXIS), nd(w));
}

} // namespace
