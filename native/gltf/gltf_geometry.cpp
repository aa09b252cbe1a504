/*
 * gltf_geometry.cpp - glTF meshes to VertexBuffers and TriangleStripArrays
 * (docs/GLTF.md, "Meshes"): attributes read as floats, primitives of the
 * same vertex layout concatenated into one VertexBuffer (at most 65,535
 * vertices: a larger primitive is split by triangles), positions and texture
 * coordinates quantised to 16 bits with a per-buffer scale and bias, normals
 * to bytes, colours to bytes; morph targets as absolute target buffers;
 * skinned vertices reordered so that equal influences are contiguous.
 */
#include "gltf_internal.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace gltf {

namespace {

const int kMaxVertices = 65535;
const int kWeightUnits = 255; /* skin weights are multiples of 1/255 */

/* Float streams of a vertex set, in fixed slots. */
enum { S_POS, S_NRM, S_COL, S_UV0, S_UV1, S_JOINT, S_WEIGHT, S_TARGETS };
inline int s_tpos(int t) { return S_TARGETS + 3 * t; }
inline int s_tnrm(int t) { return S_TARGETS + 3 * t + 1; }
inline int s_tcol(int t) { return S_TARGETS + 3 * t + 2; }

struct stream {
    int comps = 0; /* 0: absent */
    std::vector<float> v;
};

struct vertex_set {
    std::vector<stream> s;
    int count = 0;
    std::vector<uint32_t> tris;
    /* per submesh: (material, vertex colours) and the range of its triangles */
    struct sub {
        int material;
        bool vertex_colors;
        size_t first_tri, tri_count;
    };
    std::vector<sub> subs;
};

/* Gives set `vs` stream `slot` (absent so far) with neutral values: normal
 * +Z, colour white, texture coordinates, joints, weights and target deltas 0,
 * so that primitives with different attributes share a VertexBuffer. */
void pad(vertex_set &vs, size_t slot, int comps)
{
    float fill = slot == S_COL ? 1.0f : 0.0f;
    stream &s = vs.s[slot];
    s.comps = comps;
    s.v.assign((size_t)vs.count * comps, fill);
    if (slot == S_NRM)
        for (int i = 0; i < vs.count; i++)
            s.v[i * 3 + 2] = 1.0f;
}

std::string prim_name(int mesh, int prim)
{
    return obj_name("meshes", mesh) + ".primitives[" + std::to_string(prim) + "]";
}

int attr(const std::map<std::string, int> &m, const char *name)
{
    auto it = m.find(name);
    return it == m.end() ? -1 : it->second;
}

/* The triangles of a primitive as a list, degenerate ones dropped. */
std::vector<uint32_t> triangles(int mode, const std::vector<uint32_t> &idx)
{
    std::vector<uint32_t> t;
    auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
        if (a != b && b != c && a != c) {
            t.push_back(a);
            t.push_back(b);
            t.push_back(c);
        }
    };
    size_t n = idx.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        for (size_t i = 0; i + 2 < n; i += 3)
            add(idx[i], idx[i + 1], idx[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (size_t i = 0; i + 2 < n; i++) /* glTF 3.7.2.1: odd ones swap the first two */
            if (i % 2 == 0)
                add(idx[i], idx[i + 1], idx[i + 2]);
            else
                add(idx[i + 1], idx[i], idx[i + 2]);
    } else { /* TRIANGLE_FAN */
        for (size_t i = 1; i + 1 < n; i++)
            add(idx[0], idx[i], idx[i + 1]);
    }
    return t;
}

/* Reads one primitive into a vertex set (one submesh); false when it is
 * skipped (with a warning). */
bool read_primitive(context &ctx, int mi, int pi, vertex_set *out)
{
    const tinygltf::Primitive &p = ctx.model.meshes[mi].primitives[pi];
    std::string who = prim_name(mi, pi);
    int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE ||
        mode == TINYGLTF_MODE_LINE_LOOP || mode == TINYGLTF_MODE_LINE_STRIP) {
        ctx.warn(who + ": points and lines are skipped");
        return false;
    }
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
        fail(who + ": mode " + std::to_string(mode) + " is not a glTF mode");
    int ipos = attr(p.attributes, "POSITION");
    if (ipos < 0) {
        ctx.warn(who + ": no POSITION, skipped");
        return false;
    }
    const unsigned quant = CT_BYTE | CT_UBYTE | CT_SHORT | CT_USHORT; /* KHR_mesh_quantization */
    out->s.assign(S_TARGETS + 3 * p.targets.size(), stream());
    accessor_floats pos =
        read_floats(ctx, ipos, {TINYGLTF_TYPE_VEC3}, CT_FLOAT | quant, who + " POSITION");
    int n = pos.count;
    out->count = n;
    out->s[S_POS] = {3, std::move(pos.v)};
    auto same_count = [&](const accessor_floats &a, const char *name) {
        if (a.count != n)
            fail(who + ": " + name + " has " + std::to_string(a.count) + " elements, POSITION " +
                 std::to_string(n));
    };
    int inrm = attr(p.attributes, "NORMAL");
    if (inrm >= 0) {
        accessor_floats a = read_floats(ctx, inrm, {TINYGLTF_TYPE_VEC3},
                                        CT_FLOAT | CT_BYTE | CT_SHORT, who + " NORMAL");
        same_count(a, "NORMAL");
        out->s[S_NRM] = {3, std::move(a.v)};
    }
    int icol = attr(p.attributes, "COLOR_0");
    if (icol >= 0) {
        accessor_floats a = read_floats(ctx, icol, {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                                        CT_FLOAT | CT_UBYTE | CT_USHORT, who + " COLOR_0");
        same_count(a, "COLOR_0");
        std::vector<float> rgba((size_t)n * 4);
        for (int i = 0; i < n; i++)
            for (int k = 0; k < 4; k++)
                rgba[i * 4 + k] = k < a.components ? a.v[i * a.components + k] : 1.0f;
        out->s[S_COL] = {4, std::move(rgba)};
    }
    for (int u = 0; u < 2; u++) {
        int iuv = attr(p.attributes, u ? "TEXCOORD_1" : "TEXCOORD_0");
        if (iuv < 0)
            continue;
        accessor_floats a = read_floats(ctx, iuv, {TINYGLTF_TYPE_VEC2}, CT_FLOAT | quant,
                                        who + (u ? " TEXCOORD_1" : " TEXCOORD_0"));
        same_count(a, u ? "TEXCOORD_1" : "TEXCOORD_0");
        out->s[S_UV0 + u] = {2, std::move(a.v)};
    }
    if (attr(p.attributes, "TEXCOORD_2") >= 0)
        ctx.warn(who + ": texture coordinates past TEXCOORD_1 are skipped (M3G has 2 units)");
    /* Joints and weights: the (up to) 4 largest influences of JOINTS_0/1. */
    int ij0 = attr(p.attributes, "JOINTS_0"), iw0 = attr(p.attributes, "WEIGHTS_0");
    if ((ij0 >= 0) != (iw0 >= 0))
        fail(who + ": JOINTS_0 and WEIGHTS_0 must come together");
    if (ij0 >= 0) {
        std::vector<float> joints((size_t)n * 4, 0.0f), weights((size_t)n * 4, 0.0f);
        bool dropped = false;
        for (int set = 0; set < 2; set++) {
            int ij = attr(p.attributes, set ? "JOINTS_1" : "JOINTS_0");
            int iw = attr(p.attributes, set ? "WEIGHTS_1" : "WEIGHTS_0");
            if (ij < 0 || iw < 0)
                continue;
            std::vector<uint32_t> j =
                read_uints(ctx, ij, {TINYGLTF_TYPE_VEC4}, CT_UBYTE | CT_USHORT, who + " JOINTS", nullptr);
            accessor_floats w = read_floats(ctx, iw, {TINYGLTF_TYPE_VEC4},
                                            CT_FLOAT | CT_UBYTE | CT_USHORT, who + " WEIGHTS");
            same_count(w, "WEIGHTS");
            if (j.size() != (size_t)n * 4)
                fail(who + ": JOINTS has " + std::to_string(j.size() / 4) +
                     " elements, POSITION " + std::to_string(n));
            for (int i = 0; i < n; i++)
                for (int k = 0; k < 4; k++) {
                    float wk = w.v[i * 4 + k];
                    if (wk < 0.0f)
                        fail(who + ": a negative skin weight at vertex " + std::to_string(i));
                    if (wk <= 0.0f)
                        continue;
                    /* keep the 4 largest: replace the smallest kept one */
                    int low = 0;
                    for (int q = 1; q < 4; q++)
                        if (weights[i * 4 + q] < weights[i * 4 + low])
                            low = q;
                    if (weights[i * 4 + low] > 0.0f)
                        dropped = true;
                    if (wk > weights[i * 4 + low]) {
                        weights[i * 4 + low] = wk;
                        joints[i * 4 + low] = (float)j[i * 4 + k];
                    }
                }
        }
        if (dropped)
            ctx.warn(who + ": more than 4 joints on a vertex: the 4 largest weights are kept");
        out->s[S_JOINT] = {4, std::move(joints)};
        out->s[S_WEIGHT] = {4, std::move(weights)};
    }
    for (size_t t = 0; t < p.targets.size(); t++) {
        std::string tw = who + ".targets[" + std::to_string(t) + "]";
        int tp = attr(p.targets[t], "POSITION"), tn = attr(p.targets[t], "NORMAL"),
            tc = attr(p.targets[t], "COLOR_0");
        stream dp{3, std::vector<float>((size_t)n * 3, 0.0f)};
        if (tp >= 0) {
            accessor_floats a = read_floats(ctx, tp, {TINYGLTF_TYPE_VEC3},
                                            CT_FLOAT | CT_BYTE | CT_SHORT, tw + " POSITION");
            same_count(a, "a target POSITION");
            dp.v = std::move(a.v);
        }
        out->s[s_tpos((int)t)] = std::move(dp);
        if (tn >= 0 && inrm >= 0) {
            accessor_floats a = read_floats(ctx, tn, {TINYGLTF_TYPE_VEC3},
                                            CT_FLOAT | CT_BYTE | CT_SHORT, tw + " NORMAL");
            same_count(a, "a target NORMAL");
            out->s[s_tnrm((int)t)] = {3, std::move(a.v)};
        }
        if (tc >= 0 && icol >= 0) {
            accessor_floats a = read_floats(ctx, tc, {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                                            CT_FLOAT | CT_UBYTE | CT_USHORT, tw + " COLOR_0");
            same_count(a, "a target COLOR_0");
            std::vector<float> rgba((size_t)n * 4, 0.0f);
            for (int i = 0; i < n; i++)
                for (int k = 0; k < a.components; k++)
                    rgba[i * 4 + k] = a.v[i * a.components + k];
            out->s[s_tcol((int)t)] = {4, std::move(rgba)};
        }
    }
    /* indices */
    std::vector<uint32_t> idx;
    if (p.indices >= 0) {
        idx = read_uints(ctx, p.indices, {TINYGLTF_TYPE_SCALAR}, CT_UBYTE | CT_USHORT | CT_UINT,
                         who + " indices", nullptr);
        for (uint32_t i : idx)
            if (i >= (uint32_t)n)
                fail(obj_name("accessors", p.indices) + ": index " + std::to_string(i) +
                     " >= the vertex count " + std::to_string(n) + " of " + who);
    } else { /* real files do leave them out: generate them */
        idx.resize((size_t)n);
        for (int i = 0; i < n; i++)
            idx[i] = (uint32_t)i;
    }
    out->tris = triangles(mode, idx);
    /* Colours: baseColorFactor is baked into them (vertex colour tracking
     * replaces the Material's diffuse); an unlit material without COLOR_0
     * gets its base colour as a colour array (no Material, no lighting). */
    float bc[4];
    base_color(ctx, p.material, bc);
    bool unlit = material_is_unlit(ctx, p.material);
    bool has_col = out->s[S_COL].comps != 0;
    if (has_col || unlit) {
        if (!has_col)
            out->s[S_COL] = {4, std::vector<float>((size_t)n * 4, 1.0f)};
        for (int i = 0; i < n; i++)
            for (int k = 0; k < 4; k++)
                out->s[S_COL].v[i * 4 + k] *= bc[k];
    }
    out->subs.push_back({p.material, has_col && !unlit, 0, out->tris.size() / 3});
    return true;
}

/* dst += src (same layout); src's triangles and submeshes follow dst's. */
void append(vertex_set &dst, const vertex_set &src)
{
    if (dst.s.empty()) {
        dst = src;
        return;
    }
    uint32_t base = (uint32_t)dst.count;
    vertex_set padded = src;
    for (size_t k = 0; k < dst.s.size(); k++) {
        if (dst.s[k].comps && !padded.s[k].comps)
            pad(padded, k, dst.s[k].comps);
        else if (!dst.s[k].comps && padded.s[k].comps)
            pad(dst, k, padded.s[k].comps);
    }
    const vertex_set &src2 = padded;
    for (size_t k = 0; k < dst.s.size(); k++)
        dst.s[k].v.insert(dst.s[k].v.end(), src2.s[k].v.begin(), src2.s[k].v.end());
    size_t tri0 = dst.tris.size() / 3;
    for (uint32_t i : src.tris)
        dst.tris.push_back(i + base);
    for (vertex_set::sub s : src.subs) {
        s.first_tri += tri0;
        dst.subs.push_back(s);
    }
    dst.count += src.count;
}

/* The vertices `map` names (new index -> old), as a new set without triangles. */
vertex_set gather(const vertex_set &src, const std::vector<uint32_t> &map)
{
    vertex_set out;
    out.count = (int)map.size();
    out.s.resize(src.s.size());
    for (size_t k = 0; k < src.s.size(); k++) {
        const stream &s = src.s[k];
        out.s[k].comps = s.comps;
        if (!s.comps)
            continue;
        out.s[k].v.resize(map.size() * s.comps);
        for (size_t i = 0; i < map.size(); i++)
            for (int c = 0; c < s.comps; c++)
                out.s[k].v[i * s.comps + c] = s.v[(size_t)map[i] * s.comps + c];
    }
    return out;
}

/* Splits a primitive of more than 65,535 vertices by triangles: each piece
 * takes triangles in order while its distinct vertices fit. */
std::vector<vertex_set> split(const vertex_set &vs)
{
    std::vector<vertex_set> pieces;
    std::vector<int32_t> slot((size_t)vs.count, -1);
    std::vector<uint32_t> map, tris;
    auto flush = [&]() {
        vertex_set piece = gather(vs, map);
        piece.tris = std::move(tris);
        piece.subs.push_back({vs.subs[0].material, vs.subs[0].vertex_colors, 0, piece.tris.size() / 3});
        pieces.push_back(std::move(piece));
        for (uint32_t o : map)
            slot[o] = -1;
        map.clear();
        tris.clear();
    };
    for (size_t t = 0; t + 2 < vs.tris.size(); t += 3) {
        int fresh = 0;
        for (int k = 0; k < 3; k++)
            fresh += slot[vs.tris[t + k]] < 0;
        if (map.size() + fresh > (size_t)kMaxVertices)
            flush();
        for (int k = 0; k < 3; k++) {
            uint32_t o = vs.tris[t + k];
            if (slot[o] < 0) {
                slot[o] = (int32_t)map.size();
                map.push_back(o);
            }
            tris.push_back((uint32_t)slot[o]);
        }
    }
    if (!tris.empty())
        flush();
    return pieces;
}

/* Orders the vertices of a skinned set by their quantised influences (so
 * that addTransform ranges are long) and computes the ranges. */
void reorder_for_skin(context &ctx, vertex_set &vs, mesh_part &part)
{
    int n = vs.count;
    std::vector<std::vector<std::pair<int, int>>> inf((size_t)n);
    const std::vector<float> &J = vs.s[S_JOINT].v, &W = vs.s[S_WEIGHT].v;
    for (int i = 0; i < n; i++) {
        float sum = 0;
        for (int k = 0; k < 4; k++)
            sum += W[i * 4 + k];
        if (sum <= 0)
            continue;
        /* largest-remainder rounding: the integer weights sum to kWeightUnits */
        int q[4], total = 0;
        float rem[4];
        for (int k = 0; k < 4; k++) {
            float x = W[i * 4 + k] / sum * kWeightUnits;
            q[k] = (int)std::floor(x);
            rem[k] = x - q[k];
            total += q[k];
        }
        while (total < kWeightUnits) {
            int best = 0;
            for (int k = 1; k < 4; k++)
                if (rem[k] > rem[best])
                    best = k;
            q[best]++;
            rem[best] = -1;
            total++;
        }
        for (int k = 0; k < 4; k++) {
            float err = std::fabs((float)q[k] / kWeightUnits - W[i * 4 + k] / sum);
            ctx.summary.max_weight_error = std::max(ctx.summary.max_weight_error, err);
            if (q[k] > 0)
                inf[i].push_back({(int)J[i * 4 + k], q[k]});
        }
        std::sort(inf[i].begin(), inf[i].end());
        /* the same joint twice: one influence */
        for (size_t a = 1; a < inf[i].size();)
            if (inf[i][a].first == inf[i][a - 1].first) {
                inf[i][a - 1].second += inf[i][a].second;
                inf[i].erase(inf[i].begin() + a);
            } else {
                a++;
            }
    }
    std::vector<uint32_t> order((size_t)n);
    for (int i = 0; i < n; i++)
        order[i] = (uint32_t)i;
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t a, uint32_t b) { return inf[a] < inf[b]; });
    std::vector<uint32_t> inverse((size_t)n);
    for (int i = 0; i < n; i++)
        inverse[order[i]] = (uint32_t)i;
    vertex_set re = gather(vs, order);
    re.subs = vs.subs;
    re.tris.resize(vs.tris.size());
    for (size_t t = 0; t < vs.tris.size(); t++)
        re.tris[t] = inverse[vs.tris[t]];
    /* ranges: one per (joint, weight) over each stretch of vertices having it */
    std::map<std::pair<int, int>, size_t> open;
    for (int i = 0; i < n; i++)
        for (const auto &jw : inf[order[i]]) {
            auto it = open.find(jw);
            if (it != open.end() && part.runs[it->second].first + part.runs[it->second].count == i) {
                part.runs[it->second].count++;
            } else {
                open[jw] = part.runs.size();
                part.runs.push_back({i, 1, {jw}});
            }
        }
    part.skinned = true;
    vs = std::move(re);
}

