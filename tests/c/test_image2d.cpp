/*
 * Image2D (include/m3g/image2d.h; spec semantics 2.1: not animatable; 8.4 for
 * the formats and the palette rule).
 */
#include "appearance_test_util.h"

using namespace m3gtest;
using namespace m3gtest::appr;

namespace {

class Image2DTest : public M3GTest {};

std::vector<uint8_t> pixels_of(m3g_image2d *img) {
    const uint8_t *p = m3g_image2d_get_pixels(img);
    size_t n = (size_t)m3g_image2d_get_width(img) * (size_t)m3g_image2d_get_height(img) *
               (size_t)m3g_image2d_get_bytes_per_pixel(img);
    return std::vector<uint8_t>(p, p + n);
}

Ref<m3g_image2d> make_mutable(int format, int w, int h) {
    Ref<m3g_image2d> img;
    EXPECT_EQ(m3g_image2d_create(format, w, h, img.out()), M3G_OK);
    EXPECT_NE(img.get(), nullptr);
    return img;
}

const int kFormats[] = {M3G_IMAGE2D_ALPHA, M3G_LUMINANCE, M3G_LUMINANCE_ALPHA, M3G_RGB, M3G_RGBA};

TEST_F(Image2DTest, ConstantValuesAndBytesPerPixel) {
    EXPECT_EQ(M3G_IMAGE2D_ALPHA, 96);
    EXPECT_EQ(M3G_LUMINANCE, 97);
    EXPECT_EQ(M3G_LUMINANCE_ALPHA, 98);
    EXPECT_EQ(M3G_RGB, 99);
    EXPECT_EQ(M3G_RGBA, 100);
    EXPECT_EQ(m3g_image2d_format_bytes_per_pixel(M3G_IMAGE2D_ALPHA), 1);
    EXPECT_EQ(m3g_image2d_format_bytes_per_pixel(M3G_LUMINANCE), 1);
    EXPECT_EQ(m3g_image2d_format_bytes_per_pixel(M3G_LUMINANCE_ALPHA), 2);
    EXPECT_EQ(m3g_image2d_format_bytes_per_pixel(M3G_RGB), 3);
    EXPECT_EQ(m3g_image2d_format_bytes_per_pixel(M3G_RGBA), 4);
    EXPECT_EQ(m3g_image2d_format_bytes_per_pixel(95), 0);
    EXPECT_EQ(m3g_image2d_format_bytes_per_pixel(101), 0);
    EXPECT_EQ(m3g_image2d_format_bytes_per_pixel(M3G_ALPHA), 0); // 256, not a format
}

/* ---- mutable images ------------------------------------------------------- */

TEST_F(Image2DTest, MutableDefaultsEveryFormat) {
    for (int f : kFormats) {
        Ref<m3g_image2d> img = make_mutable(f, 5, 3);
        EXPECT_EQ(m3g_image2d_get_format(img), f);
        EXPECT_EQ(m3g_image2d_get_width(img), 5);
        EXPECT_EQ(m3g_image2d_get_height(img), 3);
        EXPECT_EQ(m3g_image2d_is_mutable(img), 1);
        EXPECT_EQ(m3g_image2d_get_bytes_per_pixel(img), m3g_image2d_format_bytes_per_pixel(f));
        std::vector<uint8_t> px = pixels_of(img);
        EXPECT_EQ(px.size(), (size_t)(15 * m3g_image2d_format_bytes_per_pixel(f)));
        for (uint8_t b : px) EXPECT_EQ(b, 0) << "zero-filled";
        EXPECT_EQ(m3g_object_get_class(img.obj()), M3G_CLASS_IMAGE2D);
        EXPECT_EQ(m3g_as_image2d(img.obj()), img.get());
    }
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_as_image2d(g.obj()), nullptr);
}

TEST_F(Image2DTest, CreateErrors) {
    m3g_image2d *img = (m3g_image2d *)0x1;
    EXPECT_EQ(m3g_image2d_create(M3G_RGB, 4, 4, nullptr), M3G_NULL_POINTER);
    for (int f : {0, 95, 101, M3G_ALPHA}) {
        EXPECT_EQ(m3g_image2d_create(f, 4, 4, &img), M3G_INVALID_VALUE) << f;
        EXPECT_EQ(img, nullptr);
    }
    struct Size {
        int w, h;
    };
    for (Size s : {Size{0, 4}, Size{4, 0}, Size{-1, 4}, Size{4, -8}, Size{INT32_MIN, 1}}) {
        EXPECT_EQ(m3g_image2d_create(M3G_RGBA, s.w, s.h, &img), M3G_INVALID_VALUE)
            << s.w << "x" << s.h;
    }
    EXPECT_EQ(live_blocks(), 0);
}

