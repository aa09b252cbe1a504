/*
 * deform.c - skinning and morphing math (spec 6.1, 6.2) on plain arrays, and
 * the raw -> float conversions the Mesh classes share. No allocation, no
 * object access: the callers (skinned_mesh.c, morphing_mesh.c, mesh.c) hand
 * in the arrays and own the outputs.
 */
#include "geometry_internal.h"

/* Raw value i of a component array of size 1 (int8_t) or 2 (int16_t). */
static inline float raw_at(const void *raw, int size, size_t i)
{
    return size == 1 ? (float)((const int8_t *)raw)[i] : (float)((const int16_t *)raw)[i];
}

void m3g_deform_convert(const void *raw, int size, int comps, int vertex_count, float scale,
                        const float *bias, float *out)
{
    static const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const float *b = bias ? bias : zero;
    int v, c;
    size_t i = 0;
    for (v = 0; v < vertex_count; v++)
        for (c = 0; c < comps; c++, i++)
            out[i] = scale * raw_at(raw, size, i) + b[c];
}

void m3g_deform_colors(const void *raw, int comps, int vertex_count, float *out)
{
    const uint8_t *p = (const uint8_t *)raw;
    const float k = 1.0f / 255.0f;
    int v;
    for (v = 0; v < vertex_count; v++, p += comps, out += 4) {
        out[0] = p[0] * k;
        out[1] = p[1] * k;
        out[2] = p[2] * k;
        out[3] = comps == 4 ? p[3] * k : 1.0f;
    }
}

/* --- skinning ---------------------------------------------------------------- */

/* Layout of one matrix slot (M3G_SKIN_MATRIX_FLOATS floats): four 8-lane
 * rows, row c holding column c of P and column c of N, 4 lanes each (lane 3
 * is 0), so that one 8-lane operation blends or applies a column of both:
 *   [0..7]   P column 0 | N column 0      [8..15]  P column 1 | N column 1
 *   [16..23] P column 2 | N column 2      [24..31] the translation | 0 */
#define P_AT(c, r) (8 * (c) + (r))
#define N_AT(c, r) (8 * (c) + 4 + (r))

/* The kernel is written with GCC/Clang generic vectors, which each target
 * lowers to what it has: SSE on x86-64 (AVX in the AVX2 copy), NEON on
 * aarch64, scalar code on ARMv5TE. The project's compilers (GCC 12 for the
 * host and the cross targets, Clang for the fuzz build) all have them and
 * __builtin_shufflevector, so there is no plain-C copy. Loads and stores go
 * through memcpy: the matrix scratch and the outputs come from the allocator
 * hooks, which promise no more than float alignment. */
typedef float m3g_v4 __attribute__((vector_size(16)));
typedef float m3g_v8 __attribute__((vector_size(32)));

/* Clang contracts a * b + c into an FMA within an expression by default;
 * that would change the bits (GCC does not in the ISO C mode we build in). */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

void m3g_deform_bone_matrices(const float mb[16], float scale, const float bias[3], float *out)
{
    /* mb column-major: element (r, c) = mb[4c + r]. */
    float a[9], inv[9], det;
    int r, c;
    memset(out, 0, M3G_SKIN_MATRIX_FLOATS * sizeof *out);
    for (c = 0; c < 3; c++)
        for (r = 0; r < 3; r++)
            a[3 * c + r] = mb[4 * c + r];
    /* P = (M B) S: the 3x3 part times the scale, the translation
     * (M B)_3x3 bias + t. */
    for (c = 0; c < 3; c++)
        for (r = 0; r < 3; r++)
            out[P_AT(c, r)] = a[3 * c + r] * scale;
    for (r = 0; r < 3; r++)
        out[P_AT(3, r)] = a[r] * bias[0] + a[3 + r] * bias[1] + a[6 + r] * bias[2] + mb[12 + r];
    /* N = inverse transpose of A = cofactor(A) / det(A). The cofactor matrix
     * C has C(r,c) = (-1)^(r+c) minor(r,c); (A^-1)^T = C / det. */
#define A(r, c) a[3 * (c) + (r)]
    inv[0] = A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1); /* C(0,0) */
    inv[1] = A(0, 2) * A(2, 1) - A(0, 1) * A(2, 2); /* C(1,0) */
    inv[2] = A(0, 1) * A(1, 2) - A(0, 2) * A(1, 1); /* C(2,0) */
    inv[3] = A(1, 2) * A(2, 0) - A(1, 0) * A(2, 2); /* C(0,1) */
    inv[4] = A(0, 0) * A(2, 2) - A(0, 2) * A(2, 0); /* C(1,1) */
    inv[5] = A(0, 2) * A(1, 0) - A(0, 0) * A(1, 2); /* C(2,1) */
    inv[6] = A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0); /* C(0,2) */
    inv[7] = A(0, 1) * A(2, 0) - A(0, 0) * A(2, 1); /* C(1,2) */
    inv[8] = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0); /* C(2,2) */
