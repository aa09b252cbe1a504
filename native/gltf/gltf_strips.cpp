/*
 * gltf_strips.cpp - triangle lists to triangle strips (M3G's only index
 * buffer is the TriangleStripArray). Greedy: a strip starts at the first
 * unused triangle, in the rotation that has an unused neighbour, and grows
 * while the triangle across its last edge is unused and winds the way the
 * strip's parity needs, so every triangle keeps its facing.
 *
 * In a strip s, triangle j is (s[j], s[j+1], s[j+2]) for even j and
 * (s[j], s[j+2], s[j+1]) for odd j (index_buffer.h): the next triangle
 * (number j = length - 2) must hold the directed edge s[j] -> s[j+1] when j
 * is even, s[j+1] -> s[j] when odd; its third vertex extends the strip.
 */
#include "gltf_internal.hpp"

#include <algorithm>
#include <unordered_map>

namespace gltf {

namespace {

uint64_t edge_key(uint32_t a, uint32_t b)
{
    return ((uint64_t)a << 32) | b;
}

} // namespace

void make_strips(const std::vector<uint32_t> &tris, std::vector<int32_t> *indices,
                 std::vector<int32_t> *lengths)
{
    size_t n = tris.size() / 3;
    /* directed edge -> the triangles that have it */
    std::unordered_multimap<uint64_t, uint32_t> edges;
    edges.reserve(n * 3);
    for (size_t t = 0; t < n; t++)
        for (int k = 0; k < 3; k++)
            edges.emplace(edge_key(tris[t * 3 + k], tris[t * 3 + (k + 1) % 3]), (uint32_t)t);
    std::vector<char> used(n, 0);
    /* an unused triangle with directed edge a -> b; its third vertex in *c */
    auto find = [&](uint32_t a, uint32_t b, uint32_t *c) -> long {
        auto range = edges.equal_range(edge_key(a, b));
        for (auto it = range.first; it != range.second; ++it) {
            uint32_t t = it->second;
            if (used[t])
                continue;
            for (int k = 0; k < 3; k++)
                if (tris[t * 3 + k] == a && tris[t * 3 + (k + 1) % 3] == b) {
                    *c = tris[t * 3 + (k + 2) % 3];
                    return (long)t;
                }
        }
        return -1;
    };
    /* start candidates: fewest neighbours first (in file order among equals) */
    std::vector<uint32_t> order(n);
    std::vector<int> neighbours(n, 0);
    for (size_t t = 0; t < n; t++) {
        order[t] = (uint32_t)t;
        for (int k = 0; k < 3; k++)
            neighbours[t] += (int)edges.count(edge_key(tris[t * 3 + (k + 1) % 3], tris[t * 3 + k]));
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t a, uint32_t b) { return neighbours[a] < neighbours[b]; });
    for (uint32_t start : order) {
        if (used[start])
            continue;
        used[start] = 1;
        const uint32_t *v = &tris[start * 3];
        /* rotation (v[r], v[r+1], v[r+2]): the second triangle needs the edge
         * s[2] -> s[1] */
        int rot = 0;
        for (int r = 0; r < 3; r++) {
            uint32_t c;
            if (find(v[(r + 2) % 3], v[(r + 1) % 3], &c) >= 0) {
                rot = r;
                break;
            }
        }
        size_t first = indices->size();
        for (int k = 0; k < 3; k++)
            indices->push_back((int32_t)v[(rot + k) % 3]);
        for (;;) {
            size_t len = indices->size() - first;
            size_t j = len - 2;
            uint32_t p = (uint32_t)(*indices)[first + j], q = (uint32_t)(*indices)[first + j + 1];
            uint32_t c;
            long t = j % 2 == 0 ? find(p, q, &c) : find(q, p, &c);
            if (t < 0)
                break;
            used[(size_t)t] = 1;
            indices->push_back((int32_t)c);
        }
        lengths->push_back((int32_t)(indices->size() - first));
    }
}

} // namespace gltf
