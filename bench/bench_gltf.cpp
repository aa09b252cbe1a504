/*
 * bench_gltf.cpp - glTF import speed: per file, the time of one
 * m3g_gltf_import from memory (external buffers and images served from
 * memory by a resolver, so no file I/O is timed) and MB/s, split into
 * tinygltf's parse and our mapping; and the peak memory per MB of input.
 *
 * The split comes from the importer's own progress callback (gltf.h): it
 * reports stage "parse" 1/1 when tinygltf has parsed the JSON/GLB, read the
 * buffers and decoded the images, and the importer has checked the result;
 * everything after that (scene, geometry quantisation and strips, skins,
 * animations, names) is the mapping.
 *
 * Memory: the peak of what was live at once during an import, counting both
 * the core's allocator hooks (m3g_set_allocator: the M3G objects, the
 * importer's own buffers) and the C++ heap (a counting global operator new:
 * tinygltf's model, JSON tree and the importer's work vectors). Plain
 * malloc calls inside tinygltf's C dependencies (stb_image) are not seen.
 *
 * Files: every test file of tests/data/gltf, and a synthetic GLB made here
 * (a grid mesh with normals and texture coordinates, 65,025 vertices, and an
 * animation of 3 channels x 2,000 keys) as a file of realistic size: the
 * test files are a few KB, where fixed costs dominate.
 * Figures only; exits non-zero on an import error or a leak.
 */
#include "bench_util.h"

#include <m3g/gltf.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#ifndef M3G_BENCH_GLTF_DIR
#error "M3G_BENCH_GLTF_DIR names tests/data/gltf"
#endif

/* Counting C++ heap --------------------------------------------------------- */

namespace {
int64_t cxx_live, cxx_peak;
const size_t k_head = 16; /* keeps max_align_t alignment */

void *counted_new(size_t size)
{
    void *p = std::malloc(size + k_head);
    if (!p)
        throw std::bad_alloc();
    *(size_t *)p = size;
    cxx_live += (int64_t)size;
    if (cxx_live + bench_alloc.live_bytes > cxx_peak)
        cxx_peak = cxx_live + bench_alloc.live_bytes;
    return (char *)p + k_head;
}

void counted_delete(void *p)
{
    if (!p)
        return;
    char *b = (char *)p - k_head;
    cxx_live -= (int64_t) * (size_t *)b;
    std::free(b);
}
} // namespace

void *operator new(size_t size) { return counted_new(size); }
void *operator new[](size_t size) { return counted_new(size); }
void *operator new(size_t size, const std::nothrow_t &) noexcept
{
    try {
        return counted_new(size);
    } catch (...) {
        return nullptr;
    }
}
void *operator new[](size_t size, const std::nothrow_t &) noexcept
{
    try {
        return counted_new(size);
    } catch (...) {
        return nullptr;
    }
}
void operator delete(void *p) noexcept { counted_delete(p); }
void operator delete[](void *p) noexcept { counted_delete(p); }
void operator delete(void *p, size_t) noexcept { counted_delete(p); }
void operator delete[](void *p, size_t) noexcept { counted_delete(p); }

/* The core's allocator also feeds the combined peak. */
static void *peak_alloc(void *ctx, size_t size)
{
    void *p = bench_alloc_fn(ctx, size);
    if (p && cxx_live + bench_alloc.live_bytes > cxx_peak)
        cxx_peak = cxx_live + bench_alloc.live_bytes;
    return p;
}

/* Inputs ------------------------------------------------------------------- */

struct blob {
    std::string name; /* relative to the top file's folder */
    std::vector<uint8_t> data;
};

struct input {
    std::string label;
    std::vector<uint8_t> top;
    std::vector<blob> beside; /* external buffers and images */
    size_t bytes() const
    {
        size_t n = top.size();
        for (const blob &b : beside)
            n += b.data.size();
        return n;
    }
};

static bool read_file(const std::string &path, std::vector<uint8_t> *out)
{
    FILE *f = std::fopen(path.c_str(), "rb");
    if (!f)
        return false;
    std::fseek(f, 0, SEEK_END);
    long n = std::ftell(f);
    std::fseek(f, 0, SEEK_SET);
    out->resize(n > 0 ? (size_t)n : 0);
    bool ok = n >= 0 && std::fread(out->data(), 1, out->size(), f) == out->size();
    std::fclose(f);
    return ok;
}

