/*
 * Skins and morph targets of the real files, against glTF's formulas worked
 * from the files' own data (read with tinygltf's defaults):
 *  - skins: at import each joint's world transform is the glTF world matrix
 *    of the joint (the hierarchy moved under the skeleton keeps it), and at
 *    several animation times every drawn vertex is sum_i w_i J_i IBM_i v in
 *    world space (glTF 3.7.3), J_i the joint's world transform then;
 *  - morphs: every drawn vertex is base + sum_i w_i delta_i with the
 *    MorphingMesh's current weights (glTF 3.7.2.2).
 * Tolerances: the position quantisation (scale / 2 per component, through
 * the transforms), and for skins the weight quantisation (1/255 per weight,
 * docs/GLTF.md) times the spread of the joints' positions for the vertex.
 */
#include "gltf_test_util.h"

#include <tiny_gltf.h>

using namespace m3gtest;

namespace {

tinygltf::Model metadata(const std::string &path) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model m;
    std::string err, warn;
    EXPECT_TRUE(loader.LoadASCIIFromFile(&m, &err, &warn, path)) << err;
    return m;
}

/* Float (or normalised unsigned) accessor values, tightly packed or strided. */
std::vector<double> values(const tinygltf::Model &m, int index, int *comps) {
    const tinygltf::Accessor &a = m.accessors[index];
    const tinygltf::BufferView &bv = m.bufferViews[a.bufferView];
    const unsigned char *base = m.buffers[bv.buffer].data.data() + bv.byteOffset + a.byteOffset;
    int n = tinygltf::GetNumComponentsInType(a.type);
    int cs = tinygltf::GetComponentSizeInBytes(a.componentType);
    size_t stride = bv.byteStride ? bv.byteStride : (size_t)n * cs;
    std::vector<double> out;
    for (size_t i = 0; i < a.count; i++)
        for (int k = 0; k < n; k++) {
            const unsigned char *p = base + i * stride + k * cs;
            double v;
            if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
                float f;
                std::memcpy(&f, p, 4);
                v = f;
            } else if (cs == 1) {
                v = a.normalized ? p[0] / 255.0 : p[0];
            } else {
                uint16_t u = (uint16_t)(p[0] | (p[1] << 8));
                v = a.normalized ? u / 65535.0 : u;
            }
            out.push_back(v);
        }
    *comps = n;
    return out;
}

/* Column-major 4x4 helpers */
using M4 = std::vector<double>;
M4 mul(const M4 &a, const M4 &b) {
    M4 r(16, 0.0);
    for (int c = 0; c < 4; c++)
        for (int rr = 0; rr < 4; rr++)
            for (int k = 0; k < 4; k++) r[c * 4 + rr] += a[k * 4 + rr] * b[c * 4 + k];
    return r;
}
M4 local_of(const tinygltf::Node &n) {
    if (n.matrix.size() == 16) return M4(n.matrix.begin(), n.matrix.end());
    M4 t = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    if (n.translation.size() == 3) t[12] = n.translation[0], t[13] = n.translation[1], t[14] = n.translation[2];
    M4 r = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    if (n.rotation.size() == 4) {
        double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
        double l = std::sqrt(x * x + y * y + z * z + w * w);
        x /= l, y /= l, z /= l, w /= l;
        r = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0,
             2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0,
             2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0,
             0, 0, 0, 1};
    }
    M4 s = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    if (n.scale.size() == 3) s[0] = n.scale[0], s[5] = n.scale[1], s[10] = n.scale[2];
    return mul(t, mul(r, s));
}
M4 gltf_world(const tinygltf::Model &m, int node) {
    std::vector<int> parent(m.nodes.size(), -1);
    for (size_t i = 0; i < m.nodes.size(); i++)
        for (int c : m.nodes[i].children) parent[c] = (int)i;
    M4 w = local_of(m.nodes[node]);
    for (int p = parent[node]; p >= 0; p = parent[p]) w = mul(local_of(m.nodes[p]), w);
    return w;
}
M4 m3g_world(m3g_object *world, m3g_object *node) {
    m3g_transform t;
    int found = 0;
    EXPECT_EQ(m3g_node_get_transform_to(m3g_as_node(node), m3g_as_node(world), &t, &found), M3G_OK);
    EXPECT_EQ(found, 1);
    return M4(t.m, t.m + 16);
}
void apply(const M4 &m, const double *v, double *out) {
    for (int r = 0; r < 3; r++) out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r];
}

/* The (one) Mesh of glTF node i: itself or its content child. */
m3g_mesh *mesh_of(const Import &im, int i) {
    m3g_object *o = im.find(i + 1);
    if (m3g_as_mesh(o)) return m3g_as_mesh(o);
    m3g_group *g = m3g_as_group(o);
    for (int c = 0; g && c < m3g_group_get_child_count(g); c++) {
        m3g_node *ch;
        m3g_group_get_child(g, c, &ch);
        if (m3g_as_mesh(M3G_OBJECT(ch))) return m3g_as_mesh(M3G_OBJECT(ch));
    }
    return nullptr;
}

