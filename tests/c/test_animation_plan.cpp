// animate()'s flattened plan (native/anim/anim_plan.c, DESIGN.md "Animation
// plan") against the straightforward walk it replaces (m3g_animate_reference,
// internal): two scenes built alike, the same random mutations applied to
// both between animate() calls, one animated through the plan and the other
// through the walk; every animated value must be bit-identical, and so must
// the status and the validity.
#include "m3g_test_util.h"

#include <cstring>

using namespace m3gtest;

extern "C" m3g_status m3g_animate_reference(m3g_object *obj, int32_t world_time,
                                            int32_t *validity, m3g_reason *why);

namespace {

class AnimationPlanTest : public M3GTest {};

struct Rng {
    uint32_t s;
    explicit Rng(uint32_t seed) : s(seed ? seed : 1) {}
    uint32_t next() {
        s ^= s << 13;
        s ^= s >> 17;
        s ^= s << 5;
        return s;
    }
    int below(int n) { return (int)(next() % (uint32_t)n); }
    float unit() { return (float)(next() >> 8) / 16777216.0f; }
    float in(float lo, float hi) { return lo + (hi - lo) * unit(); }
};

const int kProperties[] = {M3G_TRANSLATION, M3G_ORIENTATION, M3G_SCALE, M3G_ALPHA};

/* A scene the mutations work on: a World, Groups hanging below it, a pool of
 * controllers, sequences and tracks; the same indices name the same objects
 * in both scenes of a test. */
struct Scene {
    Ref<m3g_world> world;
    std::vector<Ref<m3g_group>> groups; /* groups[i] is in the graph when attached[i] */
    std::vector<int> parent;            /* -1: the world */
    std::vector<bool> attached;
    std::vector<Ref<m3g_animation_controller>> controllers;
    std::vector<Ref<m3g_keyframe_sequence>> sequences;
    std::vector<int> sequence_property;
    std::vector<Ref<m3g_animation_track>> tracks;
    std::vector<int> track_owner; /* group index, -1: none */
};

int components_of(int property, Rng &r) {
    switch (property) {
    case M3G_TRANSLATION: return 3;
    case M3G_ORIENTATION: return 4;
    case M3G_SCALE: return r.below(2) ? 3 : 1;
    default: return 1;
    }
}

int interpolation_for(int comps, Rng &r) {
    if (comps == 4) {
        const int q[] = {M3G_SLERP, M3G_SQUAD, M3G_LINEAR, M3G_SPLINE, M3G_STEP};
        return q[r.below(5)];
    }
    const int v[] = {M3G_LINEAR, M3G_SPLINE, M3G_STEP};
    return v[r.below(3)];
}

/* Keys at increasing times (sometimes equal), random values. */
void fill_sequence(m3g_keyframe_sequence *s, Rng &r) {
    int n = m3g_keyframe_sequence_get_keyframe_count(s);
    int c = m3g_keyframe_sequence_get_component_count(s);
    int time = r.below(3) * 10;
    std::vector<float> v((size_t)c);
    for (int k = 0; k < n; k++) {
        for (auto &x : v) x = r.in(-2.0f, 2.0f);
        ASSERT_EQ(m3g_keyframe_sequence_set_keyframe(s, k, time, v.data(), c), M3G_OK);
        time += r.below(4) == 0 ? 0 : 1 + r.below(60);
    }
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, time + r.below(50) + 1), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(s, r.below(2) ? M3G_LOOP : M3G_CONSTANT),
              M3G_OK);
}

void add_sequence(Scene &sc, Rng &r) {
    int property = kProperties[r.below(4)];
    int c = components_of(property, r);
    Ref<m3g_keyframe_sequence> s = make_seq(1 + r.below(6), c, interpolation_for(c, r));
    fill_sequence(s, r);
    sc.sequences.push_back(std::move(s));
    sc.sequence_property.push_back(property);
}

void add_controller(Scene &sc, Rng &r) {
    Ref<m3g_animation_controller> c = make_controller();
    if (r.below(3) == 0) {
        ASSERT_EQ(m3g_animation_controller_set_weight(c, r.below(4) ? r.in(0.1f, 2.0f) : 0.0f),
                  M3G_OK);
    }
    if (r.below(3) == 0) m3g_animation_controller_set_speed(c, r.in(-2.0f, 3.0f), r.below(500));
    sc.controllers.push_back(std::move(c));
}