/* The test files, with the external files each names (read from the files
 * by hand; data: URIs need nothing). */
static const struct {
    const char *path;
    const char *beside[3];
} k_files[] = {
    {"khronos/AnimatedTriangle/AnimatedTriangle.gltf", {}},
    {"khronos/BoxAnimated/BoxAnimated.gltf", {}},
    {"khronos/RiggedSimple/RiggedSimple.gltf", {}},
    {"khronos/SimpleSkin/bevy-embedded/SimpleSkin.gltf", {}},
    {"khronos/SimpleMorph/glTF/SimpleMorph.gltf",
     {"simpleMorphGeometry.bin", "simpleMorphAnimation.bin"}},
    {"khronos/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf", {"AnimatedMorphCube.bin"}},
    {"khronos/MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf",
     {"MorphPrimitivesTest.bin", "uv_texture.jpg"}},
    {"assimp-fixtures/animation_interpolation_cubic.gltf", {}},
};

static void put32(std::vector<uint8_t> &v, uint32_t x)
{
    for (int i = 0; i < 4; i++)
        v.push_back((uint8_t)(x >> (8 * i)));
}

static void put_f(std::vector<uint8_t> &v, float f)
{
    uint32_t u;
    std::memcpy(&u, &f, 4);
    put32(v, u);
}

/* A GLB: a (n x n)-vertex grid with NORMAL and TEXCOORD_0, indexed
 * triangles, and a 2,000-key LINEAR translation, rotation and scale on its
 * node. */
static input synthetic_glb(int n)
{
    const int keys = 2000;
    std::vector<uint8_t> bin;
    size_t verts = (size_t)n * n;
    for (int y = 0; y < n; y++)
        for (int x = 0; x < n; x++) {
            put_f(bin, (float)x / (n - 1) * 10.f);
            put_f(bin, std::sin(x * 0.1f) * std::cos(y * 0.1f));
            put_f(bin, (float)y / (n - 1) * 10.f);
        }
    size_t normals = bin.size();
    for (size_t i = 0; i < verts; i++) {
        put_f(bin, 0.f);
        put_f(bin, 1.f);
        put_f(bin, 0.f);
    }
    size_t uvs = bin.size();
    for (int y = 0; y < n; y++)
        for (int x = 0; x < n; x++) {
            put_f(bin, (float)x / (n - 1));
            put_f(bin, (float)y / (n - 1));
        }
    size_t indices = bin.size();
    size_t index_count = 0;
    for (int y = 0; y + 1 < n; y++)
        for (int x = 0; x + 1 < n; x++) {
            uint32_t a = (uint32_t)(y * n + x), b = a + 1, c = a + (uint32_t)n, d = c + 1;
            uint32_t tri[6] = {a, c, b, b, c, d};
            for (uint32_t t : tri)
                put32(bin, t);
            index_count += 6;
        }
    size_t times = bin.size();
    for (int k = 0; k < keys; k++)
        put_f(bin, k / 30.f);
    size_t trans = bin.size();
    for (int k = 0; k < keys; k++) {
        put_f(bin, std::sin(k * 0.05f));
        put_f(bin, 0.f);
        put_f(bin, std::cos(k * 0.05f));
    }
    size_t rots = bin.size();
    for (int k = 0; k < keys; k++) {
        float a = k * 0.02f;
        put_f(bin, 0.f);
        put_f(bin, std::sin(a / 2));
        put_f(bin, 0.f);
        put_f(bin, std::cos(a / 2));
    }
    size_t scales = bin.size();
    for (int k = 0; k < keys; k++) {
        float s = 1.f + 0.1f * std::sin(k * 0.1f);
        put_f(bin, s);
        put_f(bin, s);
        put_f(bin, s);
    }
    size_t end = bin.size();
    char json[4096];
    std::snprintf(
        json, sizeof json,
        "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
        "\"nodes\":[{\"name\":\"grid\",\"mesh\":0}],"
        "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1,"
        "\"TEXCOORD_0\":2},\"indices\":3}]}],"
        "\"buffers\":[{\"byteLength\":%zu}],"
        "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":%zu},"
        "{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu},"
        "{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu},"
        "{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu},"
        "{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu}],"
        "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":%zu,\"type\":\"VEC3\","
        "\"min\":[0,-1,0],\"max\":[10,1,10]},"
        "{\"bufferView\":1,\"componentType\":5126,\"count\":%zu,\"type\":\"VEC3\"},"
        "{\"bufferView\":2,\"componentType\":5126,\"count\":%zu,\"type\":\"VEC2\"},"
        "{\"bufferView\":3,\"componentType\":5125,\"count\":%zu,\"type\":\"SCALAR\"},"
        "{\"bufferView\":4,\"componentType\":5126,\"count\":%d,\"type\":\"SCALAR\","
        "\"min\":[0],\"max\":[%g]},"
        "{\"bufferView\":4,\"byteOffset\":%zu,\"componentType\":5126,\"count\":%d,\"type\":\"VEC3\"},"
        "{\"bufferView\":4,\"byteOffset\":%zu,\"componentType\":5126,\"count\":%d,\"type\":\"VEC4\"},"
        "{\"bufferView\":4,\"byteOffset\":%zu,\"componentType\":5126,\"count\":%d,\"type\":\"VEC3\"}],"
        "\"animations\":[{\"name\":\"walk\",\"samplers\":["
        "{\"input\":4,\"output\":5},{\"input\":4,\"output\":6},{\"input\":4,\"output\":7}],"
        "\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"translation\"}},"
        "{\"sampler\":1,\"target\":{\"node\":0,\"path\":\"rotation\"}},"
        "{\"sampler\":2,\"target\":{\"node\":0,\"path\":\"scale\"}}]}]}",
        end, normals, normals, uvs - normals, uvs, indices - uvs, indices, times - indices, times,
        end - times, verts, verts, verts, index_count, keys, (keys - 1) / 30.0, trans - times,
        keys, rots - times, keys, scales - times, keys);
    std::string j = json;
    while (j.size() % 4)
        j += ' ';
    input in;
    in.label = "synthetic grid (GLB)";
    std::vector<uint8_t> &g = in.top;
    g.insert(g.end(), {'g', 'l', 'T', 'F'});
    put32(g, 2);
    put32(g, (uint32_t)(12 + 8 + j.size() + 8 + bin.size()));
    put32(g, (uint32_t)j.size());
    g.insert(g.end(), {'J', 'S', 'O', 'N'});
    g.insert(g.end(), j.begin(), j.end());
    put32(g, (uint32_t)bin.size());
    g.insert(g.end(), {'B', 'I', 'N', 0});
    g.insert(g.end(), bin.begin(), bin.end());
    return in;
}

