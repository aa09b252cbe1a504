/*
 * bench_animate.c - nanoseconds per track sample of m3g_object_animate(world)
 * on the benchmark clip (m3g_bench_clip.h): N = 16, 64, 256, 1024, 4096 joints,
 * per interpolation kind, per sample-time table.
 *
 * A cell = (joints, kind, table). The clip is built once per (joints, kind);
 * each cell warms up, calibrates, then times --runs runs of consecutive
 * animate() calls walking the time table (wrapping) and prints the median.
 * ns/track = ns per animate() call / number of tracks in the clip.
 *
 * This is a measurement, not a test: it never fails on speed. It exits
 * non-zero only when the core returns an error, a sanity check of the
 * animated values fails, or objects leak.
 */
#define _POSIX_C_SOURCE 200809L
#include "bench_util.h"
#include "m3g_bench_clip.h"

#include <math.h>

static const int joint_counts[] = {16, 64, 256, 1024, 4096};
#define JOINT_COUNTS ((int)(sizeof joint_counts / sizeof joint_counts[0]))

typedef struct filters {
    int joints;   /* 0 = all */
    int kind;     /* -1 = all */
    int table;    /* -1 = all */
    int passes;   /* > 0: count mode (see bench_animate_passes) */
} filters;

static int parse_other(const char *a, void *ctx)
{
    filters *f = (filters *)ctx;
    if (!strncmp(a, "--joints=", 9)) {
        f->joints = atoi(a + 9);
        return f->joints > 0 ? 0 : -1;
    }
    if (!strncmp(a, "--kind=", 7)) {
        for (int k = 0; k < M3G_BENCH_KIND_COUNT; k++)
            if (!strcmp(a + 7, m3g_bench_kind_name(k))) {
                f->kind = k;
                return 0;
            }
        return -1;
    }
    if (!strncmp(a, "--passes=", 9)) {
        f->passes = atoi(a + 9);
        return f->passes > 0 ? 0 : -1;
    }
    if (!strncmp(a, "--table=", 8)) {
        for (int t = 0; t < M3G_BENCH_TIMES_COUNT; t++)
            if (!strcmp(a + 8, m3g_bench_times_name(t))) {
                f->table = t;
                return 0;
            }
        return -1;
    }
    return -1;
}

/*
 * Count mode (--passes=K): K passes over the table, untimed, in a function of
 * their own, after one warm-up pass, so that an instruction counter can
 * isolate them (bench/README.md: valgrind --toggle-collect=bench_animate_passes;
 * the figure for one call is the difference between K = 3 and K = 1 over
 * 2 * table length calls, which cancels the plan's one-off build).
 */
#if defined(__clang__)
__attribute__((noinline))
#elif defined(__GNUC__)
__attribute__((noinline, noipa))
#endif
static m3g_status bench_animate_passes(m3g_object *world, const int32_t *times, int len, int passes)
{
    m3g_status st = M3G_OK;
    for (int k = 0; k < passes; k++)
        for (int i = 0; i < len && st == M3G_OK; i++)
            st = m3g_object_animate(world, times[i], NULL);
    return st;
}

typedef struct cell {
    double ns_call, min_ns, max_ns, allocs_per_call;
    int64_t calls;
} cell;

