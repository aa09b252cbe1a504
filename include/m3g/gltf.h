/*
 * gltf.h - glTF 2.0 import (an extension to JSR 184): a .gltf (with embedded
 * or external buffers and images) or .glb asset becomes M3G objects, a World
 * first. The mapping (nodes, meshes, materials, cameras, lights, skins, morph
 * targets, animations) is written down in docs/GLTF.md.
 *
 * Built by native/gltf (C++17, tinygltf + GLM) when the library is configured
 * with M3G_WITH_GLTF=ON (the host default). m3g_gltf_available() says whether
 * this build has it; without it every import returns M3G_IO with the message
 * "glTF import is not built into this library (M3G_WITH_GLTF=OFF)".
 *
 * Nothing read from a file is trusted: JSON, GLB chunks, accessors, buffer
 * views, indices, images and URIs are checked before use, and allocations are
 * capped by loader.allocation_limit. Any failure is M3G_IO with a message
 * naming the glTF object ("accessors[3]: ..."), or M3G_NO_MEMORY when the
 * allocator failed; nothing is returned and nothing leaks.
 *
 * Identity: glTF node i becomes an M3G Node with userID i + 1; glTF animation
 * k becomes AnimationController(s) with userID -(k + 1); every imported Node
 * and controller with a (non-empty) glTF name carries it as user parameter 0
 * (UTF-8), handed to loader.user_parameters exactly as the .m3g loader hands
 * a file's parameters (after the whole import succeeded; a callback status
 * other than M3G_OK fails it: M3G_NO_MEMORY as such, others as M3G_IO).
 *
 * Images are decoded only when a material uses them, after their declared
 * size is charged to loader.allocation_limit.
 */
#ifndef M3G_GLTF_H
#define M3G_GLTF_H

#include "m3g_types.h"
#include "loader.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Progress of a long import: `stage` names the step, in this order:
 * "parse" (0/1 before tinygltf parses, 1/1 after), "images" (0/n before the
 * base colour images are decoded, then after each, also for n = 0),
 * "nodes", "animations"; done/total count its items. Informational only. */
typedef void (*m3g_gltf_progress_fn)(void *ctx, const char *stage, int done, int total);

typedef struct m3g_gltf_options {
    /* resolve: external buffers and images (the same normalised, contained
     * URIs as the .m3g loader: see m3g_loader_resolve_fn); NULL in
     * m3g_gltf_import: any external reference fails; in m3g_gltf_import_file:
     * the file resolver, with the .m3g loader's rules (symbolic links
     * included). user_parameters: the glTF names (parameter 0).
     * allocation_limit: as for the loader. max_depth is unused. */
    m3g_loader_options loader;
    /* The animation that is active (weight 1) after import; the others get
     * weight 0. Out of range: none is active. 0 (default): the first. */
    int active_animation;
    /* Non-zero: the animation sequences repeat (LOOP) instead of holding
     * their end values (CONSTANT, glTF's own behaviour). */
    int loop;
    m3g_gltf_progress_fn progress; /* NULL: none */
    void *progress_ctx;
} m3g_gltf_options;

/* What an import made, for tools and tests (all zero on failure). */
typedef struct m3g_gltf_summary {
    int nodes;                 /* M3G Nodes made from glTF nodes */
    int meshes;                /* Mesh, SkinnedMesh and MorphingMesh objects */
    int submeshes;             /* TriangleStripArrays */
    int vertices;              /* vertices over all VertexBuffers */
    int keyframes;             /* keyframes over all KeyframeSequences */
    int animations;            /* glTF animations imported */
    int skin_ranges;           /* SkinnedMesh addTransform ranges over all skins */
    int warnings;              /* things skipped or approximated (see warning) */
    char warning[256];         /* the first warning, NUL-terminated ("" if none) */
    /* Largest quantisation error, in the glTF's own units: positions
     * (distance), texture coordinates, and skin weights (fraction). */
    float max_position_error;
    float max_texcoord_error;
    float max_weight_error;
} m3g_gltf_summary;

/* Fills opts with the defaults (m3g_loader_options_init for loader, the
 * first animation active, CONSTANT, no progress). */
M3G_API void m3g_gltf_options_init(m3g_gltf_options *opts);

/* 1 when this build has the glTF importer, else 0. */
M3G_API int m3g_gltf_available(void);

/*
 * Imports a glTF asset from memory: GLB bytes (magic "glTF") or glTF JSON.
 * On M3G_OK, *roots holds the imported roots, the World first; each is a new
 * reference owned by the caller; release them with m3g_loader_free_roots.
 * summary (may be NULL) is filled. On failure *roots is NULL, *root_count 0,
 * and `error` (if not NULL and error_size > 0) holds a NUL-terminated
 * message. opts NULL: defaults. M3G_NULL_POINTER when roots or root_count is
 * NULL or data is NULL with size > 0.
 */
M3G_API m3g_status m3g_gltf_import(const uint8_t *data, size_t size,
                                   const m3g_gltf_options *opts, m3g_object ***roots,
                                   int *root_count, m3g_gltf_summary *summary, char *error,
                                   size_t error_size);

/* Imports a .gltf or .glb file; external buffers and images are looked up
 * beside it with the .m3g loader's file-resolver rules (see
 * m3g_loader_load_file). Otherwise as m3g_gltf_import. */
M3G_API m3g_status m3g_gltf_import_file(const char *path, const m3g_gltf_options *opts,
                                        m3g_object ***roots, int *root_count,
                                        m3g_gltf_summary *summary, char *error,
                                        size_t error_size);

#ifdef __cplusplus
}
#endif
#endif
