/*
 * KeyframeSequence (spec semantics §1 and the worked tables of §9;
 * include/m3g/keyframe_sequence.h). Sampling goes through
 * m3g_keyframe_sequence_sample; every expected value is worked from the §1.4 /
 * §1.5 formulas in the comment next to it (and agrees with §9 where §9 has
 * the case).
 */
#include "m3g_test_util.h"

using namespace m3gtest;

namespace {

class KeyframeSequenceTest : public M3GTest {};

const int32_t INF = M3G_VALIDITY_INFINITE;

/* Unit quaternion of `angle` degrees about +z: (0, 0, sin(a/2), cos(a/2)). */
std::vector<float> qz(double angle) {
    double h = angle * kPi / 360.0;
    return {0.0f, 0.0f, (float)std::sin(h), (float)std::cos(h)};
}

void expect_quat(const std::vector<float> &got, const std::vector<float> &want, float tol,
                 const char *what) {
    ASSERT_EQ(got.size(), 4u);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], tol) << what << " component " << i;
}

/* ---- construction ----------------------------------------------------------- */

TEST_F(KeyframeSequenceTest, ConstructorErrors) {
    m3g_keyframe_sequence *ks = nullptr;
    EXPECT_EQ(m3g_keyframe_sequence_create(0, 1, M3G_LINEAR, &ks), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_create(-1, 1, M3G_LINEAR, &ks), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_create(1, 0, M3G_LINEAR, &ks), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_create(1, -3, M3G_LINEAR, &ks), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_create(1, 1, 175, &ks), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_create(1, 1, 181, &ks), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_create(1, 1, M3G_CONSTANT, &ks), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_create(1, 3, M3G_SLERP, &ks), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_create(1, 5, M3G_SLERP, &ks), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_create(1, 1, M3G_SQUAD, &ks), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_create(1, 3, M3G_SQUAD, &ks), M3G_INVALID_VALUE);
    EXPECT_EQ(live_blocks(), 0); // nothing half-built left behind
}

/* ---- construction with counts too large for memory ------------------------------ */

/* Blocks of at least this many bytes are refused by the test allocator, so no
 * test below ever gets (or zero-fills) a big block from the machine. */
const size_t kRefuseFrom = size_t(64) << 20;

TEST_F(KeyframeSequenceTest, HugeCountsAskForTheBigBlockFirst) {
    // The case: 548118372 keys of 69 components. times would be
    // 548118372 * 4 = 2,192,473,488 bytes, values 548118372 * 69 * 4 =
    // 151,280,670,672 bytes. values is asked for first and refused, so times is
    // never asked for (nothing zero-filled before the failure). With a 32-bit
    // size_t (ARM) the total does not even fit the address space, and nothing
    // is asked for at all.
    ScopedAllocRequestLog log(kRefuseFrom);
    m3g_keyframe_sequence *ks = reinterpret_cast<m3g_keyframe_sequence *>(1);
    EXPECT_EQ(m3g_keyframe_sequence_create(548118372, 69, M3G_SPLINE, &ks), M3G_NO_MEMORY);
    EXPECT_EQ(ks, nullptr);
    for (size_t i = 0; i < log.sizes().size(); ++i) {
        SCOPED_TRACE(i);
        if (log.sizes()[i] >= kRefuseFrom) {
            EXPECT_EQ(log.sizes()[i], (size_t)548118372 * 69 * sizeof(float)) << "values first";
            EXPECT_EQ(i + 1, log.sizes().size()) << "nothing asked for after the refusal";
        }
    }
    if (sizeof(size_t) >= 8) {
        ASSERT_GE(log.sizes().size(), 1u);
        EXPECT_EQ(log.sizes().back(), (size_t)548118372 * 69 * sizeof(float));
    }
    EXPECT_EQ(live_blocks(), 0);
}

TEST_F(KeyframeSequenceTest, ValuesRefusedBeforeTimesIsAllocated) {
    // 10,000,000 keys of 3: values 120,000,000 bytes (refused), times
    // 40,000,000 (would be granted): a times-first order would zero-fill 40 MB
    // and then fail. The whole footprint (times, values, range times and
    // 4-float records: 10^7 * (4 + 12 + 4 + 16) = 360 MB) fits 32 bits too.
    ScopedAllocRequestLog log(size_t(100) << 20);
    m3g_keyframe_sequence *ks = nullptr;
    EXPECT_EQ(m3g_keyframe_sequence_create(10000000, 3, M3G_LINEAR, &ks), M3G_NO_MEMORY);
    EXPECT_EQ(ks, nullptr);
    for (size_t i = 0; i < log.sizes().size(); ++i)
        EXPECT_NE(log.sizes()[i], (size_t)40000000) << "times asked for (request " << i << ")";
    ASSERT_GE(log.sizes().size(), 1u);
    EXPECT_EQ(log.sizes().back(), (size_t)120000000);
    EXPECT_FALSE(log.granted().back());
    EXPECT_EQ(live_blocks(), 0);
}

TEST_F(KeyframeSequenceTest, FootprintBeyondTheAddressSpaceIsRefusedUpFront) {
    // SPLINE records are 1 + 3C floats a key. C = 700,000,000 keeps that below
    // INT_MAX (2,100,000,001), yet INT_MAX keys of it need about
    // 2^31 * 4 * (C + 3C + 1) > 2^63 bytes; C = INT_MAX makes the record size
    // itself overflow an int. Both are refused before any request.
    ScopedAllocRequestLog log(kRefuseFrom);
    m3g_keyframe_sequence *ks = nullptr;
    EXPECT_EQ(m3g_keyframe_sequence_create(INT32_MAX, 700000000, M3G_SPLINE, &ks), M3G_NO_MEMORY);
    EXPECT_EQ(m3g_keyframe_sequence_create(1, INT32_MAX, M3G_SPLINE, &ks), M3G_NO_MEMORY);
    EXPECT_EQ(m3g_keyframe_sequence_create(INT32_MAX, INT32_MAX, M3G_LINEAR, &ks), M3G_NO_MEMORY);
    EXPECT_EQ(ks, nullptr);
    EXPECT_EQ(log.sizes().size(), 0u) << "first request: " << (log.sizes().empty() ? 0 : log.sizes()[0]);
    EXPECT_EQ(live_blocks(), 0);
}

TEST_F(KeyframeSequenceTest, NormalSizeStillWorksAndEveryFailedBlockIsReleased) {
    // 1000 keys of 3 LINEAR: every allocation of create failing in turn gives
    // M3G_NO_MEMORY with nothing left allocated; then it succeeds.
    long n = 0;
    for (;; ++n) {
        ASSERT_LT(n, 20);
        m3g_keyframe_sequence *ks = nullptr;
        fail_allocation_after(n);
        m3g_status st = m3g_keyframe_sequence_create(1000, 3, M3G_LINEAR, &ks);
        stop_failing_allocations();
        if (st == M3G_OK) {
            ASSERT_NE(ks, nullptr);
            EXPECT_EQ(m3g_keyframe_sequence_get_keyframe_count(ks), 1000);
            float v[3] = {1, 2, 3};
            EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 999, 5, v, 3), M3G_OK);
            m3g_object_unref(M3G_OBJECT(ks));
            break;
        }
        EXPECT_EQ(st, M3G_NO_MEMORY);
        EXPECT_EQ(ks, nullptr);
        EXPECT_EQ(live_blocks(), 0) << "after failing allocation " << n;
    }
    EXPECT_GE(n, 3) << "object, values and times are three allocations";
}

TEST_F(KeyframeSequenceTest, EveryInterpolationAccepted) {
    const int types[] = {M3G_LINEAR, M3G_SLERP, M3G_SPLINE, M3G_SQUAD, M3G_STEP};
    for (int type : types) {
        Ref<m3g_keyframe_sequence> ks = make_seq(2, 4, type);
        EXPECT_EQ(m3g_keyframe_sequence_get_interpolation_type(ks), type);
    }
    // the non-quaternion types take any component count
    for (int type : {M3G_LINEAR, M3G_SPLINE, M3G_STEP}) {
        Ref<m3g_keyframe_sequence> ks = make_seq(1, 7, type);
        EXPECT_EQ(m3g_keyframe_sequence_get_component_count(ks), 7);
    }
}

TEST_F(KeyframeSequenceTest, Defaults) {
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 2, M3G_SPLINE);
    EXPECT_EQ(m3g_keyframe_sequence_get_keyframe_count(ks), 3);
    EXPECT_EQ(m3g_keyframe_sequence_get_component_count(ks), 2);
    EXPECT_EQ(m3g_keyframe_sequence_get_interpolation_type(ks), M3G_SPLINE);
    EXPECT_EQ(m3g_keyframe_sequence_get_duration(ks), 0);
    EXPECT_EQ(m3g_keyframe_sequence_get_repeat_mode(ks), M3G_CONSTANT);
    EXPECT_EQ(m3g_keyframe_sequence_get_valid_range_first(ks), 0);
    EXPECT_EQ(m3g_keyframe_sequence_get_valid_range_last(ks), 2);
    for (int i = 0; i < 3; ++i) {
        float v[2] = {-1, -1};
        int t = -1;
        ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(ks, i, v, 2, &t), M3G_OK);
        EXPECT_EQ(t, 0);
        EXPECT_EQ(v[0], 0.0f);
        EXPECT_EQ(v[1], 0.0f);
    }
    // all keys at 0 with duration 0 is a valid sequence: the value is 0
    EXPECT_VEC_NEAR(sample(ks, 5), 0.0f, 0, 0);
}

/* ---- setKeyframe / getKeyframe -------------------------------------------- */