/* Times one cell. Returns the first non-OK status of animate(). */
static m3g_status run_cell(m3g_object *world, const int32_t *times, int len,
                           const bench_options *o, cell *out)
{
    m3g_status st = M3G_OK;
    int32_t validity = 0;
    int64_t vsum = 0;
    int pos = 0;

    /* Warm-up and calibration: up to one table pass or 15% of the budget. */
    int64_t warm_budget = (int64_t)(o->cell_ms * 0.15e6);
    int64_t t0 = bench_now_ns(), t1 = t0;
    int64_t calls = 0;
    do {
        st = m3g_object_animate(world, times[pos], &validity);
        if (st != M3G_OK)
            return st;
        vsum += validity;
        if (++pos == len)
            pos = 0;
        calls++;
        t1 = bench_now_ns();
    } while (!o->quick && calls < len && t1 - t0 < warm_budget);
    double est = (double)(t1 - t0) / (double)calls;
    if (est < 1.0)
        est = 1.0;

    int64_t per_run = (int64_t)(o->cell_ms * 1e6 / o->runs / est);
    if (per_run < 1)
        per_run = 1;
    if (o->quick)
        per_run = 3;

    double ns[101];
    int64_t a0 = bench_alloc.allocs;
    for (int r = 0; r < o->runs; r++) {
        int64_t s = bench_now_ns();
        for (int64_t i = 0; i < per_run; i++) {
            st = m3g_object_animate(world, times[pos], &validity);
            if (st != M3G_OK)
                return st;
            vsum += validity;
            if (++pos == len)
                pos = 0;
        }
        int64_t e = bench_now_ns();
        ns[r] = (double)(e - s) / (double)per_run;
    }
    out->calls = per_run * o->runs;
    out->allocs_per_call = (double)(bench_alloc.allocs - a0) / (double)out->calls;
    out->min_ns = out->max_ns = ns[0];
    for (int r = 1; r < o->runs; r++) {
        if (ns[r] < out->min_ns)
            out->min_ns = ns[r];
        if (ns[r] > out->max_ns)
            out->max_ns = ns[r];
    }
    out->ns_call = bench_median(ns, o->runs);
    bench_sink += (double)vsum;
    return M3G_OK;
}

/* Finds the track of `property` on obj (borrowed) or NULL. */
static m3g_animation_track *track_of(m3g_object *obj, int property)
{
    int n = m3g_object_get_animation_track_count(obj);
    for (int i = 0; i < n; i++) {
        m3g_animation_track *t = NULL;
        if (m3g_object_get_animation_track(obj, i, &t) == M3G_OK && t &&
            m3g_animation_track_get_target_property(t) == property)
            return t;
    }
    return NULL;
}

/*
 * Sanity check of the animated values at an exact key time (key 30, 1000 ms,
 * plus one full loop): the joint's property must equal the key value. STEP
 * is also checked between keys. Returns the number of mismatches (printed).
 */
static int sanity(const m3g_bench_clip *clip, int kind)
{
    int bad = 0;
    const int key = 30;
    const int joints_to_check[2] = {0, clip->joint_count - 1};
    for (int jc = 0; jc < 2; jc++) {
        m3g_group *g = m3g_bench_clip_joint(clip, joints_to_check[jc]);
        if (!g) {
            printf("  sanity: joint %d not found\n", joints_to_check[jc]);
            return bad + 1;
        }
        int trs = kind <= M3G_BENCH_SPLINE;
        int prop = trs ? M3G_TRANSLATION : M3G_ORIENTATION;
        int comps = trs ? 3 : 4;
        m3g_animation_track *t = track_of(M3G_OBJECT(g), prop);
        if (!t) {
            printf("  sanity: joint %d has no track %d\n", joints_to_check[jc], prop);
            return bad + 1;
        }
        m3g_keyframe_sequence *ks = m3g_animation_track_get_keyframe_sequence(t);
        float want[4], got[4] = {0, 0, 0, 0};
        int kt = 0;
        if (m3g_keyframe_sequence_get_keyframe(ks, key, want, 4, &kt) != M3G_OK) {
            printf("  sanity: get_keyframe failed\n");
            return bad + 1;
        }
        /* pass 0: exactly at the key, one loop later; pass 1 (STEP only):
         * half-way to the next key, where STEP still holds the key value. */
        for (int pass = 0; pass < (kind == M3G_BENCH_STEP ? 2 : 1); pass++) {
            int32_t wt = kt + M3G_BENCH_DURATION +
                         (pass ? (m3g_bench_key_time(key + 1) - kt) / 2 : 0);
            int32_t validity = 0;
            m3g_status st = m3g_object_animate(M3G_OBJECT(clip->world), wt, &validity);
            if (st != M3G_OK) {
                printf("  sanity: animate(%d) failed: %s\n", (int)wt, m3g_status_string(st));
                return bad + 1;
            }
            if (trs)
                m3g_transformable_get_translation(M3G_TRANSFORMABLE(g), got, 3);
            else
                m3g_transformable_get_orientation_quat(M3G_TRANSFORMABLE(g), got);
            /* A quaternion and its negation are the same rotation. */
            double d = 0.0, dn = 0.0;
            for (int c = 0; c < comps; c++) {
                d = fmax(d, fabs((double)got[c] - want[c]));
                dn = fmax(dn, fabs((double)got[c] + want[c]));
            }
            if (!trs && dn < d)
                d = dn;
            if (!(d <= 1e-4)) {
                printf("  sanity: %s joint %d at t=%d: got (%g %g %g %g), key %d is (%g %g %g "
                       "%g)  <-- MISMATCH\n",
                       m3g_bench_kind_name(kind), joints_to_check[jc], (int)wt, got[0], got[1],
                       got[2], comps > 3 ? got[3] : 0.0f, key, want[0], want[1], want[2],
                       comps > 3 ? want[3] : 0.0f);
                bad++;
            }
        }
    }
    return bad;
}

