/* m3g_info.c - m3g-info FILE...: loads each file with the library's loader and
 * prints the root-level objects as a tree (class, user ID, animation tracks),
 * then the number of distinct objects per class. Exit status 1 on a failed load. */
#include <m3g/m3g.h>

#include <stdio.h>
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

static void print_tree(m3g_object *o, int depth, seen_set *seen, int max_depth)
{
    int n = 0, i, first;
    m3g_object **refs;
    first = seen_add(seen, o);
    printf("%*s%s", depth * 2, "", class_name(m3g_object_get_class(o)));
    if (m3g_object_get_user_id(o))
        printf(" id=%d", (int)m3g_object_get_user_id(o));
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
        fprintf(stderr, "usage: m3g-info FILE.m3g|FILE.png ...\n");
        return 2;
    }
    for (a = 1; a < argc; a++) {
        m3g_object **roots = NULL;
        int count = 0, i, per_class[23] = {0};
        char err[512];
        seen_set seen = {NULL, 0, 0};
        m3g_status st = m3g_loader_load_file(argv[a], NULL, &roots, &count, err, sizeof err);
        if (st != M3G_OK) {
            fprintf(stderr, "%s: %s: %s\n", argv[a], m3g_status_string(st), err);
            rc = 1;
            continue;
        }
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