TEST_F(KeyframeSequenceTest, SetKeyframeErrorOrder) {
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 3, M3G_LINEAR);
    key(ks, 1, 5, {1, 2, 3});
    const float v3[3] = {9, 9, 9};
    // NPE before everything else
    EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 7, -1, nullptr, 0), M3G_NULL_POINTER);
    // then IAE (short value, negative time) before IOOBE
    EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 7, 0, v3, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 7, -1, v3, 3), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 1, -1, v3, 3), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 1, 0, v3, 2), M3G_INVALID_VALUE);
    // then IOOBE
    EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 2, 0, v3, 3), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, -1, 0, v3, 3), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, INT32_MIN, 0, v3, 3), M3G_INVALID_INDEX);
    // key 1 untouched by all of the above
    float v[3];
    int t = -1;
    ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 1, v, 3, &t), M3G_OK);
    EXPECT_EQ(t, 5);
    EXPECT_VEC_NEAR(std::vector<float>(v, v + 3), 0.0f, 1, 2, 3);
}

TEST_F(KeyframeSequenceTest, SetKeyframeIgnoresExtraValues) {
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 2, M3G_LINEAR);
    const float v5[5] = {1, 2, 3, 4, 5};
    ASSERT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 0, 3, v5, 5), M3G_OK);
    float v[4] = {-1, -1, -1, -1};
    int t = -1;
    ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 0, v, 4, &t), M3G_OK);
    EXPECT_EQ(t, 3);
    EXPECT_EQ(v[0], 1.0f);
    EXPECT_EQ(v[1], 2.0f);
    EXPECT_EQ(v[2], -1.0f); // only component_count values are written
    EXPECT_EQ(v[3], -1.0f);
}

TEST_F(KeyframeSequenceTest, SetKeyframeTimeZeroAndMax) {
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    key(ks, 0, 0, {1});
    key(ks, 1, INT32_MAX, {2});
    int t = -1;
    ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 1, nullptr, 0, &t), M3G_OK);
    EXPECT_EQ(t, INT32_MAX);
}

TEST_F(KeyframeSequenceTest, GetKeyframeWithNullValueReturnsTime) {
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 3, M3G_LINEAR);
    key(ks, 1, 42, {1, 2, 3});
    int t = -1;
    ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 1, nullptr, 0, &t), M3G_OK);
    EXPECT_EQ(t, 42);
}

TEST_F(KeyframeSequenceTest, GetKeyframeErrors) {
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 3, M3G_LINEAR);
    key(ks, 0, 7, {1, 2, 3});
    float v[3] = {-1, -1, -1};
    int t = -1;
    EXPECT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 2, v, 3, &t), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_keyframe_sequence_get_keyframe(ks, -1, v, 3, &t), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 2, nullptr, 0, &t), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 0, v, 2, &t), M3G_INVALID_VALUE);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(v[i], -1.0f) << "written on error";
}

TEST_F(KeyframeSequenceTest, SlerpAndSquadKeysAreNormalised) {
    // |(0,0,2,2)| = 2 sqrt2 -> (0,0,0.707107,0.707107)  (§9)
    for (int type : {M3G_SLERP, M3G_SQUAD}) {
        Ref<m3g_keyframe_sequence> ks = make_seq(1, 4, type);
        key(ks, 0, 0, {0, 0, 2, 2});
        float v[4];
        int t;
        ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 0, v, 4, &t), M3G_OK);
        EXPECT_VEC_NEAR(std::vector<float>(v, v + 4), 1e-5f, 0, 0, 0.707107f, 0.707107f);
        // (0,0,0,-3) -> (0,0,0,-1): normalised, not sign-flipped
        key(ks, 0, 0, {0, 0, 0, -3});
        ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 0, v, 4, &t), M3G_OK);
        EXPECT_VEC_NEAR(std::vector<float>(v, v + 4), 1e-5f, 0, 0, 0, -1);
        // (1,2,3,4) / sqrt(30)
        key(ks, 0, 0, {1, 2, 3, 4});
        ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 0, v, 4, &t), M3G_OK);
        const float n = (float)std::sqrt(30.0);
        EXPECT_VEC_NEAR(std::vector<float>(v, v + 4), 1e-5f, 1 / n, 2 / n, 3 / n, 4 / n);
    }
}

TEST_F(KeyframeSequenceTest, LinearKeysAreNotNormalised) {
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 4, M3G_LINEAR);
    key(ks, 0, 0, {0, 0, 2, 2});
    float v[4];
    int t;
    ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 0, v, 4, &t), M3G_OK);
    EXPECT_VEC_NEAR(std::vector<float>(v, v + 4), 0.0f, 0, 0, 2, 2); // §9
    Ref<m3g_keyframe_sequence> sp = make_seq(1, 4, M3G_SPLINE);
    key(sp, 0, 0, {0, 0, 2, 2});
    ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(sp, 0, v, 4, &t), M3G_OK);
    EXPECT_VEC_NEAR(std::vector<float>(v, v + 4), 0.0f, 0, 0, 2, 2);
}

TEST_F(KeyframeSequenceTest, ZeroQuaternionBecomesIdentity) {
    for (int type : {M3G_SLERP, M3G_SQUAD}) {
        Ref<m3g_keyframe_sequence> ks = make_seq(1, 4, type);
        key(ks, 0, 0, {0, 0, 0, 0});
        float v[4] = {-1, -1, -1, -1};
        int t;
        ASSERT_EQ(m3g_keyframe_sequence_get_keyframe(ks, 0, v, 4, &t), M3G_OK);
        EXPECT_VEC_NEAR(std::vector<float>(v, v + 4), 0.0f, 0, 0, 0, 1);
        for (int i = 0; i < 4; ++i) EXPECT_FALSE(std::isnan(v[i]));
    }
}

/* ---- valid range, duration, repeat mode ------------------------------------ */

TEST_F(KeyframeSequenceTest, ValidRangeErrors) {
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 1, M3G_LINEAR);
    ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 1, 2), M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_set_valid_range(ks, -1, 0), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 0, -1), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 0, 3), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 3, 0), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_keyframe_sequence_get_valid_range_first(ks), 1);
    EXPECT_EQ(m3g_keyframe_sequence_get_valid_range_last(ks), 2);
    // wrap-around (first > last) and a single key are accepted
    EXPECT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 2, 0), M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_get_valid_range_first(ks), 2);
    EXPECT_EQ(m3g_keyframe_sequence_get_valid_range_last(ks), 0);
    EXPECT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 1, 1), M3G_OK);
}

TEST_F(KeyframeSequenceTest, DurationErrors) {
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 1, M3G_LINEAR);
    EXPECT_EQ(m3g_keyframe_sequence_set_duration(ks, 0), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_set_duration(ks, -1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_set_duration(ks, INT32_MIN), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_get_duration(ks), 0);
    EXPECT_EQ(m3g_keyframe_sequence_set_duration(ks, 1), M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_set_duration(ks, INT32_MAX), M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_get_duration(ks), INT32_MAX);
    EXPECT_EQ(m3g_keyframe_sequence_set_duration(ks, 0), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_keyframe_sequence_get_duration(ks), INT32_MAX);
}

TEST_F(KeyframeSequenceTest, RepeatModeErrors) {
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 1, M3G_LINEAR);
    for (int bad : {0, 191, 194, M3G_LINEAR, -1})
        EXPECT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, bad), M3G_INVALID_VALUE) << bad;
    EXPECT_EQ(m3g_keyframe_sequence_get_repeat_mode(ks), M3G_CONSTANT);
    EXPECT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_get_repeat_mode(ks), M3G_LOOP);
    EXPECT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_CONSTANT), M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_get_repeat_mode(ks), M3G_CONSTANT);
}

/* ---- sample() errors and lazy validation --------------------------------- */

TEST_F(KeyframeSequenceTest, SampleArgumentErrors) {
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 3, M3G_LINEAR);
    float out[3] = {-1, -1, -1};
    int32_t validity = -7;
    EXPECT_EQ(m3g_keyframe_sequence_sample(ks, 0, nullptr, 3, &validity), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_keyframe_sequence_sample(ks, 0, out, 2, &validity), M3G_INVALID_VALUE);
    EXPECT_EQ(out[0], -1.0f);
    // validity may be NULL
    EXPECT_EQ(m3g_keyframe_sequence_sample(ks, 0, out, 3, nullptr), M3G_OK);
}

TEST_F(KeyframeSequenceTest, SettersDoNotValidateEagerly) {
    // Decreasing times and a time past the (unset) duration are accepted by
    // the setters; only sampling refuses them.
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 0, 20, std::vector<float>{1}.data(), 1),
              M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 1, 10, std::vector<float>{2}.data(), 1),
              M3G_OK);
    float out[1];
    EXPECT_EQ(m3g_keyframe_sequence_sample(ks, 0, out, 1, nullptr), M3G_INVALID_OPERATION);
}

TEST_F(KeyframeSequenceTest, DefaultDurationWithLaterKeyIsInvalid) {
    // duration 0 ("not set") and a valid key at t=10 > 0
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    key(ks, 0, 0, {0});
    key(ks, 1, 10, {10});
    float out[1];
    EXPECT_EQ(m3g_keyframe_sequence_sample(ks, 5, out, 1, nullptr), M3G_INVALID_OPERATION);
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK); // time[last] == duration: fine
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 5);
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 9), M3G_OK); // 10 > 9
    EXPECT_EQ(m3g_keyframe_sequence_sample(ks, 5, out, 1, nullptr), M3G_INVALID_OPERATION);
}

