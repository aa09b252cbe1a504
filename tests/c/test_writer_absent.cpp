/*
 * A build without the writer (M3G_WITH_WRITER=OFF): include/m3g/writer.h
 * is still there; every write fails with M3G_INVALID_OPERATION naming the
 * missing feature and no file is created (built only in such a build).
 */
#include "m3g_test_util.h"

#include <unistd.h>

using namespace m3gtest;

static const char k_absent[] = "the .m3g writer is not built into this library (M3G_WITH_WRITER=OFF)";

TEST_F(M3GTest, WriterIsAbsent) {
    m3g_group *g = nullptr;
    ASSERT_EQ(m3g_group_create(&g), M3G_OK);
    Ref<m3g_group> keep(g);
    m3g_object *roots[1] = {M3G_OBJECT(g)};
    uint8_t *data = (uint8_t *)1;
    size_t size = 9;
    char err[128] = "";
    EXPECT_EQ(m3g_writer_write(roots, 1, nullptr, &data, &size, err, sizeof err),
              M3G_INVALID_OPERATION);
    EXPECT_EQ(data, nullptr);
    EXPECT_EQ(size, 0u);
    EXPECT_STREQ(err, k_absent);

    char path[] = "/tmp/m3g_writer_absent_XXXXXX";
    int fd = mkstemp(path);
    ASSERT_GE(fd, 0);
    close(fd);
    unlink(path);
    err[0] = 0;
    EXPECT_EQ(m3g_writer_write_file(path, roots, 1, nullptr, err, sizeof err), M3G_INVALID_OPERATION);
    EXPECT_STREQ(err, k_absent);
    EXPECT_NE(access(path, F_OK), 0) << "no file is created";
}

TEST_F(M3GTest, WriterAbsentNullResults) {
    size_t size;
    uint8_t *data;
    EXPECT_EQ(m3g_writer_write(nullptr, 0, nullptr, nullptr, &size, nullptr, 0), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_writer_write(nullptr, 0, nullptr, &data, nullptr, nullptr, 0), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_writer_write_file(nullptr, nullptr, 0, nullptr, nullptr, 0), M3G_NULL_POINTER);
}

TEST_F(M3GTest, WriterAbsentKeepsOptions) {
    m3g_writer_options o;
    memset(&o, 0x5a, sizeof o);
    m3g_writer_options_init(&o);
    EXPECT_EQ(o.compression, M3G_WRITER_RAW);
    EXPECT_EQ(o.zlib_level, -1);
    EXPECT_EQ(o.authoring_field, nullptr);
    EXPECT_EQ(o.external_image, nullptr);
    m3g_writer_free(nullptr, 0);
}
