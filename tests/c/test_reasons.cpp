// The reason table (m3g_reasons.h) and the calls that report through it: each
// reason provoked once, with the status the headers document for it.
#include "m3g_test_util.h"

#include <climits>
#include <set>
#include <string>

using namespace m3gtest;

namespace {

// A value no call writes, to see that a call did write *why.
const m3g_reason kUnset = (m3g_reason)-7;

class ReasonTest : public M3GTest {
protected:
    m3g_reason why = kUnset;
    // One _ex call's outcome: its status, the reason it gave, and that the
    // two agree with the table.
    void expect(m3g_status st, m3g_status status, m3g_reason reason) {
        EXPECT_EQ(st, status);
        EXPECT_EQ(why, reason) << "got " << m3g_reason_string(why) << ", wanted "
                               << m3g_reason_string(reason);
        EXPECT_EQ(m3g_reason_status(why), st);
        why = kUnset;
    }
    void expect_ok(m3g_status st) { expect(st, M3G_OK, M3G_REASON_NONE); }
};

/* ---- the table ----------------------------------------------------------- */

TEST_F(ReasonTest, EveryRowHasItsOwnMessageAndAFailureStatus) {
    std::set<std::string> seen;
    for (int r = 0; r < M3G_REASON_COUNT; r++) {
        const char *m = m3g_reason_string((m3g_reason)r);
        ASSERT_NE(m, nullptr);
        EXPECT_GT(std::strlen(m), 1u) << r;
        EXPECT_TRUE(seen.insert(m).second) << "two reasons say \"" << m << "\"";
        if (r != M3G_REASON_NONE) {
            EXPECT_NE(m3g_reason_status((m3g_reason)r), M3G_OK) << m;
        }
    }
    EXPECT_EQ(m3g_reason_status(M3G_REASON_NONE), M3G_OK);
}

TEST_F(ReasonTest, ThePlainReasonsAreTheStatusesAndTheirStrings) {
    const m3g_status all[] = {M3G_OK,           M3G_INVALID_VALUE, M3G_INVALID_INDEX,
                              M3G_INVALID_OPERATION, M3G_NULL_POINTER, M3G_ARITHMETIC,
                              M3G_IO,           M3G_NO_MEMORY};
    for (m3g_status s : all) {
        m3g_reason r = m3g_reason_of_status(s);
        EXPECT_EQ(m3g_reason_status(r), s);
        EXPECT_STREQ(m3g_reason_string(r), m3g_status_string(s));
    }
    EXPECT_EQ(m3g_reason_of_status(M3G_NO_MEMORY), M3G_REASON_NO_MEMORY);
    EXPECT_STREQ(m3g_status_string(M3G_NO_MEMORY), "out of memory");
    EXPECT_STREQ(m3g_reason_string(M3G_REASON_TRACK_NULL), "track is null");
}

TEST_F(ReasonTest, ValuesOutsideTheTableAreStillFailures) {
    EXPECT_STREQ(m3g_reason_string(M3G_REASON_COUNT), "unknown reason");
    EXPECT_STREQ(m3g_reason_string((m3g_reason)-1), "unknown reason");
    EXPECT_EQ(m3g_reason_status(M3G_REASON_COUNT), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_reason_status((m3g_reason)-1), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_reason_of_status((m3g_status)99), M3G_REASON_INVALID_OPERATION);
    EXPECT_STREQ(m3g_status_string((m3g_status)99), "unknown status");
}

TEST_F(ReasonTest, WhyMayBeNullAndThePlainCallIsTheSame) {
    Ref<m3g_keyframe_sequence> ks;
    EXPECT_EQ(m3g_keyframe_sequence_create_ex(0, 1, M3G_LINEAR, ks.out(), nullptr),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_create(0, 1, M3G_LINEAR, ks.out()), M3G_INVALID_VALUE);
    EXPECT_EQ(ks.get(), nullptr);
}

/* ---- Object3D ------------------------------------------------------------ */

TEST_F(ReasonTest, AddAnimationTrack) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_keyframe_sequence> s1 = make_seq(1, 1, M3G_LINEAR);
    Ref<m3g_keyframe_sequence> s3 = make_seq(1, 3, M3G_LINEAR);
    Ref<m3g_animation_track> density = make_track(s1, M3G_DENSITY);
    Ref<m3g_animation_track> scale1 = make_track(s1, M3G_SCALE);
    Ref<m3g_animation_track> scale3 = make_track(s3, M3G_SCALE);

    expect(m3g_object_add_animation_track_ex(g.obj(), nullptr, &why), M3G_NULL_POINTER,
           M3G_REASON_TRACK_NULL);
    // DENSITY is Fog's, not a Group's (spec section 2.3 table).
    expect(m3g_object_add_animation_track_ex(g.obj(), density, &why), M3G_INVALID_VALUE,
           M3G_REASON_TRACK_NOT_ANIMATABLE);
    expect_ok(m3g_object_add_animation_track_ex(g.obj(), scale1, &why));
    expect(m3g_object_add_animation_track_ex(g.obj(), scale1, &why), M3G_INVALID_VALUE,
           M3G_REASON_TRACK_ALREADY_ATTACHED);
    expect(m3g_object_add_animation_track_ex(g.obj(), scale3, &why), M3G_INVALID_VALUE,
           M3G_REASON_TRACK_COMPONENTS_DIFFER);
    EXPECT_EQ(m3g_object_get_animation_track_count(g.obj()), 1);
}