TEST_F(KeyframeSequenceTest, DecreasingTimesInvalidOnlyInsideTheRange) {
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 1, M3G_LINEAR);
    key(ks, 0, 0, {0});
    key(ks, 1, 20, {20});
    key(ks, 2, 10, {99}); // before key 1
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 30), M3G_OK);
    float out[1];
    EXPECT_EQ(m3g_keyframe_sequence_sample(ks, 5, out, 1, nullptr), M3G_INVALID_OPERATION);
    // key 2 outside the valid range: valid again, and key 2 is never used
    ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 0, 1), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 10), kEps, 10); // 0 -> 20 over [0,20]: s = 0.5
    EXPECT_VEC_NEAR(sample(ks, 25), kEps, 20); // past the last valid key
}

TEST_F(KeyframeSequenceTest, DecreasingWrappedRangeIsInvalid) {
    // §9: keys 10, 20, 30, 40 with range 3..1 -> order 40, 10, 20: decreasing.
    Ref<m3g_keyframe_sequence> ks = make_seq(4, 1, M3G_LINEAR);
    for (int i = 0; i < 4; ++i) key(ks, i, 10 * (i + 1), {(float)i});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 40), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 15), kEps, 0.5f); // full range is fine
    ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 3, 1), M3G_OK);
    float out[1];
    EXPECT_EQ(m3g_keyframe_sequence_sample(ks, 15, out, 1, nullptr), M3G_INVALID_OPERATION);
    ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 3, 0), M3G_OK); // 40, 10
    EXPECT_EQ(m3g_keyframe_sequence_sample(ks, 15, out, 1, nullptr), M3G_INVALID_OPERATION);
    ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 1, 3), M3G_OK); // 20, 30, 40
    EXPECT_VEC_NEAR(sample(ks, 25), kEps, 1.5f);
}

TEST_F(KeyframeSequenceTest, LoopWithZeroDurationIsInvalid) {
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 1, M3G_LINEAR);
    key(ks, 0, 0, {3});
    EXPECT_VEC_NEAR(sample(ks, 5), 0.0f, 3); // CONSTANT, duration 0, key at 0: valid
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    float out[1];
    EXPECT_EQ(m3g_keyframe_sequence_sample(ks, 5, out, 1, nullptr), M3G_INVALID_OPERATION);
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 5), 0.0f, 3);
}

TEST_F(KeyframeSequenceTest, ValidationRecheckedAfterEveryChange) {
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    key(ks, 0, 0, {0});
    key(ks, 1, 10, {10});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 5);
    key(ks, 0, 11, {0}); // now 11 > 10 (order) and 11 > duration
    float out[1];
    EXPECT_EQ(m3g_keyframe_sequence_sample(ks, 5, out, 1, nullptr), M3G_INVALID_OPERATION);
    key(ks, 0, 0, {0});
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 5);
}

/* ---- STEP ----------------------------------------------------------------- */

TEST_F(KeyframeSequenceTest, StepConstantValuesAndValidity) {
    // keys 0@0 -> 1, 10@10 -> 2, 30@30 -> 3; CONSTANT, duration 30.
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 1, M3G_STEP);
    key(ks, 0, 0, {1});
    key(ks, 1, 10, {2});
    key(ks, 2, 30, {3});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 30), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, -5, &v), 0.0f, 1);
    EXPECT_EQ(v, 5); // before the first key: t_f - t = 0 - (-5)
    EXPECT_VEC_NEAR(sample(ks, 0, &v), 0.0f, 1);
    EXPECT_EQ(v, 10); // Δ0 - (t - t0) = 10 - 0
    EXPECT_VEC_NEAR(sample(ks, 4, &v), 0.0f, 1);
    EXPECT_EQ(v, 6); // 10 - 4
    EXPECT_VEC_NEAR(sample(ks, 10, &v), 0.0f, 2);
    EXPECT_EQ(v, 20); // Δ1 = 30 - 10
    EXPECT_VEC_NEAR(sample(ks, 29, &v), 0.0f, 2);
    EXPECT_EQ(v, 1); // 20 - 19
    EXPECT_VEC_NEAR(sample(ks, 30, &v), 0.0f, 3);
    EXPECT_EQ(v, INF); // at or after the last key
    EXPECT_VEC_NEAR(sample(ks, 1000, &v), 0.0f, 3);
    EXPECT_EQ(v, INF);
}

TEST_F(KeyframeSequenceTest, StepLoopValidity) {
    // keys 10 -> 1, 30 -> 2; LOOP, duration 50. Last segment 30 -> 10+50:
    // Δ_l = (50 - 30) + 10 = 30.
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_STEP);
    key(ks, 0, 10, {1});
    key(ks, 1, 30, {2});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 50), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, 10, &v), 0.0f, 1);
    EXPECT_EQ(v, 20);
    EXPECT_VEC_NEAR(sample(ks, 20, &v), 0.0f, 1);
    EXPECT_EQ(v, 10);
    EXPECT_VEC_NEAR(sample(ks, 30, &v), 0.0f, 2);
    EXPECT_EQ(v, 30);
    EXPECT_VEC_NEAR(sample(ks, 40, &v), 0.0f, 2);
    EXPECT_EQ(v, 20);
    // t = 5: t' = 5 < t_f = 10 -> 55; i = key 1; validity 30 - (55 - 30) = 5
    EXPECT_VEC_NEAR(sample(ks, 5, &v), 0.0f, 2);
    EXPECT_EQ(v, 5);
    // t = 60: t' = 10 -> key 0, validity 20
    EXPECT_VEC_NEAR(sample(ks, 60, &v), 0.0f, 1);
    EXPECT_EQ(v, 20);
    // t = -45: (-45 mod 50) = 5 -> 55 -> key 1, validity 5
    EXPECT_VEC_NEAR(sample(ks, -45, &v), 0.0f, 2);
    EXPECT_EQ(v, 5);
}

/* ---- LINEAR ---------------------------------------------------------------- */

TEST_F(KeyframeSequenceTest, LinearBasics) {
    // keys 0 -> (0,10), 10 -> (10,30); s = t/10
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 2, M3G_LINEAR);
    key(ks, 0, 0, {0, 10});
    key(ks, 1, 10, {10, 30});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, 3, &v), kEps, 3, 16); // (0.7*0 + 0.3*10, 0.7*10 + 0.3*30)
    EXPECT_EQ(v, 1);                                 // interpolating
    EXPECT_VEC_NEAR(sample(ks, 0, &v), kEps, 0, 10); // exact hit on key 0
    EXPECT_EQ(v, 1);
    EXPECT_VEC_NEAR(sample(ks, 10, &v), kEps, 10, 30);
    EXPECT_EQ(v, INF);
}

TEST_F(KeyframeSequenceTest, LinearBeforeFirstKey) {
    // first key at 10: before it the value is v_f, valid for t_f - t
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    key(ks, 0, 10, {4});
    key(ks, 1, 20, {14});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 20), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, 3, &v), 0.0f, 4);
    EXPECT_EQ(v, 7);
    EXPECT_VEC_NEAR(sample(ks, -100, &v), 0.0f, 4);
    EXPECT_EQ(v, 110);
    EXPECT_VEC_NEAR(sample(ks, 15, &v), kEps, 9);
    EXPECT_EQ(v, 1);
}

TEST_F(KeyframeSequenceTest, Section9LinearLoopCoincidentKeys) {
    // Keys 0:(0,0,0), 50:(10,0,0), 50:(20,0,0), 80:(0,5,0); duration 100; LOOP.
    //  25: s=25/50      -> (5,0,0)
    //  49: s=0.98       -> (9.8,0,0)
    //  50: last key of the t=50 group -> (20,0,0)
    //  51: seg 50->80, s=1/30 -> (20*29/30, 5/30) = (19.3333, 0.166667)
    //  65: s=0.5        -> (10,2.5,0)
    //  80: exact        -> (0,5,0)
    //  90: wrap seg 80->100, Δ=(100-80)+0=20, s=0.5 -> (0,2.5,0)
    //  99: s=19/20      -> (0,0.25,0)
    // 100: t'=0         -> (0,0,0);  125 -> 25;  -10 -> 90
    Ref<m3g_keyframe_sequence> ks = make_seq(4, 3, M3G_LINEAR);
    key(ks, 0, 0, {0, 0, 0});
    key(ks, 1, 50, {10, 0, 0});
    key(ks, 2, 50, {20, 0, 0});
    key(ks, 3, 80, {0, 5, 0});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 100), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    struct Row {
        int t;
        float x, y;
    };
    const Row rows[] = {{0, 0, 0},        {25, 5, 0},          {49, 9.8f, 0},
                        {50, 20, 0},      {51, 19.3333f, 0.166667f}, {65, 10, 2.5f},
                        {80, 0, 5},       {90, 0, 2.5f},       {99, 0, 0.25f},
                        {100, 0, 0},      {125, 5, 0},         {-10, 0, 2.5f}};
    for (const Row &r : rows) {
        SCOPED_TRACE(r.t);
        EXPECT_VEC_NEAR(sample(ks, r.t), kEps, r.x, r.y, 0);
    }
}

TEST_F(KeyframeSequenceTest, Section9LinearLoopWrapSegment) {
    // Keys 0@0, 1@100, 3@200; duration 1000; LOOP. Wrap segment 200 -> 1000:
    // Δ = 800. -50 -> 950: s = 750/800 = 0.9375 -> 3*(1-0.9375) = 0.1875;
    // 250: s = 50/800 -> 3*0.9375 = 2.8125; 150: 1 + 0.5*2 = 2.
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 1, M3G_LINEAR);
    key(ks, 0, 0, {0});
    key(ks, 1, 100, {1});
    key(ks, 2, 200, {3});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 1000), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, -50), kEps, 0.1875f);
    EXPECT_VEC_NEAR(sample(ks, 0), kEps, 0);
    EXPECT_VEC_NEAR(sample(ks, 50), kEps, 0.5f);
    EXPECT_VEC_NEAR(sample(ks, 150), kEps, 2);
    EXPECT_VEC_NEAR(sample(ks, 200), kEps, 3);
    EXPECT_VEC_NEAR(sample(ks, 250), kEps, 2.8125f);
    EXPECT_VEC_NEAR(sample(ks, 1000), kEps, 0);
}

