/*
 * m3g_test_util.h - shared helpers of the C-level tests.
 *
 * - A counting allocator installed through m3g_set_allocator before any
 *   object exists (a global gtest Environment). Every test fixture derived
 *   from M3GTest checks in TearDown that the number of live blocks is back
 *   to what it was in SetUp (so every reference a test takes must be
 *   released), and that release() always got the size alloc() was asked for.
 * - Ref<T>: a scope guard that drops one reference at the end of a scope.
 * - Small builders for sequences, tracks and controllers.
 */
#ifndef M3G_TEST_UTIL_H
#define M3G_TEST_UTIL_H

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <initializer_list>
#include <vector>

extern "C" {
#include <m3g/m3g.h>
}

namespace m3gtest {

/* ---- counting allocator -------------------------------------------------- */

struct AllocStats {
    long live_blocks;
    long total_allocs;
    long size_mismatches;
    long foreign_releases;
    long fail_countdown; /* allocations left before one fails; -1: never */
    long failed_allocs;
    size_t live_bytes;   /* asked sizes of the live blocks */
    size_t peak_bytes;   /* the most live_bytes reached (a test may reset it) */
};

inline AllocStats &alloc_stats() {
    static AllocStats s = {0, 0, 0, 0, -1, 0, 0, 0};
    return s;
}

/* Header in front of each block: the asked size and a magic word, padded so
 * the user block keeps max_align_t alignment. */
struct alignas(alignof(std::max_align_t)) BlockHeader {
    size_t size;
    uint32_t magic;
};
static const uint32_t kBlockMagic = 0x4D334721u; /* "M3G!" */

/* Optional record of the sizes asked for, and a size from which requests are
 * refused (0: none), so that a test can check which blocks a call asked for,
 * in which order, without the machine providing (or zero-filling) them. */
struct AllocRequestLog {
    bool recording = false;
    size_t refuse_from = 0;
    std::vector<size_t> sizes;   /* every request while recording, in order */
    std::vector<bool> granted;   /* whether each was */
};

inline AllocRequestLog &alloc_request_log() {
    static AllocRequestLog log;
    return log;
}

inline bool counting_alloc_refused_by_log(size_t size) {
    AllocRequestLog &log = alloc_request_log();
    bool refuse = log.refuse_from != 0 && size >= log.refuse_from;
    if (log.recording) {
        log.sizes.push_back(size);
        log.granted.push_back(!refuse);
    }
    return refuse;
}

/* Records requests (and refuses those of at least refuse_from bytes) for its
 * lifetime. */
class ScopedAllocRequestLog {
public:
    explicit ScopedAllocRequestLog(size_t refuse_from) {
        AllocRequestLog &log = alloc_request_log();
        log.sizes.clear();
        log.granted.clear();
        log.refuse_from = refuse_from;
        log.recording = true;
    }
    ~ScopedAllocRequestLog() {
        alloc_request_log().recording = false;
        alloc_request_log().refuse_from = 0;
    }
    const std::vector<size_t> &sizes() const { return alloc_request_log().sizes; }
    const std::vector<bool> &granted() const { return alloc_request_log().granted; }
};

inline void *counting_alloc(void *ctx, size_t size) {
    (void)ctx;
    if (counting_alloc_refused_by_log(size)) {
        alloc_stats().failed_allocs++;
        return nullptr;
    }
    if (alloc_stats().fail_countdown == 0) {
        alloc_stats().fail_countdown = -1; /* one-shot */
        alloc_stats().failed_allocs++;
        return nullptr;
    }
    if (alloc_stats().fail_countdown > 0) alloc_stats().fail_countdown--;
    BlockHeader *h = static_cast<BlockHeader *>(std::malloc(sizeof(BlockHeader) + size));
    if (!h) return nullptr;
    h->size = size;
    h->magic = kBlockMagic;
    alloc_stats().live_blocks++;
    alloc_stats().total_allocs++;
    alloc_stats().live_bytes += size;
    if (alloc_stats().live_bytes > alloc_stats().peak_bytes)
        alloc_stats().peak_bytes = alloc_stats().live_bytes;
    return h + 1;
}

inline void counting_release(void *ctx, void *block, size_t size) {
    (void)ctx;
    if (!block) {
        alloc_stats().foreign_releases++; /* the contract says never NULL */
        return;
    }
    BlockHeader *h = static_cast<BlockHeader *>(block) - 1;
    if (h->magic != kBlockMagic) {
        alloc_stats().foreign_releases++;
        return; /* not ours: do not free what we did not allocate */
    }
    if (h->size != size) alloc_stats().size_mismatches++;
    h->magic = 0;
    alloc_stats().live_blocks--;
    alloc_stats().live_bytes -= h->size;
    std::free(h);
}

class AllocatorEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        m3g_allocator a;
        a.alloc = counting_alloc;
        a.release = counting_release;
        a.ctx = nullptr;
        m3g_set_allocator(&a);
    }
};

