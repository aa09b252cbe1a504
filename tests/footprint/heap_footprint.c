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

    {
        /* The scene classes, each created with defaults (sizes include what
         * the object itself allocates; referenced objects are listed apart). */
        m3g_object *objs[16];
        int n = 0, k;
        m3g_image2d *img;
        m3g_vertex_array *va;
        m3g_vertex_buffer *vb;
        m3g_triangle_strip_array *tsa;
        int32_t strip = 3;
#define MEASURE(label, call, var)                                                  \
        do {                                                                       \
            size_t before = g_live;                                                \
            if ((call) == M3G_OK) {                                                \
                printf("%-34s %8u\n", label, (unsigned)(g_live - before));        \
                objs[n++] = M3G_OBJECT(var);                                       \
            } else {                                                               \
                check(0, "create " label);                                         \
            }                                                                      \
        } while (0)
        m3g_appearance *ap;
        m3g_compositing_mode *cm;
        m3g_polygon_mode *pm;
        m3g_material *mat;
        m3g_fog *fog;
        m3g_background *bg;
        m3g_camera *cam;
        m3g_light *light;
        m3g_texture2d *tex;
        m3g_mesh *mesh;
        m3g_index_buffer *ib;
        MEASURE("Appearance", m3g_appearance_create(&ap), ap);
        MEASURE("CompositingMode", m3g_compositing_mode_create(&cm), cm);
        MEASURE("PolygonMode", m3g_polygon_mode_create(&pm), pm);
        MEASURE("Material", m3g_material_create(&mat), mat);
        MEASURE("Fog", m3g_fog_create(&fog), fog);
        MEASURE("Background", m3g_background_create(&bg), bg);
        MEASURE("Camera", m3g_camera_create(&cam), cam);
        MEASURE("Light", m3g_light_create(&light), light);
        MEASURE("Image2D RGB 64x64", m3g_image2d_create(M3G_RGB, 64, 64, &img), img);
        MEASURE("Texture2D (on that image)", m3g_texture2d_create(img, &tex), tex);
        MEASURE("VertexArray 100 x 3 x short", m3g_vertex_array_create(100, 3, 2, &va), va);
        MEASURE("VertexBuffer (empty)", m3g_vertex_buffer_create(&vb), vb);
        MEASURE("TriangleStripArray (1 strip)",
                m3g_triangle_strip_array_create_implicit(0, &strip, 1, &tsa), tsa);
        ib = M3G_INDEX_BUFFER(tsa);
        MEASURE("Mesh (1 submesh)", m3g_mesh_create(vb, &ib, 1, &ap, 1, &mesh), mesh);
#undef MEASURE
        for (k = n - 1; k >= 0; k--)
            m3g_object_unref(objs[k]);
    }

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