/* Wrap-around valid range: keys (index: time -> x) 0: 30->0, 1: 40->1,
 * 2: 45->99 (outside the range), 3: 10->3; duration 50; range 3..1, so the
 * valid order is 3 (10), 0 (30), 1 (40). */
Ref<m3g_keyframe_sequence> wrapped_range_seq(int mode) {
    Ref<m3g_keyframe_sequence> ks = make_seq(4, 1, M3G_LINEAR);
    key(ks, 0, 30, {0});
    key(ks, 1, 40, {1});
    key(ks, 2, 45, {99});
    key(ks, 3, 10, {3});
    EXPECT_EQ(m3g_keyframe_sequence_set_duration(ks, 50), M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 3, 1), M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, mode), M3G_OK);
    return ks;
}

TEST_F(KeyframeSequenceTest, Section9WrappedRangeConstant) {
    // t < 10 -> v3 = 3; 20: seg 10->30, s=0.5 -> 1.5; 35: seg 30->40 -> 0.5; >= 40 -> 1.
    Ref<m3g_keyframe_sequence> ks = wrapped_range_seq(M3G_CONSTANT);
    const int ts[] = {0, 5, 10, 20, 30, 35, 40, 45, 49, 55};
    const float xs[] = {3, 3, 3, 1.5f, 0, 0.5f, 1, 1, 1, 1};
    for (int i = 0; i < 10; ++i) {
        SCOPED_TRACE(ts[i]);
        EXPECT_VEC_NEAR(sample(ks, ts[i]), kEps, xs[i]);
    }
}

TEST_F(KeyframeSequenceTest, Section9WrappedRangeLoop) {
    // Wrap segment 40 -> 60 (= 10 + 50): Δ = (50-40)+10 = 20, values 1 -> 3.
    // 0 -> t'=50: s=0.5 -> 2; 5 -> 55: s=0.75 -> 2.5; 45: s=0.25 -> 1.5;
    // 49: s=0.45 -> 1.9; 55 -> 5 -> 55 -> 2.5.
    Ref<m3g_keyframe_sequence> ks = wrapped_range_seq(M3G_LOOP);
    const int ts[] = {0, 5, 10, 20, 30, 35, 40, 45, 49, 55};
    const float xs[] = {2, 2.5f, 3, 1.5f, 0, 0.5f, 1, 1.5f, 1.9f, 2.5f};
    for (int i = 0; i < 10; ++i) {
        SCOPED_TRACE(ts[i]);
        EXPECT_VEC_NEAR(sample(ks, ts[i]), kEps, xs[i]);
    }
}

/* ---- SPLINE --------------------------------------------------------------- */

/* §9: keys 0@0, 10@20, 0@60; duration 100. */
Ref<m3g_keyframe_sequence> section9_spline(int mode) {
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 1, M3G_SPLINE);
    key(ks, 0, 0, {0});
    key(ks, 1, 20, {10});
    key(ks, 2, 60, {0});
    EXPECT_EQ(m3g_keyframe_sequence_set_duration(ks, 100), M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, mode), M3G_OK);
    return ks;
}

const int kSplineT[] = {0, 5, 10, 20, 40, 60, 80, 95};
/* CONSTANT: end tangents 0 and T_1 = (0 - 0)/2 = 0, so every tangent is 0:
 * seg 0->1 v = 10(-2s^3+3s^2): s=.25 -> 1.5625, s=.5 -> 5;
 * seg 1->2 v = 10(2s^3-3s^2+1): s=.5 -> 5. */
const float kSplineConstant[] = {0, 1.5625f, 5, 10, 5, 0, 0, 0};
/* LOOP: Δ0=20, Δ1=40, Δ2=(100-60)+0=40; T0=(10-0)/2=5, T1=0, T2=(0-10)/2=-5.
 * Key 0: Δprev=40, Δ0=20: F-=80/60=4/3, F+=40/60=2/3 -> T0+=10/3, T0-=20/3.
 * Key 2: Δprev=Δ2=40: F=1 -> T2+-=-5.
 *  5: s=.25: h01*10 + h10*T0+ = .15625*10 + .140625*10/3 = 2.03125
 * 10: s=.5:  5 + .125*10/3 = 5.41667
 * 40: s=.5:  h00*10 + h11*T2- = 5 + (-.125)(-5) = 5.625
 * 80: seg 2->0, s=.5: h10*T2+ + h11*T0- = .125(-5) - .125(20/3) = -1.45833
 * 95: s=.875: h10=.013671875, h11=-.095703125 -> -.068359 - .638021 = -.706380 */
const float kSplineLoop[] = {0, 2.03125f, 5.41667f, 10, 5.625f, 0, -1.45833f, -0.70638f};

TEST_F(KeyframeSequenceTest, Section9SplineConstant) {
    Ref<m3g_keyframe_sequence> ks = section9_spline(M3G_CONSTANT);
    for (int i = 0; i < 8; ++i) {
        SCOPED_TRACE(kSplineT[i]);
        EXPECT_VEC_NEAR(sample(ks, kSplineT[i]), kEps, kSplineConstant[i]);
    }
}

TEST_F(KeyframeSequenceTest, Section9SplineLoop) {
    Ref<m3g_keyframe_sequence> ks = section9_spline(M3G_LOOP);
    for (int i = 0; i < 8; ++i) {
        SCOPED_TRACE(kSplineT[i]);
        EXPECT_VEC_NEAR(sample(ks, kSplineT[i]), kEps, kSplineLoop[i]);
    }
}

TEST_F(KeyframeSequenceTest, SplineSwitchConstantToLoopAfterSampling) {
    // §9: the reference keeps stale CONSTANT tangents here; we must recompute.
    Ref<m3g_keyframe_sequence> ks = section9_spline(M3G_CONSTANT);
    for (int i = 0; i < 8; ++i) EXPECT_VEC_NEAR(sample(ks, kSplineT[i]), kEps, kSplineConstant[i]);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    for (int i = 0; i < 8; ++i) {
        SCOPED_TRACE(kSplineT[i]);
        EXPECT_VEC_NEAR(sample(ks, kSplineT[i]), kEps, kSplineLoop[i]);
    }
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_CONSTANT), M3G_OK);
    for (int i = 0; i < 8; ++i) {
        SCOPED_TRACE(kSplineT[i]);
        EXPECT_VEC_NEAR(sample(ks, kSplineT[i]), kEps, kSplineConstant[i]);
    }
}

TEST_F(KeyframeSequenceTest, SplineUnevenSpacingTangents) {
    // §1.5 worked check: keys t = 0, 10, 30 (values 0, 10, 20), CONSTANT.
    // T1 = (20 - 0)/2 = 10; Δprev = 10, Δ1 = 20: F- = 20/30, F+ = 40/30
    // -> T1- = 20/3, T1+ = 40/3; end tangents 0.
    //  5: seg 0->1, s=.5: h01*10 + h11*T1- = 5 - .125*20/3 = 4.166667
    // 20: seg 1->2, s=.5: h00*10 + h01*20 + h10*T1+ = 5 + 10 + .125*40/3 = 16.666667
    // 2-component: second component = 2 * first.
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 2, M3G_SPLINE);
    key(ks, 0, 0, {0, 0});
    key(ks, 1, 10, {10, 20});
    key(ks, 2, 30, {20, 40});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 30), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, 5, &v), kEps, 4.166667f, 8.333333f);
    EXPECT_EQ(v, 1);
    EXPECT_VEC_NEAR(sample(ks, 20), kEps, 16.666667f, 33.333333f);
    EXPECT_VEC_NEAR(sample(ks, 10), kEps, 10, 20);
    EXPECT_VEC_NEAR(sample(ks, 30), kEps, 20, 40);
}

TEST_F(KeyframeSequenceTest, SplineTangentsRecomputedAfterSetKeyframe) {
    // As above, then key 2 becomes 10@30: T1 = (10-0)/2 = 5, T1- = 2/3*5 = 10/3;
    //  5: 5 - .125*10/3 = 4.583333
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 1, M3G_SPLINE);
    key(ks, 0, 0, {0});
    key(ks, 1, 10, {10});
    key(ks, 2, 30, {20});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 30), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 4.166667f);
    key(ks, 2, 30, {10});
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 4.583333f);
}

TEST_F(KeyframeSequenceTest, SplineCoincidentKeysStayFinite) {
    // keys 0@0, 10@10, 20@10, 30@10, 40@20; CONSTANT. Key 2 has Δprev = Δ2 = 0
    // (its factors would be 0/0) but its segments have zero length and are never
    // interpolated.
    //  5: seg 0->1; T1 = (20-0)/2 = 10, F1- = 2*10/(10+0) = 2 -> T1- = 20;
    //     v = h01*10 + h11*20 = 5 - 2.5 = 2.5
    // 10: last key of the group -> 30
    // 15: seg 3->4; T3 = (40-20)/2 = 10, F3+ = 2*10/(0+10) = 2 -> T3+ = 20;
    //     v = h00*30 + h01*40 + h10*20 = 15 + 20 + 2.5 = 37.5
    Ref<m3g_keyframe_sequence> ks = make_seq(5, 1, M3G_SPLINE);
    key(ks, 0, 0, {0});
    key(ks, 1, 10, {10});
    key(ks, 2, 10, {20});
    key(ks, 3, 10, {30});
    key(ks, 4, 20, {40});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 20), M3G_OK);
    for (int t = -1; t <= 21; ++t) {
        std::vector<float> v = sample(ks, t);
        EXPECT_TRUE(std::isfinite(v[0])) << "t=" << t;
    }
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 2.5f);
    EXPECT_VEC_NEAR(sample(ks, 10), kEps, 30);
    EXPECT_VEC_NEAR(sample(ks, 15), kEps, 37.5f);
}