/* For each drawn vertex, the glTF vertex it came from: the importer may
 * reorder vertices (skins), so match by the base position (these files'
 * vertices that share a position share every attribute that matters here). */
std::vector<int> origin_of(m3g_mesh *mesh, const std::vector<double> &pos, double tol) {
    m3g_vertex_buffer *vb = m3g_mesh_get_vertex_buffer(mesh);
    float sb[4];
    m3g_vertex_array *pa;
    m3g_vertex_buffer_get_positions(vb, sb, 4, &pa);
    int nv = m3g_vertex_array_get_vertex_count(pa);
    std::vector<int16_t> raw((size_t)nv * 3);
    m3g_vertex_array_get_shorts(pa, 0, nv, raw.data(), (int)raw.size());
    std::vector<int> out((size_t)nv, -1);
    for (int v = 0; v < nv; v++) {
        double best = 1e30;
        for (size_t g = 0; g < pos.size() / 3; g++) {
            double d = 0;
            for (int k = 0; k < 3; k++) {
                double x = sb[0] * raw[v * 3 + k] + sb[1 + k] - pos[g * 3 + k];
                d = std::max(d, std::fabs(x));
            }
            if (d < best) best = d, out[v] = (int)g;
        }
        EXPECT_LE(best, tol) << "vertex " << v << " has no glTF origin";
    }
    return out;
}

struct SkinCase {
    const char *file;
    int mesh_node;
};

class GltfSkin : public M3GTest, public ::testing::WithParamInterface<SkinCase> {};

