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

/* Layout of one matrix slot (M3G_SKIN_MATRIX_FLOATS floats): 4-lane
 * columns (lane 3 is 0) paired into 8-lane rows, so that the blend and the
 * transform are 8- or 4-wide vector operations:
 *   [0..7]   P columns 0 | 1        [8..15]  P column 2 | the translation
 *   [16..23] N columns 0 | 1        [24..31] N column 2 | 0 */
#define P_AT(c, r) (4 * (c) + (r))
#define N_AT(c, r) (16 + 4 * (c) + (r))

/* Unrolls the short constant loops of the kernel completely, so the blend
 * stays in vector registers (GCC and Clang; others ignore it). */
#if defined(__GNUC__)
#define UNROLL_ALL _Pragma("GCC unroll 8")
#else
#define UNROLL_ALL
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

/* The skinning loop for one layout: has_p / has_n say whether positions /
 * normals are computed, ps / ns their component sizes. Called with
 * constants, so each layout gets its own loop. Per vertex the four slots'
 * matrices are blended (unused slots point at the zero matrix with weight
 * 0, so there is no branch on the influence count), then the blend is
 * applied once, 4 lanes wide. Every loop has a constant trip count of 8 or
 * 4 lanes, which the compiler turns into vector operations; stores are 4
 * lanes wide, the 4th overwritten by the next vertex (the last vertex is
 * stored as 3). */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void skin_layout(const m3g_skin_job *job, int has_p, int ps, int has_n, int ns)
{
    const int n = job->vertex_count;
    const int weighted = job->weighted_count < n ? job->weighted_count : n;
    const int lo = has_p ? 0 : 16, hi = has_n ? M3G_SKIN_MATRIX_FLOATS : 16;
    const float *mats = job->matrices;
    const void *rp = job->raw_positions, *rn = job->raw_normals;
    float *op = job->out_positions, *on = job->out_normals;
    int v, e, r;
    for (v = 0; v < weighted; v++) {
        const uint32_t *sl = job->slots + 4 * (size_t)v;
        const float *w = job->weights + 4 * (size_t)v;
        const float *m0 = mats + M3G_SKIN_MATRIX_FLOATS * (size_t)sl[0];
        const float *m1 = mats + M3G_SKIN_MATRIX_FLOATS * (size_t)sl[1];
        const float *m2 = mats + M3G_SKIN_MATRIX_FLOATS * (size_t)sl[2];
        const float *m3 = mats + M3G_SKIN_MATRIX_FLOATS * (size_t)sl[3];
        const float w0 = w[0], w1 = w[1], w2 = w[2], w3 = w[3];
        const size_t i = (size_t)v * 3;
        const int last = v == n - 1;
        float acc[M3G_SKIN_MATRIX_FLOATS], o[4];
        UNROLL_ALL
        for (e = lo; e < hi; e += 8)
            for (r = e; r < e + 8; r++)
                acc[r] = w0 * m0[r] + w1 * m1[r] + w2 * m2[r] + w3 * m3[r];
        if (has_p) {
            const float x = raw_at(rp, ps, i), y = raw_at(rp, ps, i + 1),
                        z = raw_at(rp, ps, i + 2);
            for (r = 0; r < 4; r++)
                o[r] = acc[P_AT(0, r)] * x + acc[P_AT(1, r)] * y + acc[P_AT(2, r)] * z +
                       acc[P_AT(3, r)];
            if (!last)
                for (r = 0; r < 4; r++)
                    op[i + r] = o[r];
            else
                for (r = 0; r < 3; r++)
                    op[i + r] = o[r];
        }
        if (has_n) {
            const float x = raw_at(rn, ns, i), y = raw_at(rn, ns, i + 1),
                        z = raw_at(rn, ns, i + 2);
            for (r = 0; r < 4; r++)
                o[r] = acc[N_AT(0, r)] * x + acc[N_AT(1, r)] * y + acc[N_AT(2, r)] * z;
            if (!last)
                for (r = 0; r < 4; r++)
                    on[i + r] = o[r];
            else
                for (r = 0; r < 3; r++)
                    on[i + r] = o[r];
        }
    }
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

/* On x86-64 glibc an AVX2 copy of the kernel is picked at load time (8-lane
 * rows in one register); the arithmetic is the same C, without FMA, so both
 * copies give the same bits. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__GLIBC__)
__attribute__((target_clones("avx2", "default")))
#endif
void m3g_deform_skin(const m3g_skin_job *job)
{
    const int has_p = job->out_positions != NULL, has_n = job->raw_normals != NULL;
    const int ps = job->position_size, ns = job->normal_size;
    /* The common layouts get their own loops; the rest share a generic one. */
    if (has_p && has_n && ps == 2 && ns == 2)
        skin_layout(job, 1, 2, 1, 2);
    else if (has_p && has_n && ps == 2 && ns == 1)
        skin_layout(job, 1, 2, 1, 1);
    else if (has_p && !has_n && ps == 2)
        skin_layout(job, 1, 2, 0, 1);
    else
        skin_layout(job, has_p, ps, has_n, ns);
}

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