TEST_F(ReasonTest, AddAnimationTrackOutOfMemory) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_keyframe_sequence> s = make_seq(1, 3, M3G_LINEAR);
    Ref<m3g_animation_track> t = make_track(s, M3G_TRANSLATION);
    fail_allocation_after(0); // the track array's first block
    expect(m3g_object_add_animation_track_ex(g.obj(), t, &why), M3G_NO_MEMORY,
           M3G_REASON_NO_MEMORY);
    stop_failing_allocations();
    expect_ok(m3g_object_add_animation_track_ex(g.obj(), t, &why));
}

TEST_F(ReasonTest, GetAnimationTrackAndReferences) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_keyframe_sequence> s = make_seq(1, 3, M3G_LINEAR);
    Ref<m3g_animation_track> t = make_track(s, M3G_TRANSLATION);
    ASSERT_EQ(m3g_object_add_animation_track(g.obj(), t), M3G_OK);
    m3g_animation_track *got = nullptr;
    expect(m3g_object_get_animation_track_ex(g.obj(), 1, &got, &why), M3G_INVALID_INDEX,
           M3G_REASON_TRACK_INDEX);
    expect(m3g_object_get_animation_track_ex(g.obj(), -1, &got, &why), M3G_INVALID_INDEX,
           M3G_REASON_TRACK_INDEX);
    expect_ok(m3g_object_get_animation_track_ex(g.obj(), 0, &got, &why));
    EXPECT_EQ(got, t.get());

    m3g_object *refs[1];
    int count = -1;
    expect(m3g_object_get_references_ex(g.obj(), refs, 0, &count, &why), M3G_INVALID_VALUE,
           M3G_REASON_REFERENCES_TOO_SHORT);
    EXPECT_EQ(count, 1);
    expect_ok(m3g_object_get_references_ex(g.obj(), refs, 1, &count, &why));
    EXPECT_EQ(refs[0], t.obj());
}

/* ---- find: out of memory is not "not found" ------------------------------ */

TEST_F(ReasonTest, FindTellsOutOfMemoryFromNotFound) {
    // 70 children: more than the walk's 64 slots on the C stack, so the walk
    // must ask for a block at the root.
    Ref<m3g_group> root = make_group();
    for (int i = 0; i < 70; i++) {
        Ref<m3g_group> c = make_group();
        m3g_object_set_user_id(c.obj(), 100 + i);
        ASSERT_EQ(m3g_group_add_child(root, M3G_NODE(c.get())), M3G_OK);
    }
    m3g_object *found = root.obj();
    long n = 0;
    for (;; ++n) {
        ASSERT_LT(n, 10);
        fail_allocation_after(n);
        long failed_before = failed_allocations();
        m3g_status st = m3g_object_find(root.obj(), 169, &found);
        bool failed = failed_allocations() != failed_before;
        stop_failing_allocations();
        if (!failed) {
            ASSERT_EQ(st, M3G_OK);
            break;
        }
        EXPECT_EQ(st, M3G_NO_MEMORY) << "allocation " << n << " failed";
        EXPECT_EQ(found, nullptr);
    }
    EXPECT_GE(n, 1) << "the walk allocated nothing: the test does not reach the failure";
    ASSERT_NE(found, nullptr);
    EXPECT_EQ(m3g_object_get_user_id(found), 169);
    // Not found is M3G_OK with NULL.
    found = root.obj();
    EXPECT_EQ(m3g_object_find(root.obj(), 7, &found), M3G_OK);
    EXPECT_EQ(found, nullptr);
    EXPECT_EQ(m3g_object_find(root.obj(), 7, nullptr), M3G_NULL_POINTER);
}

/* ---- KeyframeSequence ---------------------------------------------------- */

