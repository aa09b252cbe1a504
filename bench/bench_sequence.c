/*
 * bench_sequence.c - nanoseconds per m3g_keyframe_sequence_sample() call on a
 * single KeyframeSequence with 2, 10, 100 and 1000 keys, per interpolation
 * (STEP, LINEAR, SPLINE with 3 components; SLERP, SQUAD with 4), per
 * sample-time table (forward 60 Hz, random, same; m3g_bench_clip.h).
 *
 * The keys are spread evenly over the same 4000 ms LOOP as the animate clip
 * (key k at round(k * 4000 / (n - 1)); values are a random walk, so every
 * segment really interpolates, also for 2 keys), so 1000 keys are 4 ms apart and a 60 Hz forward step skips about 4 keys,
 * while a random time needs a real search: the random/forward gap at 1000
 * keys shows how the core finds the segment.
 *
 * A measurement, not a test: exits non-zero only on a core error or a leak.
 */
#define _POSIX_C_SOURCE 200809L
#include "bench_util.h"
#include "m3g_bench_clip.h"

static const int key_counts[] = {2, 10, 100, 1000};
#define KEY_COUNTS ((int)(sizeof key_counts / sizeof key_counts[0]))

static const int interpolations[] = {M3G_STEP, M3G_LINEAR, M3G_SPLINE, M3G_SLERP, M3G_SQUAD};
static const char *const interpolation_names[] = {"step", "linear", "spline", "slerp", "squad"};
#define INTERPOLATIONS 5

static m3g_status make_sequence(int keys, int interpolation, m3g_keyframe_sequence **out)
{
    int comps = (interpolation == M3G_SLERP || interpolation == M3G_SQUAD) ? 4 : 3;
    m3g_keyframe_sequence *ks = NULL;
    m3g_status st = m3g_keyframe_sequence_create(keys, comps, interpolation, &ks);
    if (st != M3G_OK)
        return st;
    uint32_t rng = M3G_BENCH_SEED ^ (uint32_t)(keys * 7919 + interpolation);
    float v[4];
    for (int c = 0; c < comps; c++)
        v[c] = m3g_bench_rand01(&rng) * 2.0f - 1.0f;
    if (comps == 4)
        v[3] += 2.0f; /* keep the walk away from the zero quaternion */
    for (int k = 0; st == M3G_OK && k < keys; k++) {
        if (k > 0)
            for (int c = 0; c < comps; c++)
                v[c] += 0.1f * (m3g_bench_rand01(&rng) * 2.0f - 1.0f);
        int t = keys > 1 ? (int)(((int64_t)k * M3G_BENCH_DURATION + (keys - 1) / 2) / (keys - 1))
                         : 0;
        st = m3g_keyframe_sequence_set_keyframe(ks, k, t, v, comps);
    }
    if (st == M3G_OK)
        st = m3g_keyframe_sequence_set_duration(ks, M3G_BENCH_DURATION);
    if (st == M3G_OK)
        st = m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP);
    if (st != M3G_OK) {
        m3g_object_unref(M3G_OBJECT(ks));
        return st;
    }
    *out = ks;
    return M3G_OK;
}

typedef struct cell {
    double ns, min_ns, max_ns, allocs_per_call;
} cell;

