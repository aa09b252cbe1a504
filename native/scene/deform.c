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

void m3g_deform_bone_matrices(const float mb[16], float scale, const float bias[3], float *out)
{
    /* mb column-major: element (r, c) = mb[4c + r]. */
    float a[9], inv[9], det;
    int r, c;
    for (c = 0; c < 3; c++)
        for (r = 0; r < 3; r++)
            a[3 * c + r] = mb[4 * c + r];
    /* P = (M B) S: the 3x3 part times the scale, the translation
     * (M B)_3x3 bias + t. */
    for (c = 0; c < 3; c++)
        for (r = 0; r < 3; r++)
            out[3 * c + r] = a[3 * c + r] * scale;
    for (r = 0; r < 3; r++)
        out[9 + r] = a[r] * bias[0] + a[3 + r] * bias[1] + a[6 + r] * bias[2] + mb[12 + r];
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
    for (c = 0; c < 9; c++)
        out[12 + c] = det != 0.0f ? inv[c] / det : inv[c];
}

/* out = sum over the influences, 3 floats. */
static inline void blend_position(const float *m, float w, float x, float y, float z, float *acc)
{
    acc[0] += w * (m[0] * x + m[3] * y + m[6] * z + m[9]);
    acc[1] += w * (m[1] * x + m[4] * y + m[7] * z + m[10]);
    acc[2] += w * (m[2] * x + m[5] * y + m[8] * z + m[11]);
}

static inline void blend_normal(const float *n, float w, float x, float y, float z, float *acc)
{
    acc[0] += w * (n[0] * x + n[3] * y + n[6] * z);
    acc[1] += w * (n[1] * x + n[4] * y + n[7] * z);
    acc[2] += w * (n[2] * x + n[5] * y + n[8] * z);
}

/* The skinning loop for one layout: has_p / has_n say whether positions /
 * normals are computed, ps / ns their component sizes. Called with
 * constants, so each layout gets its own branch-free loop. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void skin_layout(const m3g_skin_job *job, int has_p, int ps, int has_n, int ns)
{
    const int n = job->vertex_count;
    const int weighted = job->weighted_count < n ? job->weighted_count : n;
    const float s = job->scale;
    const float *b = job->bias;
    const float *mats = job->matrices;
    const void *rp = job->raw_positions, *rn = job->raw_normals;
    float *op = job->out_positions, *on = job->out_normals;
    int v;
    for (v = 0; v < n; v++) {
        const int k = v < weighted ? job->counts[v] : 0;
        const size_t i = (size_t)v * 3;
        float px = 0, py = 0, pz = 0, nx = 0, ny = 0, nz = 0;
        if (has_p) {
            px = raw_at(rp, ps, i);
            py = raw_at(rp, ps, i + 1);
            pz = raw_at(rp, ps, i + 2);
        }
        if (has_n) {
            nx = raw_at(rn, ns, i);
            ny = raw_at(rn, ns, i + 1);
            nz = raw_at(rn, ns, i + 2);
        }
        if (k == 0) {
            if (has_p) {
                op[i] = s * px + b[0];
                op[i + 1] = s * py + b[1];
                op[i + 2] = s * pz + b[2];
            }
            if (has_n) {
                on[i] = nx;
                on[i + 1] = ny;
                on[i + 2] = nz;
            }
        } else {
            const uint16_t *bones = job->bones + 4 * (size_t)v;
            const float *w = job->weights + 4 * (size_t)v;
            float pa[3] = {0, 0, 0}, na[3] = {0, 0, 0};
            int j;
            for (j = 0; j < k; j++) {
                const float *m = mats + 21 * (size_t)bones[j];
                if (has_p)
                    blend_position(m, w[j], px, py, pz, pa);
                if (has_n)
                    blend_normal(m + 12, w[j], nx, ny, nz, na);
            }
            if (has_p) {
                op[i] = pa[0];
                op[i + 1] = pa[1];
                op[i + 2] = pa[2];
            }
            if (has_n) {
                on[i] = na[0];
                on[i + 1] = na[1];
                on[i + 2] = na[2];
            }
        }
    }
}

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
