/*
 * gltf_import.cpp - the entry points of include/m3g/gltf.h: parsing with
 * tinygltf, whose file callbacks are replaced by the .m3g loader's resolver
 * rules (normalised relative URIs inside the file's folder, symbolic links
 * contained: native/io/resolver.c), then the mapping (the other gltf_*.cpp
 * files), the names handed to loader.user_parameters, and the roots.
 */
#include "gltf_internal.hpp"

#include <cstdio>
#include <cstring>
#include <new>

extern "C" {
#include "io/io_internal.h"
}

namespace gltf {

void fail(const std::string &message)
{
    throw import_error{M3G_IO, message};
}

void fail_memory(const std::string &what)
{
    throw import_error{M3G_NO_MEMORY, "out of memory while " + what};
}

void check(m3g_status st, const std::string &what)
{
    if (st == M3G_OK)
        return;
    if (st == M3G_NO_MEMORY)
        fail_memory("making " + what);
    fail(what + ": " + m3g_status_string(st));
}

std::string obj_name(const char *kind, int index)
{
    return std::string(kind) + "[" + std::to_string(index) + "]";
}

void to_m3g(const float m[16], m3g_transform *out)
{
    std::memcpy(out->m, m, sizeof out->m);
}

void context::charge(size_t bytes, const std::string &what)
{
    if (bytes > allocation_limit || charged > allocation_limit - bytes)
        fail(what + ": needs more than the allocation limit of " +
             std::to_string(allocation_limit) + " bytes");
    charged += bytes;
}

void context::warn(const std::string &message)
{
    if (summary.warnings++ == 0)
        std::snprintf(summary.warning, sizeof summary.warning, "%s", message.c_str());
}

void context::progress(const char *stage, int done, int total)
{
    if (opts.progress)
        opts.progress(opts.progress_ctx, stage, done, total);
}

namespace {

/* Extensions whose absence changes nothing we cannot map (docs/GLTF.md). */
const char *const k_supported_required[] = {
    "KHR_materials_unlit", "KHR_texture_transform", "KHR_lights_punctual",
    "KHR_mesh_quantization",
};

/* ---- external files -------------------------------------------------------- */

struct file_state {
    const m3g_loader_options *loader = nullptr;
    m3g_loader_resolve_fn resolve = nullptr;
    void *resolve_ctx = nullptr;
    m3g_io_file_resolver *file_resolver = nullptr; /* for its reasons */
    size_t limit = 0;
    size_t read = 0; /* bytes of external files so far */
    bool no_memory = false;
    std::string first_error; /* "uri \"x\": why" */
    std::map<std::string, std::string> image_errors;
};

bool cb_exists(const std::string &, void *)
{
    return true; /* the read says why it fails */
}

std::string cb_expand(const std::string &path, void *)
{
    return path; /* tinygltf's default does shell expansion: never */
}

bool cb_write(std::string *err, const std::string &, const std::vector<unsigned char> &, void *)
{
    if (err)
        *err = "writing is not supported";
    return false;
}

bool cb_read(std::vector<unsigned char> *out, std::string *err, const std::string &uri,
             void *user)
{
    file_state &fs = *static_cast<file_state *>(user);
    auto refuse = [&](const std::string &why) {
        std::string msg = "uri \"" + uri + "\": " + why;
        if (fs.first_error.empty())
            fs.first_error = msg;
        fs.image_errors[uri] = why;
        if (err)
            *err = why;
        return false;
    };
    std::vector<char> key(uri.size() + 1);
    int bad = m3g_io_normalise_uri(nullptr, uri.c_str(), uri.size(), key.data());
    if (std::memchr(uri.data(), 0, uri.size()))
        bad = 1;
    if (bad == 1)
        return refuse("not a relative path inside the file's folder (absolute, a scheme other "
                      "than data:, a drive letter, a backslash or an empty segment)");
    if (bad == 2)
        return refuse("climbs above the file's folder");
    if (bad == 3)
        return refuse("names a folder, not a file");
    if (!fs.resolve)
        return refuse("an external reference and no resolver");
    m3g_loader_blob blob;
    std::memset(&blob, 0, sizeof blob);
    if (fs.file_resolver)
        fs.file_resolver->why[0] = 0;
    m3g_status st = fs.resolve(fs.resolve_ctx, key.data(), &blob);
    if (st == M3G_NO_MEMORY) {
        fs.no_memory = true;
        return refuse("out of memory");
    }
    if (st != M3G_OK || (!blob.data && blob.size)) {
        if (st == M3G_OK && blob.release)
            blob.release(blob.release_ctx, blob.data, blob.size);
        std::string why = fs.file_resolver && fs.file_resolver->why[0]
                              ? std::string(fs.file_resolver->why)
                              : std::string(m3g_status_string(st == M3G_OK ? M3G_NULL_POINTER : st));
        return refuse("could not be resolved (" + why + ")");
    }
    bool ok = true;
    if (blob.size > fs.limit || fs.read > fs.limit - blob.size) {
        ok = false;
    } else {
        fs.read += blob.size;
        try {
            out->assign(blob.data, blob.data + blob.size);
        } catch (...) {
            if (blob.release)
                blob.release(blob.release_ctx, blob.data, blob.size);
            throw;
        }
    }
    if (blob.release)
        blob.release(blob.release_ctx, blob.data, blob.size);
    if (!ok)
        return refuse("more than the allocation limit of " + std::to_string(fs.limit) + " bytes");
    return true;
}

/* Images are kept as they are (decoded later, only when a texture uses them,
 * after their declared size is checked: gltf_material.cpp). */
bool cb_image(tinygltf::Image *image, const int, std::string *, std::string *, int, int,
              const unsigned char *bytes, int size, void *)
{
    image->image.assign(bytes, bytes + (size > 0 ? size : 0));
    image->as_is = true;
    return true;
}

/* Deepest nesting of JSON arrays/objects (tinygltf converts `extras` and
 * `extensions` recursively: a bound keeps its stack small). */
size_t json_depth(const unsigned char *p, size_t n)
{
    size_t depth = 0, deepest = 0;
    bool in_string = false;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = p[i];
        if (in_string) {
            if (c == '\\')
                i++;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > deepest)
                deepest = depth;
        } else if ((c == ']' || c == '}') && depth) {
            depth--;
        }
    }
    return deepest;
}

