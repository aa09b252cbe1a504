/* m3g_info.c - m3g-info FILE...: loads each file with the library's loader
 * (or, for a glTF 2.0 asset, .gltf/.glb or the GLB magic, with the importer)
 * and prints its sections (compression, sizes, external references; for
 * glTF the import summary instead), the root-level objects as a tree (class,
 * user ID, user parameter 0 as a name when it is text, controllers with
 * their weight and speed, animation tracks with their property, sequences with interpolation, repeat mode, key count,
 * duration and valid range), then the number of distinct objects per class.
 * Exit status 1 on a failed load. */
#include "tool_input.h"

#include <stdio.h>
#include <zlib.h>
#include <stdlib.h>

static const char *class_name(m3g_class_id id)
{
    static const char *const names[] = {
        "?", "AnimationController", "AnimationTrack", "Appearance", "Background", "Camera",
        "CompositingMode", "Fog", "PolygonMode", "Group", "Image2D", "TriangleStripArray",
        "Light", "Material", "Mesh", "MorphingMesh", "SkinnedMesh", "Texture2D", "Sprite3D",
        "KeyframeSequence", "VertexArray", "VertexBuffer", "World"};
    return id >= 1 && id <= 22 ? names[id] : "?";
}

typedef struct seen_set {
    m3g_object **items;
    int count, cap;
} seen_set;

static int seen_add(seen_set *s, m3g_object *o)
{
    int i;
    for (i = 0; i < s->count; i++)
        if (s->items[i] == o)
            return 0;
    if (s->count == s->cap) {
        int cap = s->cap ? s->cap * 2 : 64;
        m3g_object **n = realloc(s->items, (size_t)cap * sizeof *n);
        if (!n)
            return 0;
        s->items = n;
        s->cap = cap;
    }
    s->items[s->count++] = o;
    return 1;
}

static const char *interpolation_name(int i)
{
    switch (i) {
    case M3G_LINEAR: return "LINEAR";
    case M3G_SLERP: return "SLERP";
    case M3G_SPLINE: return "SPLINE";
    case M3G_SQUAD: return "SQUAD";
    case M3G_STEP: return "STEP";
    }
    return "?";
}

static const char *property_name(int p)
{
    static const char *names[] = {
        "ALPHA", "AMBIENT_COLOR", "COLOR", "CROP", "DENSITY", "DIFFUSE_COLOR",
        "EMISSIVE_COLOR", "FAR_DISTANCE", "FIELD_OF_VIEW", "INTENSITY", "MORPH_WEIGHTS",
        "NEAR_DISTANCE", "ORIENTATION", "PICKABILITY", "SCALE", "SHININESS", "SPECULAR_COLOR",
        "SPOT_ANGLE", "SPOT_EXPONENT", "TRANSLATION", "VISIBILITY"};
    return p >= M3G_ALPHA && p <= M3G_VISIBILITY ? names[p - M3G_ALPHA] : "?";
}

/* Animation details of a track or sequence, after its class name. */
static void print_animation(m3g_object *o)
{
    m3g_animation_track *t = m3g_as_animation_track(o);
    m3g_keyframe_sequence *ks = m3g_as_keyframe_sequence(o);
    m3g_animation_controller *c = m3g_as_animation_controller(o);
    if (c)
        printf(" weight %g speed %g", (double)m3g_animation_controller_get_weight(c),
               (double)m3g_animation_controller_get_speed(c));
    if (t)
        printf(" %s", property_name(m3g_animation_track_get_target_property(t)));
    if (ks)
        printf(" %s %s, %d keys x %d, duration %d, range %d..%d",
               interpolation_name(m3g_keyframe_sequence_get_interpolation_type(ks)),
               m3g_keyframe_sequence_get_repeat_mode(ks) == M3G_LOOP ? "LOOP" : "CONSTANT",
               m3g_keyframe_sequence_get_keyframe_count(ks),
               m3g_keyframe_sequence_get_component_count(ks),
               m3g_keyframe_sequence_get_duration(ks),
               m3g_keyframe_sequence_get_valid_range_first(ks),
               m3g_keyframe_sequence_get_valid_range_last(ks));
}

static uint32_t le32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* External references (object type 255) among the objects of one section. */
static void print_external_references(const unsigned char *obj, size_t size)
{
    size_t at = 0;
    while (size - at >= 5) {
        uint32_t len = le32(obj + at + 1);
        if (len > size - at - 5)
            return;
        if (obj[at] == 255) {
            size_t n = 0;
            while (n < len && obj[at + 5 + n])
                n++;
            printf("    external reference: \"%.*s\"\n", (int)n, (const char *)obj + at + 5);
        }
        at += 5 + (size_t)len;
    }
}