struct quantised_axis {
    float scale;
    float bias[3];
};

/* Uniform scale and per-component bias mapping the values of `streams`
 * (comps components each) onto -32767..32767. */
quantised_axis choose_scale(const std::vector<const std::vector<float> *> &streams, int comps)
{
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const std::vector<float> *v : streams)
        for (size_t i = 0; i < v->size(); i++) {
            int c = (int)(i % comps);
            lo[c] = std::min(lo[c], (*v)[i]);
            hi[c] = std::max(hi[c], (*v)[i]);
        }
    quantised_axis q{};
    float half = 0;
    for (int c = 0; c < comps; c++) {
        q.bias[c] = (lo[c] + hi[c]) * 0.5f;
        half = std::max(half, (hi[c] - lo[c]) * 0.5f);
    }
    q.scale = half > 0 ? half / 32767.0f : 1.0f;
    return q;
}

ref<m3g_vertex_array> short_array(context &ctx, const std::vector<float> &v, int comps,
                                  const quantised_axis &q, float *max_err, const std::string &who)
{
    int n = (int)(v.size() / comps);
    std::vector<int16_t> s(v.size());
    for (int i = 0; i < n; i++) {
        float err2 = 0;
        for (int c = 0; c < comps; c++) {
            float x = (v[i * comps + c] - q.bias[c]) / q.scale;
            long r = std::lround(x);
            r = std::max(-32767L, std::min(32767L, r));
            s[i * comps + c] = (int16_t)r;
            float back = (float)r * q.scale + q.bias[c];
            float d = back - v[i * comps + c];
            err2 += d * d;
        }
        *max_err = std::max(*max_err, std::sqrt(err2));
    }
    ref<m3g_vertex_array> va;
    check(m3g_vertex_array_create(n, comps, 2, va.out()), who);
    check(m3g_vertex_array_set_shorts(va, 0, n, s.data(), (int)s.size()), who);
    (void)ctx;
    return va;
}

