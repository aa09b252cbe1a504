/* m3g_info.c - m3g-info [--json] FILE...: loads each file with the
 * library's loader (or, for a glTF 2.0 asset, .gltf/.glb or the GLB magic,
 * with the importer) and prints its sections (compression, sizes, external
 * references; for glTF the import summary instead), the root-level objects
 * as a tree (class, user ID, user parameter 0 as a name when it is text,
 * controllers with their weight and speed, animation tracks with their
 * property, sequences with interpolation, repeat mode, key count, duration
 * and valid range), then the number of distinct objects per class. --json
 * prints the same as one JSON array, an object per file. */
#include "tool_input.h"
#include "tool_json.h"
#include "tool_options.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

enum { OPT_JSON = 'j' };

static const struct option long_options[] = {{"json", no_argument, NULL, OPT_JSON},
                                             {NULL, 0, NULL, 0}};

static const tool_cli cli = {
    "m3g-info", "[--json] FILE.m3g|FILE.png|FILE.gltf|FILE.glb ...",
    "Loads each FILE and prints its sections (or the glTF import summary), its root\n"
    "objects as a tree and the number of objects per class.",
    "  -j, --json           print one JSON array, an object per file, for scripts:\n"
    "                       file, format (m3g|gltf), sections (m3g) or gltf (the\n"
    "                       import summary), roots (the tree: class, user_id, name,\n"
    "                       animation details, references), objects, classes; a\n"
    "                       file that fails to load is {file, error}\n",
    long_options, "j"};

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

/* Animation details of a controller, track or sequence: after its class
 * name (text), or as members (j). */
static void print_animation(m3g_object *o, tool_json *j)
{
    m3g_animation_track *t = m3g_as_animation_track(o);
    m3g_keyframe_sequence *ks = m3g_as_keyframe_sequence(o);
    m3g_animation_controller *c = m3g_as_animation_controller(o);
    if (c && j) {
        tool_json_number(j, "weight", (double)m3g_animation_controller_get_weight(c));
        tool_json_number(j, "speed", (double)m3g_animation_controller_get_speed(c));
    } else if (c) {
        printf(" weight %g speed %g", (double)m3g_animation_controller_get_weight(c),
               (double)m3g_animation_controller_get_speed(c));
    }
    if (t && j)
        tool_json_string(j, "property", property_name(m3g_animation_track_get_target_property(t)));
    else if (t)
        printf(" %s", property_name(m3g_animation_track_get_target_property(t)));
    if (ks) {
        const char *interp = interpolation_name(m3g_keyframe_sequence_get_interpolation_type(ks));
        const char *repeat =
            m3g_keyframe_sequence_get_repeat_mode(ks) == M3G_LOOP ? "LOOP" : "CONSTANT";
        int keys = m3g_keyframe_sequence_get_keyframe_count(ks);
        int comps = m3g_keyframe_sequence_get_component_count(ks);
        int duration = m3g_keyframe_sequence_get_duration(ks);
        int first = m3g_keyframe_sequence_get_valid_range_first(ks);
        int last = m3g_keyframe_sequence_get_valid_range_last(ks);
        if (j) {
            tool_json_string(j, "interpolation", interp);
            tool_json_string(j, "repeat", repeat);
            tool_json_int(j, "keyframes", keys);
            tool_json_int(j, "components", comps);
            tool_json_int(j, "duration", duration);
            tool_json_open(j, "valid_range", '[');
            tool_json_int(j, NULL, first);
            tool_json_int(j, NULL, last);
            tool_json_close(j, ']');
        } else {
            printf(" %s %s, %d keys x %d, duration %d, range %d..%d", interp, repeat, keys, comps,
                   duration, first, last);
        }
    }
}

static uint32_t le32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* External references (object type 255) among the objects of one section. */
static void print_external_references(const unsigned char *obj, size_t size, tool_json *j)
{
    size_t at = 0;
    if (j)
        tool_json_open(j, "external_references", '[');
    while (size - at >= 5) {
        uint32_t len = le32(obj + at + 1);
        if (len > size - at - 5)
            break;
        if (obj[at] == 255) {
            size_t n = 0;
            while (n < len && obj[at + 5 + n])
                n++;
            if (j)
                tool_json_string_n(j, NULL, (const char *)obj + at + 5, n);
            else
                printf("    external reference: \"%.*s\"\n", (int)n, (const char *)obj + at + 5);
        }
        at += 5 + (size_t)len;
    }
    if (j)
        tool_json_close(j, ']');
}