static m3g_status run_cell(m3g_keyframe_sequence *ks, const int32_t *times, int len,
                           const bench_options *o, cell *out)
{
    float v[4] = {0, 0, 0, 0};
    int32_t validity = 0;
    double acc = 0.0;
    int64_t vsum = 0;
    int pos = 0;
    m3g_status st;

    int64_t warm_budget = (int64_t)(o->cell_ms * 0.15e6);
    int64_t t0 = bench_now_ns(), t1 = t0, calls = 0;
    do {
        /* Batches of 64 so the clock is not what we measure. */
        for (int i = 0; i < 64; i++) {
            st = m3g_keyframe_sequence_sample(ks, times[pos], v, 4, &validity);
            if (st != M3G_OK)
                return st;
            acc += v[0];
            vsum += validity;
            if (++pos == len)
                pos = 0;
        }
        calls += 64;
        t1 = bench_now_ns();
    } while (!o->quick && calls < 4 * len && t1 - t0 < warm_budget);
    double est = (double)(t1 - t0) / (double)calls;
    if (est < 0.5)
        est = 0.5;
    int64_t per_run = (int64_t)(o->cell_ms * 1e6 / o->runs / est);
    if (per_run < 1)
        per_run = 1;
    if (o->quick)
        per_run = 16;

    double ns[101];
    int64_t a0 = bench_alloc.allocs;
    for (int r = 0; r < o->runs; r++) {
        int64_t s = bench_now_ns();
        for (int64_t i = 0; i < per_run; i++) {
            st = m3g_keyframe_sequence_sample(ks, times[pos], v, 4, &validity);
            if (st != M3G_OK)
                return st;
            acc += v[0];
            vsum += validity;
            if (++pos == len)
                pos = 0;
        }
        int64_t e = bench_now_ns();
        ns[r] = (double)(e - s) / (double)per_run;
    }
    out->allocs_per_call = (double)(bench_alloc.allocs - a0) / (double)(per_run * o->runs);
    out->min_ns = out->max_ns = ns[0];
    for (int r = 1; r < o->runs; r++) {
        if (ns[r] < out->min_ns)
            out->min_ns = ns[r];
        if (ns[r] > out->max_ns)
            out->max_ns = ns[r];
    }
    out->ns = bench_median(ns, o->runs);
    bench_sink += acc + (double)vsum;
    return M3G_OK;
}

int main(int argc, char **argv)
{
    bench_install_allocator();
    bench_options o;
    int pr = bench_parse(argc, argv, &o, NULL, NULL);
    if (pr != 0) {
        bench_usage(argv[0], NULL);
        return pr > 0 ? 0 : 2;
    }

    int32_t tables[M3G_BENCH_TIMES_COUNT][M3G_BENCH_TIME_TABLE_LENGTH];
    for (int t = 0; t < M3G_BENCH_TIMES_COUNT; t++)
        m3g_bench_time_table(t, tables[t], M3G_BENCH_TIME_TABLE_LENGTH);

    printf("bench_sequence: m3g_keyframe_sequence_sample() on one sequence, keys spread over "
           "%d ms, LOOP;\n  3 components (step/linear/spline), 4 (slerp/squad); median of %d "
           "runs, ~%.0f ms/cell%s\n\n",
           M3G_BENCH_DURATION, o.runs, o.cell_ms,
           o.quick ? "  [--quick: figures are NOT meaningful]" : "");
    printf("%6s  %-7s %-8s %10s %10s %8s %10s\n", "keys", "interp", "table", "ns/sample", "best",
           "spread", "alloc/call");

    int failures = 0;
    for (int ki = 0; ki < KEY_COUNTS; ki++) {
        for (int ii = 0; ii < INTERPOLATIONS; ii++) {
            m3g_keyframe_sequence *ks = NULL;
            m3g_status st = make_sequence(key_counts[ki], interpolations[ii], &ks);
            if (st != M3G_OK) {
                printf("%6d  %-7s sequence creation failed: %s\n", key_counts[ki],
                       interpolation_names[ii], m3g_status_string(st));
                failures++;
                continue;
            }
            for (int t = 0; t < M3G_BENCH_TIMES_COUNT; t++) {
                cell c;
                st = run_cell(ks, tables[t], M3G_BENCH_TIME_TABLE_LENGTH, &o, &c);
                if (st != M3G_OK) {
                    printf("%6d  %-7s %-8s sample failed: %s\n", key_counts[ki],
                           interpolation_names[ii], m3g_bench_times_name(t),
                           m3g_status_string(st));
                    failures++;
                    continue;
                }
                printf("%6d  %-7s %-8s %10.2f %10.2f %7.1f%% %10.2f\n", key_counts[ki],
                       interpolation_names[ii], m3g_bench_times_name(t), c.ns, c.min_ns,
                       100.0 * (c.max_ns - c.min_ns) / c.ns, c.allocs_per_call);
                fflush(stdout);
            }
            m3g_object_unref(M3G_OBJECT(ks));
        }
    }
    printf("\nns/sample = median over the runs; best = fastest run; spread = (slowest - fastest) "
           "/ median\n(a large spread means the machine was busy: trust best then); alloc/call = "
           "core allocations per sample() call\n");
    int leak = bench_report_allocator();
    return (failures || leak) ? 1 : 0;
}
