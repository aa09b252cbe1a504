/*
 * gltf_accessor.cpp - reading accessors: every index, offset, stride and
 * count is checked against the buffer view and the buffer before a byte is
 * read (tinygltf only parses them); sparse substitution and normalised
 * integers (glTF 2.0 section 3.11) are applied here.
 */
#include "gltf_internal.hpp"

#include <cmath>
#include <cstring>

namespace gltf {

namespace {

unsigned ct_bit(int component_type)
{
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return CT_BYTE;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return CT_UBYTE;
    case TINYGLTF_COMPONENT_TYPE_SHORT: return CT_SHORT;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return CT_USHORT;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return CT_UINT;
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return CT_FLOAT;
    default: return 0;
    }
}

int ct_size(int component_type)
{
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
    }
}

int type_components(int type)
{
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
    }
}

const char *type_name(int type)
{
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "?";
    }
}

/* Little-endian reads without alignment assumptions. */
uint32_t rd_uint(const unsigned char *p, int component_type)
{
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
    case TINYGLTF_COMPONENT_TYPE_BYTE: return p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
    case TINYGLTF_COMPONENT_TYPE_SHORT: return (uint32_t)p[0] | ((uint32_t)p[1] << 8);
    default:
        return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) |
               ((uint32_t)p[3] << 24);
    }
}

float rd_float(const unsigned char *p, int component_type, bool normalized)
{
    uint32_t u = rd_uint(p, component_type);
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, &u, 4);
        return f;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        int v = (int8_t)(uint8_t)u;
        return normalized ? std::fmax(v / 127.0f, -1.0f) : (float)v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? u / 255.0f : (float)u;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int v = (int16_t)(uint16_t)u;
        return normalized ? std::fmax(v / 32767.0f, -1.0f) : (float)v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return normalized ? u / 65535.0f : (float)u;
    default: return normalized ? (float)(u / 4294967295.0) : (float)u;
    }
}

/* Where the elements of a (view, offset, count, element size) live: checks
 * that they fit the view and the view its buffer. */
const unsigned char *view_span(context &ctx, const std::string &who, int view_index,
                               size_t offset, size_t count, size_t elem_size, size_t *stride)
{
    const tinygltf::Model &m = ctx.model;
    if (view_index < 0 || (size_t)view_index >= m.bufferViews.size())
        fail(who + ": bufferView " + std::to_string(view_index) + " does not exist");
    const tinygltf::BufferView &bv = m.bufferViews[view_index];
    std::string vname = obj_name("bufferViews", view_index);
    if (bv.buffer < 0 || (size_t)bv.buffer >= m.buffers.size())
        fail(vname + ": buffer " + std::to_string(bv.buffer) + " does not exist");
    const tinygltf::Buffer &b = m.buffers[bv.buffer];
    if (bv.byteOffset > b.data.size() || bv.byteLength > b.data.size() - bv.byteOffset)
        fail(vname + ": bytes " + std::to_string(bv.byteOffset) + " + " +
             std::to_string(bv.byteLength) + " overlap the end of " +
             obj_name("buffers", bv.buffer) + " (" + std::to_string(b.data.size()) +
             " bytes)");
    size_t s = bv.byteStride ? bv.byteStride : elem_size;
    if (bv.byteStride && (bv.byteStride < elem_size || bv.byteStride > 252))
        fail(vname + ": byteStride " + std::to_string(bv.byteStride) +
             " is not in [element size " + std::to_string(elem_size) + ", 252]");
    if (count == 0)
        fail(who + ": count 0");
    /* the last element ends at offset + (count - 1) * stride + elem_size */
    if (offset > bv.byteLength || (count - 1) > (bv.byteLength - offset) / s ||
        elem_size > bv.byteLength - offset - (count - 1) * s)
        fail(who + ": " + std::to_string(count) + " elements from byte " +
             std::to_string(offset) + " overlap the end of " + vname + " (" +
             std::to_string(bv.byteLength) + " bytes)");
    *stride = s;
    return b.data.data() + bv.byteOffset + offset;
}

struct checked {
    const tinygltf::Accessor *a;
    int comps;
    int csize;
    std::string who;
};