/* A track on sequence si; owner -1 (kept in the pool only). */
void add_track(Scene &sc, int si, Rng &r) {
    Ref<m3g_animation_track> t = make_track(sc.sequences[(size_t)si], sc.sequence_property[(size_t)si]);
    if (r.below(5))
        m3g_animation_track_set_controller(t, sc.controllers[(size_t)r.below((int)sc.controllers.size())]);
    sc.tracks.push_back(std::move(t));
    sc.track_owner.push_back(-1);
}

m3g_node *node_of(m3g_group *g) { return m3g_as_node(M3G_OBJECT(g)); }

/* Attaches track ti to group gi (as the API allows: a property keeps one
 * component count per object). */
void attach_track(Scene &sc, int ti, int gi) {
    if (sc.track_owner[(size_t)ti] >= 0) return;
    m3g_status st = m3g_object_add_animation_track(M3G_OBJECT(sc.groups[(size_t)gi].get()),
                                                   sc.tracks[(size_t)ti]);
    if (st == M3G_OK) {
        sc.track_owner[(size_t)ti] = gi;
    } else {
        ASSERT_EQ(st, M3G_INVALID_VALUE);
    }
}

void detach_track(Scene &sc, int ti) {
    int gi = sc.track_owner[(size_t)ti];
    if (gi < 0) return;
    m3g_object_remove_animation_track(M3G_OBJECT(sc.groups[(size_t)gi].get()), sc.tracks[(size_t)ti]);
    sc.track_owner[(size_t)ti] = -1;
}

/* parent[i]: the group index, -1 the world, -2 none (attached[i] false).
 * A detached group keeps its own children. */
bool is_below(const Scene &sc, int gi, int ancestor) {
    for (int p = gi; p >= 0; p = sc.parent[(size_t)p])
        if (p == ancestor) return true;
    return false;
}

m3g_group *group_or_world(const Scene &sc, int parent) {
    return parent < 0 ? m3g_as_group(M3G_OBJECT(sc.world.get())) : sc.groups[(size_t)parent].get();
}

void attach_group(Scene &sc, int gi, int parent) {
    if (sc.attached[(size_t)gi]) return;
    if (parent >= 0 && is_below(sc, parent, gi)) parent = -1;
    ASSERT_EQ(m3g_group_add_child(group_or_world(sc, parent), node_of(sc.groups[(size_t)gi])),
              M3G_OK);
    sc.parent[(size_t)gi] = parent;
    sc.attached[(size_t)gi] = true;
}

void detach_group(Scene &sc, int gi) {
    if (!sc.attached[(size_t)gi]) return;
    ASSERT_EQ(m3g_group_remove_child(group_or_world(sc, sc.parent[(size_t)gi]),
                                     node_of(sc.groups[(size_t)gi])),
              M3G_OK);
    sc.parent[(size_t)gi] = -2;
    sc.attached[(size_t)gi] = false;
}

void build(Scene &sc, uint32_t seed) {
    Rng r(seed);
    sc.world = make_world();
    for (int i = 0; i < 3; i++) add_controller(sc, r);
    for (int i = 0; i < 10; i++) add_sequence(sc, r);
    for (int i = 0; i < 16; i++) add_track(sc, r.below((int)sc.sequences.size()), r);
    for (int i = 0; i < 8; i++) {
        sc.groups.push_back(make_group());
        sc.parent.push_back(-2);
        sc.attached.push_back(false);
    }
    for (int i = 0; i < 8; i++) attach_group(sc, i, i == 0 ? -1 : r.below(i + 1) - 1);
    for (int i = 0; i < 16; i++) attach_track(sc, i, r.below(8));
}