/* The file's sections, from its bytes (the loader has already validated it). */
static void print_sections(const char *path)
{
    FILE *f = fopen(path, "rb");
    unsigned char *data = NULL;
    long size;
    size_t at = 12;
    int index = 0;
    if (!f)
        return;
    if (fseek(f, 0, SEEK_END) == 0 && (size = ftell(f)) > 12 && fseek(f, 0, SEEK_SET) == 0 &&
        (data = malloc((size_t)size)) != NULL && fread(data, 1, (size_t)size, f) == (size_t)size) {
        while ((size_t)size - at >= 13) {
            uint32_t total = le32(data + at + 1), raw = le32(data + at + 5);
            if (total < 13 || total > (size_t)size - at)
                break;
            printf("section %d: %s, %u bytes stored, %u bytes of objects\n", index++,
                   data[at] ? "zlib" : "raw", (unsigned)total, (unsigned)raw);
            if (data[at] == 0) {
                print_external_references(data + at + 9, total - 13);
            } else if (raw <= 64u * 1024 * 1024) {
                unsigned char *out = malloc(raw ? raw : 1);
                uLongf out_len = raw;
                if (out && uncompress(out, &out_len, data + at + 9, total - 13) == Z_OK)
                    print_external_references(out, out_len);
                free(out);
            }
            at += total;
        }
    }
    free(data);
    fclose(f);
}

/* User parameter 0 (a glTF name) when it is printable text. */
static void print_name(const m3g_object *o)
{
    const tool_params *p = tool_params_of(o);
    int i;
    uint32_t k;
    for (i = 0; p && i < p->count; i++) {
        if (p->ids[i] != 0 || p->lengths[i] == 0 || p->lengths[i] > 200)
            continue;
        for (k = 0; k < p->lengths[i]; k++)
            if (p->data[i][k] < 0x20 || p->data[i][k] == 0x7f)
                return;
        printf(" name=\"%.*s\"", (int)p->lengths[i], (const char *)p->data[i]);
    }
}

static void print_summary(const m3g_gltf_summary *s)
{
    printf("glTF import: nodes %d, meshes %d (%d submeshes), vertices %d, keyframes %d in %d "
           "animation%s, skin ranges %d\n",
           s->nodes, s->meshes, s->submeshes, s->vertices, s->keyframes, s->animations,
           s->animations == 1 ? "" : "s", s->skin_ranges);
    printf("largest quantisation error: position %g, texcoord %g, skin weight %g\n",
           (double)s->max_position_error, (double)s->max_texcoord_error,
           (double)s->max_weight_error);
    if (s->warnings)
        printf("warnings %d (first: %s)\n", s->warnings, s->warning);
}

static void print_tree(m3g_object *o, int depth, seen_set *seen, int max_depth)
{
    int n = 0, i, first;
    m3g_object **refs;
    first = seen_add(seen, o);
    printf("%*s%s", depth * 2, "", class_name(m3g_object_get_class(o)));
    print_animation(o);
    if (m3g_object_get_user_id(o))
        printf(" id=%d", (int)m3g_object_get_user_id(o));
    print_name(o);
    if (m3g_object_get_animation_track_count(o))
        printf(" tracks=%d", m3g_object_get_animation_track_count(o));
    if (!first) {
        printf(" (shared, above)\n");
        return;
    }
    printf("\n");
    if (m3g_object_get_references(o, NULL, 0, &n) != M3G_OK || n == 0)
        return;
    refs = malloc((size_t)n * sizeof *refs);
    if (!refs || m3g_object_get_references(o, refs, n, &n) != M3G_OK) {
        free(refs);
        return;
    }
    for (i = 0; i < n; i++)
        if (depth < max_depth)
            print_tree(refs[i], depth + 1, seen, max_depth);
    free(refs);
}

int main(int argc, char **argv)
{
    int a, rc = 0;
    if (argc < 2) {
        fprintf(stderr, "usage: m3g-info FILE.m3g|FILE.png|FILE.gltf|FILE.glb ...\n");
        return 2;
    }
    for (a = 1; a < argc; a++) {
        m3g_object **roots = NULL;
        int count = 0, i, per_class[23] = {0}, is_gltf = 0;
        char err[512];
        seen_set seen = {NULL, 0, 0};
        tool_input_options io = {0, 0, -1, "m3g-info"};
        m3g_gltf_summary summary;
        m3g_status st = tool_load(argv[a], &io, &roots, &count, &is_gltf, &summary, err,
                                  sizeof err);
        if (st != M3G_OK) {
            fprintf(stderr, "%s: %s: %s\n", argv[a], m3g_status_string(st), err);
            rc = 1;
            continue;
        }
        if (is_gltf)
            print_summary(&summary);
        else
            print_sections(argv[a]);
        printf("%s: %d root object%s\n", argv[a], count, count == 1 ? "" : "s");
        for (i = 0; i < count; i++)
            print_tree(roots[i], 1, &seen, 64);
        for (i = 0; i < seen.count; i++) {
            int c = m3g_object_get_class(seen.items[i]);
            if (c >= 1 && c <= 22)
                per_class[c]++;
        }
        printf("objects: %d\n", seen.count);
        for (i = 1; i <= 22; i++)
            if (per_class[i])
                printf("  %-20s %d\n", class_name((m3g_class_id)i), per_class[i]);
        free(seen.items);
        m3g_loader_free_roots(roots, count);
    }
    return rc;
}
