/*
 * gltf_internal.hpp - shared by the glTF importer's files (not installed).
 *
 * The importer builds M3G objects through the public C API only. Errors are
 * thrown as gltf::import_error (status + message naming the glTF object) and
 * caught at the entry points (gltf_import.cpp); every M3G object is held by
 * a gltf::ref, so unwinding releases whatever was made. std::bad_alloc from
 * tinygltf or our own containers becomes M3G_NO_MEMORY as well.
 */
#ifndef M3G_GLTF_INTERNAL_HPP
#define M3G_GLTF_INTERNAL_HPP

#include <tiny_gltf.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

extern "C" {
#include <m3g/m3g.h>
}

namespace gltf {

/* ---- errors ------------------------------------------------------------- */

struct import_error {
    m3g_status status;
    std::string message;
};

/* M3G_IO with `message` ("accessors[3]: ..."). */
[[noreturn]] void fail(const std::string &message);
/* M3G_NO_MEMORY ("out of memory while <what>"). */
[[noreturn]] void fail_memory(const std::string &what);
/* A call of the M3G API that must succeed: M3G_NO_MEMORY is thrown as such,
 * any other failure as M3G_IO naming `what` (the glTF object being made). */
void check(m3g_status st, const std::string &what);

/* "accessors[3]" */
std::string obj_name(const char *kind, int index);

/* ---- references ------------------------------------------------------------ */

/* Owns one reference to an M3G object (move-only). */
template <class T> class ref {
public:
    ref() = default;
    explicit ref(T *p) : p_(p) {}
    ref(const ref &) = delete;
    ref &operator=(const ref &) = delete;
    ref(ref &&o) noexcept : p_(o.p_) { o.p_ = nullptr; }
    ref &operator=(ref &&o) noexcept {
        if (this != &o) {
            reset();
            p_ = o.p_;
            o.p_ = nullptr;
        }
        return *this;
    }
    ~ref() { reset(); }
    void reset() {
        if (p_) m3g_object_unref(M3G_OBJECT(p_));
        p_ = nullptr;
    }
    T **out() {
        reset();
        return &p_;
    }
    T *get() const { return p_; }
    operator T *() const { return p_; }
    m3g_object *obj() const { return M3G_OBJECT(p_); }
    /* A new reference to the same object. */
    ref share() const { return ref((T *)m3g_object_ref(M3G_OBJECT(p_))); }
    T *release() {
        T *p = p_;
        p_ = nullptr;
        return p;
    }

private:
    T *p_ = nullptr;
};

/* ---- accessors (gltf_accessor.cpp) ----------------------------------------- */

/* Component types an accessor may have for a use, as a bit set. */
enum : unsigned {
    CT_BYTE = 1u << 0,
    CT_UBYTE = 1u << 1,
    CT_SHORT = 1u << 2,
    CT_USHORT = 1u << 3,
    CT_UINT = 1u << 5,
    CT_FLOAT = 1u << 6,
};

struct accessor_floats {
    int count = 0;
    int components = 0;
    std::vector<float> v; /* count * components, normalised integers mapped to [0,1] / [-1,1] */
};

class context;

/* The values of accessor `index` as floats, sparse substitution applied.
 * `types` are the TINYGLTF_TYPE_* allowed (e.g. {VEC3}), `cts` the component
 * types (CT_*); integer components are normalised when the accessor says so
 * and must be (normalised == true) when `need_normalized` for an integer type.
 * Fails with "accessors[i]: ..." (and `use` saying what it is for). */
accessor_floats read_floats(context &ctx, int index, std::initializer_list<int> types,
                            unsigned cts, const std::string &use);
/* Unsigned integer values (indices, joints), sparse applied. */
std::vector<uint32_t> read_uints(context &ctx, int index, std::initializer_list<int> types,
                                 unsigned cts, const std::string &use, int *components);

/* The bytes of bufferViews[index], checked against its buffer. */
const unsigned char *buffer_view_bytes(context &ctx, int index, size_t *size, const std::string &who);

/* ---- import context ---------------------------------------------------------- */

/* What a glTF mesh became, per primitive group: shared by every node that
 * uses the mesh (the vertex and index buffers and appearances; the Mesh
 * nodes themselves are made per node). */
struct mesh_part {
    ref<m3g_vertex_buffer> vb;
    std::vector<ref<m3g_vertex_buffer>> targets; /* morph targets */
    std::vector<ref<m3g_index_buffer>> submeshes;
    std::vector<ref<m3g_appearance>> appearances;
    /* Skinned parts: per vertex (after the reordering) its joints (indices
     * into the skin's joints) and integer weights; runs of equal influences
     * are contiguous. */
    bool skinned = false;
    struct run {
        int first, count;
        std::vector<std::pair<int, int>> influences; /* (joint, integer weight) */
    };
    std::vector<run> runs;
};

struct mesh_data {
    bool built = false;
    std::vector<mesh_part> parts;
    std::vector<float> default_weights;
    int target_count = 0;
};

class context {
public:
    context(const tinygltf::Model &m, const m3g_gltf_options &o) : model(m), opts(o) {}
    const tinygltf::Model &model;
    const m3g_gltf_options &opts;
    m3g_gltf_summary summary{};
    size_t allocation_limit = 0;
    size_t charged = 0;