TEST_F(Image2DTest, OversizedImagesAreRefusedBeforeAllocating) {
    m3g_image2d *img = (m3g_image2d *)0x1;
    // 2^30 x 1 x 2 bytes = 2^31 > 2^31 - 1
    EXPECT_EQ(m3g_image2d_create(M3G_LUMINANCE_ALPHA, 1 << 30, 1, &img), M3G_INVALID_VALUE);
    // 65536 x 32768 x 4 = 2^33; (2^31 - 1)^2 x 4 does not even fit 64 bits
    EXPECT_EQ(m3g_image2d_create(M3G_RGBA, 65536, 32768, &img), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_image2d_create(M3G_RGBA, INT32_MAX, INT32_MAX, &img), M3G_INVALID_VALUE);
    const uint8_t px[4] = {0, 0, 0, 0};
    EXPECT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, INT32_MAX, 2, px, 4, &img),
              M3G_INVALID_VALUE);
    EXPECT_EQ(img, nullptr);
    EXPECT_EQ(live_blocks(), 0);
}

TEST_F(Image2DTest, SetWritesARegionRowByRow) {
    // 4x3 RGB; rectangle (1, 1, 2, 2) with pixels p0 p1 / p2 p3, p_i = (10i+1, 10i+2, 10i+3).
    // Byte offset of pixel (x, y) is (y * 4 + x) * 3: (1,1) -> 15, (2,1) -> 18, (1,2) -> 27, (2,2) -> 30.
    Ref<m3g_image2d> img = make_mutable(M3G_RGB, 4, 3);
    const uint8_t src[12] = {1, 2, 3, 11, 12, 13, 21, 22, 23, 31, 32, 33};
    ASSERT_EQ(m3g_image2d_set(img, 1, 1, 2, 2, src, 12), M3G_OK);
    std::vector<uint8_t> expect(36, 0);
    const int offs[4] = {15, 18, 27, 30};
    for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 3; ++c) expect[(size_t)(offs[i] + c)] = src[3 * i + c];
    EXPECT_EQ(pixels_of(img), expect);
    // the whole image, extra bytes ignored
    std::vector<uint8_t> all(40, 7);
    ASSERT_EQ(m3g_image2d_set(img, 0, 0, 4, 3, all.data(), 40), M3G_OK);
    EXPECT_EQ(pixels_of(img), std::vector<uint8_t>(36, 7));
    // a single pixel at the last corner: offset (2 * 4 + 3) * 3 = 33
    const uint8_t one[3] = {200, 201, 202};
    ASSERT_EQ(m3g_image2d_set(img, 3, 2, 1, 1, one, 3), M3G_OK);
    std::vector<uint8_t> px = pixels_of(img);
    EXPECT_EQ(px[33], 200);
    EXPECT_EQ(px[34], 201);
    EXPECT_EQ(px[35], 202);
    EXPECT_EQ(px[32], 7);
}

TEST_F(Image2DTest, SetErrors) {
    Ref<m3g_image2d> img = make_mutable(M3G_LUMINANCE_ALPHA, 4, 4);
    std::vector<uint8_t> big(64, 9);
    EXPECT_EQ(m3g_image2d_set(img, 0, 0, 1, 1, nullptr, 0), M3G_NULL_POINTER);
    struct Rect {
        int x, y, w, h;
    };
    for (Rect r : {Rect{-1, 0, 1, 1}, Rect{0, -1, 1, 1}, Rect{0, 0, 0, 1}, Rect{0, 0, 1, 0},
                   Rect{0, 0, -2, 1}, Rect{3, 0, 2, 1}, Rect{0, 3, 1, 2}, Rect{4, 0, 1, 1},
                   Rect{0, 0, 5, 1}, Rect{1, 1, INT32_MAX, 1}, Rect{1, 1, 1, INT32_MAX},
                   Rect{INT32_MAX, 0, 1, 1}}) {
        EXPECT_EQ(m3g_image2d_set(img, r.x, r.y, r.w, r.h, big.data(), 64), M3G_INVALID_VALUE)
            << r.x << "," << r.y << " " << r.w << "x" << r.h;
    }
    // 2 x 2 pixels x 2 bytes = 8 bytes are needed
    EXPECT_EQ(m3g_image2d_set(img, 0, 0, 2, 2, big.data(), 7), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_image2d_set(img, 0, 0, 2, 2, big.data(), -1), M3G_INVALID_VALUE);
    EXPECT_EQ(pixels_of(img), std::vector<uint8_t>(32, 0)) << "nothing changed";
    EXPECT_EQ(m3g_image2d_set(img, 0, 0, 2, 2, big.data(), 8), M3G_OK);
}