#undef A
    det = a[0] * inv[0] + a[3] * inv[3] + a[6] * inv[6];
    for (c = 0; c < 3; c++)
        for (r = 0; r < 3; r++)
            out[N_AT(c, r)] = det != 0.0f ? inv[3 * c + r] / det : inv[3 * c + r];
}

void m3g_deform_fixed_matrices(float scale, const float bias[3], float *zero, float *identity)
{
    int r;
    memset(zero, 0, M3G_SKIN_MATRIX_FLOATS * sizeof *zero);
    memset(identity, 0, M3G_SKIN_MATRIX_FLOATS * sizeof *identity);
    for (r = 0; r < 3; r++) {
        identity[P_AT(r, r)] = scale;
        identity[P_AT(3, r)] = bias[r];
        identity[N_AT(r, r)] = 1.0f;
    }
}

/* The halves of an 8-lane row: two 4-lane columns. */
#define LO4(v8) __builtin_shufflevector((v8), (v8), 0, 1, 2, 3)
#define HI4(v8) __builtin_shufflevector((v8), (v8), 4, 5, 6, 7)

/* Lanes [at, at + 8) (BLEND8) or [at, at + 4) (BLEND4) of the weighted sum
 * w0 m0 + w1 m1 + w2 m2 + w3 m3, summed left to right. Macros, not
 * functions: an 8-lane vector passed by value would change the ABI of the
 * non-AVX build (GCC warns about it). */
#define BLEND(type, at)                                                                  \
    __extension__({                                                                      \
        type a_, b_, c_, d_;                                                             \
        memcpy(&a_, m0 + (at), sizeof a_);                                               \
        memcpy(&b_, m1 + (at), sizeof b_);                                               \
        memcpy(&c_, m2 + (at), sizeof c_);                                               \
        memcpy(&d_, m3 + (at), sizeof d_);                                               \
        w0 * a_ + w1 * b_ + w2 * c_ + w3 * d_;                                           \
    })
#define BLEND8(at) BLEND(m3g_v8, at)
#define BLEND4(at) BLEND(m3g_v4, at)

/* Stores the 3 lanes of a vertex, and a 4th (overwritten by the next vertex)
 * unless it is the last one: one 4-lane store instead of three. */
static inline void store3(float *out, m3g_v4 o, int last)
{
    if (last)
        memcpy(out, &o, 3 * sizeof(float));
    else
        memcpy(out, &o, sizeof o);
}

/* Each layout gets its own loop (the sizes and has_* are constants in it),
 * except when optimising for size: without vector registers (ARMv5TE) every
 * vector operation is a row of scalar ones, and eight inlined copies of the
 * vertex would multiply the code. */
#if defined(__GNUC__) && !defined(__OPTIMIZE_SIZE__)
#define ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define ALWAYS_INLINE inline
#endif
/* The same for the short loops over the rows and outputs: unrolled (-O2
 * would keep the rows in memory), except when optimising for size. */
#if defined(__GNUC__) && !defined(__OPTIMIZE_SIZE__)
#define UNROLL_ROWS _Pragma("GCC unroll 4")
#else
#define UNROLL_ROWS
#endif

/* The raw x, y, z of vertex v as floats in lanes 0-2 (lane 3: the next
 * vertex's x, or 0 for the last vertex, whose array ends at its z). The four
 * 8- or 16-bit values are widened by repeating each across its 32-bit lane
 * (the same whatever the byte order) and shifting it down arithmetically:
 * GCC 12 lowers a direct 4 x 16 -> 4 x 32 conversion piecewise. */