/* One mutation drawn from r, the same on both scenes (r is copied). */
void mutate(Scene &sc, Rng r) {
    int kind = r.below(14);
    int gi = r.below((int)sc.groups.size());
    int ti = r.below((int)sc.tracks.size());
    int si = r.below((int)sc.sequences.size());
    int ci = r.below((int)sc.controllers.size());
    m3g_keyframe_sequence *s = sc.sequences[(size_t)si];
    m3g_animation_controller *c = sc.controllers[(size_t)ci];
    switch (kind) {
    case 0: attach_group(sc, gi, r.below((int)sc.groups.size() + 1) - 1); break;
    case 1: detach_group(sc, gi); break;
    case 2: attach_track(sc, ti, gi); break;
    case 3: detach_track(sc, ti); break;
    case 4:
        m3g_animation_track_set_controller(sc.tracks[(size_t)ti], r.below(4) ? c : nullptr);
        break;
    case 5: { /* any time, so that a sequence may become invalid and valid again */
        int c_count = m3g_keyframe_sequence_get_component_count(s);
        std::vector<float> v((size_t)c_count);
        for (auto &x : v) x = r.in(-3.0f, 3.0f);
        int k = r.below(m3g_keyframe_sequence_get_keyframe_count(s));
        int32_t prev = 0;
        m3g_keyframe_sequence_get_keyframe(s, k, nullptr, 0, &prev);
        int t = r.below(3) ? prev : r.below(300);
        ASSERT_EQ(m3g_keyframe_sequence_set_keyframe(s, k, t, v.data(), c_count), M3G_OK);
        break;
    }
    case 6: {
        int n = m3g_keyframe_sequence_get_keyframe_count(s);
        ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(s, r.below(n), r.below(n)), M3G_OK);
        break;
    }
    case 7:
        ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(s, r.below(2) ? M3G_LOOP : M3G_CONSTANT),
                  M3G_OK);
        break;
    case 8: ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, 1 + r.below(400)), M3G_OK); break;
    case 9: fill_sequence(s, r); break;
    case 10:
        ASSERT_EQ(m3g_animation_controller_set_weight(c, r.below(5) ? r.in(0.0f, 2.0f) : 0.0f),
                  M3G_OK);
        break;
    case 11: {
        int a = r.below(600) - 100, b = a + r.below(3) * r.below(400);
        ASSERT_EQ(m3g_animation_controller_set_active_interval(c, a, b), M3G_OK);
        break;
    }
    case 12: m3g_animation_controller_set_speed(c, r.in(-2.0f, 3.0f), r.below(1000)); break;
    default: m3g_animation_controller_set_position(c, r.in(-500.0f, 500.0f), r.below(1000)); break;
    }
}

/* Every value animate() may write, as bits. */
std::vector<uint32_t> state_of(const Scene &sc) {
    std::vector<uint32_t> out;
    auto put = [&](const float *v, int n) {
        for (int i = 0; i < n; i++) {
            uint32_t b;
            std::memcpy(&b, &v[i], 4);
            out.push_back(b);
        }
    };
    for (const auto &g : sc.groups) {
        m3g_object *o = M3G_OBJECT(g.get());
        std::vector<float> t = translation(o), s = scale_of(o), q = orientation(o);
        float a = m3g_node_get_alpha_factor(node_of(g));
        put(t.data(), 3);
        put(s.data(), 3);
        put(q.data(), 4);
        put(&a, 1);
    }
    return out;
}

struct Outcome {
    m3g_status status;
    int32_t validity;
};

Outcome animate_plan(m3g_object *root, int32_t t) {
    Outcome o{M3G_OK, -5};
    o.status = m3g_object_animate(root, t, &o.validity);
    return o;
}
Outcome animate_walk(m3g_object *root, int32_t t) {
    Outcome o{M3G_OK, M3G_VALIDITY_INFINITE};
    o.status = m3g_animate_reference(root, t, &o.validity, nullptr);
    return o;
}

/* The root animated: the world, or now and then a group (a second root over
 * part of the same objects, animated at its own times). */
m3g_object *root_of(const Scene &sc, int which) {
    if (which < 0) return M3G_OBJECT(sc.world.get());
    return M3G_OBJECT(sc.groups[(size_t)which].get());
}