/* ---- immutable images ----------------------------------------------------- */

TEST_F(Image2DTest, FromPixelsCopiesAndIsImmutable) {
    uint8_t src[8] = {1, 2, 3, 4, 5, 6, 7, 8}; // 2x2 LUMINANCE_ALPHA
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_LUMINANCE_ALPHA, 2, 2, src, 8, img.out()),
              M3G_OK);
    EXPECT_EQ(m3g_image2d_is_mutable(img), 0);
    EXPECT_EQ(m3g_image2d_get_format(img), M3G_LUMINANCE_ALPHA);
    src[0] = 99; // a copy was taken
    EXPECT_EQ(pixels_of(img), (std::vector<uint8_t>{1, 2, 3, 4, 5, 6, 7, 8}));
    // set is refused on an immutable image, even with a bad region
    EXPECT_EQ(m3g_image2d_set(img, 0, 0, 1, 1, src, 2), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_image2d_set(img, -5, 0, 0, 1, src, 0), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_image2d_set(img, 0, 0, 1, 1, nullptr, 0), M3G_NULL_POINTER); // NULL first
    EXPECT_EQ(pixels_of(img)[0], 1);
}

TEST_F(Image2DTest, FromPixelsErrors) {
    const uint8_t src[12] = {0};
    m3g_image2d *img = (m3g_image2d *)0x1;
    EXPECT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, src, 12, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, nullptr, 12, &img), M3G_NULL_POINTER);
    EXPECT_EQ(img, nullptr);
    // NULL pixels is reported before a bad format (header order)
    EXPECT_EQ(m3g_image2d_create_from_pixels(42, 2, 2, nullptr, 0, &img), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_image2d_create_from_pixels(42, 2, 2, src, 12, &img), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 0, 2, src, 12, &img), M3G_INVALID_VALUE);
    // 2 x 2 x 3 = 12 bytes needed
    EXPECT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, src, 11, &img), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, src, -12, &img), M3G_INVALID_VALUE);
    EXPECT_EQ(img, nullptr);
    EXPECT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, src, 12, &img), M3G_OK);
    m3g_object_unref(M3G_OBJECT(img));
    EXPECT_EQ(live_blocks(), 0);
}

TEST_F(Image2DTest, FromPaletteExpandsTheIndices) {
    // RGB palette of 3 entries: 0 = (1,2,3), 1 = (4,5,6), 2 = (7,8,9); indices 2 0 / 1 2.
    const uint8_t palette[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    const uint8_t indices[4] = {2, 0, 1, 2};
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 2, 2, palette, 9, indices, 4, img.out()),
              M3G_OK);
    EXPECT_EQ(m3g_image2d_is_mutable(img), 0);
    EXPECT_EQ(m3g_image2d_get_bytes_per_pixel(img), 3);
    EXPECT_EQ(pixels_of(img), (std::vector<uint8_t>{7, 8, 9, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
}

TEST_F(Image2DTest, FromPaletteAlphaFormatAnd256Entries) {
    // ALPHA palette of 256 entries (value = 255 - index) plus 3 ignored bytes past 256 entries
    std::vector<uint8_t> palette(259);
    for (int i = 0; i < 259; ++i) palette[(size_t)i] = (uint8_t)(255 - i);
    const uint8_t indices[3] = {0, 255, 128};
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create_from_palette(M3G_IMAGE2D_ALPHA, 3, 1, palette.data(), 259,
                                              indices, 3, img.out()),
              M3G_OK);
    EXPECT_EQ(pixels_of(img), (std::vector<uint8_t>{255, 0, 127}));
}

TEST_F(Image2DTest, FromPaletteLongPaletteNeedNotBeWholeEntries) {
    // RGBA: 256 entries are 1024 bytes; 1025 is not a multiple of 4 but >= 256 entries
    std::vector<uint8_t> palette(1025, 0);
    palette[4 * 3 + 0] = 10; // entry 3
    palette[4 * 3 + 3] = 40;
    const uint8_t indices[1] = {3};
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create_from_palette(M3G_RGBA, 1, 1, palette.data(), 1025, indices, 1,
                                              img.out()),
              M3G_OK);
    EXPECT_EQ(pixels_of(img), (std::vector<uint8_t>{10, 0, 0, 40}));
}