TEST_F(KeyframeSequenceTest, SplineTwoKeysLoop) {
    // 0@0 -> 0, 10@10 -> 10, D=20, LOOP: pred(0) = succ(0) = 1 and vice versa, so
    // T0 = (v1 - v1)/2 = 0 and T1 = (v0 - v0)/2 = 0: plain Hermite with zero tangents.
    // 2: s=.2, h01 = -2(.008) + 3(.04) = .104 -> 1.04;  5: 5;  15: seg 1 -> 0, s=.5 -> 5;
    // 12: s=.2, h00 = 1 - .104 = .896 -> 8.96.
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_SPLINE);
    key(ks, 0, 0, {0});
    key(ks, 1, 10, {10});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 20), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 2), kEps, 1.04f);
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 5);
    EXPECT_VEC_NEAR(sample(ks, 12), kEps, 8.96f);
    EXPECT_VEC_NEAR(sample(ks, 15), kEps, 5);
}

/* SPLINE over the wrapped valid range 3..1 (keys 3: 10->3, 0: 30->0, 1: 40->1;
 * key 2 at 45 -> 99 is outside). Tangents follow the range order. */
Ref<m3g_keyframe_sequence> wrapped_range_spline(int mode) {
    Ref<m3g_keyframe_sequence> ks = make_seq(4, 1, M3G_SPLINE);
    key(ks, 0, 30, {0});
    key(ks, 1, 40, {1});
    key(ks, 2, 45, {99});
    key(ks, 3, 10, {3});
    EXPECT_EQ(m3g_keyframe_sequence_set_duration(ks, 50), M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 3, 1), M3G_OK);
    EXPECT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, mode), M3G_OK);
    return ks;
}

TEST_F(KeyframeSequenceTest, SplineWrappedRangeConstant) {
    // Ends (keys 3 and 1) have zero tangents. Key 0: T0 = (v1 - v3)/2 = (1 - 3)/2 = -1,
    // Δprev = 30 - 10 = 20, Δ0 = 40 - 30 = 10: F- = 40/30, F+ = 20/30 -> T0- = -4/3, T0+ = -2/3.
    // 20: seg 3->0, s=.5: h00*3 + h11*T0- = 1.5 + (-.125)(-4/3) = 1.666667
    // 35: seg 0->1, s=.5: h01*1 + h10*T0+ = .5 + .125(-2/3) = .416667
    Ref<m3g_keyframe_sequence> ks = wrapped_range_spline(M3G_CONSTANT);
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 3);
    EXPECT_VEC_NEAR(sample(ks, 20), kEps, 1.666667f);
    EXPECT_VEC_NEAR(sample(ks, 30), kEps, 0);
    EXPECT_VEC_NEAR(sample(ks, 35), kEps, 0.416667f);
    EXPECT_VEC_NEAR(sample(ks, 45), kEps, 1);
}

TEST_F(KeyframeSequenceTest, SplineWrappedRangeLoop) {
    // Wrap segment 1 -> 3 runs 40 -> 60 (Δ = (50-40)+10 = 20).
    // Key 3: pred 1, succ 0: T3 = (0 - 1)/2 = -.5; Δprev = 20, Δ3 = 20 -> F = 1.
    // Key 0: as in CONSTANT: T0- = -4/3, T0+ = -2/3.
    // Key 1: pred 0, succ 3: T1 = (3 - 0)/2 = 1.5; Δprev = 10, Δ1 = 20: F- = 2/3, F+ = 4/3
    //   -> T1- = 1, T1+ = 2.
    // 20: seg 3->0, s=.5: 1.5 + .125(-.5) - .125(-4/3) = 1.604167
    // 35: seg 0->1, s=.5: .5 + .125(-2/3) - .125(1) = .291667
    // 50: seg 1->3, s=.5: .5*1 + .5*3 + .125*2 - .125(-.5) = 2.3125; 0 -> t'=50 likewise
    Ref<m3g_keyframe_sequence> ks = wrapped_range_spline(M3G_LOOP);
    EXPECT_VEC_NEAR(sample(ks, 20), kEps, 1.604167f);
    EXPECT_VEC_NEAR(sample(ks, 35), kEps, 0.291667f);
    EXPECT_VEC_NEAR(sample(ks, 50), kEps, 2.3125f);
    EXPECT_VEC_NEAR(sample(ks, 0), kEps, 2.3125f);
    EXPECT_VEC_NEAR(sample(ks, 10), kEps, 3);
}

TEST_F(KeyframeSequenceTest, SingleKeyValidRange) {
    // keys 0@0 -> 1, 1@5 -> 2, 2@9 -> 3; range 1..1: only key 1 (5 -> 2) counts.
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 1, M3G_LINEAR);
    key(ks, 0, 0, {1});
    key(ks, 1, 5, {2});
    key(ks, 2, 9, {3});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 1, 1), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, 0, &v), 0.0f, 2);
    EXPECT_EQ(v, 5);
    EXPECT_VEC_NEAR(sample(ks, 7, &v), 0.0f, 2);
    EXPECT_EQ(v, INF);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 0), 0.0f, 2);
    EXPECT_VEC_NEAR(sample(ks, 9), 0.0f, 2);
}

/* ---- SLERP ------------------------------------------------------------------ */

TEST_F(KeyframeSequenceTest, SlerpQuarterTurn) {
    // identity @0 -> 90 about z @100: c = cos45, θ = 45 (half-angle space):
    // q(s) = rotation of 90*s about z.
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 4, M3G_SLERP);
    key(ks, 0, 0, {0, 0, 0, 1});
    std::vector<float> q90 = qz(90);
    key(ks, 1, 100, {q90[0], q90[1], q90[2], q90[3]});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 100), M3G_OK);
    int32_t v = 0;
    expect_quat(sample(ks, 50, &v), qz(45), 1e-4f, "t=50");
    EXPECT_EQ(v, 1);
    expect_quat(sample(ks, 25), qz(22.5), 1e-4f, "t=25");
    expect_quat(sample(ks, 100), q90, 1e-5f, "t=100");
}

TEST_F(KeyframeSequenceTest, Section9SlerpTheLongWay) {
    // identity @0 and 270 about -z = (0,0,-0.7071068,-0.7071068) @100.
    // c = -0.7071 -> θ = 135 deg, no hemisphere flip. q = [sin((1-s)θ) q0 + sin(sθ) q1]/sin θ.
    // s=.25: sin(101.25)=.980785, sin(33.75)=.555570:
    //   z = -.555570*.707107/.707107 = -.555570; w = (.980785 - .392847)/.707107 = .831470
    //   (67.5 deg about -z)
    // s=.5:  (0,0,-.923880,.382683) (135 deg about -z)
    // s=.75: z = -.980785, w = (.555570 - .693520)/.707107 = -.195090 (202.5 deg about -z)
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 4, M3G_SLERP);
    key(ks, 0, 0, {0, 0, 0, 1});
    key(ks, 1, 100, {0, 0, -0.7071068f, -0.7071068f});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 100), M3G_OK);
    expect_quat(sample(ks, 25), {0, 0, -0.555570f, 0.831470f}, 1e-4f, "t=25");
    expect_quat(sample(ks, 50), {0, 0, -0.923880f, 0.382683f}, 1e-4f, "t=50");
    expect_quat(sample(ks, 75), {0, 0, -0.980785f, -0.195090f}, 1e-4f, "t=75");
    expect_quat(sample(ks, 100), {0, 0, -0.7071068f, -0.7071068f}, 1e-4f, "t=100");
}

/* ---- SQUAD ------------------------------------------------------------------ */

/* Rotations about one axis: log q = (half-angle) * axis and L(a,b) is the
 * half-angle difference, so SQUAD reduces to 1-D in half-angles φ:
 * φ0=0, φ1=45, φ2=90 (keys 0, 90, 180 deg at t = 0, 10, 40; CONSTANT).
 * Key 1: Δprev=10, Δ1=30 -> F-=0.5, F+=1.5; C1=(45+45)/2=45;
 *   a1 = 45 + (1.5*45 - 45)/2 = 56.25; b1 = 45 + (45 - 0.5*45)/2 = 56.25.
 * Open ends (factor 0): a0 = 0 + (0 - 45)/2 = -22.5; b2 = 90 + (45 - 0)/2 = 112.5.
 * squad = (1-h) P + h Q, P = lerp(φi,φj,s), Q = lerp(ai,bj,s), h = 2s(1-s).
 *  5: s=.5: P=22.5, Q=16.875, h=.5 -> 19.6875 -> 39.375 deg
 * 20: s=1/3: P=60, Q=75, h=4/9 -> 66.6667 -> 133.333 deg
 * 25: s=.5: P=67.5, Q=84.375 -> 75.9375 -> 151.875 deg
 * 30: s=2/3: P=75, Q=93.75, h=4/9 -> 83.3333 -> 166.667 deg
 * (§9 lists the same angles.) */
Ref<m3g_keyframe_sequence> section9_squad() {
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 4, M3G_SQUAD);
    std::vector<float> q0 = qz(0), q1 = qz(90), q2 = qz(180);
    key(ks, 0, 0, {q0[0], q0[1], q0[2], q0[3]});
    key(ks, 1, 10, {q1[0], q1[1], q1[2], q1[3]});
    key(ks, 2, 40, {q2[0], q2[1], q2[2], q2[3]});
    EXPECT_EQ(m3g_keyframe_sequence_set_duration(ks, 40), M3G_OK);
    return ks;
}

