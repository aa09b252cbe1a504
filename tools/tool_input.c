/* tool_input.c - see tool_input.h. */
#include "tool_input.h"
#include "tool_options.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void release_params(void *user, void *ctx)
{
    (void)ctx;
    free(user);
}

/* The loader's callback: one block holding the record, its arrays and a copy
 * of the bytes, set as obj's user object (released by release_params). */
static m3g_status keep_params(void *ctx, m3g_object *obj, int count, const uint32_t *ids,
                              const uint8_t *const *data, const uint32_t *lengths)
{
    size_t bytes = 0, head;
    int i;
    tool_params *p;
    uint32_t *pid, *plen;
    const uint8_t **pdata;
    uint8_t *at;
    (void)ctx;
    for (i = 0; i < count; i++)
        bytes += lengths[i];
    head = sizeof *p + (size_t)count * (2 * sizeof(uint32_t) + sizeof(uint8_t *));
    /* the pointer array first after the record, so it stays aligned */
    p = malloc(head + bytes);
    if (!p)
        return M3G_NO_MEMORY;
    pdata = (const uint8_t **)(void *)(p + 1);
    pid = (uint32_t *)(void *)(pdata + count);
    plen = pid + count;
    at = (uint8_t *)(plen + count);
    for (i = 0; i < count; i++) {
        pid[i] = ids[i];
        plen[i] = lengths[i];
        if (lengths[i])
            memcpy(at, data[i], lengths[i]);
        pdata[i] = at;
        at += lengths[i];
    }
    p->count = count;
    p->ids = pid;
    p->lengths = plen;
    p->data = pdata;
    m3g_object_set_user_object(obj, p);
    return M3G_OK;
}

const tool_params *tool_params_of(const m3g_object *obj)
{
    return (const tool_params *)m3g_object_get_user_object(obj);
}

m3g_status tool_writer_params(void *ctx, m3g_object *obj, int *count, const uint32_t **ids,
                              const uint8_t *const **data, const uint32_t **lengths)
{
    const tool_params *p = tool_params_of(obj);
    (void)ctx;
    *count = p ? p->count : 0;
    if (p) {
        *ids = p->ids;
        *data = p->data;
        *lengths = p->lengths;
    }
    return M3G_OK;
}

int tool_is_gltf(const char *path)
{
    unsigned char magic[4];
    FILE *f;
    int glb = 0;
    if (tool_ends_with_ci(path, ".gltf") || tool_ends_with_ci(path, ".glb"))
        return 1;
    f = fopen(path, "rb");
    if (f) {
        glb = fread(magic, 1, 4, f) == 4 && memcmp(magic, "glTF", 4) == 0;
        fclose(f);
    }
    return glb;
}

/* The progress line: one line on stderr, rewritten in place as each stage
 * advances (at most every whole percent), ended when the import returns. */
typedef struct progress_line {
    const char *tool;
    char stage[32];
    int percent;
    int shown;
} progress_line;

static void show_progress(void *ctx, const char *stage, int done, int total)
{
    progress_line *p = (progress_line *)ctx;
    int percent = total > 0 ? (int)((long long)done * 100 / total) : 100;
    if (strncmp(p->stage, stage, sizeof p->stage - 1) == 0 && percent == p->percent)
        return;
    snprintf(p->stage, sizeof p->stage, "%s", stage);
    p->percent = percent;
    p->shown = 1;
    fprintf(stderr, "\r%s: %-12s %3d%% (%d/%d)   ", p->tool, stage, percent, done, total);
    fflush(stderr);
}

static long file_size(const char *path)
{
    FILE *f = fopen(path, "rb");
    long n = -1;
    if (f) {
        if (fseek(f, 0, SEEK_END) == 0)
            n = ftell(f);
        fclose(f);
    }
    return n;
}

m3g_status tool_load(const char *path, const tool_input_options *opts, m3g_object ***roots,
                     int *count, int *is_gltf, m3g_gltf_summary *summary, char *err,
                     size_t err_size)
{
    static const tool_input_options defaults = {0, 0, -1, "m3g"};
    m3g_user_object_hooks hooks = {NULL, release_params, NULL};
    m3g_loader_options lo;
    m3g_status st;
    if (!opts)
        opts = &defaults;
    /* host-wide, but every user object in a tool is a tool_params */
    m3g_set_user_object_hooks(&hooks);
    m3g_loader_options_init(&lo);
    lo.user_parameters = keep_params;
    if (summary)
        memset(summary, 0, sizeof *summary);
    *is_gltf = tool_is_gltf(path);
    if (*is_gltf) {
        m3g_gltf_options go;
        progress_line line;
        memset(&line, 0, sizeof line);
        line.tool = opts->tool ? opts->tool : "m3g";
        line.percent = -1;
        m3g_gltf_options_init(&go);
        go.loader = lo;
        go.active_animation = opts->active_animation;
        go.loop = opts->loop;
        if (opts->progress > 0 || (opts->progress < 0 && file_size(path) >= TOOL_PROGRESS_BYTES)) {
            go.progress = show_progress;
            go.progress_ctx = &line;
        }
        st = m3g_gltf_import_file(path, &go, roots, count, summary, err, err_size);
        if (line.shown)
            fputc('\n', stderr);
        return st;
    }
    return m3g_loader_load_file(path, &lo, roots, count, err, err_size);
}