TEST_F(Image2DTest, FromPaletteErrors) {
    const uint8_t palette[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    const uint8_t indices[4] = {0, 1, 2, 3};
    m3g_image2d *img = (m3g_image2d *)0x1;
    EXPECT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 2, 2, palette, 12, indices, 4, nullptr),
              M3G_NULL_POINTER);
    EXPECT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 2, 2, nullptr, 12, indices, 4, &img),
              M3G_NULL_POINTER);
    EXPECT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 2, 2, palette, 12, nullptr, 4, &img),
              M3G_NULL_POINTER);
    EXPECT_EQ(img, nullptr);
    EXPECT_EQ(m3g_image2d_create_from_palette(7, 2, 2, palette, 12, indices, 4, &img),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 2, -2, palette, 12, indices, 4, &img),
              M3G_INVALID_VALUE);
    // 11 bytes: not a whole number of 3-byte entries (and < 256 entries)
    EXPECT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 2, 2, palette, 11, indices, 4, &img),
              M3G_INVALID_VALUE);
    // 4 indices needed
    EXPECT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 2, 2, palette, 12, indices, 3, &img),
              M3G_INVALID_VALUE);
    // index 3 with 3 entries (9 bytes)
    EXPECT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 2, 2, palette, 9, indices, 4, &img),
              M3G_INVALID_VALUE);
    // an empty palette has no valid index
    EXPECT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 1, 1, palette, 0, indices, 1, &img),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 1, 1, palette, -3, indices, 1, &img),
              M3G_INVALID_VALUE);
    EXPECT_EQ(img, nullptr);
    // 12 bytes = 4 entries: index 3 is fine
    EXPECT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 2, 2, palette, 12, indices, 4, &img),
              M3G_OK);
    m3g_object_unref(M3G_OBJECT(img));
    EXPECT_EQ(live_blocks(), 0);
}

TEST_F(Image2DTest, FromArgbConvertsToEachFormat) {
    // Pixels 0x80FF0000 (A 128, R 255) and 0xFF336699 (A 255, R 51, G 102, B 153).
    // L = (299 R + 587 G + 114 B + 500) / 1000:
    //   first:  (76245 + 500) / 1000 = 76
    //   second: (15249 + 59874 + 17442 + 500) / 1000 = 93065 / 1000 = 93
    const uint32_t argb[2] = {0x80FF0000u, 0xFF336699u};
    struct Case {
        int format;
        std::vector<uint8_t> expect;
    };
    const Case cases[] = {
        {M3G_IMAGE2D_ALPHA, {128, 255}},
        {M3G_LUMINANCE, {76, 93}},
        {M3G_LUMINANCE_ALPHA, {76, 128, 93, 255}},
        {M3G_RGB, {255, 0, 0, 51, 102, 153}},
        {M3G_RGBA, {255, 0, 0, 128, 51, 102, 153, 255}},
    };
    for (const Case &c : cases) {
        Ref<m3g_image2d> img;
        ASSERT_EQ(m3g_image2d_create_from_argb(c.format, 2, 1, argb, 2, img.out()), M3G_OK);
        EXPECT_EQ(m3g_image2d_is_mutable(img), 0);
        EXPECT_EQ(pixels_of(img), c.expect) << "format " << c.format;
    }
}