ref<m3g_vertex_array> byte_array(const std::vector<float> &v, int comps, bool unsigned_range,
                                 const std::string &who)
{
    int n = (int)(v.size() / comps);
    std::vector<int8_t> b(v.size());
    for (size_t i = 0; i < v.size(); i++) {
        if (unsigned_range) { /* colours: 0..1 -> 0..255 read back as unsigned */
            long r = std::lround(std::min(1.0f, std::max(0.0f, v[i])) * 255.0f);
            b[i] = (int8_t)(uint8_t)r;
        } else { /* normals: -1..1 -> -127..127 */
            long r = std::lround(std::min(1.0f, std::max(-1.0f, v[i])) * 127.0f);
            b[i] = (int8_t)r;
        }
    }
    ref<m3g_vertex_array> va;
    check(m3g_vertex_array_create(n, comps, 1, va.out()), who);
    check(m3g_vertex_array_set_bytes(va, 0, n, b.data(), (int)b.size()), who);
    return va;
}

std::vector<float> add(const std::vector<float> &a, const std::vector<float> &d)
{
    std::vector<float> r(a);
    for (size_t i = 0; i < r.size() && i < d.size(); i++)
        r[i] += d[i];
    return r;
}

/* The M3G objects of one vertex set. */
mesh_part make_part(context &ctx, vertex_set &vs, int mi, int target_count)
{
    std::string who = obj_name("meshes", mi);
    mesh_part part;
    if (vs.s[S_JOINT].comps)
        reorder_for_skin(ctx, vs, part);
    int n = vs.count;
    check(m3g_vertex_buffer_create(part.vb.out()), who);
    /* positions: one scale and bias for the base and every target, which
     * M3G morphs in the base's units */
    std::vector<std::vector<float>> target_pos;
    std::vector<const std::vector<float> *> all_pos = {&vs.s[S_POS].v};
    for (int t = 0; t < target_count; t++)
        target_pos.push_back(add(vs.s[S_POS].v, vs.s[s_tpos(t)].v));
    for (auto &tp : target_pos)
        all_pos.push_back(&tp);
    quantised_axis qp = choose_scale(all_pos, 3);
    ref<m3g_vertex_array> pos =
        short_array(ctx, vs.s[S_POS].v, 3, qp, &ctx.summary.max_position_error, who + " positions");
    check(m3g_vertex_buffer_set_positions(part.vb, pos, qp.scale, qp.bias, 3), who + " positions");
    if (vs.s[S_NRM].comps)
        check(m3g_vertex_buffer_set_normals(part.vb, byte_array(vs.s[S_NRM].v, 3, false, who)),
              who + " normals");
    if (vs.s[S_COL].comps)
        check(m3g_vertex_buffer_set_colors(part.vb, byte_array(vs.s[S_COL].v, 4, true, who)),
              who + " colors");
    for (int u = 0; u < 2; u++) {
        if (!vs.s[S_UV0 + u].comps)
            continue;
        quantised_axis qt = choose_scale({&vs.s[S_UV0 + u].v}, 2);
        ref<m3g_vertex_array> uv = short_array(ctx, vs.s[S_UV0 + u].v, 2, qt,
                                               &ctx.summary.max_texcoord_error, who + " texcoords");
        check(m3g_vertex_buffer_set_tex_coords(part.vb, u, uv, qt.scale, qt.bias, 2),
              who + " texcoords");
    }
    ctx.summary.vertices += n;
    /* morph targets: absolute (base + delta) positions, and normals and
     * colours when any target moves them */
    bool any_nrm = false, any_col = false;
    for (int t = 0; t < target_count; t++) {
        any_nrm |= vs.s[s_tnrm(t)].comps != 0;
        any_col |= vs.s[s_tcol(t)].comps != 0;
    }
    for (int t = 0; t < target_count; t++) {
        std::string tw = who + " target " + std::to_string(t);
        ref<m3g_vertex_buffer> tvb;
        check(m3g_vertex_buffer_create(tvb.out()), tw);
        float dummy = 0;
        ref<m3g_vertex_array> tp = short_array(ctx, target_pos[t], 3, qp, &dummy, tw);
        check(m3g_vertex_buffer_set_positions(tvb, tp, qp.scale, qp.bias, 3), tw);
        if (any_nrm && vs.s[S_NRM].comps)
            check(m3g_vertex_buffer_set_normals(
                      tvb, byte_array(add(vs.s[S_NRM].v, vs.s[s_tnrm(t)].v), 3, false, tw)),
                  tw);
        if (any_col && vs.s[S_COL].comps)
            check(m3g_vertex_buffer_set_colors(
                      tvb, byte_array(add(vs.s[S_COL].v, vs.s[s_tcol(t)].v), 4, true, tw)),
                  tw);
        part.targets.push_back(std::move(tvb));
    }
    /* submeshes */
    for (const vertex_set::sub &s : vs.subs) {
        std::vector<uint32_t> tris(vs.tris.begin() + s.first_tri * 3,
                                   vs.tris.begin() + (s.first_tri + s.tri_count) * 3);
        if (tris.empty())
            continue;
        std::vector<int32_t> indices, lengths;
        make_strips(tris, &indices, &lengths);
        ref<m3g_triangle_strip_array> tsa;
        check(m3g_triangle_strip_array_create_explicit(indices.data(), (int)indices.size(),
                                                       lengths.data(), (int)lengths.size(),
                                                       tsa.out()),
              who + " strips");
        part.submeshes.push_back(ref<m3g_index_buffer>(M3G_INDEX_BUFFER(tsa.release())));
        part.appearances.push_back(
            ref<m3g_appearance>((m3g_appearance *)m3g_object_ref(
                M3G_OBJECT(appearance_for(ctx, s.material, s.vertex_colors)))));
    }
    return part;
}

} // namespace

