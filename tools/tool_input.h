/* tool_input.h - what the command-line tools share about their input: a
 * .m3g/PNG file (the loader) or a glTF 2.0 asset (the importer, picked by
 * the name's .gltf/.glb extension or the GLB magic "glTF"), each object's
 * user parameters kept as its user object (so m3g-convert writes them back
 * and m3g-info shows glTF names), and the glTF import summary. Tools only. */
#ifndef M3G_TOOL_INPUT_H
#define M3G_TOOL_INPUT_H

#include <m3g/m3g.h>
#include <m3g/gltf.h>

/* One object's user parameters, as the loader handed them (one block,
 * freed through the user-object release hook). */
typedef struct tool_params {
    int count;
    const uint32_t *ids;
    const uint32_t *lengths;
    const uint8_t *const *data;
} tool_params;

typedef struct tool_input_options {
    int active_animation;  /* glTF: m3g_gltf_options.active_animation */
    int loop;              /* glTF: m3g_gltf_options.loop */
    int progress;          /* glTF: 1 show a progress line on stderr, 0 never, -1 for a
                            * file of TOOL_PROGRESS_BYTES or more */
    const char *tool;      /* the tool's name, for the progress line */
} tool_input_options;

/* A glTF import of this many bytes or more shows progress by default. */
#define TOOL_PROGRESS_BYTES (1024L * 1024L)

/* 1 when path is a glTF asset: its name ends in .gltf or .glb (any case) or
 * its first four bytes are "glTF"; else 0 (.m3g, PNG, unreadable). */
int tool_is_gltf(const char *path);

/* Loads path with the loader or the importer (external references beside
 * it), every object's user parameters kept (tool_params_of). *is_gltf says
 * which was used; summary (may be NULL) is the import's (zeroed for a .m3g).
 * opts NULL: defaults (first animation, CONSTANT, progress on large files).
 * Errors as m3g_loader_load_file / m3g_gltf_import_file. */
m3g_status tool_load(const char *path, const tool_input_options *opts, m3g_object ***roots,
                     int *count, int *is_gltf, m3g_gltf_summary *summary, char *err,
                     size_t err_size);

/* The parameters tool_load kept for obj, or NULL when it has none. */
const tool_params *tool_params_of(const m3g_object *obj);

/* m3g_writer_user_parameters_fn serving what tool_load kept (ctx unused). */
m3g_status tool_writer_params(void *ctx, m3g_object *obj, int *count, const uint32_t **ids,
                              const uint8_t *const **data, const uint32_t **lengths);

#endif