TEST_F(KeyframeSequenceTest, Section9Squad) {
    Ref<m3g_keyframe_sequence> ks = section9_squad();
    expect_quat(sample(ks, 5), qz(39.375), 1e-4f, "t=5");
    expect_quat(sample(ks, 10), qz(90), 1e-4f, "t=10");
    expect_quat(sample(ks, 20), qz(133.3333), 1e-4f, "t=20");
    expect_quat(sample(ks, 25), qz(151.875), 1e-4f, "t=25");
    expect_quat(sample(ks, 30), qz(166.6667), 1e-4f, "t=30");
    expect_quat(sample(ks, 40), qz(180), 1e-4f, "t=40");
    int32_t v = 0;
    sample(ks, 25, &v);
    EXPECT_EQ(v, 1);
}

TEST_F(KeyframeSequenceTest, SquadInnerQuaternionsRecomputedAfterSetKeyframe) {
    // Key 2 becomes 90 deg: φ = 0, 45, 45. Key 1: L01=45, L12=0, C1=22.5;
    // a1 = 45 + (1.5*22.5 - 0)/2 = 61.875; b1 = 45 + (45 - .5*22.5)/2 = 61.875;
    // a0 = -22.5; b2 = 45 + (0 - 0)/2 = 45.
    //  5: P=22.5, Q=(-22.5+61.875)/2=19.6875, h=.5 -> 21.09375 -> 42.1875 deg
    // 25: P=45, Q=(61.875+45)/2=53.4375, h=.5 -> 49.21875 -> 98.4375 deg
    Ref<m3g_keyframe_sequence> ks = section9_squad();
    expect_quat(sample(ks, 5), qz(39.375), 1e-4f, "before");
    expect_quat(sample(ks, 25), qz(151.875), 1e-4f, "before");
    std::vector<float> q = qz(90);
    key(ks, 2, 40, {q[0], q[1], q[2], q[3]});
    expect_quat(sample(ks, 5), qz(42.1875), 1e-4f, "t=5 after");
    expect_quat(sample(ks, 25), qz(98.4375), 1e-4f, "t=25 after");
}

/* ---- caches: any change invalidates ----------------------------------------- */

TEST_F(KeyframeSequenceTest, KeyTimeChangeAfterSampling) {
    // 0@0 -> 10@10; t=8 -> 8. Move key 1 to t=20: t=8 -> s=0.4 -> 4.
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    key(ks, 0, 0, {0});
    key(ks, 1, 10, {10});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 20), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 8), kEps, 8);
    key(ks, 1, 20, {10});
    EXPECT_VEC_NEAR(sample(ks, 8), kEps, 4);
    EXPECT_VEC_NEAR(sample(ks, 15), kEps, 7.5f);
}

TEST_F(KeyframeSequenceTest, ValidRangeChangeAfterSampling) {
    // 0@0 -> 10@10 -> 0@20; t=15 -> 5. Range 0..1: t=15 is past the last key -> 10.
    // Range 1..2: t=5 is before the first key -> 10.
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 1, M3G_LINEAR);
    key(ks, 0, 0, {0});
    key(ks, 1, 10, {10});
    key(ks, 2, 20, {0});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 20), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 15), kEps, 5);
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 5);
    ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 0, 1), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 15), kEps, 10);
    ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 1, 2), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 10);
    EXPECT_VEC_NEAR(sample(ks, 15), kEps, 5);
}

TEST_F(KeyframeSequenceTest, DurationChangeAfterSampling) {
    // LOOP 0@0 -> 10@10. D=20: wrap seg 10 -> 20 (Δ=10): t=15 -> s=.5 -> 5.
    // D=30: Δ=20: t=15 -> s=.25 -> 7.5; t=25 -> s=.75 -> 2.5.
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    key(ks, 0, 0, {0});
    key(ks, 1, 10, {10});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 20), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 15), kEps, 5);
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 30), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 15), kEps, 7.5f);
    EXPECT_VEC_NEAR(sample(ks, 25), kEps, 2.5f);
}

TEST_F(KeyframeSequenceTest, DurationChangeAfterSamplingInALaterPeriod) {
    // LOOP 0@0 -> 10@10. D=20: t=25 -> t'=5 -> 5.
    // D=30: t=25 -> t'=25, wrap seg 10 -> 30 (Δ=20), s=15/20 -> 10*(1-0.75) = 2.5.
    // (A looped-time cache kept from D=20 would still say t'=5.)
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    key(ks, 0, 0, {0});
    key(ks, 1, 10, {10});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 20), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 25), kEps, 5);
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 30), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 25), kEps, 2.5f);
    // D=15: t=25 -> t'=10 -> exact key 1 -> 10
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 15), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 25), kEps, 10);
}

TEST_F(KeyframeSequenceTest, FirstKeyTimeChangeAfterSamplingInALaterPeriod) {
    // LOOP, D=20, keys 0@0 -> 0, 10@10 -> 10: t=45 -> t'=5 -> 5.
    // Key 0 moves to t=8: t'=5 < 8 -> 25: wrap seg 10 -> 28 (Δ=(20-10)+8=18),
    // s=15/18 -> 10 + (0-10)*0.833333 = 1.666667.
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    key(ks, 0, 0, {0});
    key(ks, 1, 10, {10});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 20), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 45), kEps, 5);
    key(ks, 0, 8, {0});
    EXPECT_VEC_NEAR(sample(ks, 45), kEps, 1.666667f);
}

TEST_F(KeyframeSequenceTest, SplineDurationChangeAfterSampling) {
    // §9 spline LOOP, then D = 60 (= t_l): Δ2 = 0 + 0 = 0. Key 0: Δprev = 0, Δ0 = 20:
    // F+ = 2*20/20 = 2 -> T0+ = 2*5 = 10 (T0 = (10 - 0)/2 = 5).
    // t=5, s=.25: h01*10 + h10*T0+ + h11*T1- (T1 = 0) = 1.5625 + .140625*10 = 2.96875
    Ref<m3g_keyframe_sequence> ks = section9_spline(M3G_LOOP);
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 2.03125f);
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 60), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 2.96875f);
}

TEST_F(KeyframeSequenceTest, CursorWorksInAnyDirection) {
    // The segment cursor is a cache: jumping back and forth must not matter.
    Ref<m3g_keyframe_sequence> ks = make_seq(5, 1, M3G_LINEAR);
    for (int i = 0; i < 5; ++i) key(ks, i, 10 * i, {(float)(i * i)}); // 0,1,4,9,16
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 40), M3G_OK);
    // t=35: 9 + .5*7 = 12.5; t=5: .5; t=25: 4 + .5*5 = 6.5; t=15: 1 + .5*3 = 2.5
    const int ts[] = {35, 5, 25, 15, 35, 0, 40, 5};
    const float xs[] = {12.5f, 0.5f, 6.5f, 2.5f, 12.5f, 0, 16, 0.5f};
    for (int i = 0; i < 8; ++i) {
        SCOPED_TRACE(ts[i]);
        EXPECT_VEC_NEAR(sample(ks, ts[i]), kEps, xs[i]);
    }
}

/* ---- coincident keys, one-key sequences ----------------------------------- */

TEST_F(KeyframeSequenceTest, CoincidentKeysStep) {
    // 0@0 -> 1, 10@10 -> 2, 10@10 -> 3, 20@20 -> 4; CONSTANT.
    Ref<m3g_keyframe_sequence> ks = make_seq(4, 1, M3G_STEP);
    key(ks, 0, 0, {1});
    key(ks, 1, 10, {2});
    key(ks, 2, 10, {3});
    key(ks, 3, 20, {4});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 20), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, 9, &v), 0.0f, 1);
    EXPECT_EQ(v, 1); // Δ0 = 10, 10 - 9
    EXPECT_VEC_NEAR(sample(ks, 10, &v), 0.0f, 3); // the last of the t=10 group
    EXPECT_EQ(v, 10);
    EXPECT_VEC_NEAR(sample(ks, 20, &v), 0.0f, 4);
    EXPECT_EQ(v, INF);
}

TEST_F(KeyframeSequenceTest, CoincidentKeysAtTheEnd) {
    // 0@0 -> 0, 10@10 -> 5, 10@10 -> 7: t >= t_l -> v_l = 7; t=5 -> 2.5.
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 1, M3G_LINEAR);
    key(ks, 0, 0, {0});
    key(ks, 1, 10, {5});
    key(ks, 2, 10, {7});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 2.5f);
    EXPECT_VEC_NEAR(sample(ks, 10), kEps, 7);
    EXPECT_VEC_NEAR(sample(ks, 11), kEps, 7);
}

TEST_F(KeyframeSequenceTest, OnlyCoincidentKeys) {
    // Three keys at t=0 (1, 2, 3), LINEAR.
    // CONSTANT: t >= 0 -> v_l = 3; t < 0 -> v_f = 1.
    // LOOP, D=10: t'=5 -> start key 2 (last with t <= 5); wrap segment 2 -> 0 has
    // Δ = (10 - 0) + 0 = 10: s = .5 -> (3 + 1)/2 = 2.
    Ref<m3g_keyframe_sequence> ks = make_seq(3, 1, M3G_LINEAR);
    key(ks, 0, 0, {1});
    key(ks, 1, 0, {2});
    key(ks, 2, 0, {3});
    EXPECT_VEC_NEAR(sample(ks, 0), kEps, 3);
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 3);
    EXPECT_VEC_NEAR(sample(ks, -1), kEps, 1);
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 0), kEps, 3);
    EXPECT_VEC_NEAR(sample(ks, 5), kEps, 2);
}