TEST_F(AnimationPlanTest, RandomMutationsGiveTheWalksResultsBitForBit) {
    const int kSequences = 600, kSteps = 12;
    long compared = 0, failures_seen = 0;
    for (int seq = 0; seq < kSequences && !HasFailure(); seq++) {
        Scene a, b;
        build(a, 1000 + (uint32_t)seq);
        build(b, 1000 + (uint32_t)seq);
        Rng r(77 + (uint32_t)seq);
        int32_t time = r.below(200) - 50;
        for (int step = 0; step < kSteps && !HasFailure(); step++) {
            int mutations = r.below(3);
            for (int m = 0; m < mutations; m++) {
                Rng draw(r.next());
                mutate(a, draw);
                mutate(b, draw);
            }
            /* forward playback mostly, sometimes a seek */
            time = r.below(4) ? time + 1 + r.below(40) : r.below(2000) - 300;
            int which = r.below(6) == 0 ? r.below((int)a.groups.size()) : -1;
            int calls = 1 + r.below(3);
            for (int k = 0; k < calls; k++) {
                int32_t t = time + k * r.below(20);
                Outcome pa = animate_plan(root_of(a, which), t);
                Outcome pb = animate_walk(root_of(b, which), t);
                ASSERT_EQ(pa.status, pb.status) << "sequence " << seq << " step " << step;
                if (pa.status == M3G_OK)
                    ASSERT_EQ(pa.validity, pb.validity) << "sequence " << seq << " step " << step;
                else
                    failures_seen++;
                ASSERT_EQ(state_of(a), state_of(b)) << "sequence " << seq << " step " << step
                                                    << " t " << t;
                compared++;
            }
        }
    }
    EXPECT_GT(compared, 10000);
    /* the mutations do make sequences invalid now and then (times out of
     * order): those calls fail alike on both paths */
    EXPECT_GT(failures_seen, 0);
}

/* ---- a scene the mutations cannot reach ---------------------------------- */

/* A World with one Group animated by a 0 -> 10 LINEAR ramp on x over 10 ms. */
struct Ramp {
    Ref<m3g_world> world = make_world();
    Ref<m3g_group> group = make_group();
    Ref<m3g_keyframe_sequence> seq = make_seq(2, 3, M3G_LINEAR);
    Ref<m3g_animation_controller> ctrl = make_controller();
    Ref<m3g_animation_track> track;
    Ramp() {
        key(seq, 0, 0, {0, 0, 0});
        key(seq, 1, 10, {10, 0, 0});
        EXPECT_EQ(m3g_keyframe_sequence_set_duration(seq, 10), M3G_OK);
        track = make_track(seq, M3G_TRANSLATION, ctrl);
        EXPECT_EQ(m3g_object_add_animation_track(M3G_OBJECT(group.get()), track), M3G_OK);
        EXPECT_EQ(m3g_group_add_child(m3g_as_group(M3G_OBJECT(world.get())), node_of(group)),
                  M3G_OK);
    }
    float x() { return translation(M3G_OBJECT(group.get()))[0]; }
};

TEST_F(AnimationPlanTest, CallsOnAnUnchangedSceneAllocateNothing) {
    Ramp s;
    int32_t v;
    ASSERT_EQ(m3g_object_animate(s.world.obj(), 3, &v), M3G_OK); /* builds the plan */
    long before = alloc_stats().total_allocs;
    for (int t = 0; t < 40; t++) ASSERT_EQ(m3g_object_animate(s.world.obj(), t, &v), M3G_OK);
    EXPECT_EQ(alloc_stats().total_allocs, before);
    /* 3/10 of the ramp at t = 3, 7 at 7 (x = 10 * t / 10) */
    ASSERT_EQ(m3g_object_animate(s.world.obj(), 7, &v), M3G_OK);
    EXPECT_FLOAT_EQ(s.x(), 7.0f);
}