/* The import ---------------------------------------------------------------- */

static m3g_status resolve(void *ctx, const char *uri, m3g_loader_blob *out)
{
    const input *in = (const input *)ctx;
    for (const blob &b : in->beside)
        if (b.name == uri) {
            out->data = b.data.data();
            out->size = b.data.size();
            out->release = nullptr;
            out->release_ctx = nullptr;
            return M3G_OK;
        }
    return M3G_IO;
}

struct timing {
    int64_t start, parsed, decoded;
};

static void on_progress(void *ctx, const char *stage, int done, int total)
{
    timing *t = (timing *)ctx;
    if (std::strcmp(stage, "parse") == 0 && done == total && total > 0)
        t->parsed = bench_now_ns();
    if (std::strcmp(stage, "images") == 0 && done == total)
        t->decoded = bench_now_ns();
}

int main(int argc, char **argv)
{
    bench_options o;
    int rc = bench_parse(argc, argv, &o, nullptr, nullptr);
    if (rc) {
        bench_usage(argv[0], nullptr);
        return rc > 0 ? 0 : 2;
    }
    m3g_allocator a;
    a.alloc = peak_alloc;
    a.release = bench_release_fn;
    a.ctx = &bench_alloc;
    m3g_set_allocator(&a);
    if (!m3g_gltf_available()) {
        std::printf("bench_gltf: this build has no glTF importer (M3G_WITH_GLTF=OFF)\n");
        return 0;
    }

    std::vector<input> inputs;
    int status = 0;
    for (const auto &f : k_files) {
        input in;
        std::string path = std::string(M3G_BENCH_GLTF_DIR) + "/" + f.path;
        in.label = f.path;
        in.label = in.label.substr(in.label.rfind('/') + 1);
        bool ok = read_file(path, &in.top);
        std::string dir = path.substr(0, path.rfind('/') + 1);
        for (const char *b : f.beside) {
            if (!b)
                break;
            blob x;
            x.name = b;
            ok = ok && read_file(dir + b, &x.data);
            in.beside.push_back(x);
        }
        if (!ok) {
            std::printf("%-30s missing\n", f.path);
            status = 1;
            continue;
        }
        inputs.push_back(std::move(in));
    }
    inputs.push_back(synthetic_glb(o.quick ? 32 : 255));

    std::printf("m3g_gltf_import from memory, median of %d runs%s\n", o.runs,
                o.quick ? "  [--quick: figures are NOT meaningful]" : "");
    std::printf("%-30s %9s %10s %10s %10s %10s %8s %8s %13s\n", "file", "bytes", "us/import",
                "parse us", "images us", "map us", "MB/s", "map/parse", "peak mem/MB");
    double parse_sum = 0, map_sum = 0;
    for (const input &in : inputs) {
        std::vector<double> total(o.runs), parse(o.runs), images(o.runs);
        int64_t peak = 0;
        size_t size = in.bytes();
        m3g_gltf_options go;
        m3g_gltf_options_init(&go);
        go.loader.resolve = resolve;
        go.loader.resolve_ctx = (void *)&in;
        timing t;
        go.progress = on_progress;
        go.progress_ctx = &t;
        bool failed = false;
        for (int r = 0; r < o.runs && !failed; r++) {
            int64_t t0 = bench_now_ns(), spent_parse = 0, spent_images = 0, t1;
            int n = 0;
            do {
                m3g_object **roots = nullptr;
                int count = 0;
                char err[512];
                int64_t base = cxx_live + bench_alloc.live_bytes;
                cxx_peak = base;
                t.start = bench_now_ns();
                t.parsed = 0;
                t.decoded = 0;
                if (m3g_gltf_import(in.top.data(), in.top.size(), &go, &roots, &count, nullptr,
                                    err, sizeof err) != M3G_OK) {
                    std::printf("%-30s import failed: %s\n", in.label.c_str(), err);
                    failed = true;
                    break;
                }
                spent_parse += (t.parsed ? t.parsed : t.start) - t.start;
                if (t.parsed && t.decoded)
                    spent_images += t.decoded - t.parsed;
                if (cxx_peak - base > peak)
                    peak = cxx_peak - base;
                m3g_loader_free_roots(roots, count);
                n++;
                t1 = bench_now_ns();
            } while (!o.quick && (double)(t1 - t0) < o.cell_ms * 1e6);
            total[r] = (double)(bench_now_ns() - t0) / (n ? n : 1);
            parse[r] = (double)spent_parse / (n ? n : 1);
            images[r] = (double)spent_images / (n ? n : 1);
        }
        if (failed) {
            status = 1;
            continue;
        }
        double ns = bench_median(total.data(), o.runs);
        double ps = bench_median(parse.data(), o.runs);
        double is = bench_median(images.data(), o.runs);
        double ms = ns - ps - is;
        double mb = (double)size / (1024.0 * 1024.0);
        parse_sum += ps;
        if (in.label.rfind("synthetic", 0) != 0) /* the test files' sum */
            map_sum += ms;
        else
            parse_sum -= ps;
        std::printf("%-30s %9zu %10.1f %10.1f %10.1f %10.1f %8.1f %8.2f %13.1f\n",
                    in.label.c_str(), size, ns / 1e3, ps / 1e3, is / 1e3, ms / 1e3,
                    mb / (ns * 1e-9), ps > 0 ? ms / ps : 0.0,
                    (double)peak / (1024.0 * 1024.0) / mb);
    }
    std::printf("test files: mapping / parse = %.2f (sum of the medians; goal <= 1)\n",
                parse_sum > 0 ? map_sum / parse_sum : 0.0);
    std::printf("parse = tinygltf (JSON/GLB, buffers) and the importer's checks, up to its "
                "\"parse\" 1/1 progress; images = stb_image decoding (and power-of-two "
                "resampling) of the base colour images, its \"images\" stage; map = the rest "
                "of m3g_gltf_import\n"
                "peak mem/MB = the most live at once (core allocator + C++ heap) during an "
                "import, in MB per MB of input (the file and its external files)\n");
    status |= bench_report_allocator();
    return status;
}
