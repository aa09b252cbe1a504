/*
 * gltf_animation.cpp - glTF animations as AnimationControllers, tracks and
 * KeyframeSequences (docs/GLTF.md, "Animations").
 *
 * One controller per animation (userID -(k + 1); the active one weight 1,
 * the others 0), one sequence + track per channel. Seconds become integer
 * milliseconds at controller speed 1 from position 0 (keys that meet after
 * rounding are merged, the later one kept); every sequence of a clip has the
 * clip's duration (its last key). LINEAR stays LINEAR, rotations become
 * SLERP with the keys flipped into one hemisphere, STEP stays STEP,
 * CUBICSPLINE is resampled into LINEAR / SLERP keys until the linear
 * interpolation is within kCubicTolerance of the curve.
 */
#include "gltf_internal.hpp"

#include <algorithm>
#include <cmath>

namespace gltf {

namespace {

/* resampling bound: of the channel's value extent (at least 1 unit) */
const float kCubicTolerance = 1e-3f;
/* The largest per-millisecond table of one CUBICSPLINE interval (4 MB). */
const size_t kCubicTableFloats = (size_t)1 << 20;

struct channel_keys {
    std::vector<int32_t> times; /* ms */
    std::vector<float> values;  /* comps per key */
    int comps = 0;
};

int to_ms(double t)
{
    return (int)std::lround(t * 1000.0);
}

/* Hermite segment of a CUBICSPLINE sampler (glTF appendix C). */
void hermite(const float *v0, const float *b0, const float *v1, const float *a1, double dt, double s,
             int comps, float *out)
{
    double s2 = s * s, s3 = s2 * s;
    double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    for (int c = 0; c < comps; c++)
        out[c] = (float)(h00 * v0[c] + h10 * dt * b0[c] + h01 * v1[c] + h11 * dt * a1[c]);
}

void normalise(float *q)
{
    double l = std::sqrt((double)q[0] * q[0] + (double)q[1] * q[1] + (double)q[2] * q[2] +
                         (double)q[3] * q[3]);
    if (l > 0)
        for (int c = 0; c < 4; c++)
            q[c] = (float)(q[c] / l);
}

/* Slerp (short arc already arranged by the caller) for the error check. */
void slerp(const float *a, const float *b, double s, float *out)
{
    double d = 0;
    for (int c = 0; c < 4; c++)
        d += (double)a[c] * b[c];
    d = std::min(1.0, std::max(-1.0, d));
    double th = std::acos(d);
    if (th < 1e-6) {
        for (int c = 0; c < 4; c++)
            out[c] = (float)(a[c] + s * (b[c] - a[c]));
        return;
    }
    double wa = std::sin((1 - s) * th) / std::sin(th), wb = std::sin(s * th) / std::sin(th);
    for (int c = 0; c < 4; c++)
        out[c] = (float)(wa * a[c] + wb * b[c]);
}

void add_key(channel_keys &k, int32_t t, const float *v)
{
    if (!k.times.empty() && k.times.back() == t) { /* merged: the later key wins */
        std::copy(v, v + k.comps, k.values.end() - k.comps);
        return;
    }
    k.times.push_back(t);
    k.values.insert(k.values.end(), v, v + k.comps);
}

/* CUBICSPLINE: per glTF key interval, candidate keys at every millisecond.
 * From each kept key, the next one is the furthest millisecond whose chord
 * stays within the tolerance of the curve between them, found by doubling
 * the chord and then bisecting: O(log) chord checks per kept key. Linear
 * chords (translation, scale, weights) are checked exactly over the whole
 * span between the first and last millisecond inside the chord; slerp
 * chords (rotations) at those milliseconds (all of them for chords up to
 * 64 ms, else 64 evenly spaced ones). */
void resample_cubic(const std::vector<float> &in, const std::vector<float> &out, int comps,
                    bool rotation, channel_keys *keys)
{
    size_t n = in.size();
    float lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < comps; c++) {
            float v = out[(i * 3 + 1) * comps + c];
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    float tol = kCubicTolerance * std::max(1.0f, hi - lo);
    std::vector<float> last_v((size_t)comps), end_v((size_t)comps), mid((size_t)comps),
        lin((size_t)comps), table;
    std::vector<double> poly((size_t)comps * 4); /* per interval, see below */
    auto value = [&](size_t i) { return &out[(i * 3 + 1) * comps]; };
    add_key(*keys, to_ms(in[0]), value(0));
    for (size_t i = 0; i + 1 < n; i++) {
        double t0 = in[i], t1 = in[i + 1], dt = t1 - t0;
        const float *v0 = value(i), *b0 = &out[(i * 3 + 2) * comps];
        const float *v1 = value(i + 1), *a1 = &out[((i + 1) * 3) * comps];
        int m0 = to_ms(t0), m1 = to_ms(t1);
        auto eval = [&](int ms, float *o) {
            double s = dt > 0 ? std::min(1.0, std::max(0.0, (ms / 1000.0 - t0) / dt)) : 1.0;
            hermite(v0, b0, v1, a1, dt, s, comps, o);
            if (rotation)
                normalise(o);
        };
        /* for the sampled (slerp) check: the curve at every millisecond of
         * the interval, once, unless that is more than kCubicTableFloats (an
         * interval of hours): then each check evaluates it */
        size_t cells = (size_t)(m1 - m0 + 1) * comps;
        table.clear();
        if (rotation && cells <= kCubicTableFloats) {
            table.resize(cells);
            for (int ms = m0; ms <= m1; ms++)
                eval(ms, &table[(size_t)(ms - m0) * comps]);
        }
        /* the curve at ms: a row of the table, or evaluated into o */
        auto at = [&](int ms, float *o) -> const float * {
            if (table.empty()) {
                eval(ms, o);
                return o;
            }
            return &table[(size_t)(ms - m0) * comps];
        };
        int last = m0;
        std::copy_n(at(last, last_v.data()), comps, last_v.data());
        /* Translation, scale, weights: inside one glTF interval the curve
         * is a cubic polynomial in s (coefficients k[c][0..3]), so the
         * chord's largest error over the milliseconds strictly between last
         * and e is found exactly: at the first and last of them or where
         * the error's derivative (a quadratic) is zero. */
        for (int c = 0; c < comps && !rotation; c++) {
            double p0 = v0[c], p1 = dt * b0[c], q0 = v1[c], q1 = dt * a1[c];
            poly[c * 4 + 0] = p0;
            poly[c * 4 + 1] = p1;
            poly[c * 4 + 2] = -3 * p0 - 2 * p1 + 3 * q0 - q1;
            poly[c * 4 + 3] = 2 * p0 + p1 - 2 * q0 + q1;
        }
        auto s_of = [&](int ms) { return (ms / 1000.0 - t0) / dt; };
        auto chord_ok_exact = [&](int e) {
            const float *ev = at(e, end_v.data());
            if (e - last < 2)
                return true;
            double sa = s_of(last), sb = s_of(e), lo_s = s_of(last + 1), hi_s = s_of(e - 1);
            for (int c = 0; c < comps; c++) {
                const double *k = &poly[(size_t)c * 4];
                double slope = (ev[c] - last_v[c]) / (sb - sa);
                auto err = [&](double x) {
                    double curve = k[0] + x * (k[1] + x * (k[2] + x * k[3]));
                    return std::fabs(curve - (last_v[c] + slope * (x - sa)));
                };
                double worst = std::max(err(lo_s), err(hi_s));
                double A = 3 * k[3], B = 2 * k[2], C = k[1] - slope;
                double roots[2];
                int nr = 0;
                if (std::fabs(A) < 1e-12) {
                    if (B != 0)
                        roots[nr++] = -C / B;
                } else {
                    double disc = B * B - 4 * A * C;
                    if (disc >= 0) {
                        double r = std::sqrt(disc);
                        roots[nr++] = (-B - r) / (2 * A);
                        roots[nr++] = (-B + r) / (2 * A);
                    }
                }
                for (int j = 0; j < nr; j++)
                    if (roots[j] > lo_s && roots[j] < hi_s)
                        worst = std::max(worst, err(roots[j]));
                if (worst > tol)
                    return false;
            }
            return true;
        };
        /* does the chord last -> e stay within tol? */
        auto chord_ok = [&](int e) {
            if (!rotation && dt > 0)
                return chord_ok_exact(e);
            const float *ev = at(e, end_v.data());
            int step = std::max(1, (e - last) / 64);
            for (int t = last + 1; t < e; t += step) {
                const float *mv = at(t, mid.data());
                double s = (double)(t - last) / (e - last);
                if (rotation)
                    slerp(last_v.data(), ev, s, lin.data());
                else
                    for (int c = 0; c < comps; c++)
                        lin[c] = (float)(last_v[c] + s * (ev[c] - last_v[c]));
                for (int c = 0; c < comps; c++)
                    if (std::fabs(lin[c] - mv[c]) > tol)
                        return false;
            }
            return true;
        };
        /* the first guess is the previous chord's length: keys of a curve
         * tend to be evenly spaced */
        int guess = 2;
        while (last < m1) {
            int good = last + 1; /* no millisecond between: always within */
            int bad = m1 + 1;
            if (chord_ok(m1)) {
                good = m1;
            } else {
                bad = m1;
                for (int span = guess; last + span < bad; span *= 2) {
                    if (!chord_ok(last + span)) {
                        bad = last + span;
                        break;
                    }
                    good = last + span;
                }
                while (bad - good > 1) {
                    int m = good + (bad - good) / 2;
                    if (chord_ok(m))
                        good = m;
                    else
                        bad = m;
                }
            }
            guess = std::max(2, good - last);
            std::copy_n(at(good, last_v.data()), comps, last_v.data());
            add_key(*keys, good, last_v.data());
            last = good;
        }
        if (m1 == m0) { /* a zero-length interval (keys merged): the later value */
            std::copy_n(at(m1, last_v.data()), comps, last_v.data());
            add_key(*keys, m1, last_v.data());
        }
    }
}

/* The targets of a channel: the glTF node's M3G node, or for weights the
 * MorphingMeshes made for it. */
void targets_of(context &ctx, int node, const std::string &path, std::vector<m3g_object *> *out)
{
    if (path == "weights") {
        for (m3g_mesh *m : ctx.node_meshes[node])
            if (m3g_as_morphing_mesh(M3G_OBJECT(m)))
                out->push_back(M3G_OBJECT(m));
    } else {
        out->push_back(ctx.nodes[node].obj());
    }
}

void build_animation(context &ctx, int ai, std::vector<std::pair<int, std::string>> *seen)
{
    const tinygltf::Animation &anim = ctx.model.animations[ai];
    std::string who = obj_name("animations", ai);
    ref<m3g_animation_controller> ctl;
    check(m3g_animation_controller_create(ctl.out()), who);
    m3g_object_set_user_id(ctl.obj(), -(ai + 1));
    check(m3g_animation_controller_set_weight(ctl, ai == ctx.opts.active_animation ? 1.0f : 0.0f), who);
    if (!anim.name.empty())
        ctx.names.push_back({ctl.obj(), anim.name});
    struct pending {
        std::vector<m3g_object *> targets;
        int property;
        int interpolation;
        channel_keys keys;
    };
    std::vector<pending> tracks;
    int32_t duration = 0;
    for (size_t ci = 0; ci < anim.channels.size(); ci++) {
        const tinygltf::AnimationChannel &ch = anim.channels[ci];
        std::string cw = who + ".channels[" + std::to_string(ci) + "]";
        if (ch.sampler < 0 || (size_t)ch.sampler >= anim.samplers.size())
            fail(cw + ": sampler " + std::to_string(ch.sampler) + " does not exist");
        if (ch.target_node < 0) {
            ctx.warn(cw + ": no target node (an extension's target), skipped");
            continue;
        }
        if ((size_t)ch.target_node >= ctx.model.nodes.size())
            fail(cw + ": node " + std::to_string(ch.target_node) + " does not exist");
        const std::string &path = ch.target_path;
        int property, comps;
        if (path == "translation")
            property = M3G_TRANSLATION, comps = 3;
        else if (path == "rotation")
            property = M3G_ORIENTATION, comps = 4;
        else if (path == "scale")
            property = M3G_SCALE, comps = 3;
        else if (path == "weights")
            property = M3G_MORPH_WEIGHTS, comps = 0;
        else
            fail(cw + ": path \"" + path + "\" is not translation, rotation, scale or weights");
        if (!ctx.in_scene[ch.target_node]) {
            ctx.warn(cw + ": its node is not in the scene, skipped");
            continue;
        }
        std::pair<int, std::string> key(ch.target_node, path);
        if (std::find(seen->begin(), seen->end(), key) != seen->end()) {
            ctx.warn(cw + ": a second channel for the same node and path, skipped");
            continue;
        }
        seen->push_back(key);
        std::vector<m3g_object *> targets;
        targets_of(ctx, ch.target_node, path, &targets);
        if (targets.empty()) {
            ctx.warn(cw + ": weights of a node without morph targets, skipped");
            continue;
        }
        if (property == M3G_MORPH_WEIGHTS)
            comps = m3g_morphing_mesh_get_morph_target_count(m3g_as_morphing_mesh(targets[0]));
        const tinygltf::AnimationSampler &sm = anim.samplers[ch.sampler];
        std::string sw = who + ".samplers[" + std::to_string(ch.sampler) + "]";
        bool cubic = sm.interpolation == "CUBICSPLINE", step = sm.interpolation == "STEP";
        if (!cubic && !step && sm.interpolation != "LINEAR")
            fail(sw + ": interpolation \"" + sm.interpolation + "\"");
        accessor_floats in = read_floats(ctx, sm.input, {TINYGLTF_TYPE_SCALAR}, CT_FLOAT, sw + " input");
        const unsigned ints = CT_BYTE | CT_UBYTE | CT_SHORT | CT_USHORT;
        accessor_floats out = read_floats(
            ctx, sm.output, {property == M3G_MORPH_WEIGHTS ? TINYGLTF_TYPE_SCALAR : (comps == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3)},
            CT_FLOAT | ints, sw + " output");
        size_t per_key = (size_t)comps * (cubic ? 3 : 1);
        if (out.v.size() != in.v.size() * per_key)
            fail(obj_name("accessors", sm.output) + ": " + std::to_string(out.v.size()) +
                 " output values for " + std::to_string(in.count) + " keys of " + sw + " (" +
                 std::to_string(per_key) + " per key needed)");
        for (size_t k = 0; k < in.v.size(); k++) {
            if (in.v[k] < 0 || in.v[k] > 2.0e6f)
                fail(obj_name("accessors", sm.input) + ": key time " + std::to_string(in.v[k]) +
                     " s is outside [0, 2e6]");
            if (k && in.v[k] <= in.v[k - 1])
                fail(obj_name("accessors", sm.input) + ": key times do not increase");
        }
        pending p;
        p.targets = targets;
        p.property = property;
        p.keys.comps = comps;
        bool rotation = property == M3G_ORIENTATION;
        p.interpolation = step ? M3G_STEP : (rotation ? M3G_SLERP : M3G_LINEAR);
        if (cubic)
            resample_cubic(in.v, out.v, comps, rotation, &p.keys);
        else
            for (size_t k = 0; k < in.v.size(); k++)
                add_key(p.keys, to_ms(in.v[k]), &out.v[k * comps]);
        if (rotation) /* one hemisphere: M3G's SLERP takes the arc it is given */
            for (size_t k = 1; k < p.keys.times.size(); k++) {
                float *a = &p.keys.values[(k - 1) * 4], *b = &p.keys.values[k * 4];
                if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0)
                    for (int c = 0; c < 4; c++)
                        b[c] = -b[c];
            }
        duration = std::max(duration, p.keys.times.back());
        tracks.push_back(std::move(p));
    }
    if (duration < 1)
        duration = 1;
    for (pending &p : tracks) {
        channel_keys &k = p.keys;
        if (ctx.opts.loop) { /* hold the ends as glTF does: keys at 0 and at the duration */
            if (k.times.front() > 0) {
                std::vector<float> v(k.values.begin(), k.values.begin() + k.comps);
                k.times.insert(k.times.begin(), 0);
                k.values.insert(k.values.begin(), v.begin(), v.end());
            }
            if (k.times.back() < duration) {
                std::vector<float> v(k.values.end() - k.comps, k.values.end());
                k.times.push_back(duration);
                k.values.insert(k.values.end(), v.begin(), v.end());
            }
        }
        int nk = (int)k.times.size();
        ref<m3g_keyframe_sequence> seq;
        check(m3g_keyframe_sequence_create(nk, k.comps, p.interpolation, seq.out()), who + " keyframes");
        for (int i = 0; i < nk; i++)
            check(m3g_keyframe_sequence_set_keyframe(seq, i, k.times[i], &k.values[(size_t)i * k.comps],
                                                     k.comps),
                  who + " keyframes");
        check(m3g_keyframe_sequence_set_duration(seq, duration), who);
        check(m3g_keyframe_sequence_set_repeat_mode(seq, ctx.opts.loop ? M3G_LOOP : M3G_CONSTANT), who);
        ctx.summary.keyframes += nk;
        for (m3g_object *target : p.targets) {
            ref<m3g_animation_track> track;
            check(m3g_animation_track_create(seq, p.property, track.out()), who + " track");
            m3g_animation_track_set_controller(track, ctl);
            check(m3g_object_add_animation_track(target, track), who + " track");
        }
    }
    ctx.summary.animations++;
    ctx.controllers.push_back(std::move(ctl));
}

} // namespace

void build_animations(context &ctx)
{
    int n = (int)ctx.model.animations.size();
    for (int ai = 0; ai < n; ai++) {
        std::vector<std::pair<int, std::string>> seen;
        build_animation(ctx, ai, &seen);
        ctx.progress("animations", ai + 1, n);
    }
}

} // namespace gltf