    /* Charges `bytes` against the allocation limit ("<what> needs more than
     * the allocation limit of N bytes"). */
    void charge(size_t bytes, const std::string &what);
    void warn(const std::string &message);
    void progress(const char *stage, int done, int total);

    ref<m3g_world> world;
    /* Per glTF node: its M3G node (empty when the node is not in the scene). */
    std::vector<ref<m3g_node>> nodes;
    /* Per glTF node: the Mesh objects made for its mesh (for the weights). */
    std::vector<std::vector<m3g_mesh *>> node_meshes;
    std::vector<int> parent; /* glTF parent, -1 for roots */
    std::vector<char> in_scene;
    std::vector<mesh_data> meshes;
    /* Appearances by (material index (-1: default), vertex colors). */
    std::map<std::pair<int, int>, ref<m3g_appearance>> appearances;
    std::map<int, ref<m3g_texture2d>> textures;
    std::map<int, ref<m3g_image2d>> images;
    std::vector<ref<m3g_animation_controller>> controllers;
    /* Objects with a glTF name, for the user-parameter callback. */
    std::vector<std::pair<m3g_object *, std::string>> names;
    /* SkinnedMeshes made by build_scene, for attach_skins. */
    struct skin_instance {
        int node;
        int skin;
        m3g_skinned_mesh *mesh; /* borrowed: held by the scene */
        const mesh_part *part;
    };
    std::vector<skin_instance> skins;
    /* A joint's skin, -1 for other nodes. */
    std::vector<int> joint_skin;
    ref<m3g_camera> active_camera;
    int light_count = 0;
};

/* ---- the mapping, by concern --------------------------------------------- */

/* gltf_geometry.cpp: the mesh's parts (cached in ctx.meshes). */
mesh_data &build_mesh(context &ctx, int mesh_index);
/* Greedy strips over a triangle list (3 indices per triangle), the winding of
 * each triangle kept. */
void make_strips(const std::vector<uint32_t> &tris, std::vector<int32_t> *indices,
                 std::vector<int32_t> *lengths);

/* gltf_material.cpp: every base colour image that the scene's triangle
 * primitives use, decoded once before the meshes are built (progress stage
 * "images", 0/n first, then after each image; bench_gltf times it apart
 * from the mapping). An index that does not resolve is left to the mesh
 * that uses it, which reports it where it is. */
void decode_images(context &ctx);
/* the Appearance of a primitive. */
m3g_appearance *appearance_for(context &ctx, int material, bool vertex_colors);
/* baseColorFactor of material (-1: the default), RGBA. */
void base_color(const context &ctx, int material, float out[4]);
bool material_is_unlit(const context &ctx, int material);

/* gltf_scene.cpp: nodes, hierarchy, cameras, lights (build_scene); then,
 * once the skins are attached, the active camera (a framing one when the
 * file has none), default lights and the Background (finish_scene). */
void build_scene(context &ctx);
void finish_scene(context &ctx);

/* gltf_skin.cpp: SkinnedMesh skeletons and bone ranges (after build_scene
 * has placed every node). */
void attach_skins(context &ctx);
/* Checks the skins and fills ctx.joint_skin (before build_scene). */
void check_skins(context &ctx);

/* gltf_animation.cpp */
void build_animations(context &ctx);

/* Column-major 4x4 (glTF / m3g_transform layout). */
void to_m3g(const float m[16], m3g_transform *out);

} // namespace gltf

#endif