/* Lets the next n allocations succeed and fails the one after (once):
 * n = 0 fails the very next allocation. */
inline void fail_allocation_after(long n) { alloc_stats().fail_countdown = n; }
inline void stop_failing_allocations() { alloc_stats().fail_countdown = -1; }
inline long failed_allocations() { return alloc_stats().failed_allocs; }

/* Registered once per test executable (the header is included by one .cpp
 * per executable). */
static ::testing::Environment *const g_alloc_env =
    ::testing::AddGlobalTestEnvironment(new AllocatorEnvironment);

class M3GTest : public ::testing::Test {
protected:
    void SetUp() override {
        stop_failing_allocations();
        baseline_ = alloc_stats().live_blocks;
        mismatch_baseline_ = alloc_stats().size_mismatches;
        foreign_baseline_ = alloc_stats().foreign_releases;
    }
    void TearDown() override {
        stop_failing_allocations();
        EXPECT_EQ(alloc_stats().live_blocks, baseline_)
            << "blocks allocated through the m3g allocator were not released (leaked reference?)";
        EXPECT_EQ(alloc_stats().size_mismatches, mismatch_baseline_)
            << "release() was called with a size different from the one passed to alloc()";
        EXPECT_EQ(alloc_stats().foreign_releases, foreign_baseline_)
            << "release() was called with NULL or a block that alloc() did not return";
    }
    long live_blocks() const { return alloc_stats().live_blocks - baseline_; }

private:
    long baseline_ = 0;
    long mismatch_baseline_ = 0;
    long foreign_baseline_ = 0;
};

/* ---- references ----------------------------------------------------------- */

/* Owns one reference; drops it at the end of the scope. */
template <class T>
class Ref {
public:
    Ref() = default;
    explicit Ref(T *p) : p_(p) {}
    Ref(const Ref &) = delete;
    Ref &operator=(const Ref &) = delete;
    Ref(Ref &&o) noexcept : p_(o.p_) { o.p_ = nullptr; }
    Ref &operator=(Ref &&o) noexcept {
        if (this != &o) {
            reset();
            p_ = o.p_;
            o.p_ = nullptr;
        }
        return *this;
    }
    ~Ref() { reset(); }
    void reset() {
        if (p_) m3g_object_unref(M3G_OBJECT(p_));
        p_ = nullptr;
    }
    T *get() const { return p_; }
    T **out() {
        reset();
        return &p_;
    }
    operator T *() const { return p_; }
    m3g_object *obj() const { return M3G_OBJECT(p_); }
    T *release() {
        T *p = p_;
        p_ = nullptr;
        return p;
    }

private:
    T *p_ = nullptr;
};

inline Ref<m3g_group> make_group() {
    Ref<m3g_group> g;
    EXPECT_EQ(m3g_group_create(g.out()), M3G_OK);
    EXPECT_NE(g.get(), nullptr);
    return g;
}

inline Ref<m3g_world> make_world() {
    Ref<m3g_world> w;
    EXPECT_EQ(m3g_world_create(w.out()), M3G_OK);
    EXPECT_NE(w.get(), nullptr);
    return w;
}

inline Ref<m3g_keyframe_sequence> make_seq(int keys, int comps, int interp) {
    Ref<m3g_keyframe_sequence> s;
    EXPECT_EQ(m3g_keyframe_sequence_create(keys, comps, interp, s.out()), M3G_OK);
    EXPECT_NE(s.get(), nullptr);
    return s;
}

inline Ref<m3g_animation_controller> make_controller() {
    Ref<m3g_animation_controller> c;
    EXPECT_EQ(m3g_animation_controller_create(c.out()), M3G_OK);
    EXPECT_NE(c.get(), nullptr);
    return c;
}

inline Ref<m3g_animation_track> make_track(m3g_keyframe_sequence *s, int property,
                                           m3g_animation_controller *c = nullptr) {
    Ref<m3g_animation_track> t;
    EXPECT_EQ(m3g_animation_track_create(s, property, t.out()), M3G_OK);
    EXPECT_NE(t.get(), nullptr);
    if (t.get() && c) m3g_animation_track_set_controller(t, c);
    return t;
}

/* Sets keyframe i; expects success. */
inline void key(m3g_keyframe_sequence *s, int index, int time, std::initializer_list<float> v) {
    std::vector<float> vals(v);
    ASSERT_EQ(m3g_keyframe_sequence_set_keyframe(s, index, time, vals.data(), (int)vals.size()),
              M3G_OK)
        << "setting keyframe " << index << " at time " << time;
}