mesh_data &build_mesh(context &ctx, int mi)
{
    mesh_data &md = ctx.meshes[mi];
    if (md.built)
        return md;
    md.built = true;
    const tinygltf::Mesh &mesh = ctx.model.meshes[mi];
    size_t targets = mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
    for (size_t pi = 0; pi < mesh.primitives.size(); pi++)
        if (mesh.primitives[pi].targets.size() != targets)
            fail(prim_name(mi, (int)pi) + ": " + std::to_string(mesh.primitives[pi].targets.size()) +
                 " morph targets, primitive 0 has " + std::to_string(targets));
    md.target_count = (int)targets;
    md.default_weights.assign(targets, 0.0f);
    if (!mesh.weights.empty()) {
        if (mesh.weights.size() != targets)
            fail(obj_name("meshes", mi) + ": " + std::to_string(mesh.weights.size()) +
                 " weights for " + std::to_string(targets) + " morph targets");
        for (size_t t = 0; t < targets; t++)
            md.default_weights[t] = (float)mesh.weights[t];
    }
    /* group the primitives by layout, in order */
    std::vector<vertex_set> groups;
    for (size_t pi = 0; pi < mesh.primitives.size(); pi++) {
        vertex_set vs;
        if (!read_primitive(ctx, mi, (int)pi, &vs))
            continue;
        if (vs.tris.empty()) {
            ctx.warn(prim_name(mi, (int)pi) + ": no triangles, skipped");
            continue;
        }
        std::vector<vertex_set> pieces;
        if (vs.count > kMaxVertices) {
            if (vs.s[S_JOINT].comps)
                ctx.warn(prim_name(mi, (int)pi) +
                         ": a skinned primitive of more than 65,535 vertices is split; each "
                         "piece is skinned on its own");
            pieces = split(vs);
        } else {
            pieces.push_back(std::move(vs));
        }
        for (vertex_set &piece : pieces) /* one VertexBuffer while they fit */
            if (!groups.empty() && groups.back().count + piece.count <= kMaxVertices)
                append(groups.back(), piece);
            else
                groups.push_back(std::move(piece));
    }
    for (vertex_set &g : groups)
        md.parts.push_back(make_part(ctx, g, mi, (int)targets));
    return md;
}

} // namespace gltf