TEST_F(KeyframeSequenceTest, OneKeyConstant) {
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 1, M3G_LINEAR);
    key(ks, 0, 5, {7});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, 0, &v), 0.0f, 7);
    EXPECT_EQ(v, 5); // t_f - t
    EXPECT_VEC_NEAR(sample(ks, 5, &v), 0.0f, 7);
    EXPECT_EQ(v, INF);
    EXPECT_VEC_NEAR(sample(ks, 100, &v), 0.0f, 7);
    EXPECT_EQ(v, INF);
}

TEST_F(KeyframeSequenceTest, OneKeyEveryInterpolationEveryMode) {
    // one key at t=5, D=10: every type, both modes, any time gives the key.
    // (SLERP/SQUAD key: 90 about x, already unit.)
    const float h = 0.70710678f;
    for (int type : {M3G_STEP, M3G_LINEAR, M3G_SPLINE, M3G_SLERP, M3G_SQUAD}) {
        for (int mode : {M3G_CONSTANT, M3G_LOOP}) {
            SCOPED_TRACE(::testing::Message() << "type " << type << " mode " << mode);
            Ref<m3g_keyframe_sequence> ks = make_seq(1, 4, type);
            key(ks, 0, 5, {h, 0, 0, h});
            ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
            ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, mode), M3G_OK);
            for (int t : {-3, 0, 3, 5, 7, 10, 13, 1000}) {
                SCOPED_TRACE(t);
                EXPECT_VEC_NEAR(sample(ks, t), 1e-5f, h, 0, 0, h);
            }
        }
    }
}

TEST_F(KeyframeSequenceTest, OneKeyStepLoopValidity) {
    // key at 5, D=10, LOOP: Δ_l = (10 - 5) + 5 = 10.
    // t=7: t'=7, 10 - (7-5) = 8. t=3: t'=13, 10 - 8 = 2.
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 1, M3G_STEP);
    key(ks, 0, 5, {7});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, 7, &v), 0.0f, 7);
    EXPECT_EQ(v, 8);
    EXPECT_VEC_NEAR(sample(ks, 3, &v), 0.0f, 7);
    EXPECT_EQ(v, 2);
    EXPECT_VEC_NEAR(sample(ks, 5, &v), 0.0f, 7);
    EXPECT_EQ(v, 10);
}

/* ---- extreme times ----------------------------------------------------------- */

TEST_F(KeyframeSequenceTest, ExtremeTimesConstant) {
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    key(ks, 0, 0, {1});
    key(ks, 1, 10, {2});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, INT32_MIN, &v), 0.0f, 1);
    // t_f - t = 2^31 does not fit: any positive (conservative) validity is right
    EXPECT_GT(v, 0);
    EXPECT_VEC_NEAR(sample(ks, INT32_MAX, &v), 0.0f, 2);
    EXPECT_EQ(v, INF);
}

TEST_F(KeyframeSequenceTest, ExtremeTimesLoop) {
    // The §9 coincident LOOP sequence, D=100.
    // INT32_MAX mod 100 = 47 -> seg 0->50, s=.94 -> (9.4,0,0)
    // INT32_MIN: -2147483648 = -21474836*100 - 48 -> -48 + 100 = 52 ->
    //   seg 50->80, s=2/30 -> (20*28/30, 5*2/30) = (18.6667, 0.333333)
    Ref<m3g_keyframe_sequence> ks = make_seq(4, 3, M3G_LINEAR);
    key(ks, 0, 0, {0, 0, 0});
    key(ks, 1, 50, {10, 0, 0});
    key(ks, 2, 50, {20, 0, 0});
    key(ks, 3, 80, {0, 5, 0});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 100), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, INT32_MAX), kEps, 9.4f, 0, 0);
    EXPECT_VEC_NEAR(sample(ks, INT32_MIN), kEps, 18.6667f, 0.333333f, 0);
}

TEST_F(KeyframeSequenceTest, ExtremeKeyTimesAndDuration) {
    // One key at INT32_MAX - 10, D = INT32_MAX, STEP LOOP. t=5: t' = 5 < t_f, so
    // t' = 5 + D (needs more than 32 bits); Δ_l = (D - t_l) + t_f = 10 + (INT32_MAX - 10)
    // = INT32_MAX; validity = Δ_l - (t' - t_l) = INT32_MAX - (5 + 10) = 2147483632,
    // which is exactly the distance from 5 to the key at INT32_MAX - 10.
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 1, M3G_STEP);
    key(ks, 0, INT32_MAX - 10, {7});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, INT32_MAX), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, 5, &v), 0.0f, 7);
    EXPECT_EQ(v, 2147483632);
    EXPECT_VEC_NEAR(sample(ks, INT32_MIN, &v), 0.0f, 7);
    EXPECT_GT(v, 0);
    EXPECT_VEC_NEAR(sample(ks, INT32_MAX, &v), 0.0f, 7);
    EXPECT_GT(v, 0);
}

TEST_F(KeyframeSequenceTest, ExtremeSegmentLength) {
    // 0@0 -> 0, 100@INT32_MAX; CONSTANT, D = INT32_MAX. t = 2^30: s ~ 0.5 -> 50.
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_LINEAR);
    key(ks, 0, 0, {0});
    key(ks, 1, INT32_MAX, {100});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, INT32_MAX), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 1 << 30), 1e-3f, 50);
    EXPECT_VEC_NEAR(sample(ks, INT32_MAX), 0.0f, 100);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    EXPECT_VEC_NEAR(sample(ks, 1 << 30), 1e-3f, 50);
    // t = INT32_MAX: t' = 0 -> 0
    EXPECT_VEC_NEAR(sample(ks, INT32_MAX), 1e-3f, 0);
    EXPECT_VEC_NEAR(sample(ks, INT32_MIN), 1e-3f, 100); // -2^31 mod (2^31-1) = 2^31-2: s ~ 1
}


TEST_F(KeyframeSequenceTest, StepLoopLastKeyAtDuration) {
    // keys 0@0 -> 1, 10@10 -> 2, D=10, LOOP: looped time is in [0,10), so key 1
    // (at 10 == 0 of the next period) is never the start key: t'=0 -> key 0.
    // Δ0 = 10: t=5 -> 1, validity 5; t=10 -> t'=0 -> 1, validity 10.
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 1, M3G_STEP);
    key(ks, 0, 0, {1});
    key(ks, 1, 10, {2});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    int32_t v = 0;
    EXPECT_VEC_NEAR(sample(ks, 5, &v), 0.0f, 1);
    EXPECT_EQ(v, 5);
    EXPECT_VEC_NEAR(sample(ks, 10, &v), 0.0f, 1);
    EXPECT_EQ(v, 10);
}

TEST_F(KeyframeSequenceTest, SquadLoopTurnaround) {
    // keys 0 deg @0 and 90 deg @20 about z, D=40, LOOP: half-angles 0, 45; both
    // segments 20 long, so F = 1 everywhere.
    // Key 0: L(q0,q1) = 45, L(q_pred=q1, q0) = -45, C0 = 0:
    //   a0 = 0 + (0 - 45)/2 = -22.5, b0 = 0 + (-45 - 0)/2 = -22.5.
    // Key 1: L(q1,q0) = -45, L(q0,q1) = 45, C1 = 0: a1 = 45 + (0+45)/2 = 67.5, b1 = 67.5.
    //  5: seg 0->1, s=.25: P=11.25, Q=-22.5+.25*90=0, h=.375 -> .625*11.25 = 7.03125 -> 14.0625 deg
    // 10: s=.5: P=22.5, Q=22.5 -> 45 deg
    // 15: s=.75: P=33.75, Q=45, h=.375 -> 21.09375+16.875 = 37.96875 -> 75.9375 deg
    // 25: seg 1->0, s=.25: P=33.75, Q=67.5-.25*90=45 -> 75.9375 deg (mirror image)
    // 30: s=.5: P=22.5, Q=22.5 -> 45 deg;  35: s=.75 -> 14.0625 deg
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 4, M3G_SQUAD);
    std::vector<float> q0 = qz(0), q1 = qz(90);
    key(ks, 0, 0, {q0[0], q0[1], q0[2], q0[3]});
    key(ks, 1, 20, {q1[0], q1[1], q1[2], q1[3]});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 40), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
    expect_quat(sample(ks, 5), qz(14.0625), 1e-4f, "t=5");
    expect_quat(sample(ks, 10), qz(45), 1e-4f, "t=10");
    expect_quat(sample(ks, 15), qz(75.9375), 1e-4f, "t=15");
    expect_quat(sample(ks, 20), qz(90), 1e-4f, "t=20");
    expect_quat(sample(ks, 25), qz(75.9375), 1e-4f, "t=25");
    expect_quat(sample(ks, 30), qz(45), 1e-4f, "t=30");
    expect_quat(sample(ks, 35), qz(14.0625), 1e-4f, "t=35");
    expect_quat(sample(ks, 40), qz(0), 1e-4f, "t=40");
}

