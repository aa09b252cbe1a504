/* A program that uses the installed (or embedded) library as an outside
 * project would: the README's animation example, the version API, and with
 * --load FILE a .m3g file (zlib sections, external PNG images beside it),
 * with --write a zlib-compressed write read back, with --gltf FILE a glTF
 * import (the importer's C++ runtime must come with the library). Exit
 * status 0 when every
 * check holds; each failure is printed. */
#include <m3g/m3g.h>
#include <m3g/gltf.h>
#include <m3g/m3g_version.h>

#include <stdio.h>
#include <string.h>

static int failures;

#define CHECK(cond)                                                                    \
    do {                                                                               \
        if (!(cond)) {                                                                 \
            fprintf(stderr, "consumer: check failed: %s (line %d)\n", #cond, __LINE__); \
            failures++;                                                                \
        }                                                                              \
    } while (0)

/* The README's example: a LINEAR translation from (0,0,0) at 0 to (10,0,0)
 * at 1000, sampled at 500: halfway, (5,0,0). */
static void animate(void)
{
    m3g_group *g;
    m3g_keyframe_sequence *ks;
    m3g_animation_track *track;
    m3g_animation_controller *ctrl;
    float key0[3] = {0, 0, 0}, key1[3] = {10, 0, 0}, t[3] = {-1, -1, -1};
    int32_t validity;

    CHECK(m3g_group_create(&g) == M3G_OK);
    CHECK(m3g_keyframe_sequence_create(2, 3, M3G_LINEAR, &ks) == M3G_OK);
    CHECK(m3g_keyframe_sequence_set_keyframe(ks, 0, 0, key0, 3) == M3G_OK);
    CHECK(m3g_keyframe_sequence_set_keyframe(ks, 1, 1000, key1, 3) == M3G_OK);
    CHECK(m3g_keyframe_sequence_set_duration(ks, 1000) == M3G_OK);
    CHECK(m3g_animation_track_create(ks, M3G_TRANSLATION, &track) == M3G_OK);
    CHECK(m3g_animation_controller_create(&ctrl) == M3G_OK);
    m3g_animation_track_set_controller(track, ctrl);
    CHECK(m3g_object_add_animation_track(M3G_OBJECT(g), track) == M3G_OK);
    CHECK(m3g_object_animate(M3G_OBJECT(g), 500, &validity) == M3G_OK);
    CHECK(m3g_transformable_get_translation(M3G_TRANSFORMABLE(g), t, 3) == M3G_OK);
    CHECK(t[0] > 4.9999f && t[0] < 5.0001f && t[1] == 0.0f && t[2] == 0.0f);
    m3g_object_unref(M3G_OBJECT(track));
    m3g_object_unref(M3G_OBJECT(ctrl));
    m3g_object_unref(M3G_OBJECT(ks));
    m3g_object_unref(M3G_OBJECT(g));
}

static void version(void)
{
    char expect[32];
    snprintf(expect, sizeof expect, "%d.%d.%d", M3G_LIB_VERSION_MAJOR, M3G_LIB_VERSION_MINOR,
             M3G_LIB_VERSION_PATCH);
    CHECK(m3g_library_version() == M3G_LIB_VERSION);
    CHECK(strcmp(m3g_library_version_string(), expect) == 0);
}

static void load(const char *path)
{
    m3g_object **roots = NULL;
    int n = 0;
    char err[256] = "";
    m3g_status st = m3g_loader_load_file(path, NULL, &roots, &n, err, sizeof err);
    if (st != M3G_OK)
        fprintf(stderr, "consumer: %s: %s\n", path, err);
    CHECK(st == M3G_OK && n > 0);
    m3g_loader_free_roots(roots, n);
}

static void import_gltf(const char *path)
{
    m3g_object **roots = NULL;
    int n = 0;
    char err[256] = "";
    m3g_status st = m3g_gltf_import_file(path, NULL, &roots, &n, NULL, err, sizeof err);
    if (st != M3G_OK)
        fprintf(stderr, "consumer: %s: %s\n", path, err);
    CHECK(st == M3G_OK && n >= 1 && m3g_as_world(roots[0]) != NULL); /* the World first */
    m3g_loader_free_roots(roots, n);
}

/* zlib both ways: a Group written compressed, loaded back with its user ID. */
static void write_and_load(int can_load)
{
    m3g_group *g;
    m3g_object *root;
    m3g_object **roots = NULL;
    m3g_writer_options o;
    uint8_t *data = NULL;
    size_t size = 0;
    int n = 0;
    char err[256] = "";
    CHECK(m3g_group_create(&g) == M3G_OK);
    m3g_object_set_user_id(M3G_OBJECT(g), 1234);
    root = M3G_OBJECT(g);
    m3g_writer_options_init(&o);
    o.compression = M3G_WRITER_ZLIB;
    CHECK(m3g_writer_write(&root, 1, &o, &data, &size, err, sizeof err) == M3G_OK);
    if (can_load) {
        CHECK(m3g_loader_load(data, size, NULL, &roots, &n, err, sizeof err) == M3G_OK);
        CHECK(n == 1 && m3g_object_get_user_id(roots[0]) == 1234);
        m3g_loader_free_roots(roots, n);
    }
    m3g_writer_free(data, size);
    m3g_object_unref(root);
}

int main(int argc, char **argv)
{
    int i, loads = 0, writes = 0;
    animate();
    version();
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--load") == 0 && i + 1 < argc) {
            load(argv[++i]);
            loads = 1;
        } else if (strcmp(argv[i], "--gltf") == 0 && i + 1 < argc) {
            import_gltf(argv[++i]);
        } else if (strcmp(argv[i], "--write") == 0) {
            writes = 1;
        } else {
            fprintf(stderr, "usage: consumer [--load FILE.m3g] [--gltf FILE.gltf] [--write]\n");
            return 2;
        }
    }
    if (writes)
        write_and_load(loads);
    if (failures == 0)
        printf("consumer: ok (m3g %s)\n", m3g_library_version_string());
    return failures ? 1 : 0;
}