TEST_P(GltfSkin, JointsKeepTheirPlaceAndVerticesFollowGltfSkinning) {
    const SkinCase &c = GetParam();
    std::string path = gltf_dir() + c.file;
    tinygltf::Model m = metadata(path);
    Import im;
    import_file(path, &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    const tinygltf::Skin &skin = m.skins[m.nodes[c.mesh_node].skin];
    m3g_mesh *mesh = mesh_of(im, c.mesh_node);
    ASSERT_NE(m3g_as_skinned_mesh(M3G_OBJECT(mesh)), nullptr);
    EXPECT_GT(im.summary.skin_ranges, 0);
    EXPECT_LT(im.summary.max_weight_error, 1.0f / 255); /* the stated bound */
    /* at import: the joints where glTF puts them */
    for (int j : skin.joints) {
        M4 want = gltf_world(m, j), got = m3g_world(im.world(), im.find(j + 1));
        for (int k = 0; k < 16; k++) EXPECT_NEAR(got[k], want[k], 1e-4) << "joint " << j << " element " << k;
    }
    const tinygltf::Primitive &prim = m.meshes[m.nodes[c.mesh_node].mesh].primitives[0];
    int pc, jc, wc, ic;
    std::vector<double> pos = values(m, prim.attributes.at("POSITION"), &pc);
    std::vector<double> joints = values(m, prim.attributes.at("JOINTS_0"), &jc);
    std::vector<double> weights = values(m, prim.attributes.at("WEIGHTS_0"), &wc);
    std::vector<double> ibm = values(m, skin.inverseBindMatrices, &ic);
    float sb[4];
    m3g_vertex_array *pa;
    m3g_vertex_buffer_get_positions(m3g_mesh_get_vertex_buffer(mesh), sb, 4, &pa);
    std::vector<int> origin = origin_of(mesh, pos, sb[0]);
    for (int32_t t : {0, 250, 500, 1000, 1700}) {
        SCOPED_TRACE("t = " + std::to_string(t) + " ms");
        ASSERT_EQ(m3g_object_animate(im.world(), t, nullptr), M3G_OK);
        std::vector<M4> jw;
        for (size_t k = 0; k < skin.joints.size(); k++)
            jw.push_back(mul(m3g_world(im.world(), im.find(skin.joints[k] + 1)),
                             M4(ibm.begin() + k * 16, ibm.begin() + k * 16 + 16)));
        m3g_mesh_vertices mv;
        ASSERT_EQ(m3g_mesh_get_vertices(mesh, M3G_MESH_POSITIONS, &mv), M3G_OK);
        M4 to_world = m3g_world(im.world(), M3G_OBJECT(mesh));
        for (int v = 0; v < mv.vertex_count; v++) {
            int g = origin[v];
            double want[3] = {0, 0, 0}, sum = 0, parts[4][3];
            for (int k = 0; k < 4; k++) sum += weights[g * 4 + k];
            for (int k = 0; k < 4; k++) {
                apply(jw[(size_t)joints[g * 4 + k]], &pos[g * 3], parts[k]);
                for (int r = 0; r < 3; r++) want[r] += weights[g * 4 + k] / sum * parts[k][r];
            }
            double spread = 0;
            for (int k = 0; k < 4; k++)
                for (int r = 0; r < 3; r++) spread = std::max(spread, std::fabs(parts[k][r] - want[r]));
            double p[3] = {mv.positions[v * 3], mv.positions[v * 3 + 1], mv.positions[v * 3 + 2]}, got[3];
            apply(to_world, p, got);
            double tol = 4 * (0.5 / 255) * spread + 4 * sb[0] + 1e-4;
            for (int r = 0; r < 3; r++) EXPECT_NEAR(got[r], want[r], tol) << "vertex " << v << " axis " << r;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Files, GltfSkin,
                         ::testing::Values(SkinCase{"khronos/RiggedSimple/RiggedSimple.gltf", 1},
                                           SkinCase{"khronos/SimpleSkin/bevy-embedded/SimpleSkin.gltf", 0}),
                         [](const ::testing::TestParamInfo<SkinCase> &i) {
                             return std::string(i.index == 0 ? "RiggedSimple" : "SimpleSkin");
                         });

struct MorphCase {
    const char *file;
    int mesh_node;
};

std::string morph_name(size_t i) {
    static const char *n[] = {"SimpleMorph", "AnimatedMorphCube", "MorphPrimitivesTest"};
    return n[i];
}

class GltfMorph : public M3GTest, public ::testing::WithParamInterface<MorphCase> {};

TEST_P(GltfMorph, VerticesAreBasePlusWeightedDeltas) {
    const MorphCase &c = GetParam();
    std::string path = gltf_dir() + c.file;
    tinygltf::Model m = metadata(path);
    Import im;
    import_file(path, &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    m3g_mesh *mesh = mesh_of(im, c.mesh_node);
    m3g_morphing_mesh *mm = m3g_as_morphing_mesh(M3G_OBJECT(mesh));
    ASSERT_NE(mm, nullptr);
    const tinygltf::Mesh &gm = m.meshes[m.nodes[c.mesh_node].mesh];
    int nt = (int)gm.primitives[0].targets.size();
    ASSERT_EQ(m3g_morphing_mesh_get_morph_target_count(mm), nt);
    /* initial weights: the node's, else the mesh's defaults */
    std::vector<double> dw = !m.nodes[c.mesh_node].weights.empty() ? m.nodes[c.mesh_node].weights : gm.weights;
    std::vector<float> w((size_t)nt);
    m3g_morphing_mesh_get_weights(mm, w.data(), nt);
    for (int t = 0; t < nt; t++) EXPECT_FLOAT_EQ(w[t], t < (int)dw.size() ? (float)dw[t] : 0.0f);
    /* all primitives' vertices, in order, as the importer concatenates them */
    std::vector<double> pos;
    std::vector<std::vector<double>> deltas((size_t)nt);
    for (const auto &prim : gm.primitives) {
        int pc;
        std::vector<double> p = values(m, prim.attributes.at("POSITION"), &pc);
        pos.insert(pos.end(), p.begin(), p.end());
        for (int t = 0; t < nt; t++) {
            std::vector<double> d = values(m, prim.targets[t].at("POSITION"), &pc);
            deltas[t].insert(deltas[t].end(), d.begin(), d.end());
        }
    }
    float sb[4];
    m3g_vertex_array *pa;
    m3g_vertex_buffer_get_positions(m3g_mesh_get_vertex_buffer(mesh), sb, 4, &pa);
    ASSERT_EQ(m3g_vertex_array_get_vertex_count(pa) * 3, (int)pos.size());
    for (int32_t t : {0, 300, 1000, 2500}) {
        ASSERT_EQ(m3g_object_animate(im.world(), t, nullptr), M3G_OK);
        m3g_morphing_mesh_get_weights(mm, w.data(), nt);
        m3g_mesh_vertices mv;
        ASSERT_EQ(m3g_mesh_get_vertices(mesh, M3G_MESH_POSITIONS, &mv), M3G_OK);
        double wsum = 1;
        for (int k = 0; k < nt; k++) wsum += std::fabs(w[k]);
        for (int v = 0; v < mv.vertex_count; v++)
            for (int r = 0; r < 3; r++) {
                double want = pos[v * 3 + r];
                for (int k = 0; k < nt; k++) want += w[k] * deltas[k][v * 3 + r];
                /* base and targets each off by at most half a step */
                EXPECT_NEAR(mv.positions[v * 3 + r], want, wsum * sb[0] / 2 + 1e-5)
                    << "t " << t << " vertex " << v << " axis " << r;
            }
    }
}

INSTANTIATE_TEST_SUITE_P(Files, GltfMorph,
                         ::testing::Values(MorphCase{"khronos/SimpleMorph/glTF/SimpleMorph.gltf", 0},
                                           MorphCase{"khronos/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf", 0},
                                           MorphCase{"khronos/MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf", 1}),
                         [](const ::testing::TestParamInfo<MorphCase> &i) { return morph_name(i.index); });

} // namespace