TEST_F(KeyframeSequenceTest, SlerpOppositeQuaternionsStayFiniteAndUnit) {
    // (0,0,0,1) -> (0,0,0,-1): c = -1, sin θ = 0. The in-between plane is
    // arbitrary (§1.5), but every sample must be a finite unit quaternion and
    // the keys must be hit exactly.
    Ref<m3g_keyframe_sequence> ks = make_seq(2, 4, M3G_SLERP);
    key(ks, 0, 0, {0, 0, 0, 1});
    key(ks, 1, 10, {0, 0, 0, -1});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 10), M3G_OK);
    for (int t = 0; t <= 10; ++t) {
        SCOPED_TRACE(t);
        std::vector<float> q = sample(ks, t);
        float n2 = 0;
        for (float x : q) {
            EXPECT_TRUE(std::isfinite(x));
            n2 += x * x;
        }
        EXPECT_NEAR(n2, 1.0f, 1e-3f);
    }
    EXPECT_VEC_NEAR(sample(ks, 0), 1e-5f, 0, 0, 0, 1);
    EXPECT_VEC_NEAR(sample(ks, 10), 1e-5f, 0, 0, 0, -1);
}

TEST_F(KeyframeSequenceTest, DuplicateOfASampledSequenceOutlivesTheOriginal) {
    // The wrapped-range LOOP sequence of §9, sampled (caches built), duplicated,
    // the original released: the copy samples the same table (t=0 -> 2, 45 -> 1.5).
    Ref<m3g_keyframe_sequence> ks = wrapped_range_seq(M3G_LOOP);
    EXPECT_VEC_NEAR(sample(ks, 0), kEps, 2);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(ks.obj(), d.out()), M3G_OK);
    ks.reset();
    m3g_keyframe_sequence *dk = m3g_as_keyframe_sequence(d.get());
    ASSERT_NE(dk, nullptr);
    EXPECT_VEC_NEAR(sample(dk, 0), kEps, 2);
    EXPECT_VEC_NEAR(sample(dk, 45), kEps, 1.5f);
    EXPECT_VEC_NEAR(sample(dk, 20), kEps, 1.5f);
}

/* ---- out of memory while building the caches --------------------------------- */

TEST_F(KeyframeSequenceTest, OutOfMemoryWhileSamplingThenRecovers) {
    // A wrapped valid range with SPLINE needs derived arrays. Whatever
    // allocation fails during the first sample, the call reports M3G_OK or
    // M3G_NO_MEMORY, and the next sample (memory available) gives the right
    // value: the §9 wrapped-range LOOP table at t=45 is 1.5 for LINEAR; for
    // the same keys with SPLINE we only require the key value at t=30 (0).
    const long failed_before = failed_allocations();
    for (long n = 0; n < 20; ++n) {
        SCOPED_TRACE(n);
        for (int interp : {M3G_LINEAR, M3G_SPLINE}) {
            Ref<m3g_keyframe_sequence> ks = make_seq(4, 1, interp);
            key(ks, 0, 30, {0});
            key(ks, 1, 40, {1});
            key(ks, 2, 45, {99});
            key(ks, 3, 10, {3});
            ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 50), M3G_OK);
            ASSERT_EQ(m3g_keyframe_sequence_set_valid_range(ks, 3, 1), M3G_OK);
            ASSERT_EQ(m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP), M3G_OK);
            float out[1];
            fail_allocation_after(n);
            m3g_status st = m3g_keyframe_sequence_sample(ks, 45, out, 1, nullptr);
            stop_failing_allocations();
            EXPECT_TRUE(st == M3G_OK || st == M3G_NO_MEMORY) << st;
            if (interp == M3G_LINEAR) {
                if (st == M3G_OK) {
                    EXPECT_NEAR(out[0], 1.5f, kEps);
                }
                EXPECT_VEC_NEAR(sample(ks, 45), kEps, 1.5f);
            }
            EXPECT_VEC_NEAR(sample(ks, 30), kEps, 0);
        }
    }
    // at least the first attempts really hit a failing allocation (caches are
    // built on the first sample); if none did, this test exercised nothing
    EXPECT_GT(failed_allocations(), failed_before);
}

TEST_F(KeyframeSequenceTest, OutOfMemoryWhileBuildingQuaternionCachesThenRecovers) {
    // Keys qz(0) at 0 and qz(90) at 20 (CONSTANT, duration 40), sampled at
    // t = 5: s = 5/20 = 0.25. SLERP: qz(0.25 * 90) = qz(22.5). SQUAD (§1.5):
    // with both ends open the tangent factors are 0, so the inner quaternions
    // are a0 = q0 exp(-L/2) = qz(-45), b1 = q1 exp(L/2) = qz(135) (L =
    // log(q0^-1 q1) = (0, 0, pi/4)); slerp(q0, q1, s) = qz(22.5),
    // slerp(a0, b1, s) = qz(-45 + 0.25 * 180) = qz(0), and
    // slerp(qz(22.5), qz(0), 2 s (1 - s) = 0.375) = qz(22.5 - 0.375 * 22.5)
    // = qz(14.0625). Whatever allocation fails while the caches are built,
    // the sample reports M3G_OK or M3G_NO_MEMORY and the next one is right.
    const long failed_before = failed_allocations();
    for (long n = 0; n < 20; ++n) {
        SCOPED_TRACE(n);
        for (int interp : {M3G_SLERP, M3G_SQUAD}) {
            Ref<m3g_keyframe_sequence> ks = make_seq(2, 4, interp);
            std::vector<float> q0 = qz(0), q1 = qz(90);
            ASSERT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 0, 0, q0.data(), 4), M3G_OK);
            ASSERT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 1, 20, q1.data(), 4), M3G_OK);
            ASSERT_EQ(m3g_keyframe_sequence_set_duration(ks, 40), M3G_OK);
            float out[4];
            fail_allocation_after(n);
            m3g_status st = m3g_keyframe_sequence_sample(ks, 5, out, 4, nullptr);
            stop_failing_allocations();
            EXPECT_TRUE(st == M3G_OK || st == M3G_NO_MEMORY) << st;
            expect_quat(sample(ks, 5), qz(interp == M3G_SLERP ? 22.5 : 14.0625), 1e-5f,
                        interp == M3G_SLERP ? "SLERP" : "SQUAD");
        }
    }
    EXPECT_GT(failed_allocations(), failed_before);
}

} // namespace

/* ---- segment search over many keys -------------------------------------------- */

namespace {

/* LINEAR keys k = 0..999 at t = 10k with value k^2 (exact in float), so for
 * t in [0, 9990), with k = floor(t / 10), value(t) = k^2 + (t - 10k)/10 (2k+1),
 * and 999^2 after. A wrong segment extrapolates a different chord, so the
 * sampler's search (cursor, gallop forward, binary search back) must land in
 * the right segment wherever it comes from. */
class ManyKeysTest : public KeyframeSequenceTest {
protected:
    void SetUp() override {
        KeyframeSequenceTest::SetUp();
        ASSERT_EQ(M3G_OK, m3g_keyframe_sequence_create(1000, 1, M3G_LINEAR, ks_.out()));
        for (int k = 0; k < 1000; ++k) {
            float v = (float)(k * k);
            ASSERT_EQ(M3G_OK, m3g_keyframe_sequence_set_keyframe(ks_, k, 10 * k, &v, 1));
        }
        ASSERT_EQ(M3G_OK, m3g_keyframe_sequence_set_duration(ks_, 10000));
    }
    void TearDown() override {
        ks_.reset();
        KeyframeSequenceTest::TearDown();
    }
    void expect_at(int32_t t) {
        float v = -1.0f;
        int32_t validity = 0;
        ASSERT_EQ(M3G_OK, m3g_keyframe_sequence_sample(ks_, t, &v, 1, &validity)) << "t=" << t;
        double want = 999.0 * 999.0;
        if (t < 9990) {
            int k = t / 10;
            want = (double)k * k + (t - 10.0 * k) / 10.0 * (2.0 * k + 1.0);
        }
        EXPECT_NEAR(v, want, 1e-6 * want + 1e-3) << "t=" << t;
    }
    Ref<m3g_keyframe_sequence> ks_;
};

}  // namespace

TEST_F(ManyKeysTest, ForwardStridesOfEveryLength) {
    /* strides inside a segment, to the next one, two ahead (23, 27), and
     * skipping about 3, 37 and 370 keys */
    const int32_t strides[] = {3, 10, 17, 23, 27, 37, 370, 3701};
    for (int32_t stride : strides) {
        for (int32_t t = 0; t < 10000; t += stride) expect_at(t);
        expect_at(9989);
        expect_at(9990);
    }
}

TEST_F(ManyKeysTest, BackwardAndScatteredJumps) {
    const int32_t times[] = {9985, 5, 5005, 4995, 9999, 0, 10, 9, 7777, 1234, 1233, 8888, 20};
    for (int32_t t : times) expect_at(t);
    for (int32_t t = 9990; t >= 0; t -= 333) expect_at(t);
}

TEST_F(ManyKeysTest, LoopWrapsIntoTheLastSegment) {
    /* LOOP: the wrap segment runs from key 999 (t 9990, value 999^2 = 998001)
     * to key 0 (t 10000 = 0 + D, value 0): at 9995, 998001 * (1 - 5/10). */
    ASSERT_EQ(M3G_OK, m3g_keyframe_sequence_set_repeat_mode(ks_, M3G_LOOP));
    float v = -1.0f;
    int32_t validity;
    ASSERT_EQ(M3G_OK, m3g_keyframe_sequence_sample(ks_, 9995, &v, 1, &validity));
    EXPECT_NEAR(v, 499000.5f, 0.1f);
    /* 25: k = 2, 4 + 0.5 * 5 */
    ASSERT_EQ(M3G_OK, m3g_keyframe_sequence_sample(ks_, 25, &v, 1, &validity));
    EXPECT_NEAR(v, 6.5f, 1e-3f);
    /* 15005 loops to 5005: k = 500, 250000 + 0.5 * 1001 */
    ASSERT_EQ(M3G_OK, m3g_keyframe_sequence_sample(ks_, 10000 + 5005, &v, 1, &validity));
    EXPECT_NEAR(v, 250500.5f, 0.1f);
}