checked check_accessor(context &ctx, int index, std::initializer_list<int> types, unsigned cts,
                       const std::string &use)
{
    const tinygltf::Model &m = ctx.model;
    std::string who = obj_name("accessors", index);
    if (index < 0 || (size_t)index >= m.accessors.size())
        fail(use + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor &a = m.accessors[index];
    bool type_ok = false;
    std::string allowed;
    for (int t : types) {
        type_ok |= a.type == t;
        allowed += std::string(allowed.empty() ? "" : " or ") + type_name(t);
    }
    if (!type_ok)
        fail(who + ": type " + type_name(a.type) + " for " + use + " (" + allowed + " needed)");
    unsigned bit = ct_bit(a.componentType);
    if (!(bit & cts))
        fail(who + ": componentType " + std::to_string(a.componentType) + " is not allowed for " +
             use);
    if (a.count == 0 || a.count > (size_t)INT32_MAX)
        fail(who + ": count " + std::to_string(a.count) + " out of range");
    int comps = type_components(a.type);
    ctx.charge(a.count * (size_t)comps * sizeof(float), who);
    return {&a, comps, ct_size(a.componentType), who};
}

/* Calls put(element, bytes) for every element of the accessor (dense data,
 * or zeros without a bufferView), then for the sparse substitutes. */
template <class Put>
void walk(context &ctx, const checked &c, Put put)
{
    const tinygltf::Accessor &a = *c.a;
    size_t elem = (size_t)c.comps * (size_t)c.csize;
    if (a.bufferView >= 0) {
        size_t stride;
        const unsigned char *p =
            view_span(ctx, c.who, a.bufferView, a.byteOffset, a.count, elem, &stride);
        if (a.byteOffset % (size_t)c.csize)
            fail(c.who + ": byteOffset " + std::to_string(a.byteOffset) +
                 " is not a multiple of the component size");
        for (size_t i = 0; i < a.count; i++)
            put(i, p + i * stride);
    } else {
        static const unsigned char zeros[64] = {0};
        for (size_t i = 0; i < a.count; i++)
            put(i, zeros);
    }
    if (!a.sparse.isSparse)
        return;
    int n = a.sparse.count;
    if (n < 1 || (size_t)n > a.count)
        fail(c.who + ": sparse count " + std::to_string(n) + " not in [1, " +
             std::to_string(a.count) + "]");
    int ict = a.sparse.indices.componentType;
    if (!(ct_bit(ict) & (CT_UBYTE | CT_USHORT | CT_UINT)))
        fail(c.who + ": sparse indices componentType " + std::to_string(ict) +
             " is not an unsigned integer type");
    size_t istride, vstride;
    const unsigned char *ip = view_span(ctx, c.who + " sparse indices", a.sparse.indices.bufferView,
                                        a.sparse.indices.byteOffset, n, ct_size(ict), &istride);
    const unsigned char *vp = view_span(ctx, c.who + " sparse values", a.sparse.values.bufferView,
                                        a.sparse.values.byteOffset, n, elem, &vstride);
    /* sparse data is tightly packed whatever the view's stride */
    istride = ct_size(ict);
    vstride = elem;
    uint32_t prev = 0;
    for (int k = 0; k < n; k++) {
        uint32_t idx = rd_uint(ip + k * istride, ict);
        if (idx >= a.count)
            fail(c.who + ": sparse index " + std::to_string(idx) + " >= count " +
                 std::to_string(a.count));
        if (k > 0 && idx <= prev)
            fail(c.who + ": sparse indices are not strictly increasing");
        prev = idx;
        put(idx, vp + k * vstride);
    }
}

} // namespace

accessor_floats read_floats(context &ctx, int index, std::initializer_list<int> types,
                            unsigned cts, const std::string &use)
{
    checked c = check_accessor(ctx, index, types, cts, use);
    accessor_floats out;
    out.count = (int)c.a->count;
    out.components = c.comps;
    out.v.resize(c.a->count * (size_t)c.comps);
    bool norm = c.a->normalized;
    int ct = c.a->componentType;
    /* a matrix column of 1- or 2-byte components is padded to 4 bytes */
    bool padded = (c.a->type == TINYGLTF_TYPE_MAT2 && c.csize == 1) ||
                  (c.a->type == TINYGLTF_TYPE_MAT3 && c.csize < 4);
    if (padded)
        fail(c.who + ": padded matrix columns are not supported");
    walk(ctx, c, [&](size_t i, const unsigned char *p) {
        float *o = &out.v[i * c.comps];
        for (int k = 0; k < c.comps; k++) {
            float f = rd_float(p + k * c.csize, ct, norm);
            if (!std::isfinite(f))
                fail(c.who + ": element " + std::to_string(i) + " is not finite");
            o[k] = f;
        }
    });
    return out;
}

std::vector<uint32_t> read_uints(context &ctx, int index, std::initializer_list<int> types,
                                 unsigned cts, const std::string &use, int *components)
{
    checked c = check_accessor(ctx, index, types, cts, use);
    if (c.a->normalized)
        fail(c.who + ": normalized integers for " + use);
    std::vector<uint32_t> out(c.a->count * (size_t)c.comps);
    int ct = c.a->componentType;
    walk(ctx, c, [&](size_t i, const unsigned char *p) {
        for (int k = 0; k < c.comps; k++)
            out[i * c.comps + k] = rd_uint(p + k * c.csize, ct);
    });
    if (components)
        *components = c.comps;
    return out;
}

} // namespace gltf