/* Samples; expects success. */
inline std::vector<float> sample(m3g_keyframe_sequence *s, int32_t t, int32_t *validity = nullptr) {
    int n = m3g_keyframe_sequence_get_component_count(s);
    std::vector<float> out((size_t)(n > 0 ? n : 1), -12345.0f);
    int32_t v = -7;
    EXPECT_EQ(m3g_keyframe_sequence_sample(s, t, out.data(), (int)out.size(), &v), M3G_OK)
        << "sampling at " << t;
    if (validity) *validity = v;
    return out;
}

/* m3g_object_find expected to succeed: the object found, or nullptr. */
inline m3g_object *find_object(m3g_object *root, int32_t user_id) {
    m3g_object *found = reinterpret_cast<m3g_object *>(uintptr_t(1)); /* must be overwritten */
    EXPECT_EQ(m3g_object_find(root, user_id, &found), M3G_OK);
    return found;
}

inline std::vector<float> translation(m3g_object *o) {
    std::vector<float> v(3, -12345.0f);
    EXPECT_EQ(m3g_transformable_get_translation(m3g_as_transformable(o), v.data(), 3), M3G_OK);
    return v;
}

inline std::vector<float> scale_of(m3g_object *o) {
    std::vector<float> v(3, -12345.0f);
    EXPECT_EQ(m3g_transformable_get_scale(m3g_as_transformable(o), v.data(), 3), M3G_OK);
    return v;
}

/* (angle degrees, ax, ay, az) */
inline std::vector<float> orientation(m3g_object *o) {
    std::vector<float> v(4, -12345.0f);
    EXPECT_EQ(m3g_transformable_get_orientation(m3g_as_transformable(o), v.data(), 4), M3G_OK);
    return v;
}

inline std::vector<float> row_major(const m3g_transform &t) {
    std::vector<float> v(16, -12345.0f);
    EXPECT_EQ(m3g_transform_get(&t, v.data(), 16), M3G_OK);
    return v;
}

inline m3g_transform from_rows(std::initializer_list<float> rows) {
    std::vector<float> v(rows);
    m3g_transform t;
    m3g_transform_set_identity(&t);
    EXPECT_EQ(v.size(), 16u);
    EXPECT_EQ(m3g_transform_set_matrix(&t, v.data(), 16), M3G_OK);
    return t;
}

const float kEps = 1e-4f;

/* Element-wise near comparison of a vector against expected values. */
#define EXPECT_VEC_NEAR(actual, tol, ...)                                              \
    do {                                                                               \
        const std::vector<float> m3g_exp_ = {__VA_ARGS__};                             \
        const std::vector<float> m3g_act_ = (actual);                                  \
        if (m3g_act_.size() < m3g_exp_.size())                                         \
            ADD_FAILURE() << "got " << m3g_act_.size() << " values, expected "          \
                          << m3g_exp_.size();                                          \
        else                                                                           \
            for (size_t m3g_i_ = 0; m3g_i_ < m3g_exp_.size(); ++m3g_i_)                \
                EXPECT_NEAR(m3g_act_[m3g_i_], m3g_exp_[m3g_i_], (tol))                 \
                    << "component " << m3g_i_;                                         \
    } while (0)

/* Row-major 4x4 comparison. */
#define EXPECT_MAT_NEAR(transform, tol, ...) EXPECT_VEC_NEAR(::m3gtest::row_major(transform), tol, __VA_ARGS__)

/* Applies t to a 4-vector. */
inline std::vector<float> apply(const m3g_transform &t, float x, float y, float z, float w) {
    std::vector<float> v = {x, y, z, w};
    EXPECT_EQ(m3g_transform_transform(&t, v.data(), 4), M3G_OK);
    return v;
}

/* ---- test data ---------------------------------------------------------------- */

/* tests/data/m3g/ (the real files, see its NOTICE.md), with a trailing '/'.
 * The build passes the folder as an absolute path: __FILE__ is not one under
 * a compiler cache that rewrites paths (ccache's base_dir). */
inline std::string data_dir() {
    return std::string(M3G_TEST_DATA_DIR) + "/m3g/";
}

/* The bytes of tests/data/m3g/<name> (a failed check when it cannot be read). */
inline std::vector<uint8_t> read_bytes(const std::string &name) {
    std::ifstream in(data_dir() + name, std::ios::binary);
    EXPECT_TRUE(in.good()) << name;
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
}

const double kPi = 3.14159265358979323846;
inline float deg(double r) { return (float)(r * 180.0 / kPi); }
inline float rad(double d) { return (float)(d * kPi / 180.0); }

} // namespace m3gtest

#endif