typedef int8_t m3g_b4 __attribute__((vector_size(4)));
typedef int8_t m3g_b8 __attribute__((vector_size(8)));
typedef int16_t m3g_s4 __attribute__((vector_size(8)));
typedef int16_t m3g_s8 __attribute__((vector_size(16)));
typedef int32_t m3g_i4 __attribute__((vector_size(16)));
static ALWAYS_INLINE m3g_v4 raw_xyz(const void *raw, int size, size_t i, int last)
{
    if (!last && size == 2) {
        m3g_s4 s;
        m3g_s8 wide;
        memcpy(&s, (const int16_t *)raw + i, sizeof s);
        wide = __builtin_shufflevector(s, s, 0, 0, 1, 1, 2, 2, 3, 3);
        return __builtin_convertvector((m3g_i4)wide >> 16, m3g_v4);
    }
    if (!last) {
        /* Two pairings (bytes, then the 16-bit pairs): plain unpacks on SSE2. */
        m3g_b4 b;
        m3g_b8 pairs;
        m3g_s8 wide;
        memcpy(&b, (const int8_t *)raw + i, sizeof b);
        pairs = __builtin_shufflevector(b, b, 0, 0, 1, 1, 2, 2, 3, 3);
        wide = __builtin_shufflevector((m3g_s4)pairs, (m3g_s4)pairs, 0, 0, 1, 1, 2, 2, 3, 3);
        return __builtin_convertvector((m3g_i4)wide >> 24, m3g_v4);
    }
    return (m3g_v4){raw_at(raw, size, i), raw_at(raw, size, i + 1), raw_at(raw, size, i + 2),
                    0.0f};
}

/* Lane k of a in every lane; SPLAT8: lane k of each half in that half. */
#define SPLAT(a, k) __builtin_shufflevector((a), (a), k, k, k, k)
#define SPLAT8(a, k) __builtin_shufflevector((a), (a), k, k, k, k, 4 + k, 4 + k, 4 + k, 4 + k)

/* Skins vertex v (< weighted_count) of one layout: has_p / has_n say whether
 * positions / normals are computed, ps / ns their component sizes; `last`:
 * v is the mesh's last vertex; `wide`: the target has 8-lane registers. The
 * four slots' matrices are blended (unused slots point at the zero matrix
 * with weight 0, so there is no branch on the influence count), then the
 * blend is applied once:
 *   position = c0 x + c1 y + c2 z + t,  normal = c0 x + c1 y + c2 z,
 * left to right, each lane as the scalar expression would be (no FMA). With
 * both and `wide`, rows and applies are 8 lanes (position | normal);
 * otherwise each is done on the 4-lane halves of the rows (P's, then N's). */
static ALWAYS_INLINE void skin_vertex(const m3g_skin_job *job, int v, int has_p, int ps,
                                      int has_n, int ns, int last, int wide)
{
    const uint32_t *off = job->offsets + 4 * (size_t)v;
    const float *w = job->weights + 4 * (size_t)v;
    const float *m0 = job->matrices + off[0], *m1 = job->matrices + off[1],
                *m2 = job->matrices + off[2], *m3 = job->matrices + off[3];
    const float w0 = w[0], w1 = w[1], w2 = w[2], w3 = w[3];
    const size_t i = (size_t)v * 3;
    int c, k;
    if (has_p && has_n && wide) {
        /* Row 3 (the translation | 0) 8 wide too: the weights are already
         * spread over 8 lanes, and an AVX operation costs what an SSE one
         * does. */
        m3g_v8 row[4], o;
        m3g_v4 p = raw_xyz(job->raw_positions, ps, i, last);
        m3g_v4 q = raw_xyz(job->raw_normals, ns, i, last);
        m3g_v8 pq = __builtin_shufflevector(p, q, 0, 1, 2, 3, 4, 5, 6, 7);
        UNROLL_ROWS
        for (c = 0; c < 4; c++)
            row[c] = BLEND8(8 * c);
        o = row[0] * SPLAT8(pq, 0) + row[1] * SPLAT8(pq, 1) + row[2] * SPLAT8(pq, 2);
        store3(job->out_positions + i, LO4(o) + LO4(row[3]), last);
        store3(job->out_normals + i, HI4(o), last);
        return;
    }
    /* k = 0: the position, k = 1: the normal. */
    UNROLL_ROWS
    for (k = !has_p; k < 1 + has_n; k++) {
        const int at = k ? N_AT(0, 0) : P_AT(0, 0);
        m3g_v4 row[3], o;
        m3g_v4 r = k ? raw_xyz(job->raw_normals, ns, i, last)
                     : raw_xyz(job->raw_positions, ps, i, last);
        UNROLL_ROWS
        for (c = 0; c < 3; c++)
            row[c] = BLEND4(at + 8 * c);
        o = row[0] * SPLAT(r, 0) + row[1] * SPLAT(r, 1) + row[2] * SPLAT(r, 2);
        if (!k)
            o = o + BLEND4(P_AT(3, 0));
        store3((k ? job->out_normals : job->out_positions) + i, o, last);
    }
}

/* The skinning loop for one layout (see skin_vertex). Called with constants,
 * so each layout gets its own loop; the last vertex is skinned outside it, so
 * the loop's stores are all 4 lanes wide. */