TEST_F(Image2DTest, FromArgbErrors) {
    const uint32_t argb[4] = {0, 0, 0, 0};
    m3g_image2d *img = (m3g_image2d *)0x1;
    EXPECT_EQ(m3g_image2d_create_from_argb(M3G_RGB, 2, 2, argb, 4, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_image2d_create_from_argb(M3G_RGB, 2, 2, nullptr, 4, &img), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_image2d_create_from_argb(0, 2, 2, argb, 4, &img), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_image2d_create_from_argb(M3G_RGB, 2, 0, argb, 4, &img), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_image2d_create_from_argb(M3G_RGB, 2, 2, argb, 3, &img), M3G_INVALID_VALUE);
    EXPECT_EQ(img, nullptr);
    EXPECT_EQ(live_blocks(), 0);
}

/* ---- object behaviour ------------------------------------------------------ */

TEST_F(Image2DTest, NothingIsAnimatable) {
    Ref<m3g_image2d> img = make_mutable(M3G_RGB, 1, 1);
    expect_animatable_exactly(img.obj(), {});
}

TEST_F(Image2DTest, ReferencesAndFind) {
    Ref<m3g_image2d> img = make_mutable(M3G_RGB, 1, 1);
    EXPECT_TRUE(references(img.obj()).empty());
    m3g_object_set_user_id(img.obj(), 8);
    EXPECT_EQ(find_object(img.obj(), 8), img.obj());
}

TEST_F(Image2DTest, DuplicateCopiesThePixels) {
    Ref<m3g_image2d> img = make_mutable(M3G_RGBA, 2, 1);
    const uint8_t px[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    ASSERT_EQ(m3g_image2d_set(img, 0, 0, 2, 1, px, 8), M3G_OK);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(img.obj(), d.out()), M3G_OK);
    m3g_image2d *c = m3g_as_image2d(d);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(m3g_image2d_get_format(c), M3G_RGBA);
    EXPECT_EQ(m3g_image2d_get_width(c), 2);
    EXPECT_EQ(m3g_image2d_get_height(c), 1);
    EXPECT_EQ(m3g_image2d_is_mutable(c), 1);
    EXPECT_NE(m3g_image2d_get_pixels(c), m3g_image2d_get_pixels(img)); // own buffer
    EXPECT_EQ(pixels_of(c), pixels_of(img));
    const uint8_t z[4] = {0, 0, 0, 0};
    ASSERT_EQ(m3g_image2d_set(c, 0, 0, 1, 1, z, 4), M3G_OK);
    EXPECT_EQ(pixels_of(img)[0], 1) << "the original keeps its pixels";
    EXPECT_EQ(pixels_of(c)[0], 0);
}

TEST_F(Image2DTest, DuplicateOfImmutableStaysImmutable) {
    const uint8_t px[1] = {42};
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_LUMINANCE, 1, 1, px, 1, img.out()), M3G_OK);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(img.obj(), d.out()), M3G_OK);
    EXPECT_EQ(m3g_image2d_is_mutable(m3g_as_image2d(d)), 0);
    EXPECT_EQ(pixels_of(m3g_as_image2d(d)), std::vector<uint8_t>{42});
}

TEST_F(Image2DTest, OutOfMemoryAtEveryAllocation) {
    // Each call either succeeds or reports M3G_NO_MEMORY with nothing left behind.
    const uint8_t px[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    const uint8_t pal[6] = {1, 2, 3, 4, 5, 6};
    const uint8_t idx[4] = {0, 1, 1, 0};
    const uint32_t argb[4] = {1, 2, 3, 4};
    bool completed = false;
    long n = 0;
    for (; n < 50 && !completed; ++n) {
        SCOPED_TRACE(::testing::Message() << "failing allocation #" << n);
        const long failed_before = failed_allocations();
        fail_allocation_after(n);
        m3g_image2d *a = nullptr, *b = nullptr, *c = nullptr, *e = nullptr;
        m3g_object *d = nullptr;
        auto ok = [](m3g_status st) {
            EXPECT_TRUE(st == M3G_OK || st == M3G_NO_MEMORY) << st;
            return st == M3G_OK;
        };
        bool good = ok(m3g_image2d_create(M3G_RGB, 2, 2, &a));
        if (good) good = ok(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, px, 12, &b));
        if (good) good = ok(m3g_image2d_create_from_palette(M3G_RGB, 2, 2, pal, 6, idx, 4, &c));
        if (good) good = ok(m3g_image2d_create_from_argb(M3G_RGBA, 2, 2, argb, 4, &e));
        if (good) good = ok(m3g_object_duplicate(M3G_OBJECT(b), &d));
        if (good) {
            EXPECT_EQ(pixels_of(m3g_as_image2d(d)), pixels_of(b));
        } else {
            EXPECT_EQ(d, nullptr);
        }
        m3g_object_unref(d);
        m3g_object_unref(M3G_OBJECT(e));
        m3g_object_unref(M3G_OBJECT(c));
        m3g_object_unref(M3G_OBJECT(b));
        m3g_object_unref(M3G_OBJECT(a));
        stop_failing_allocations();
        completed = failed_allocations() == failed_before;
        EXPECT_EQ(live_blocks(), 0);
    }
    EXPECT_TRUE(completed);
    EXPECT_GE(n, 10); // two blocks per image, five images
}

} // namespace