const size_t k_max_json_depth = 64;

uint32_t le32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

void parse(const uint8_t *data, size_t size, file_state &fs, tinygltf::Model *model)
{
    bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    if (size > 0x7FFFFFFFu)
        fail("the file is larger than 2 GB");
    const unsigned char *json = data;
    size_t json_size = size;
    if (glb) {
        if (size < 20)
            fail("GLB: truncated header (" + std::to_string(size) + " bytes)");
        uint32_t total = le32(data + 8), chunk = le32(data + 12);
        if (total > size)
            fail("GLB: truncated: the header says " + std::to_string(total) + " bytes, the file has " +
                 std::to_string(size));
        if (le32(data + 16) != 0x4E4F534Au || chunk > size - 20)
            fail("GLB: the first chunk is not a JSON chunk inside the file");
        json = data + 20;
        json_size = chunk;
    }
    if (json_depth(json, json_size) > k_max_json_depth)
        fail("JSON: nested deeper than " + std::to_string(k_max_json_depth) + " levels");
    tinygltf::TinyGLTF loader;
    tinygltf::FsCallbacks cbs = {cb_exists, cb_expand, cb_read, cb_write, &fs};
    loader.SetFsCallbacks(cbs);
    loader.SetImageLoader(cb_image, nullptr);
    std::string err, warn;
    bool ok = glb ? loader.LoadBinaryFromMemory(model, &err, &warn, data, (unsigned)size, "")
                  : loader.LoadASCIIFromString(model, &err, &warn, (const char *)data,
                                               (unsigned)size, "");
    if (fs.no_memory)
        fail_memory("reading an external file");
    if (!ok) {
        if (!fs.first_error.empty())
            fail("buffers: " + fs.first_error);
        while (!err.empty() && (err.back() == '\n' || err.back() == '\r'))
            err.pop_back();
        fail(std::string(glb ? "GLB" : "JSON") + ": " + (err.empty() ? "cannot be parsed" : err));
    }
}

void check_required_extensions(const tinygltf::Model &m)
{
    for (size_t i = 0; i < m.extensionsRequired.size(); i++) {
        const std::string &e = m.extensionsRequired[i];
        bool ok = false;
        for (const char *s : k_supported_required)
            ok |= e == s;
        if (!ok)
            fail("extensionsRequired[" + std::to_string(i) + "]: " + e + " is not supported");
    }
}

/* Images whose external file could not be read were left by tinygltf with
 * a uri and no bytes: that is an error of the image. */
void check_images(const tinygltf::Model &m, const file_state &fs)
{
    for (size_t i = 0; i < m.images.size(); i++) {
        const tinygltf::Image &im = m.images[i];
        if (im.bufferView < 0 && im.image.empty()) {
            auto it = fs.image_errors.find(im.uri);
            fail(obj_name("images", (int)i) + ": uri \"" + im.uri + "\": " +
                 (it != fs.image_errors.end() ? it->second : std::string("could not be read")));
        }
    }
}

void hand_names(context &ctx)
{
    const m3g_loader_options &lo = ctx.opts.loader;
    if (!lo.user_parameters)
        return;
    for (auto &n : ctx.names) {
        uint32_t id = 0;
        uint32_t len = (uint32_t)n.second.size();
        const uint8_t *bytes = (const uint8_t *)n.second.data();
        m3g_status st = lo.user_parameters(lo.user_parameters_ctx, n.first, 1, &id, &bytes, &len);
        if (st == M3G_NO_MEMORY)
            fail_memory("handing over the names");
        if (st != M3G_OK)
            fail("the user-parameter callback failed (" + std::string(m3g_status_string(st)) + ")");
    }
}

