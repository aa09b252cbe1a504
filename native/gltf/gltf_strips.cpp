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

namespace gltf {

namespace {

/* The directed edges of a triangle list, grouped by their first vertex
 * (compressed rows: the edges from vertex a are at first[a] .. first[a+1]),
 * each as (second vertex, triangle, the first vertex's corner). Two flat
 * arrays instead of a node per edge: building it allocates twice. */
struct edge_index {
    std::vector<uint32_t> first;
    struct edge {
        uint32_t to, tri, corner;
    };
    std::vector<edge> edges;

    explicit edge_index(const std::vector<uint32_t> &tris)
    {
        uint32_t verts = 0;
        for (uint32_t v : tris)
            verts = std::max(verts, v + 1);
        first.assign((size_t)verts + 1, 0);
        for (uint32_t v : tris)
            first[(size_t)v + 1]++;
        for (size_t v = 0; v < verts; v++)
            first[v + 1] += first[v];
        std::vector<uint32_t> fill(first.begin(), first.end() - 1);
        edges.resize(tris.size());
        /* in triangle order within a vertex's row: the strips come out the
         * same on every platform */
        for (size_t t = 0; t < tris.size() / 3; t++)
            for (uint32_t k = 0; k < 3; k++) {
                uint32_t a = tris[t * 3 + k], b = tris[t * 3 + (k + 1) % 3];
                edges[fill[a]++] = edge{b, (uint32_t)t, k};
            }
    }
    const edge *begin(uint32_t a) const { return edges.data() + first[a]; }
    const edge *end(uint32_t a) const { return edges.data() + first[(size_t)a + 1]; }
};

} // namespace

void make_strips(const std::vector<uint32_t> &tris, std::vector<int32_t> *indices,
                 std::vector<int32_t> *lengths)
{
    size_t n = tris.size() / 3;
    edge_index ix(tris);
    std::vector<char> used(n, 0);
    /* an unused triangle with directed edge a -> b; its third vertex in *c */
    auto find = [&](uint32_t a, uint32_t b, uint32_t *c) -> long {
        for (const edge_index::edge *e = ix.begin(a); e != ix.end(a); ++e)
            if (e->to == b && !used[e->tri]) {
                *c = tris[(size_t)e->tri * 3 + (e->corner + 2) % 3];
                return (long)e->tri;
            }
        return -1;
    };
    /* start candidates: fewest neighbours first (in file order among
     * equals): a counting sort, stable */
    std::vector<uint32_t> neighbours(n, 0);
    uint32_t most = 0;
    for (size_t t = 0; t < n; t++) {
        for (int k = 0; k < 3; k++) {
            uint32_t a = tris[t * 3 + k], b = tris[t * 3 + (k + 1) % 3];
            for (const edge_index::edge *e = ix.begin(b); e != ix.end(b); ++e)
                neighbours[t] += e->to == a;
        }
        most = std::max(most, neighbours[t]);
    }
    std::vector<uint32_t> bucket((size_t)most + 2, 0), order(n);
    for (size_t t = 0; t < n; t++)
        bucket[neighbours[t] + 1]++;
    for (size_t b = 0; b + 1 < bucket.size(); b++)
        bucket[b + 1] += bucket[b];
    for (size_t t = 0; t < n; t++)
        order[bucket[neighbours[t]]++] = (uint32_t)t;
    indices->reserve(indices->size() + n + 2);
    for (uint32_t start : order) {
        if (used[start])
            continue;
        used[start] = 1;
        const uint32_t *v = &tris[(size_t)start * 3];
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