/* Forward-table figures per kind and N, for the goal lines (0 = not measured). */
typedef struct headline {
    double ns_track[M3G_BENCH_KIND_COUNT][JOINT_COUNTS];
    double best[M3G_BENCH_KIND_COUNT][JOINT_COUNTS];
} headline;

static int joint_index(int n)
{
    for (int i = 0; i < JOINT_COUNTS; i++)
        if (joint_counts[i] == n)
            return i;
    return -1;
}

/* One goal line: our figure (median, best run) next to the goal. */
static void print_ratio(const char *what, double x, double xbest, double goal)
{
    if (x > 0.0)
        printf("  %-40s %7.2f (best run %.2f)   goal <= %.2f%s\n", what, x, xbest, goal,
               x <= goal ? "  (met)" : "");
}

/* The goals of issue 14, as ratios between this project's own cells only. */
static void print_goals(const headline *h)
{
    const int i256 = joint_index(256), i1024 = joint_index(1024);
    const double lin = h->ns_track[M3G_BENCH_LINEAR][i256],
                 lin_b = h->best[M3G_BENCH_LINEAR][i256];
    printf("\ngoals (forward table; linear = LINEAR T/S + SLERP R, the dense clip):\n");
    print_ratio("linear N=256, ns/track", lin, lin_b, 4.0);
    if (lin > 0.0) {
        double l1024 = h->ns_track[M3G_BENCH_LINEAR][i1024];
        double l1024_b = h->best[M3G_BENCH_LINEAR][i1024];
        print_ratio("linear N=1024 / N=256, per track", l1024 / lin, l1024_b / lin_b, 1.25);
        print_ratio("slerp / linear, N=256, per track",
                    h->ns_track[M3G_BENCH_SLERP][i256] / lin, h->best[M3G_BENCH_SLERP][i256] / lin_b,
                    2.5);
        print_ratio("spline / linear, N=256, per track",
                    h->ns_track[M3G_BENCH_SPLINE][i256] / lin,
                    h->best[M3G_BENCH_SPLINE][i256] / lin_b, 4.5);
        print_ratio("squad / linear, N=256, per track",
                    h->ns_track[M3G_BENCH_SQUAD][i256] / lin, h->best[M3G_BENCH_SQUAD][i256] / lin_b,
                    4.5);
    }
    printf("  random table: no worse than before (see bench/README.md); alloc/call: 0\n");
}