m3g_status run(const uint8_t *data, size_t size, const m3g_gltf_options &opts, file_state &fs,
               m3g_object ***roots, int *root_count, m3g_gltf_summary *summary, char *error,
               size_t error_size)
{
    size_t limit = opts.loader.allocation_limit ? opts.loader.allocation_limit
                                                : M3G_LOADER_DEFAULT_ALLOCATION_LIMIT;
    fs.limit = limit;
    m3g_status st = M3G_OK;
    std::string message;
    try {
        tinygltf::Model model;
        if (opts.progress)
            opts.progress(opts.progress_ctx, "parse", 0, 1);
        parse(data, size, fs, &model);
        check_required_extensions(model);
        check_images(model, fs);
        context ctx(model, opts);
        ctx.allocation_limit = limit;
        ctx.charged = fs.read;
        ctx.progress("parse", 1, 1);
        build_scene(ctx);
        attach_skins(ctx);
        finish_scene(ctx);
        build_animations(ctx);
        hand_names(ctx);
        m3g_object **out = (m3g_object **)m3g_alloc(sizeof(m3g_object *));
        if (!out)
            fail_memory("returning the roots");
        out[0] = M3G_OBJECT(ctx.world.release());
        *roots = out;
        *root_count = 1;
        if (summary)
            *summary = ctx.summary;
        return M3G_OK;
    } catch (const import_error &e) {
        st = e.status;
        message = e.message;
    } catch (const std::bad_alloc &) {
        st = M3G_NO_MEMORY;
        message = "out of memory";
    } catch (const std::exception &e) {
        st = M3G_IO;
        message = e.what();
    }
    if (error && error_size)
        std::snprintf(error, error_size, "%s", message.c_str());
    return st;
}

bool begin(m3g_object ***roots, int *root_count, m3g_gltf_summary *summary, char *error,
           size_t error_size)
{
    if (error && error_size)
        error[0] = 0;
    if (summary)
        std::memset(summary, 0, sizeof *summary);
    if (!roots || !root_count)
        return false;
    *roots = nullptr;
    *root_count = 0;
    return true;
}

} // namespace
} // namespace gltf

using namespace gltf;

extern "C" {

M3G_API void m3g_gltf_options_init(m3g_gltf_options *opts)
{
    if (!opts)
        return;
    std::memset(opts, 0, sizeof *opts);
    m3g_loader_options_init(&opts->loader);
}

M3G_API int m3g_gltf_available(void)
{
    return 1;
}

M3G_API m3g_status m3g_gltf_import(const uint8_t *data, size_t size, const m3g_gltf_options *opts,
                                   m3g_object ***roots, int *root_count,
                                   m3g_gltf_summary *summary, char *error, size_t error_size)
{
    if (!begin(roots, root_count, summary, error, error_size) || (!data && size))
        return M3G_NULL_POINTER;
    m3g_gltf_options o;
    if (opts)
        o = *opts;
    else
        m3g_gltf_options_init(&o);
    file_state fs;
    fs.resolve = o.loader.resolve;
    fs.resolve_ctx = o.loader.resolve_ctx;
    static const uint8_t empty = 0;
    return run(data ? data : &empty, size, o, fs, roots, root_count, summary, error, error_size);
}

M3G_API m3g_status m3g_gltf_import_file(const char *path, const m3g_gltf_options *opts,
                                        m3g_object ***roots, int *root_count,
                                        m3g_gltf_summary *summary, char *error,
                                        size_t error_size)
{
    if (!begin(roots, root_count, summary, error, error_size) || !path)
        return M3G_NULL_POINTER;
    m3g_gltf_options o;
    if (opts)
        o = *opts;
    else
        m3g_gltf_options_init(&o);
    size_t limit = o.loader.allocation_limit ? o.loader.allocation_limit
                                             : M3G_LOADER_DEFAULT_ALLOCATION_LIMIT;
    uint8_t *buf = nullptr;
    size_t size = 0;
    char why[M3G_IO_WHY_SIZE] = {0};
    m3g_status st = m3g_io_read_top_file(path, limit, &buf, &size, why);
    if (st != M3G_OK) {
        if (error && error_size && st == M3G_NO_MEMORY)
            std::snprintf(error, error_size, "out of memory while reading \"%s\"", path);
        else if (error && error_size)
            std::snprintf(error, error_size, "cannot read \"%s\": %s", path, why);
        return st == M3G_NO_MEMORY ? M3G_NO_MEMORY : M3G_IO;
    }
    m3g_io_file_resolver fr;
    if (m3g_io_file_resolver_init(&fr, path, &o.loader) != M3G_OK) {
        m3g_io_file_resolver_fini(&fr);
        m3g_free(buf, size ? size : 1);
        if (error && error_size)
            std::snprintf(error, error_size, "out of memory while reading \"%s\"", path);
        return M3G_NO_MEMORY;
    }
    file_state fs;
    if (o.loader.resolve) {
        fs.resolve = o.loader.resolve;
        fs.resolve_ctx = o.loader.resolve_ctx;
    } else {
        fs.resolve = m3g_io_file_resolver_resolve;
        fs.resolve_ctx = &fr;
        fs.file_resolver = &fr;
    }
    st = run(buf, size, o, fs, roots, root_count, summary, error, error_size);
    m3g_io_file_resolver_fini(&fr);
    m3g_free(buf, size ? size : 1);
    return st;
}

} // extern "C"