/* The file's sections, from its bytes (the loader has already validated it). */
static void print_sections(const char *path, tool_json *j)
{
    FILE *f = fopen(path, "rb");
    unsigned char *data = NULL;
    long size;
    size_t at = 12;
    int index = 0;
    if (j)
        tool_json_open(j, "sections", '[');
    if (f && fseek(f, 0, SEEK_END) == 0 && (size = ftell(f)) > 12 && fseek(f, 0, SEEK_SET) == 0 &&
        (data = malloc((size_t)size)) != NULL && fread(data, 1, (size_t)size, f) == (size_t)size) {
        while ((size_t)size - at >= 13) {
            uint32_t total = le32(data + at + 1), raw = le32(data + at + 5);
            if (total < 13 || total > (size_t)size - at)
                break;
            if (j) {
                tool_json_open(j, NULL, '{');
                tool_json_string(j, "compression", data[at] ? "zlib" : "raw");
                tool_json_int(j, "stored_bytes", (long)total);
                tool_json_int(j, "object_bytes", (long)raw);
            } else {
                printf("section %d: %s, %u bytes stored, %u bytes of objects\n", index,
                       data[at] ? "zlib" : "raw", (unsigned)total, (unsigned)raw);
            }
            index++;
            if (data[at] == 0) {
                print_external_references(data + at + 9, total - 13, j);
            } else if (raw <= 64u * 1024 * 1024) {
                unsigned char *out = malloc(raw ? raw : 1);
                uLongf out_len = raw;
                if (out && uncompress(out, &out_len, data + at + 9, total - 13) == Z_OK)
                    print_external_references(out, out_len, j);
                else if (j)
                    print_external_references(NULL, 0, j);
                free(out);
            } else if (j) {
                print_external_references(NULL, 0, j);
            }
            if (j)
                tool_json_close(j, '}');
            at += total;
        }
    }
    if (j)
        tool_json_close(j, ']');
    free(data);
    if (f)
        fclose(f);
}

/* User parameter 0 (a glTF name): as text when it is printable (text), any
 * bytes escaped (j). */
static void print_name(const m3g_object *o, tool_json *j)
{
    const tool_params *p = tool_params_of(o);
    int i;
    uint32_t k;
    for (i = 0; p && i < p->count; i++) {
        if (p->ids[i] != 0 || p->lengths[i] == 0 || p->lengths[i] > 200)
            continue;
        if (j) {
            tool_json_string_n(j, "name", (const char *)p->data[i], p->lengths[i]);
            return;
        }
        for (k = 0; k < p->lengths[i]; k++)
            if (p->data[i][k] < 0x20 || p->data[i][k] == 0x7f)
                return;
        printf(" name=\"%.*s\"", (int)p->lengths[i], (const char *)p->data[i]);
    }
}

