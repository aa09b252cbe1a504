/*
 * heap_footprint.c - heap bytes per object of each class and per keyframe,
 * measured with a counting allocator installed through m3g_set_allocator.
 *
 * Prints a table (scripts/footprint.sh collects it per target) and checks
 * what can be stated without looking at the core's structs: every byte comes
 * back after the last unref, and a sequence's keyframe storage grows by
 * exactly one int32 time plus C floats per keyframe.
 */
#include <m3g/m3g.h>
#include <stdio.h>
#include <stdlib.h>

static size_t g_live, g_blocks;

static void *count_alloc(void *ctx, size_t size)
{
    (void)ctx;
    g_live += size;
    g_blocks++;
    return malloc(size);
}

static void count_release(void *ctx, void *block, size_t size)
{
    (void)ctx;
    g_live -= size;
    g_blocks--;
    free(block);
}

static int g_failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAILED: %s\n", what);
        g_failures++;
    }
}

static size_t sequence_bytes(int keys, int components, int interpolation, int sampled)
{
    size_t before = g_live, bytes;
    m3g_keyframe_sequence *ks;
    float v[4] = {0, 0, 0, 1};
    int32_t validity;
    if (m3g_keyframe_sequence_create(keys, components, interpolation, &ks) != M3G_OK)
        return 0;
    if (sampled) {
        /* all keys at 0, duration 1: valid; builds the sampling caches */
        m3g_keyframe_sequence_set_duration(ks, 1);
        m3g_keyframe_sequence_sample(ks, 0, v, 4, &validity);
    }
    bytes = g_live - before;
    m3g_object_unref(M3G_OBJECT(ks));
    return bytes;
}

int main(void)
{
    m3g_allocator a = {count_alloc, count_release, NULL};
    m3g_group *g;
    m3g_world *w;
    m3g_animation_controller *c;
    m3g_keyframe_sequence *ks;
    m3g_animation_track *t;
    size_t base, per_key;
    int i;
    static const int interps[] = {M3G_STEP, M3G_LINEAR, M3G_SPLINE, M3G_SLERP, M3G_SQUAD};
    static const char *names[] = {"STEP", "LINEAR", "SPLINE", "SLERP", "SQUAD"};

    m3g_set_allocator(&a);
    printf("pointer size: %u bytes\n", (unsigned)sizeof(void *));
    printf("%-34s %8s\n", "object", "heap B");

    base = g_live;
    m3g_group_create(&g);
    printf("%-34s %8u\n", "Group (empty)", (unsigned)(g_live - base));
    base = g_live;
    m3g_world_create(&w);
    printf("%-34s %8u\n", "World (empty)", (unsigned)(g_live - base));
    base = g_live;
    m3g_animation_controller_create(&c);
    printf("%-34s %8u\n", "AnimationController", (unsigned)(g_live - base));
    m3g_keyframe_sequence_create(1, 3, M3G_LINEAR, &ks);
    base = g_live;
    m3g_animation_track_create(ks, M3G_TRANSLATION, &t);
    printf("%-34s %8u\n", "AnimationTrack", (unsigned)(g_live - base));
    base = g_live;
    m3g_object_add_animation_track(M3G_OBJECT(g), t);
    printf("%-34s %8u\n", "first track on an object (list)", (unsigned)(g_live - base));
    base = g_live;
    m3g_group_add_child(M3G_GROUP(w), M3G_NODE(g));
    printf("%-34s %8u\n", "first child of a group (list)", (unsigned)(g_live - base));

    printf("\n%-34s %8s %8s\n", "KeyframeSequence, 100 keys", "unsampled", "sampled");
    for (i = 0; i < 5; i++) {
        int comps = interps[i] == M3G_SLERP || interps[i] == M3G_SQUAD ? 4 : 3;
        char label[64];
        snprintf(label, sizeof label, "%s, %d components, per key", names[i], comps);
        printf("%-34s %8.1f %8.1f\n", label,
               (double)(sequence_bytes(200, comps, interps[i], 0) -
                        sequence_bytes(100, comps, interps[i], 0)) / 100.0,
               (double)(sequence_bytes(200, comps, interps[i], 1) -
                        sequence_bytes(100, comps, interps[i], 1)) / 100.0);
    }

    /* Keyframe storage: time (int32) + C floats, per keyframe, exactly. */
    per_key = (sequence_bytes(200, 3, M3G_LINEAR, 0) - sequence_bytes(100, 3, M3G_LINEAR, 0)) / 100;
    check(per_key == sizeof(int32_t) + 3 * sizeof(float), "LINEAR/3 storage is 16 bytes per key");
    per_key = (sequence_bytes(200, 7, M3G_STEP, 0) - sequence_bytes(100, 7, M3G_STEP, 0)) / 100;
    check(per_key == sizeof(int32_t) + 7 * sizeof(float), "STEP/7 storage is 32 bytes per key");

    m3g_object_unref(M3G_OBJECT(t));
    m3g_object_unref(M3G_OBJECT(ks));
    m3g_object_unref(M3G_OBJECT(c));
    m3g_object_unref(M3G_OBJECT(g));
    m3g_object_unref(M3G_OBJECT(w));
    check(g_live == 0 && g_blocks == 0, "every block released after the last unref");
    m3g_set_allocator(NULL);

    printf("\n%d passed, %d failed\n", 3 - g_failures, g_failures);
    return g_failures ? 1 : 0;
}
