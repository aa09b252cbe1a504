/* make_scene.c - make_scene OUT.m3g: writes a World without a camera that
 * holds one Mesh, a triangle (-1,-1,5) (1,-1,5) (0,1,5) of the default
 * appearance (white) far off the origin, so that only a camera that frames
 * it sees it. For m3g-render's --camera tests (the test data's Worlds all
 * have cameras). Exit status 1 on any failure. */
#include <m3g/m3g.h>

#include <stdio.h>

int main(int argc, char **argv)
{
    static const int16_t xyz[] = {-1, -1, 5, 1, -1, 5, 0, 1, 5};
    const float bias[3] = {0, 0, 0};
    const int32_t strip = 3;
    m3g_world *world = NULL;
    m3g_vertex_array *pos = NULL;
    m3g_vertex_buffer *vb = NULL;
    m3g_triangle_strip_array *tsa = NULL;
    m3g_appearance *ap = NULL;
    m3g_mesh *mesh = NULL;
    m3g_index_buffer *ib;
    m3g_object *root;
    char err[256] = "";
    m3g_status st;
    if (argc != 2) {
        fprintf(stderr, "usage: make_scene OUT.m3g\n");
        return 1;
    }
    st = m3g_world_create(&world);
    if (st == M3G_OK)
        st = m3g_vertex_array_create(3, 3, 2, &pos);
    if (st == M3G_OK)
        st = m3g_vertex_array_set_shorts(pos, 0, 3, xyz, 9);
    if (st == M3G_OK)
        st = m3g_vertex_buffer_create(&vb);
    if (st == M3G_OK)
        st = m3g_vertex_buffer_set_positions(vb, pos, 1.0f, bias, 3);
    if (st == M3G_OK)
        st = m3g_triangle_strip_array_create_implicit(0, &strip, 1, &tsa);
    if (st == M3G_OK)
        st = m3g_appearance_create(&ap);
    if (st == M3G_OK) {
        ib = M3G_INDEX_BUFFER(tsa);
        st = m3g_mesh_create(vb, &ib, 1, &ap, 1, &mesh);
    }
    if (st == M3G_OK)
        st = m3g_group_add_child(M3G_GROUP(world), M3G_NODE(mesh));
    root = M3G_OBJECT(world);
    if (st == M3G_OK)
        st = m3g_writer_write_file(argv[1], &root, 1, NULL, err, sizeof err);
    if (st != M3G_OK)
        fprintf(stderr, "make_scene: %s %s\n", m3g_status_string(st), err);
    m3g_object_unref(M3G_OBJECT(mesh));
    m3g_object_unref(M3G_OBJECT(ap));
    m3g_object_unref(M3G_OBJECT(tsa));
    m3g_object_unref(M3G_OBJECT(vb));
    m3g_object_unref(M3G_OBJECT(pos));
    m3g_object_unref(M3G_OBJECT(world));
    return st == M3G_OK ? 0 : 1;
}