static void print_summary(const m3g_gltf_summary *s, tool_json *j)
{
    if (j) {
        tool_json_open(j, "gltf", '{');
        tool_json_int(j, "nodes", s->nodes);
        tool_json_int(j, "meshes", s->meshes);
        tool_json_int(j, "submeshes", s->submeshes);
        tool_json_int(j, "vertices", s->vertices);
        tool_json_int(j, "keyframes", s->keyframes);
        tool_json_int(j, "animations", s->animations);
        tool_json_int(j, "skin_ranges", s->skin_ranges);
        tool_json_number(j, "max_position_error", (double)s->max_position_error);
        tool_json_number(j, "max_texcoord_error", (double)s->max_texcoord_error);
        tool_json_number(j, "max_weight_error", (double)s->max_weight_error);
        tool_json_int(j, "warnings", s->warnings);
        if (s->warnings)
            tool_json_string(j, "first_warning", s->warning);
        tool_json_close(j, '}');
        return;
    }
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

/* One object and what it references, to max_depth; an object met before is
 * marked shared and not followed again. */
static void print_tree(m3g_object *o, int depth, seen_set *seen, int max_depth, tool_json *j)
{
    int n = 0, i, first;
    m3g_object **refs;
    first = seen_add(seen, o);
    if (j) {
        tool_json_open(j, NULL, '{');
        tool_json_string(j, "class", class_name(m3g_object_get_class(o)));
    } else {
        printf("%*s%s", depth * 2, "", class_name(m3g_object_get_class(o)));
    }
    print_animation(o, j);
    if (m3g_object_get_user_id(o)) {
        if (j)
            tool_json_int(j, "user_id", (long)m3g_object_get_user_id(o));
        else
            printf(" id=%d", (int)m3g_object_get_user_id(o));
    }
    print_name(o, j);
    if (m3g_object_get_animation_track_count(o)) {
        if (j)
            tool_json_int(j, "animation_tracks", m3g_object_get_animation_track_count(o));
        else
            printf(" tracks=%d", m3g_object_get_animation_track_count(o));
    }
    if (!first) {
        if (j) {
            tool_json_bool(j, "shared", 1);
            tool_json_close(j, '}');
        } else {
            printf(" (shared, above)\n");
        }
        return;
    }
    if (!j)
        printf("\n");
    if (m3g_object_get_references(o, NULL, 0, &n) == M3G_OK && n > 0 && depth < max_depth &&
        (refs = malloc((size_t)n * sizeof *refs)) != NULL) {
        if (m3g_object_get_references(o, refs, n, &n) == M3G_OK) {
            if (j)
                tool_json_open(j, "references", '[');
            for (i = 0; i < n; i++)
                print_tree(refs[i], depth + 1, seen, max_depth, j);
            if (j)
                tool_json_close(j, ']');
        }
        free(refs);
    }
    if (j)
        tool_json_close(j, '}');
}

/* One file: 0 shown, 1 failed to load (said on stderr, and in j). */
static int print_file(const char *path, tool_json *j)
{
    m3g_object **roots = NULL;
    int count = 0, i, per_class[23] = {0}, is_gltf = 0;
    char err[512];
    seen_set seen = {NULL, 0, 0};
    tool_input_options io = {0, 0, -1, "m3g-info"};
    m3g_gltf_summary summary;
    m3g_status st = tool_load(path, &io, &roots, &count, &is_gltf, &summary, err, sizeof err);
    if (j) {
        tool_json_open(j, NULL, '{');
        tool_json_string(j, "file", path);
    }
    if (st != M3G_OK) {
        tool_input_error(&cli, "%s: %s", path, err);
        if (j) {
            tool_json_string(j, "error", err);
            tool_json_close(j, '}');
        }
        return TOOL_EXIT_INPUT;
    }
    if (j)
        tool_json_string(j, "format", is_gltf ? "gltf" : "m3g");
    if (is_gltf)
        print_summary(&summary, j);
    else
        print_sections(path, j);
    if (j)
        tool_json_open(j, "roots", '[');
    else
        printf("%s: %d root object%s\n", path, count, count == 1 ? "" : "s");
    for (i = 0; i < count; i++)
        print_tree(roots[i], 1, &seen, 64, j);
    if (j)
        tool_json_close(j, ']');
    for (i = 0; i < seen.count; i++) {
        int c = m3g_object_get_class(seen.items[i]);
        if (c >= 1 && c <= 22)
            per_class[c]++;
    }
    if (j) {
        tool_json_int(j, "objects", seen.count);
        tool_json_open(j, "classes", '{');
    } else {
        printf("objects: %d\n", seen.count);
    }
    for (i = 1; i <= 22; i++) {
        if (!per_class[i])
            continue;
        if (j)
            tool_json_int(j, class_name((m3g_class_id)i), per_class[i]);
        else
            printf("  %-20s %d\n", class_name((m3g_class_id)i), per_class[i]);
    }
    if (j) {
        tool_json_close(j, '}');
        tool_json_close(j, '}');
    }
    free(seen.items);
    m3g_loader_free_roots(roots, count);
    return TOOL_EXIT_OK;
}

int main(int argc, char **argv)
{
    int c, rc = TOOL_EXIT_OK, json = 0, a;
    tool_json j;
    while ((c = tool_next_option(&cli, argc, argv, &rc)) != -1) {
        if (c == TOOL_OPT_EXIT)
            return rc;
        if (c == OPT_JSON)
            json = 1;
    }
    if (optind >= argc)
        return tool_usage_error(&cli, "no file given");
    tool_json_init(&j, stdout);
    if (json)
        tool_json_open(&j, NULL, '[');
    for (a = optind; a < argc; a++)
        if (print_file(argv[a], json ? &j : NULL) != TOOL_EXIT_OK)
            rc = TOOL_EXIT_INPUT;
    if (json)
        tool_json_close(&j, ']');
    return rc;
}