static ALWAYS_INLINE void skin_layout(const m3g_skin_job *job_in, int has_p, int ps,
                                      int has_n, int ns, int wide)
{
    /* A local copy: the stores through the outputs cannot change it, so its
     * fields stay in registers. */
    const m3g_skin_job local = *job_in, *job = &local;
    const int n = job->vertex_count;
    const int weighted = job->weighted_count < n ? job->weighted_count : n;
    const int body = weighted < n ? weighted : n - 1;
    const void *rp = job->raw_positions, *rn = job->raw_normals;
    float *op = job->out_positions, *on = job->out_normals;
    int v, r;
    for (v = 0; v < body; v++)
        skin_vertex(job, v, has_p, ps, has_n, ns, 0, wide);
    if (v < weighted)
        skin_vertex(job, v++, has_p, ps, has_n, ns, 1, wide);
    /* The vertices past the influence data are not skinned. */
    for (; v < n; v++) {
        const size_t i = (size_t)v * 3;
        for (r = 0; r < 3; r++) {
            if (has_p)
                op[i + r] = job->scale * raw_at(rp, ps, i + r) + job->bias[r];
            if (has_n)
                on[i + r] = raw_at(rn, ns, i + r);
        }
    }
}

/* The common layouts get their own loops; the rest share a generic one. */
static ALWAYS_INLINE void skin_layouts(const m3g_skin_job *job, int wide)
{
    const int has_p = job->out_positions != NULL, has_n = job->raw_normals != NULL;
    const int ps = job->position_size, ns = job->normal_size;
    if (has_p && has_n && ps == 2 && ns == 2)
        skin_layout(job, 1, 2, 1, 2, wide);
    else if (has_p && has_n && ps == 2 && ns == 1)
        skin_layout(job, 1, 2, 1, 1, wide);
    else if (has_p && !has_n && ps == 2)
        skin_layout(job, 1, 2, 0, 1, wide);
    else
        skin_layout(job, has_p, ps, has_n, ns, wide);
}

/* On x86-64 an AVX2 copy of the kernel (8-lane rows in one register) is used
 * when the CPU has AVX2; the arithmetic is the same C, without FMA (not
 * enabled by target("avx2")), so both copies give the same bits. Elsewhere
 * (SSE2, NEON, scalar) the registers hold 4 lanes: 8-lane operations would be
 * split, with their weight broadcasts built through memory, so that copy uses
 * 4-lane rows only. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target("avx2"))) static void skin_avx2(const m3g_skin_job *job)
{
    skin_layouts(job, 1);
}

void m3g_deform_skin(const m3g_skin_job *job)
{
    if (__builtin_cpu_supports("avx2"))
        skin_avx2(job);
    else
        skin_layouts(job, 0);
}
#else
void m3g_deform_skin(const m3g_skin_job *job)
{
    skin_layouts(job, 0);
}
#endif

/* --- morphing ------------------------------------------------------------------ */

void m3g_deform_morph(const void *base, const void *const *targets, const float *weights,
                      int target_count, int size, int comps, int vertex_count, float scale,
                      const float *bias, float *out)
{
    static const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const float *bb = bias ? bias : zero;
    float base_weight = 1.0f;
    int j, v, c;
    size_t i = 0;
    /* R = B + sum w_j (T_j - B) = (1 - sum w_j) B + sum w_j T_j. */
    for (j = 0; j < target_count; j++)
        base_weight -= weights[j];
    for (v = 0; v < vertex_count; v++) {
        for (c = 0; c < comps; c++, i++) {
            float r = base_weight * raw_at(base, size, i);
            for (j = 0; j < target_count; j++)
                r += weights[j] * raw_at(targets[j], size, i);
            out[i] = scale * r + bb[c];
        }
    }
}

void m3g_deform_morph_colors(const void *base, const void *const *targets,
                             const float *weights, int target_count, int comps,
                             int vertex_count, float *out)
{
    const float k = 1.0f / 255.0f;
    float base_weight = 1.0f;
    int j, v, c;
    for (j = 0; j < target_count; j++)
        base_weight -= weights[j];
    for (v = 0; v < vertex_count; v++, out += 4) {
        for (c = 0; c < comps; c++) {
            size_t i = (size_t)v * (size_t)comps + (size_t)c;
            float r = base_weight * ((const uint8_t *)base)[i];
            for (j = 0; j < target_count; j++)
                r += weights[j] * ((const uint8_t *)targets[j])[i];
            out[c] = m3g_clampf(r * k, 0.0f, 1.0f);
        }
        if (comps == 3)
            out[3] = 1.0f;
    }
}