/* A change the plan copied (a keyframe) is seen by the next call. */
TEST_F(AnimationPlanTest, AKeyframeChangedBetweenCallsIsSeen) {
    Ramp s;
    ASSERT_EQ(m3g_object_animate(s.world.obj(), 5, nullptr), M3G_OK);
    EXPECT_FLOAT_EQ(s.x(), 5.0f);
    key(s.seq, 1, 10, {20, 0, 0}); /* now 0 -> 20 over 10 ms: 10 at t = 5 */
    ASSERT_EQ(m3g_object_animate(s.world.obj(), 5, nullptr), M3G_OK);
    EXPECT_FLOAT_EQ(s.x(), 10.0f);
    m3g_animation_track_set_controller(s.track, nullptr); /* no controller: unchanged */
    key(s.seq, 1, 10, {40, 0, 0});
    ASSERT_EQ(m3g_object_animate(s.world.obj(), 5, nullptr), M3G_OK);
    EXPECT_FLOAT_EQ(s.x(), 10.0f);
}

/* Every allocation the first call makes fails in turn: the call fails with
 * M3G_NO_MEMORY before writing any value, nothing leaks (TearDown), and the
 * next call builds the plan and animates. */
TEST_F(AnimationPlanTest, NoMemoryForThePlanFailsCleanly) {
    long allocations;
    {
        Ramp s;
        long before = alloc_stats().total_allocs;
        ASSERT_EQ(m3g_object_animate(s.world.obj(), 4, nullptr), M3G_OK);
        allocations = alloc_stats().total_allocs - before;
    }
    ASSERT_GT(allocations, 3); /* the plan's blocks and the sequence's caches */
    for (long k = 0; k < allocations; k++) {
        Ramp s;
        fail_allocation_after(k);
        long failed = failed_allocations();
        int32_t v = -1;
        m3g_reason why = M3G_REASON_NONE;
        ASSERT_EQ(m3g_object_animate_ex(s.world.obj(), 4, &v, &why), M3G_NO_MEMORY)
            << "allocation " << k;
        EXPECT_EQ(why, M3G_REASON_NO_MEMORY);
        stop_failing_allocations();
        EXPECT_EQ(failed_allocations(), failed + 1) << "allocation " << k;
        EXPECT_EQ(s.x(), 0.0f) << "nothing written, allocation " << k;
        ASSERT_EQ(m3g_object_animate(s.world.obj(), 6, &v), M3G_OK);
        EXPECT_FLOAT_EQ(s.x(), 6.0f);
        EXPECT_EQ(v, 1);
        long after = alloc_stats().total_allocs;
        ASSERT_EQ(m3g_object_animate(s.world.obj(), 7, &v), M3G_OK);
        EXPECT_FLOAT_EQ(s.x(), 7.0f);
        EXPECT_EQ(alloc_stats().total_allocs, after) << "the plan was built by the second call";
    }
}

/* Two roots over the same objects (the World and the Group inside it),
 * animated at different times, each keep their own segment state. */
TEST_F(AnimationPlanTest, TwoRootsAtDifferentTimes) {
    Ramp s;
    for (int k = 0; k < 10; k++) {
        ASSERT_EQ(m3g_object_animate(s.world.obj(), k, nullptr), M3G_OK);
        EXPECT_FLOAT_EQ(s.x(), (float)k);
        ASSERT_EQ(m3g_object_animate(s.group.obj(), 9 - k, nullptr), M3G_OK);
        EXPECT_FLOAT_EQ(s.x(), (float)(9 - k));
    }
}

/* An invalid sequence fails the call as the walk does, and once fixed the
 * plan is used again. */
TEST_F(AnimationPlanTest, AnInvalidSequenceFailsUntilFixed) {
    Ramp s;
    ASSERT_EQ(m3g_object_animate(s.world.obj(), 5, nullptr), M3G_OK);
    key(s.seq, 1, 20, {10, 0, 0}); /* past the duration 10 */
    m3g_reason why = M3G_REASON_NONE;
    EXPECT_EQ(m3g_object_animate_ex(s.world.obj(), 5, nullptr, &why), M3G_INVALID_OPERATION);
    EXPECT_EQ(why, M3G_REASON_ANIMATE_PAST_DURATION);
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s.seq, 20), M3G_OK); /* 0 -> 10 over 20 ms */
    EXPECT_EQ(m3g_object_animate_ex(s.world.obj(), 5, nullptr, &why), M3G_OK);
    EXPECT_EQ(why, M3G_REASON_NONE);
    EXPECT_FLOAT_EQ(s.x(), 2.5f);
}

} // namespace