TEST_F(ReasonTest, KeyframeSequenceCreate) {
    Ref<m3g_keyframe_sequence> ks;
    expect(m3g_keyframe_sequence_create_ex(1, 1, M3G_LINEAR, nullptr, &why), M3G_NULL_POINTER,
           M3G_REASON_OUT_NULL);
    expect(m3g_keyframe_sequence_create_ex(0, 1, M3G_LINEAR, ks.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_KEYFRAME_COUNT);
    expect(m3g_keyframe_sequence_create_ex(1, 0, M3G_LINEAR, ks.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_KEYFRAME_COMPONENTS);
    expect(m3g_keyframe_sequence_create_ex(1, 1, M3G_STEP + 1, ks.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_KEYFRAME_INTERPOLATION);
    expect(m3g_keyframe_sequence_create_ex(1, 3, M3G_SLERP, ks.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_KEYFRAME_QUATERNION);
    // INT_MAX keys of INT_MAX floats exceed any address space (2^62 floats).
    expect(m3g_keyframe_sequence_create_ex(INT_MAX, INT_MAX, M3G_LINEAR, ks.out(), &why),
           M3G_NO_MEMORY, M3G_REASON_KEYFRAME_TOO_LARGE);
    fail_allocation_after(0);
    expect(m3g_keyframe_sequence_create_ex(2, 3, M3G_LINEAR, ks.out(), &why), M3G_NO_MEMORY,
           M3G_REASON_NO_MEMORY);
    stop_failing_allocations();
    EXPECT_EQ(ks.get(), nullptr);
    expect_ok(m3g_keyframe_sequence_create_ex(2, 3, M3G_LINEAR, ks.out(), &why));
    EXPECT_NE(ks.get(), nullptr);
}

TEST_F(ReasonTest, KeyframeSequenceSetters) {
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 3, M3G_LINEAR);
    const float v[3] = {1, 2, 3};
    float out[3];
    int time = 0;
    expect(m3g_keyframe_sequence_set_keyframe_ex(ks, 0, 0, nullptr, 3, &why), M3G_NULL_POINTER,
           M3G_REASON_KEYFRAME_VALUE_NULL);
    expect(m3g_keyframe_sequence_set_keyframe_ex(ks, 0, 0, v, 2, &why), M3G_INVALID_VALUE,
           M3G_REASON_KEYFRAME_VALUE_SHORT);
    expect(m3g_keyframe_sequence_set_keyframe_ex(ks, 0, -1, v, 3, &why), M3G_INVALID_VALUE,
           M3G_REASON_KEYFRAME_TIME);
    expect(m3g_keyframe_sequence_set_keyframe_ex(ks, 2, 0, v, 3, &why), M3G_INVALID_INDEX,
           M3G_REASON_KEYFRAME_INDEX);
    expect_ok(m3g_keyframe_sequence_set_keyframe_ex(ks, 1, 10, v, 3, &why));
    expect(m3g_keyframe_sequence_get_keyframe_ex(ks, -1, out, 3, &time, &why), M3G_INVALID_INDEX,
           M3G_REASON_KEYFRAME_INDEX);
    expect(m3g_keyframe_sequence_get_keyframe_ex(ks, 1, out, 2, &time, &why), M3G_INVALID_VALUE,
           M3G_REASON_KEYFRAME_VALUE_SHORT);
    expect_ok(m3g_keyframe_sequence_get_keyframe_ex(ks, 1, out, 3, &time, &why));
    EXPECT_EQ(time, 10);
    expect(m3g_keyframe_sequence_set_valid_range_ex(ks, 0, 2, &why), M3G_INVALID_INDEX,
           M3G_REASON_VALID_RANGE);
    expect(m3g_keyframe_sequence_set_valid_range_ex(ks, -1, 1, &why), M3G_INVALID_INDEX,
           M3G_REASON_VALID_RANGE);
    expect_ok(m3g_keyframe_sequence_set_valid_range_ex(ks, 1, 0, &why));
    expect(m3g_keyframe_sequence_set_duration_ex(ks, 0, &why), M3G_INVALID_VALUE,
           M3G_REASON_DURATION);
    expect_ok(m3g_keyframe_sequence_set_duration_ex(ks, 1, &why));
    expect(m3g_keyframe_sequence_set_repeat_mode_ex(ks, M3G_LINEAR, &why), M3G_INVALID_VALUE,
           M3G_REASON_REPEAT_MODE);
    expect_ok(m3g_keyframe_sequence_set_repeat_mode_ex(ks, M3G_LOOP, &why));
}

/* Object3D.animate: which check an invalid KeyframeSequence failed
 * (include/m3g/keyframe_sequence.h: times in valid-range order never
 * decrease, the last valid time is at most the duration, LOOP needs a
 * duration). Each sequence is reached from a Group through a track with a
 * controller. */
TEST_F(ReasonTest, AnimateNamesTheInvalidSequencesCheck) {
    struct Case {
        int t0, t1, duration, mode;
        m3g_reason reason;
    };
    const Case cases[] = {
        {10, 5, 20, M3G_CONSTANT, M3G_REASON_ANIMATE_TIMES_DECREASE},
        {0, 30, 20, M3G_CONSTANT, M3G_REASON_ANIMATE_PAST_DURATION},
        {0, 0, 0, M3G_LOOP, M3G_REASON_ANIMATE_LOOP_NO_DURATION},
        {0, 10, 20, M3G_LOOP, M3G_REASON_NONE},
    };
    for (const Case &c : cases) {
        Ref<m3g_group> g = make_group();
        Ref<m3g_keyframe_sequence> ks = make_seq(2, 3, M3G_LINEAR);
        Ref<m3g_animation_controller> ctrl = make_controller();
        key(ks, 0, c.t0, {0, 0, 0});
        key(ks, 1, c.t1, {1, 1, 1});
        if (c.duration > 0) expect_ok(m3g_keyframe_sequence_set_duration_ex(ks, c.duration, &why));
        expect_ok(m3g_keyframe_sequence_set_repeat_mode_ex(ks, c.mode, &why));
        Ref<m3g_animation_track> t = make_track(ks, M3G_TRANSLATION, ctrl);
        expect_ok(m3g_object_add_animation_track_ex(g.obj(), t, &why));
        int32_t validity = -3;
        m3g_status st = m3g_object_animate_ex(g.obj(), 5, &validity, &why);
        if (c.reason == M3G_REASON_NONE)
            expect_ok(st);
        else
            expect(st, M3G_INVALID_OPERATION, c.reason);
        /* the reason is kept while the sequence is unchanged */
        st = m3g_object_animate_ex(g.obj(), 6, &validity, &why);
        if (c.reason == M3G_REASON_NONE)
            expect_ok(st);
        else
            expect(st, M3G_INVALID_OPERATION, c.reason);
    }
}

/* ---- VertexArray --------------------------------------------------------- */

TEST_F(ReasonTest, VertexArrayCreate) {
    Ref<m3g_vertex_array> va;
    expect(m3g_vertex_array_create_ex(1, 2, 1, nullptr, &why), M3G_NULL_POINTER,
           M3G_REASON_OUT_NULL);
    expect(m3g_vertex_array_create_ex(0, 2, 1, va.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_VERTEX_COUNT);
    expect(m3g_vertex_array_create_ex(65536, 2, 1, va.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_VERTEX_COUNT);
    expect(m3g_vertex_array_create_ex(1, 1, 1, va.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_VERTEX_COMPONENTS);
    expect(m3g_vertex_array_create_ex(1, 5, 1, va.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_VERTEX_COMPONENTS);
    expect(m3g_vertex_array_create_ex(1, 2, 4, va.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_VERTEX_COMPONENT_SIZE);
    fail_allocation_after(1); // the object itself, then the data
    expect(m3g_vertex_array_create_ex(4, 3, 2, va.out(), &why), M3G_NO_MEMORY,
           M3G_REASON_NO_MEMORY);
    stop_failing_allocations();
    expect_ok(m3g_vertex_array_create_ex(4, 3, 2, va.out(), &why));
}

TEST_F(ReasonTest, VertexArraySetAndGet) {
    Ref<m3g_vertex_array> va;
    ASSERT_EQ(m3g_vertex_array_create(4, 3, 1, va.out()), M3G_OK);
    int8_t b[12] = {0};
    int16_t s[12] = {0};
    expect(m3g_vertex_array_set_bytes_ex(va, 0, 1, nullptr, 3, &why), M3G_NULL_POINTER,
           M3G_REASON_VERTEX_VALUES_NULL);
    expect(m3g_vertex_array_set_shorts_ex(va, 0, 1, s, 3, &why), M3G_INVALID_OPERATION,
           M3G_REASON_VERTEX_WRONG_TYPE);
    expect(m3g_vertex_array_get_shorts_ex(va, 0, 1, s, 3, &why), M3G_INVALID_OPERATION,
           M3G_REASON_VERTEX_WRONG_TYPE);
    expect(m3g_vertex_array_set_bytes_ex(va, 0, -1, b, 12, &why), M3G_INVALID_VALUE,
           M3G_REASON_VERTEX_RANGE_COUNT);
    expect(m3g_vertex_array_set_bytes_ex(va, 2, 3, b, 12, &why), M3G_INVALID_INDEX,
           M3G_REASON_VERTEX_RANGE);
    expect(m3g_vertex_array_get_bytes_ex(va, -1, 1, b, 12, &why), M3G_INVALID_INDEX,
           M3G_REASON_VERTEX_RANGE);
    // 2 vertices of 3 components need 6 values.
    expect(m3g_vertex_array_set_bytes_ex(va, 0, 2, b, 5, &why), M3G_INVALID_VALUE,
           M3G_REASON_VERTEX_VALUES_SHORT);
    expect(m3g_vertex_array_get_bytes_ex(va, 0, 2, b, 5, &why), M3G_INVALID_VALUE,
           M3G_REASON_VERTEX_VALUES_SHORT);
    expect_ok(m3g_vertex_array_set_bytes_ex(va, 0, 2, b, 6, &why));
    expect_ok(m3g_vertex_array_get_bytes_ex(va, 0, 4, b, 12, &why));
}

/* ---- VertexBuffer -------------------------------------------------------- */

TEST_F(ReasonTest, VertexBufferArrays) {
    Ref<m3g_vertex_buffer> vb;
    ASSERT_EQ(m3g_vertex_buffer_create(vb.out()), M3G_OK);
    Ref<m3g_vertex_array> p3, p2, n4, c3s, t2, t4, other;
    ASSERT_EQ(m3g_vertex_array_create(4, 3, 2, p3.out()), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_create(4, 2, 2, p2.out()), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_create(4, 4, 1, n4.out()), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_create(4, 3, 2, c3s.out()), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_create(4, 2, 2, t2.out()), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_create(4, 4, 2, t4.out()), M3G_OK);
    ASSERT_EQ(m3g_vertex_array_create(5, 3, 2, other.out()), M3G_OK);
    Ref<m3g_group> g = make_group();
    m3g_vertex_array *not_array = (m3g_vertex_array *)g.get();
    const float bias[3] = {0, 0, 0};

    expect(m3g_vertex_buffer_set_positions_ex(vb, not_array, 1, nullptr, 0, &why),
           M3G_INVALID_VALUE, M3G_REASON_NOT_VERTEX_ARRAY);
    expect(m3g_vertex_buffer_set_positions_ex(vb, p2, 1, nullptr, 0, &why), M3G_INVALID_VALUE,
           M3G_REASON_POSITIONS_COMPONENTS);
    expect(m3g_vertex_buffer_set_positions_ex(vb, p3, 1, bias, 2, &why), M3G_INVALID_VALUE,
           M3G_REASON_POSITIONS_BIAS);
    expect_ok(m3g_vertex_buffer_set_positions_ex(vb, p3, 1, bias, 3, &why));
    expect(m3g_vertex_buffer_set_normals_ex(vb, n4, &why), M3G_INVALID_VALUE,
           M3G_REASON_NORMALS_COMPONENTS);
    expect(m3g_vertex_buffer_set_normals_ex(vb, other, &why), M3G_INVALID_VALUE,
           M3G_REASON_VERTEX_COUNT_DIFFERS);
    expect(m3g_vertex_buffer_set_colors_ex(vb, c3s, &why), M3G_INVALID_VALUE,
           M3G_REASON_COLORS_FORMAT);
    expect(m3g_vertex_buffer_set_tex_coords_ex(vb, M3G_NUM_TEXTURE_UNITS, t2, 1, nullptr, 0,
                                               &why),
           M3G_INVALID_INDEX, M3G_REASON_TEXTURE_UNIT);
    expect(m3g_vertex_buffer_set_tex_coords_ex(vb, 0, t4, 1, nullptr, 0, &why),
           M3G_INVALID_VALUE, M3G_REASON_TEX_COORDS_COMPONENTS);
    expect(m3g_vertex_buffer_set_tex_coords_ex(vb, 0, t2, 1, bias, 1, &why), M3G_INVALID_VALUE,
           M3G_REASON_TEX_COORDS_BIAS);
    expect_ok(m3g_vertex_buffer_set_tex_coords_ex(vb, 0, t2, 1, bias, 2, &why));

    m3g_vertex_array *got = nullptr;
    float sb[4];
    expect(m3g_vertex_buffer_get_positions_ex(vb, sb, 4, nullptr, &why), M3G_NULL_POINTER,
           M3G_REASON_OUT_NULL);
    expect(m3g_vertex_buffer_get_positions_ex(vb, sb, 3, &got, &why), M3G_INVALID_VALUE,
           M3G_REASON_SCALE_BIAS_SHORT);
    expect_ok(m3g_vertex_buffer_get_positions_ex(vb, sb, 4, &got, &why));
    EXPECT_EQ(got, p3.get());
    expect(m3g_vertex_buffer_get_tex_coords_ex(vb, -1, sb, 4, &got, &why), M3G_INVALID_INDEX,
           M3G_REASON_TEXTURE_UNIT);
    expect(m3g_vertex_buffer_get_tex_coords_ex(vb, 0, sb, 4, nullptr, &why), M3G_NULL_POINTER,
           M3G_REASON_OUT_NULL);
    // 2 components: scale and two biases.
    expect(m3g_vertex_buffer_get_tex_coords_ex(vb, 0, sb, 2, &got, &why), M3G_INVALID_VALUE,
           M3G_REASON_SCALE_BIAS_SHORT);
    expect_ok(m3g_vertex_buffer_get_tex_coords_ex(vb, 0, sb, 3, &got, &why));
    EXPECT_EQ(got, t2.get());
}

/* ---- TriangleStripArray -------------------------------------------------- */

TEST_F(ReasonTest, TriangleStripArrayImplicit) {
    Ref<m3g_triangle_strip_array> t;
    const int32_t ok[] = {3, 4};
    const int32_t short_strip[] = {3, 2};
    expect(m3g_triangle_strip_array_create_implicit_ex(0, ok, 2, nullptr, &why),
           M3G_NULL_POINTER, M3G_REASON_OUT_NULL);
    expect(m3g_triangle_strip_array_create_implicit_ex(0, nullptr, 2, t.out(), &why),
           M3G_NULL_POINTER, M3G_REASON_STRIP_LENGTHS_NULL);
    expect(m3g_triangle_strip_array_create_implicit_ex(0, ok, 0, t.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_STRIP_LENGTHS_EMPTY);
    expect(m3g_triangle_strip_array_create_implicit_ex(0, short_strip, 2, t.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_STRIP_TOO_SHORT);
    expect(m3g_triangle_strip_array_create_implicit_ex(-1, ok, 2, t.out(), &why),
           M3G_INVALID_INDEX, M3G_REASON_STRIP_FIRST_INDEX);
    // 65530 + 7 indices: the last one would be 65536.
    expect(m3g_triangle_strip_array_create_implicit_ex(65530, ok, 2, t.out(), &why),
           M3G_INVALID_INDEX, M3G_REASON_STRIP_FIRST_INDEX);
    fail_allocation_after(0);
    expect(m3g_triangle_strip_array_create_implicit_ex(0, ok, 2, t.out(), &why), M3G_NO_MEMORY,
           M3G_REASON_NO_MEMORY);
    stop_failing_allocations();
    expect_ok(m3g_triangle_strip_array_create_implicit_ex(65529, ok, 2, t.out(), &why));
}

TEST_F(ReasonTest, TriangleStripArrayExplicit) {
    Ref<m3g_triangle_strip_array> t;
    const int32_t len[] = {3};
    const int32_t idx[] = {0, 1, 2};
    const int32_t bad[] = {0, 65536, 2};
    expect(m3g_triangle_strip_array_create_explicit_ex(idx, 3, nullptr, 1, t.out(), &why),
           M3G_NULL_POINTER, M3G_REASON_STRIP_LENGTHS_NULL);
    expect(m3g_triangle_strip_array_create_explicit_ex(nullptr, 3, len, 1, t.out(), &why),
           M3G_NULL_POINTER, M3G_REASON_STRIP_INDICES_NULL);
    expect(m3g_triangle_strip_array_create_explicit_ex(idx, 2, len, 1, t.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_STRIP_INDICES_SHORT);
    expect(m3g_triangle_strip_array_create_explicit_ex(bad, 3, len, 1, t.out(), &why),
           M3G_INVALID_INDEX, M3G_REASON_STRIP_INDEX);
    // The object, the lengths, then the indices: fail the last.
    fail_allocation_after(2);
    expect(m3g_triangle_strip_array_create_explicit_ex(idx, 3, len, 1, t.out(), &why),
           M3G_NO_MEMORY, M3G_REASON_NO_MEMORY);
    stop_failing_allocations();
    EXPECT_EQ(t.get(), nullptr);
    expect_ok(m3g_triangle_strip_array_create_explicit_ex(idx, 3, len, 1, t.out(), &why));
}

/* ---- Mesh, SkinnedMesh, MorphingMesh ------------------------------------- */

class MeshReasonTest : public ReasonTest {
protected:
    void SetUp() override {
        ReasonTest::SetUp();
        const int32_t len[] = {3};
        ASSERT_EQ(m3g_vertex_buffer_create(vb.out()), M3G_OK);
        ASSERT_EQ(m3g_triangle_strip_array_create_implicit(0, len, 1, strip.out()), M3G_OK);
        ASSERT_EQ(m3g_appearance_create(ap.out()), M3G_OK);
        ib[0] = ib[1] = (m3g_index_buffer *)strip.get();
        aps[0] = ap.get();
    }
    // Released before the base class counts the live blocks.
    void TearDown() override {
        vb.reset();
        strip.reset();
        ap.reset();
        ReasonTest::TearDown();
    }
    Ref<m3g_vertex_buffer> vb;
    Ref<m3g_triangle_strip_array> strip;
    Ref<m3g_appearance> ap;
    m3g_index_buffer *ib[2] = {};
    m3g_appearance *aps[1] = {};
};

TEST_F(MeshReasonTest, Mesh) {
    Ref<m3g_mesh> m;
    m3g_index_buffer *with_null[2] = {ib[0], nullptr};
    expect(m3g_mesh_create_ex(vb, ib, 1, nullptr, 0, nullptr, &why), M3G_NULL_POINTER,
           M3G_REASON_OUT_NULL);
    expect(m3g_mesh_create_ex(nullptr, ib, 1, nullptr, 0, m.out(), &why), M3G_NULL_POINTER,
           M3G_REASON_MESH_VERTICES_NULL);
    expect(m3g_mesh_create_ex(vb, nullptr, 1, nullptr, 0, m.out(), &why), M3G_NULL_POINTER,
           M3G_REASON_MESH_SUBMESHES_NULL);
    expect(m3g_mesh_create_ex(vb, with_null, 2, nullptr, 0, m.out(), &why), M3G_NULL_POINTER,
           M3G_REASON_MESH_SUBMESH_NULL);
    expect(m3g_mesh_create_ex(vb, ib, 0, nullptr, 0, m.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_MESH_SUBMESHES_EMPTY);
    // Two submeshes, one appearance.
    expect(m3g_mesh_create_ex(vb, ib, 2, aps, 1, m.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_MESH_APPEARANCES_SHORT);
    // An Appearance where the vertex buffer goes: the plain meaning.
    expect(m3g_mesh_create_ex((m3g_vertex_buffer *)ap.get(), ib, 1, nullptr, 0, m.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_INVALID_VALUE);
    EXPECT_EQ(m.get(), nullptr);
    fail_allocation_after(0);
    expect(m3g_mesh_create_ex(vb, ib, 1, aps, 1, m.out(), &why), M3G_NO_MEMORY,
           M3G_REASON_NO_MEMORY);
    stop_failing_allocations();
    expect_ok(m3g_mesh_create_ex(vb, ib, 2, nullptr, 0, m.out(), &why));
    EXPECT_NE(m.get(), nullptr);
}

TEST_F(MeshReasonTest, SkinnedMesh) {
    Ref<m3g_skinned_mesh> m;
    Ref<m3g_group> g = make_group(), parent = make_group(), child = make_group();
    Ref<m3g_world> w = make_world();
    ASSERT_EQ(m3g_group_add_child(parent, M3G_NODE(child.get())), M3G_OK);
    expect(m3g_skinned_mesh_create_ex(vb, ib, 1, nullptr, 0, g, nullptr, &why),
           M3G_NULL_POINTER, M3G_REASON_OUT_NULL);
    expect(m3g_skinned_mesh_create_ex(vb, ib, 1, nullptr, 0, nullptr, m.out(), &why),
           M3G_NULL_POINTER, M3G_REASON_SKELETON_NULL);
    // The Mesh checks come before those of the skeleton.
    expect(m3g_skinned_mesh_create_ex(nullptr, ib, 1, nullptr, 0, (m3g_group *)w.get(), m.out(),
                                      &why),
           M3G_NULL_POINTER, M3G_REASON_MESH_VERTICES_NULL);
    expect(m3g_skinned_mesh_create_ex(vb, ib, 0, nullptr, 0, g, m.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_MESH_SUBMESHES_EMPTY);
    expect(m3g_skinned_mesh_create_ex(vb, ib, 1, nullptr, 0, (m3g_group *)w.get(), m.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_SKELETON_WORLD);
    expect(m3g_skinned_mesh_create_ex(vb, ib, 1, nullptr, 0, child, m.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_SKELETON_HAS_PARENT);
    EXPECT_EQ(m.get(), nullptr);
    fail_allocation_after(0);
    expect(m3g_skinned_mesh_create_ex(vb, ib, 1, nullptr, 0, g, m.out(), &why), M3G_NO_MEMORY,
           M3G_REASON_NO_MEMORY);
    stop_failing_allocations();
    expect_ok(m3g_skinned_mesh_create_ex(vb, ib, 1, nullptr, 0, g, m.out(), &why));
    // The skeleton now has the mesh as parent: a second mesh cannot take it.
    Ref<m3g_skinned_mesh> m2;
    expect(m3g_skinned_mesh_create_ex(vb, ib, 1, nullptr, 0, g, m2.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_SKELETON_HAS_PARENT);
}

TEST_F(MeshReasonTest, MorphingMesh) {
    Ref<m3g_morphing_mesh> m;
    m3g_vertex_buffer *targets[1] = {vb.get()};
    m3g_vertex_buffer *null_target[1] = {nullptr};
    expect(m3g_morphing_mesh_create_ex(vb, targets, 1, ib, 1, nullptr, 0, nullptr, &why),
           M3G_NULL_POINTER, M3G_REASON_OUT_NULL);
    expect(m3g_morphing_mesh_create_ex(vb, nullptr, 1, ib, 1, nullptr, 0, m.out(), &why),
           M3G_NULL_POINTER, M3G_REASON_MORPH_TARGETS_NULL);
    expect(m3g_morphing_mesh_create_ex(vb, null_target, 1, ib, 1, nullptr, 0, m.out(), &why),
           M3G_NULL_POINTER, M3G_REASON_MORPH_TARGET_NULL);
    expect(m3g_morphing_mesh_create_ex(vb, targets, 1, nullptr, 1, nullptr, 0, m.out(), &why),
           M3G_NULL_POINTER, M3G_REASON_MESH_SUBMESHES_NULL);
    // Both empty: the submeshes are checked first.
    expect(m3g_morphing_mesh_create_ex(vb, targets, 0, ib, 0, nullptr, 0, m.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_MESH_SUBMESHES_EMPTY);
    expect(m3g_morphing_mesh_create_ex(vb, targets, 0, ib, 1, nullptr, 0, m.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_MORPH_TARGETS_EMPTY);
    EXPECT_EQ(m.get(), nullptr);
    fail_allocation_after(0);
    expect(m3g_morphing_mesh_create_ex(vb, targets, 1, ib, 1, nullptr, 0, m.out(), &why),
           M3G_NO_MEMORY, M3G_REASON_NO_MEMORY);
    stop_failing_allocations();
    expect_ok(m3g_morphing_mesh_create_ex(vb, targets, 1, ib, 1, nullptr, 0, m.out(), &why));
}

/* ---- Texture2D ----------------------------------------------------------- */

TEST_F(ReasonTest, Texture2DImage) {
    Ref<m3g_image2d> pow2, odd;
    ASSERT_EQ(m3g_image2d_create(M3G_RGB, 4, 8, pow2.out()), M3G_OK);
    ASSERT_EQ(m3g_image2d_create(M3G_RGB, 3, 4, odd.out()), M3G_OK);
    Ref<m3g_group> g = make_group();
    Ref<m3g_texture2d> t;
    expect(m3g_texture2d_create_ex(pow2, nullptr, &why), M3G_NULL_POINTER, M3G_REASON_OUT_NULL);
    expect(m3g_texture2d_create_ex(nullptr, t.out(), &why), M3G_NULL_POINTER,
           M3G_REASON_IMAGE_NULL);
    expect(m3g_texture2d_create_ex((m3g_image2d *)g.get(), t.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_TEXTURE_NOT_IMAGE);
    expect(m3g_texture2d_create_ex(odd, t.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_TEXTURE_IMAGE_SIZE);
    fail_allocation_after(0);
    expect(m3g_texture2d_create_ex(pow2, t.out(), &why), M3G_NO_MEMORY, M3G_REASON_NO_MEMORY);
    stop_failing_allocations();
    expect_ok(m3g_texture2d_create_ex(pow2, t.out(), &why));
    expect(m3g_texture2d_set_image_ex(t, odd, &why), M3G_INVALID_VALUE,
           M3G_REASON_TEXTURE_IMAGE_SIZE);
    expect(m3g_texture2d_set_image_ex(t, nullptr, &why), M3G_NULL_POINTER,
           M3G_REASON_IMAGE_NULL);
    EXPECT_EQ(m3g_texture2d_get_image(t), pow2.get());
    expect_ok(m3g_texture2d_set_image_ex(t, pow2, &why));
}

TEST_F(ReasonTest, Texture2DModes) {
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create(M3G_RGB, 2, 2, img.out()), M3G_OK);
    Ref<m3g_texture2d> t;
    ASSERT_EQ(m3g_texture2d_create(img, t.out()), M3G_OK);
    expect(m3g_texture2d_set_blending_ex(t, M3G_FUNC_ADD - 1, &why), M3G_INVALID_VALUE,
           M3G_REASON_TEXTURE_BLENDING);
    expect_ok(m3g_texture2d_set_blending_ex(t, M3G_FUNC_REPLACE, &why));
    expect(m3g_texture2d_set_wrapping_ex(t, M3G_WRAP_CLAMP, 0, &why), M3G_INVALID_VALUE,
           M3G_REASON_TEXTURE_WRAPPING);
    expect_ok(m3g_texture2d_set_wrapping_ex(t, M3G_WRAP_CLAMP, M3G_WRAP_REPEAT, &why));
    expect(m3g_texture2d_set_filtering_ex(t, 0, M3G_FILTER_LINEAR, &why), M3G_INVALID_VALUE,
           M3G_REASON_TEXTURE_LEVEL_FILTER);
    expect(m3g_texture2d_set_filtering_ex(t, M3G_FILTER_LINEAR, M3G_FILTER_BASE_LEVEL, &why),
           M3G_INVALID_VALUE, M3G_REASON_TEXTURE_IMAGE_FILTER);
    expect_ok(m3g_texture2d_set_filtering_ex(t, M3G_FILTER_LINEAR, M3G_FILTER_NEAREST, &why));
}

/* ---- Image2D ------------------------------------------------------------- */

TEST_F(ReasonTest, Image2DConstructors) {
    Ref<m3g_image2d> img;
    const uint8_t px[12] = {0};
    const uint32_t argb[4] = {0};
    const uint8_t pal[6] = {0};     // 2 RGB entries
    const uint8_t idx_ok[4] = {0, 1, 1, 0};
    const uint8_t idx_bad[4] = {0, 2, 1, 0};
    expect(m3g_image2d_create_ex(M3G_RGB, 2, 2, nullptr, &why), M3G_NULL_POINTER,
           M3G_REASON_OUT_NULL);
    expect(m3g_image2d_create_ex(95, 2, 2, img.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_IMAGE_FORMAT);
    expect(m3g_image2d_create_ex(M3G_RGB, 0, 2, img.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_IMAGE_SIZE);
    // 32768^2 RGBA pixels are 2^32 bytes.
    expect(m3g_image2d_create_ex(M3G_RGBA, 32768, 32768, img.out(), &why), M3G_INVALID_VALUE,
           M3G_REASON_IMAGE_TOO_LARGE);
    fail_allocation_after(1); // the object, then the pixels
    expect(m3g_image2d_create_ex(M3G_RGB, 2, 2, img.out(), &why), M3G_NO_MEMORY,
           M3G_REASON_NO_MEMORY);
    stop_failing_allocations();
    expect_ok(m3g_image2d_create_ex(M3G_RGB, 2, 2, img.out(), &why));

    expect(m3g_image2d_create_from_pixels_ex(M3G_RGB, 2, 2, nullptr, 12, img.out(), &why),
           M3G_NULL_POINTER, M3G_REASON_IMAGE_NULL);
    expect(m3g_image2d_create_from_pixels_ex(M3G_RGB, 2, 2, px, 11, img.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_IMAGE_PIXELS_SHORT);
    expect(m3g_image2d_create_from_pixels_ex(99 + 2, 2, 2, px, 12, img.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_IMAGE_FORMAT);
    expect_ok(m3g_image2d_create_from_pixels_ex(M3G_RGB, 2, 2, px, 12, img.out(), &why));

    expect(m3g_image2d_create_from_argb_ex(M3G_RGB, 2, 2, nullptr, 4, img.out(), &why),
           M3G_NULL_POINTER, M3G_REASON_IMAGE_NULL);
    expect(m3g_image2d_create_from_argb_ex(M3G_RGB, 2, 2, argb, 3, img.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_IMAGE_ARGB_SHORT);
    expect_ok(m3g_image2d_create_from_argb_ex(M3G_RGB, 2, 2, argb, 4, img.out(), &why));

    expect(m3g_image2d_create_from_palette_ex(M3G_RGB, 2, 2, nullptr, 6, idx_ok, 4, img.out(),
                                              &why),
           M3G_NULL_POINTER, M3G_REASON_IMAGE_PALETTE_NULL);
    expect(m3g_image2d_create_from_palette_ex(M3G_RGB, 2, 2, pal, 6, nullptr, 4, img.out(), &why),
           M3G_NULL_POINTER, M3G_REASON_IMAGE_NULL);
    // 5 bytes: fewer than 256 entries and not a whole number of 3-byte ones.
    expect(m3g_image2d_create_from_palette_ex(M3G_RGB, 2, 2, pal, 5, idx_ok, 4, img.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_IMAGE_PALETTE_LENGTH);
    expect(m3g_image2d_create_from_palette_ex(M3G_RGB, 2, 2, pal, 6, idx_ok, 3, img.out(), &why),
           M3G_INVALID_VALUE, M3G_REASON_IMAGE_INDICES_SHORT);
    expect(m3g_image2d_create_from_palette_ex(M3G_RGB, 2, 2, pal, 6, idx_bad, 4, img.out(),
                                              &why),
           M3G_INVALID_VALUE, M3G_REASON_IMAGE_INDEX_PAST_PALETTE);
    expect_ok(m3g_image2d_create_from_palette_ex(M3G_RGB, 2, 2, pal, 6, idx_ok, 4, img.out(),
                                                 &why));
}

TEST_F(ReasonTest, Image2DSet) {
    Ref<m3g_image2d> mut, fixed;
    const uint8_t px[12] = {0};
    ASSERT_EQ(m3g_image2d_create(M3G_RGB, 2, 2, mut.out()), M3G_OK);
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, px, 12, fixed.out()), M3G_OK);
    expect(m3g_image2d_set_ex(mut, 0, 0, 1, 1, nullptr, 3, &why), M3G_NULL_POINTER,
           M3G_REASON_IMAGE_NULL);
    expect(m3g_image2d_set_ex(fixed, 0, 0, 1, 1, px, 3, &why), M3G_INVALID_OPERATION,
           M3G_REASON_IMAGE_IMMUTABLE);
    expect(m3g_image2d_set_ex(mut, 1, 0, 2, 1, px, 12, &why), M3G_INVALID_VALUE,
           M3G_REASON_IMAGE_REGION);
    expect(m3g_image2d_set_ex(mut, 0, 0, 0, 1, px, 12, &why), M3G_INVALID_VALUE,
           M3G_REASON_IMAGE_REGION);
    // 2 x 1 RGB pixels need 6 bytes.
    expect(m3g_image2d_set_ex(mut, 0, 1, 2, 1, px, 5, &why), M3G_INVALID_VALUE,
           M3G_REASON_IMAGE_REGION_SHORT);
    expect_ok(m3g_image2d_set_ex(mut, 0, 1, 2, 1, px, 6, &why));
}

} // namespace
