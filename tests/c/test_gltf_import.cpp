/*
 * glTF import of the real test files (tests/data/gltf, see its NOTICE.md):
 * each imports; glTF node i is the Node with userID i + 1 carrying the glTF
 * name as user parameter 0 and the glTF local TRS; each primitive's vertex
 * count and bounds equal its POSITION accessor's count, min and max (read
 * from the file with tinygltf's own defaults) within the quantisation error
 * (half a quantisation step per component: scale / 2).
 */
#include "gltf_test_util.h"

#include <tiny_gltf.h>

#include <set>

using namespace m3gtest;

namespace {

class GltfImport : public M3GTest, public ::testing::WithParamInterface<std::string> {};

/* The file's own metadata, as tinygltf reads it with its default callbacks. */
tinygltf::Model metadata(const std::string &path) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model m;
    std::string err, warn;
    EXPECT_TRUE(loader.LoadASCIIFromFile(&m, &err, &warn, path)) << err;
    return m;
}

TEST(GltfAvailable, IsBuiltIntoThisLibrary) { EXPECT_EQ(m3g_gltf_available(), 1); }

TEST_P(GltfImport, ImportsWithAWorldFirstAndIdentities) {
    std::string path = gltf_dir() + GetParam();
    tinygltf::Model m = metadata(path);
    Import im;
    import_file(path, &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    ASSERT_EQ(im.count, 1);
    ASSERT_NE(m3g_as_world(im.world()), nullptr);
    EXPECT_NE(m3g_world_get_active_camera(m3g_as_world(im.world())), nullptr);
    EXPECT_NE(m3g_world_get_background(m3g_as_world(im.world())), nullptr);
    EXPECT_EQ(im.summary.nodes, (int)m.nodes.size()); /* every node of these is in the scene */
    EXPECT_EQ(im.summary.animations, (int)m.animations.size());
    for (size_t i = 0; i < m.nodes.size(); i++) {
        SCOPED_TRACE("node " + std::to_string(i));
        const tinygltf::Node &g = m.nodes[i];
        m3g_object *o = im.find((int32_t)i + 1);
        ASSERT_NE(o, nullptr);
        ASSERT_NE(m3g_as_node(o), nullptr);
        if (g.name.empty())
            EXPECT_EQ(im.names.count(o), 0u);
        else
            EXPECT_EQ(im.names[o], g.name);
        m3g_transformable *t = m3g_as_transformable(o);
        if (g.translation.size() == 3)
            EXPECT_VEC_NEAR(translation(o), 1e-6f, (float)g.translation[0], (float)g.translation[1],
                            (float)g.translation[2]);
        if (g.scale.size() == 3)
            EXPECT_VEC_NEAR(scale_of(o), 1e-6f, (float)g.scale[0], (float)g.scale[1], (float)g.scale[2]);
        if (g.rotation.size() == 4) {
            float q[4];
            m3g_transformable_get_orientation_quat(t, q);
            double len = 0, dot = 0;
            for (int k = 0; k < 4; k++) len += g.rotation[k] * g.rotation[k];
            for (int k = 0; k < 4; k++) dot += q[k] * g.rotation[k] / std::sqrt(len);
            EXPECT_NEAR(std::fabs(dot), 1.0, 1e-6) << "the same rotation up to sign";
        }
        if (g.matrix.size() == 16) { /* the composite is the glTF matrix */
            m3g_transform c;
            ASSERT_EQ(m3g_transformable_get_composite_transform(t, &c), M3G_OK);
            for (int k = 0; k < 16; k++) EXPECT_NEAR(c.m[k], g.matrix[k], 1e-5) << k;
        }
    }
    /* controllers: userID -(k + 1); the first active */
    for (size_t k = 0; k < m.animations.size(); k++) {
        m3g_object *c = im.find(-(int32_t)k - 1);
        ASSERT_NE(c, nullptr) << "animation " << k;
        ASSERT_NE(m3g_as_animation_controller(c), nullptr);
        EXPECT_EQ(m3g_animation_controller_get_weight(m3g_as_animation_controller(c)), k == 0 ? 1.0f : 0.0f);
        if (!m.animations[k].name.empty()) {
            EXPECT_EQ(im.names[c], m.animations[k].name);
        }
    }
}

/* The Mesh objects made for glTF node i: the node itself or its children. */
std::vector<m3g_mesh *> meshes_of(m3g_object *node) {
    std::vector<m3g_mesh *> out;
    if (m3g_as_mesh(node)) out.push_back(m3g_as_mesh(node));
    m3g_group *g = m3g_as_group(node);
    if (g && !m3g_as_world(node))
        for (int c = 0; c < m3g_group_get_child_count(g); c++) {
            m3g_node *ch;
            m3g_group_get_child(g, c, &ch);
            if (m3g_as_mesh(M3G_OBJECT(ch)) && m3g_object_get_user_id(M3G_OBJECT(ch)) == 0)
                out.push_back(m3g_as_mesh(M3G_OBJECT(ch)));
        }
    return out;
}

TEST_P(GltfImport, PrimitivesKeepTheirVertexCountsAndBounds) {
    std::string path = gltf_dir() + GetParam();
    tinygltf::Model m = metadata(path);
    Import im;
    import_file(path, &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    int total_vertices = 0;
    for (size_t i = 0; i < m.nodes.size(); i++) {
        if (m.nodes[i].mesh < 0) continue;
        const tinygltf::Mesh &mesh = m.meshes[m.nodes[i].mesh];
        std::vector<m3g_mesh *> ms = meshes_of(im.find((int32_t)i + 1));
        /* these files: one VertexBuffer per mesh, a submesh per primitive */
        ASSERT_EQ(ms.size(), 1u) << "node " << i;
        m3g_mesh *mm = ms[0];
        ASSERT_EQ(m3g_mesh_get_submesh_count(mm), (int)mesh.primitives.size());
        m3g_vertex_buffer *vb = m3g_mesh_get_vertex_buffer(mm);
        float sb[4];
        m3g_vertex_array *pa;
        ASSERT_EQ(m3g_vertex_buffer_get_positions(vb, sb, 4, &pa), M3G_OK);
        ASSERT_NE(pa, nullptr);
        int nv = m3g_vertex_array_get_vertex_count(pa);
        std::vector<int16_t> raw((size_t)nv * 3);
        ASSERT_EQ(m3g_vertex_array_get_component_type(pa), 2);
        ASSERT_EQ(m3g_vertex_array_get_shorts(pa, 0, nv, raw.data(), (int)raw.size()), M3G_OK);
        total_vertices += nv;
        int expected_vertices = 0;
        for (size_t p = 0; p < mesh.primitives.size(); p++) {
            SCOPED_TRACE("node " + std::to_string(i) + " primitive " + std::to_string(p));
            const tinygltf::Accessor &acc = m.accessors[mesh.primitives[p].attributes.at("POSITION")];
            expected_vertices += (int)acc.count;
            m3g_index_buffer *ib;
            ASSERT_EQ(m3g_mesh_get_index_buffer(mm, (int)p, &ib), M3G_OK);
            std::vector<int32_t> idx((size_t)m3g_index_buffer_get_index_count(ib));
            ASSERT_EQ(m3g_index_buffer_get_indices(ib, idx.data(), (int)idx.size()), M3G_OK);
            std::set<int32_t> used(idx.begin(), idx.end());
            EXPECT_EQ(used.size(), acc.count);
            double lo[3] = {1e30, 1e30, 1e30}, hi[3] = {-1e30, -1e30, -1e30};
            for (int32_t v : used) {
                ASSERT_LT(v, nv);
                for (int k = 0; k < 3; k++) {
                    double x = sb[0] * raw[(size_t)v * 3 + k] + sb[1 + k];
                    lo[k] = std::min(lo[k], x);
                    hi[k] = std::max(hi[k], x);
                }
            }
            ASSERT_EQ(acc.minValues.size(), 3u);
            double tol = sb[0] / 2 + 1e-6;
            for (int k = 0; k < 3; k++) {
                EXPECT_NEAR(lo[k], acc.minValues[k], tol + 1e-6 * std::fabs(acc.minValues[k])) << k;
                EXPECT_NEAR(hi[k], acc.maxValues[k], tol + 1e-6 * std::fabs(acc.maxValues[k])) << k;
            }
            /* the stated error bound: half a step per component */
            EXPECT_LE(im.summary.max_position_error, sb[0] * std::sqrt(3.0f) / 2 * 1.0001f + 1e-7f);
        }
        EXPECT_EQ(nv, expected_vertices);
    }
    EXPECT_GE(im.summary.vertices, total_vertices);
}

INSTANTIATE_TEST_SUITE_P(Files, GltfImport, ::testing::ValuesIn(gltf_files()),
                         [](const ::testing::TestParamInfo<std::string> &i) {
                             std::string s = i.param.substr(i.param.rfind('/') + 1);
                             s = s.substr(0, s.find('.'));
                             return s;
                         });

} // namespace