int main(int argc, char **argv)
{
    bench_install_allocator();
    bench_options o;
    filters f = {0, -1, -1, 0};
    int pr = bench_parse(argc, argv, &o, parse_other, &f);
    if (pr != 0) {
        bench_usage(argv[0], " [--joints=N] [--kind=step|linear|spline|slerp|squad]"
                             " [--table=forward|random|same|onkeys] [--passes=K]");
        return pr > 0 ? 0 : 2;
    }

    int32_t tables[M3G_BENCH_TIMES_COUNT][M3G_BENCH_TIME_TABLE_LENGTH];
    for (int t = 0; t < M3G_BENCH_TIMES_COUNT; t++)
        m3g_bench_time_table(t, tables[t], M3G_BENCH_TIME_TABLE_LENGTH);

    printf("bench_animate: m3g_object_animate(world, t) on the bench clip\n");
    printf("  %d keys/sequence at %d Hz over %d ms, LOOP; 3 tracks/joint (T,R,S) for "
           "step/linear/spline,\n  1 ORIENTATION track/joint for slerp/squad; tables of %d times "
           "(forward = 60 Hz + 7 ms, random, same, onkeys = 60 Hz);\n  median of %d runs, ~%.0f ms/cell%s\n\n",
           M3G_BENCH_KEY_COUNT, M3G_BENCH_KEY_RATE, M3G_BENCH_DURATION,
           M3G_BENCH_TIME_TABLE_LENGTH, o.runs, o.cell_ms,
           o.quick ? "  [--quick: figures are NOT meaningful]" : "");
    printf("%6s  %-7s %-8s %6s %10s %10s %12s %8s %10s\n", "joints", "kind", "table", "tracks",
           "ns/track", "best", "ns/animate", "spread", "alloc/call");

    headline h;
    memset(&h, 0, sizeof h);
    int failures = 0, mismatches = 0;
    for (int ni = 0; ni < JOINT_COUNTS; ni++) {
        int n = joint_counts[ni];
        if (f.joints && f.joints != n)
            continue;
        for (int kind = 0; kind < M3G_BENCH_KIND_COUNT; kind++) {
            if (f.kind >= 0 && f.kind != kind)
                continue;
            m3g_bench_clip_config cfg;
            m3g_bench_clip clip;
            m3g_status st = m3g_bench_clip_config_for_kind(n, kind, &cfg);
            if (st == M3G_OK)
                st = m3g_bench_clip_create_ex(&cfg, &clip);
            if (st != M3G_OK) {
                printf("%6d  %-7s clip creation failed: %s\n", n, m3g_bench_kind_name(kind),
                       m3g_status_string(st));
                failures++;
                continue;
            }
            mismatches += sanity(&clip, kind);
            for (int t = 0; t < M3G_BENCH_TIMES_COUNT; t++) {
                if (f.table >= 0 && f.table != t)
                    continue;
                if (f.passes > 0) {
                    for (int i = 0; i < M3G_BENCH_TIME_TABLE_LENGTH && st == M3G_OK; i++)
                        st = m3g_object_animate(M3G_OBJECT(clip.world), tables[t][i], NULL);
                    if (st == M3G_OK)
                        st = bench_animate_passes(M3G_OBJECT(clip.world), tables[t],
                                                  M3G_BENCH_TIME_TABLE_LENGTH, f.passes);
                    printf("%6d  %-7s %-8s %6d tracks: %d passes of %d calls %s\n", n,
                           m3g_bench_kind_name(kind), m3g_bench_times_name(t), clip.track_count,
                           f.passes, M3G_BENCH_TIME_TABLE_LENGTH, m3g_status_string(st));
                    failures += st != M3G_OK;
                    continue;
                }
                cell c;
                st = run_cell(M3G_OBJECT(clip.world), tables[t], M3G_BENCH_TIME_TABLE_LENGTH, &o,
                              &c);
                if (st != M3G_OK) {
                    printf("%6d  %-7s %-8s animate failed: %s\n", n, m3g_bench_kind_name(kind),
                           m3g_bench_times_name(t), m3g_status_string(st));
                    failures++;
                    continue;
                }
                double per_track = c.ns_call / clip.track_count;
                printf("%6d  %-7s %-8s %6d %10.2f %10.2f %12.1f %7.1f%% %10.2f\n", n,
                       m3g_bench_kind_name(kind), m3g_bench_times_name(t), clip.track_count,
                       per_track, c.min_ns / clip.track_count, c.ns_call,
                       100.0 * (c.max_ns - c.min_ns) / c.ns_call, c.allocs_per_call);
                fflush(stdout);
                if (t == M3G_BENCH_TIMES_FORWARD) {
                    h.ns_track[kind][ni] = per_track;
                    h.best[kind][ni] = c.min_ns / clip.track_count;
                }
            }
            m3g_bench_clip_destroy(&clip);
        }
    }

    printf("\nns/track = median ns per animate() / tracks; best = fastest run; spread = "
           "(slowest - fastest) / median\n(a large spread means the machine was busy: trust best "
           "then); alloc/call = core allocations per animate() call\n");
    print_goals(&h);
    if (mismatches)
        printf("\nsanity: %d animated values differ from their key values  <-- CHECK THE CORE\n",
               mismatches);
    else
        printf("\nsanity: animated values at exact key times match the keys\n");
    int leak = bench_report_allocator();
    return (failures || mismatches || leak) ? 1 : 0;
}
