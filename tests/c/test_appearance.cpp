/*
 * Appearance (include/m3g/appearance.h; spec semantics 2.1: no animatable
 * property of its own; section 4: animate() follows the CompositingMode, Fog,
 * Material and each Texture2D, not the PolygonMode; 7.5: 2 texture units;
 * 8.4 for the reference order).
 */
#include "appearance_test_util.h"

using namespace m3gtest;
using namespace m3gtest::appr;

namespace {

class AppearanceTest : public M3GTest {};

Ref<m3g_appearance> make_app() {
    Ref<m3g_appearance> a;
    EXPECT_EQ(m3g_appearance_create(a.out()), M3G_OK);
    EXPECT_NE(a.get(), nullptr);
    return a;
}

template <class T, m3g_status (*Create)(T **)>
Ref<T> make() {
    Ref<T> r;
    EXPECT_EQ(Create(r.out()), M3G_OK);
    return r;
}
Ref<m3g_compositing_mode> make_cm() { return make<m3g_compositing_mode, m3g_compositing_mode_create>(); }
Ref<m3g_polygon_mode> make_pm() { return make<m3g_polygon_mode, m3g_polygon_mode_create>(); }
Ref<m3g_material> make_material() { return make<m3g_material, m3g_material_create>(); }
Ref<m3g_fog> make_fog() { return make<m3g_fog, m3g_fog_create>(); }

Ref<m3g_texture2d> make_texture() {
    Ref<m3g_image2d> img;
    EXPECT_EQ(m3g_image2d_create(M3G_RGB, 2, 2, img.out()), M3G_OK);
    Ref<m3g_texture2d> t;
    EXPECT_EQ(m3g_texture2d_create(img, t.out()), M3G_OK);
    return t; // holds the only reference to its image
}

m3g_texture2d *texture_of(m3g_appearance *a, int unit) {
    m3g_texture2d *t = (m3g_texture2d *)0x1;
    EXPECT_EQ(m3g_appearance_get_texture(a, unit, &t), M3G_OK);
    return t;
}

TEST_F(AppearanceTest, Defaults) {
    Ref<m3g_appearance> a = make_app();
    EXPECT_EQ(M3G_NUM_TEXTURE_UNITS, 2);
    EXPECT_EQ(m3g_appearance_get_layer(a), 0);
    EXPECT_EQ(m3g_appearance_get_compositing_mode(a), nullptr);
    EXPECT_EQ(m3g_appearance_get_fog(a), nullptr);
    EXPECT_EQ(m3g_appearance_get_polygon_mode(a), nullptr);
    EXPECT_EQ(m3g_appearance_get_material(a), nullptr);
    for (int u = 0; u < M3G_NUM_TEXTURE_UNITS; ++u) EXPECT_EQ(texture_of(a, u), nullptr);
    EXPECT_EQ(m3g_object_get_class(a.obj()), M3G_CLASS_APPEARANCE);
    EXPECT_EQ(m3g_as_appearance(a.obj()), a.get());
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_as_appearance(g.obj()), nullptr);
    EXPECT_EQ(m3g_appearance_create(nullptr), M3G_NULL_POINTER);
}

TEST_F(AppearanceTest, Layer) {
    Ref<m3g_appearance> a = make_app();
    for (int l : {-63, -1, 0, 1, 63}) {
        EXPECT_EQ(m3g_appearance_set_layer(a, l), M3G_OK) << l;
        EXPECT_EQ(m3g_appearance_get_layer(a), l);
    }
    for (int bad : {-64, 64, 127, -128, INT32_MIN, INT32_MAX}) {
        // Spec: IndexOutOfBoundsException, so an index status, not a value one.
        EXPECT_EQ(m3g_appearance_set_layer(a, bad), M3G_INVALID_INDEX) << bad;
        EXPECT_EQ(m3g_appearance_get_layer(a), 63);
    }
}

TEST_F(AppearanceTest, ComponentsAreCountedReferences) {
    Ref<m3g_appearance> a = make_app();
    Ref<m3g_compositing_mode> cm = make_cm();
    Ref<m3g_fog> fog = make_fog();
    Ref<m3g_polygon_mode> pm = make_pm();
    Ref<m3g_material> mat = make_material();
    ASSERT_EQ(m3g_appearance_set_compositing_mode(a, cm), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_fog(a, fog), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_polygon_mode(a, pm), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(a, mat), M3G_OK);
    EXPECT_EQ(m3g_appearance_get_compositing_mode(a), cm.get());
    EXPECT_EQ(m3g_appearance_get_fog(a), fog.get());
    EXPECT_EQ(m3g_appearance_get_polygon_mode(a), pm.get());
    EXPECT_EQ(m3g_appearance_get_material(a), mat.get());
    for (m3g_object *o : {cm.obj(), fog.obj(), pm.obj(), mat.obj()})
        EXPECT_EQ(m3g_object_get_ref_count(o), 2);
    // setting the same object again keeps one reference
    ASSERT_EQ(m3g_appearance_set_material(a, mat), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(mat.obj()), 2);
    // replacing releases the old one; NULL clears
    Ref<m3g_material> mat2 = make_material();
    ASSERT_EQ(m3g_appearance_set_material(a, mat2), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(mat.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(mat2.obj()), 2);
    ASSERT_EQ(m3g_appearance_set_compositing_mode(a, nullptr), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_fog(a, nullptr), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_polygon_mode(a, nullptr), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(a, nullptr), M3G_OK);
    EXPECT_EQ(m3g_appearance_get_compositing_mode(a), nullptr);
    EXPECT_EQ(m3g_appearance_get_fog(a), nullptr);
    EXPECT_EQ(m3g_appearance_get_polygon_mode(a), nullptr);
    EXPECT_EQ(m3g_appearance_get_material(a), nullptr);
    for (m3g_object *o : {cm.obj(), fog.obj(), pm.obj(), mat2.obj()})
        EXPECT_EQ(m3g_object_get_ref_count(o), 1);
}

TEST_F(AppearanceTest, AppearanceKeepsItsComponentsAlive) {
    Ref<m3g_appearance> a = make_app();
    m3g_material *m = nullptr;
    ASSERT_EQ(m3g_material_create(&m), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(a, m), M3G_OK);
    m3g_object_unref(M3G_OBJECT(m));
    EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(m3g_appearance_get_material(a))), 1);
    a.reset(); // frees the material too (leak check)
    EXPECT_EQ(live_blocks(), 0);
}

TEST_F(AppearanceTest, ComponentsOfTheWrongClassAreRefused) {
    Ref<m3g_appearance> a = make_app();
    Ref<m3g_material> mat = make_material();
    Ref<m3g_fog> fog = make_fog();
    ASSERT_EQ(m3g_appearance_set_material(a, mat), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_fog(a, fog), M3G_OK);
    // (the handle types are opaque, so a binding could pass the wrong kind)
    EXPECT_EQ(m3g_appearance_set_compositing_mode(a, (m3g_compositing_mode *)mat.get()),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_appearance_set_fog(a, (m3g_fog *)mat.get()), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_appearance_set_polygon_mode(a, (m3g_polygon_mode *)fog.get()),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_appearance_set_material(a, (m3g_material *)fog.get()), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_appearance_set_texture(a, 0, (m3g_texture2d *)fog.get()), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_appearance_get_compositing_mode(a), nullptr);
    EXPECT_EQ(m3g_appearance_get_fog(a), fog.get());
    EXPECT_EQ(m3g_appearance_get_polygon_mode(a), nullptr);
    EXPECT_EQ(m3g_appearance_get_material(a), mat.get());
    EXPECT_EQ(texture_of(a, 0), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(mat.obj()), 2);
    EXPECT_EQ(m3g_object_get_ref_count(fog.obj()), 2);
}

TEST_F(AppearanceTest, TextureUnits) {
    Ref<m3g_appearance> a = make_app();
    Ref<m3g_texture2d> t0 = make_texture();
    Ref<m3g_texture2d> t1 = make_texture();
    ASSERT_EQ(m3g_appearance_set_texture(a, 0, t0), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_texture(a, 1, t1), M3G_OK);
    EXPECT_EQ(texture_of(a, 0), t0.get());
    EXPECT_EQ(texture_of(a, 1), t1.get());
    EXPECT_EQ(m3g_object_get_ref_count(t0.obj()), 2);
    // the same texture in both units: two references
    ASSERT_EQ(m3g_appearance_set_texture(a, 1, t0), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(t0.obj()), 3);
    EXPECT_EQ(m3g_object_get_ref_count(t1.obj()), 1);
    ASSERT_EQ(m3g_appearance_set_texture(a, 0, nullptr), M3G_OK);
    EXPECT_EQ(texture_of(a, 0), nullptr);
    EXPECT_EQ(texture_of(a, 1), t0.get());
    EXPECT_EQ(m3g_object_get_ref_count(t0.obj()), 2);
}

TEST_F(AppearanceTest, TextureUnitErrors) {
    Ref<m3g_appearance> a = make_app();
    Ref<m3g_texture2d> t = make_texture();
    for (int bad : {-1, 2, 3, INT32_MIN, INT32_MAX}) {
        EXPECT_EQ(m3g_appearance_set_texture(a, bad, t), M3G_INVALID_INDEX) << bad;
        EXPECT_EQ(m3g_appearance_set_texture(a, bad, nullptr), M3G_INVALID_INDEX) << bad;
        m3g_texture2d *got = (m3g_texture2d *)0x1;
        EXPECT_EQ(m3g_appearance_get_texture(a, bad, &got), M3G_INVALID_INDEX) << bad;
        EXPECT_EQ(got, (m3g_texture2d *)0x1) << "untouched";
    }
    EXPECT_EQ(m3g_object_get_ref_count(t.obj()), 1);
    // a bad unit is reported before a bad class
    Ref<m3g_fog> fog = make_fog();
    EXPECT_EQ(m3g_appearance_set_texture(a, 5, (m3g_texture2d *)fog.get()), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_appearance_get_texture(a, 0, nullptr), M3G_NULL_POINTER);
}

TEST_F(AppearanceTest, ComponentsCanBeShared) {
    Ref<m3g_appearance> a = make_app();
    Ref<m3g_appearance> b = make_app();
    Ref<m3g_material> mat = make_material();
    ASSERT_EQ(m3g_appearance_set_material(a, mat), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(b, mat), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(mat.obj()), 3);
    a.reset();
    EXPECT_EQ(m3g_object_get_ref_count(mat.obj()), 2);
}

TEST_F(AppearanceTest, NoAnimatablePropertyOfItsOwn) {
    Ref<m3g_appearance> a = make_app();
    expect_animatable_exactly(a.obj(), {});
    EXPECT_EQ(animate_ok(a.obj(), 0), INF);
}

/* ---- references and find ---------------------------------------------------- */

TEST_F(AppearanceTest, ReferencesInSpecOrderSkippingNulls) {
    Ref<m3g_appearance> a = make_app();
    EXPECT_TRUE(references(a.obj()).empty());
    Ref<m3g_compositing_mode> cm = make_cm();
    Ref<m3g_fog> fog = make_fog();
    Ref<m3g_polygon_mode> pm = make_pm();
    Ref<m3g_material> mat = make_material();
    Ref<m3g_texture2d> t0 = make_texture();
    Ref<m3g_texture2d> t1 = make_texture();
    // set in a different order than the reference order
    ASSERT_EQ(m3g_appearance_set_texture(a, 1, t1), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(a, mat), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_polygon_mode(a, pm), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_fog(a, fog), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_compositing_mode(a, cm), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_texture(a, 0, t0), M3G_OK);
    EXPECT_EQ(references(a.obj()), (std::vector<m3g_object *>{cm.obj(), fog.obj(), pm.obj(),
                                                              mat.obj(), t0.obj(), t1.obj()}));
    // holes are skipped
    ASSERT_EQ(m3g_appearance_set_fog(a, nullptr), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_texture(a, 0, nullptr), M3G_OK);
    EXPECT_EQ(references(a.obj()),
              (std::vector<m3g_object *>{cm.obj(), pm.obj(), mat.obj(), t1.obj()}));
    // a short array is refused
    m3g_object *two[2];
    int n = 0;
    EXPECT_EQ(m3g_object_get_references(a.obj(), two, 2, &n), M3G_INVALID_VALUE);
    EXPECT_EQ(n, 4);
}

TEST_F(AppearanceTest, FindSearchesComponentsDepthFirst) {
    Ref<m3g_appearance> a = make_app();
    Ref<m3g_material> mat = make_material();
    Ref<m3g_texture2d> t = make_texture();
    ASSERT_EQ(m3g_appearance_set_material(a, mat), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_texture(a, 1, t), M3G_OK);
    m3g_image2d *img = m3g_texture2d_get_image(t);
    m3g_object_set_user_id(M3G_OBJECT(img), 40);
    m3g_object_set_user_id(mat.obj(), 20);
    m3g_object_set_user_id(a.obj(), 10);
    EXPECT_EQ(find_object(a.obj(), 10), a.obj());
    EXPECT_EQ(find_object(a.obj(), 20), mat.obj());
    EXPECT_EQ(find_object(a.obj(), 40), M3G_OBJECT(img)); // through the texture
    EXPECT_EQ(find_object(a.obj(), 50), nullptr);
    // two objects with one ID: the material comes before the texture's image
    m3g_object_set_user_id(M3G_OBJECT(img), 20);
    EXPECT_EQ(find_object(a.obj(), 20), mat.obj());
}

/* ---- duplicate -------------------------------------------------------------- */

TEST_F(AppearanceTest, DuplicateSharesEveryComponent) {
    Ref<m3g_appearance> a = make_app();
    Ref<m3g_compositing_mode> cm = make_cm();
    Ref<m3g_fog> fog = make_fog();
    Ref<m3g_polygon_mode> pm = make_pm();
    Ref<m3g_material> mat = make_material();
    Ref<m3g_texture2d> t1 = make_texture();
    ASSERT_EQ(m3g_appearance_set_layer(a, -7), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_compositing_mode(a, cm), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_fog(a, fog), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_polygon_mode(a, pm), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(a, mat), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_texture(a, 1, t1), M3G_OK);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(a.obj(), d.out()), M3G_OK);
    m3g_appearance *c = m3g_as_appearance(d);
    ASSERT_NE(c, nullptr);
    EXPECT_NE(c, a.get());
    EXPECT_EQ(m3g_appearance_get_layer(c), -7);
    EXPECT_EQ(m3g_appearance_get_compositing_mode(c), cm.get());
    EXPECT_EQ(m3g_appearance_get_fog(c), fog.get());
    EXPECT_EQ(m3g_appearance_get_polygon_mode(c), pm.get());
    EXPECT_EQ(m3g_appearance_get_material(c), mat.get());
    EXPECT_EQ(texture_of(c, 0), nullptr);
    EXPECT_EQ(texture_of(c, 1), t1.get());
    for (m3g_object *o : {cm.obj(), fog.obj(), pm.obj(), mat.obj(), t1.obj()})
        EXPECT_EQ(m3g_object_get_ref_count(o), 3); // ours, a's, the copy's
    // independent afterwards
    ASSERT_EQ(m3g_appearance_set_material(c, nullptr), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_layer(c, 5), M3G_OK);
    EXPECT_EQ(m3g_appearance_get_material(a), mat.get());
    EXPECT_EQ(m3g_appearance_get_layer(a), -7);
    d.reset();
    for (m3g_object *o : {cm.obj(), fog.obj(), pm.obj(), mat.obj(), t1.obj()})
        EXPECT_EQ(m3g_object_get_ref_count(o), 2);
}

/* ---- animate() traversal ------------------------------------------------------ */

TEST_F(AppearanceTest, AnimateFollowsFogMaterialAndTextures) {
    Ref<m3g_appearance> a = make_app();
    Ref<m3g_compositing_mode> cm = make_cm();
    Ref<m3g_polygon_mode> pm = make_pm();
    Ref<m3g_fog> fog = make_fog();
    Ref<m3g_material> mat = make_material();
    Ref<m3g_texture2d> t0 = make_texture();
    Ref<m3g_texture2d> t1 = make_texture();
    ASSERT_EQ(m3g_appearance_set_compositing_mode(a, cm), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_polygon_mode(a, pm), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_fog(a, fog), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(a, mat), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_texture(a, 0, t0), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_texture(a, 1, t1), M3G_OK);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> density = constant_seq({0.25f});
    Ref<m3g_keyframe_sequence> shin = constant_seq({32.0f});
    Ref<m3g_keyframe_sequence> blend = constant_seq({1.0f, 0.0f, 0.0f});
    Ref<m3g_keyframe_sequence> move = make_seq(2, 3, M3G_LINEAR);
    key(move, 0, 0, {0, 0, 0});
    key(move, 1, 10, {10, 0, 0});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(move, 10), M3G_OK);
    Ref<m3g_animation_track> tf = attach(fog.obj(), density, M3G_DENSITY, c);
    Ref<m3g_animation_track> tm = attach(mat.obj(), shin, M3G_SHININESS, c);
    Ref<m3g_animation_track> t0c = attach(t0.obj(), blend, M3G_COLOR, c);
    Ref<m3g_animation_track> t1t = attach(t1.obj(), move, M3G_TRANSLATION, c);

    // t = 4: the texture-1 translation is still moving (validity 1): x = 4
    EXPECT_EQ(animate_ok(a.obj(), 4), 1);
    EXPECT_EQ(m3g_fog_get_density(fog), 0.25f);
    EXPECT_EQ(m3g_material_get_shininess(mat), 32.0f);
    EXPECT_EQ(m3g_texture2d_get_blend_color(t0), 0x00FF0000u);
    EXPECT_VEC_NEAR(translation(t1.obj()), kEps, 4, 0, 0);

    // past the last key everything is constant
    EXPECT_EQ(animate_ok(a.obj(), 10), INF);
    EXPECT_VEC_NEAR(translation(t1.obj()), kEps, 10, 0, 0);
}

TEST_F(AppearanceTest, AnimateFollowsChangedComponents) {
    // Replacing or removing a component changes what animate() reaches.
    Ref<m3g_appearance> a = make_app();
    Ref<m3g_fog> f1 = make_fog();
    Ref<m3g_fog> f2 = make_fog();
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> s = constant_seq({5.0f});
    Ref<m3g_animation_track> t1 = attach(f1.obj(), s, M3G_DENSITY, c);
    Ref<m3g_animation_track> t2 = attach(f2.obj(), s, M3G_DENSITY, c);
    ASSERT_EQ(m3g_appearance_set_fog(a, f1), M3G_OK);
    animate_ok(a.obj(), 0);
    EXPECT_EQ(m3g_fog_get_density(f1), 5.0f);
    EXPECT_EQ(m3g_fog_get_density(f2), 1.0f);
    ASSERT_EQ(m3g_appearance_set_fog(a, f2), M3G_OK);
    animate_ok(a.obj(), 0);
    EXPECT_EQ(m3g_fog_get_density(f2), 5.0f);
    // a texture set after an animate() is reached by the next one
    Ref<m3g_texture2d> tex = make_texture();
    Ref<m3g_keyframe_sequence> col = constant_seq({0.0f, 0.0f, 1.0f});
    Ref<m3g_animation_track> tc = attach(tex.obj(), col, M3G_COLOR, c);
    ASSERT_EQ(m3g_appearance_set_texture(a, 1, tex), M3G_OK);
    animate_ok(a.obj(), 0);
    EXPECT_EQ(m3g_texture2d_get_blend_color(tex), 0x000000FFu);
    // removed components are no longer animated
    ASSERT_EQ(m3g_appearance_set_texture(a, 1, nullptr), M3G_OK);
    m3g_texture2d_set_blend_color(tex, 0);
    animate_ok(a.obj(), 0);
    EXPECT_EQ(m3g_texture2d_get_blend_color(tex), 0u);
}

TEST_F(AppearanceTest, AnimateErrorInAComponentIsReported) {
    // An invalid sequence (last key time 5 > duration 0) reached through the
    // material makes animate() fail with INVALID_OPERATION (spec 1.2).
    Ref<m3g_appearance> a = make_app();
    Ref<m3g_material> mat = make_material();
    ASSERT_EQ(m3g_appearance_set_material(a, mat), M3G_OK);
    Ref<m3g_keyframe_sequence> s = make_seq(1, 1, M3G_LINEAR);
    key(s, 0, 5, {1.0f});
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t = attach(mat.obj(), s, M3G_SHININESS, c);
    EXPECT_EQ(m3g_object_animate(a.obj(), 0, nullptr), M3G_INVALID_OPERATION);
}

/* ---- out of memory ----------------------------------------------------------- */

TEST_F(AppearanceTest, OutOfMemoryAtEveryAllocation) {
    // Build an appearance with a material and a texture, duplicate it and
    // animate the copy, failing each allocation in turn.
    bool completed = false;
    long n = 0;
    for (; n < 200 && !completed; ++n) {
        SCOPED_TRACE(::testing::Message() << "failing allocation #" << n);
        const long failed_before = failed_allocations();
        fail_allocation_after(n);
        m3g_appearance *a = nullptr;
        m3g_material *m = nullptr;
        m3g_image2d *img = nullptr;
        m3g_texture2d *t = nullptr;
        m3g_keyframe_sequence *ks = nullptr;
        m3g_animation_controller *ac = nullptr;
        m3g_animation_track *tr = nullptr;
        m3g_object *d = nullptr;
        auto ok = [](m3g_status st) {
            EXPECT_TRUE(st == M3G_OK || st == M3G_NO_MEMORY) << st;
            return st == M3G_OK;
        };
        bool good = ok(m3g_appearance_create(&a));
        if (good) good = ok(m3g_material_create(&m));
        if (good) good = ok(m3g_image2d_create(M3G_RGB, 4, 4, &img));
        if (good) good = ok(m3g_texture2d_create(img, &t));
        if (good) good = ok(m3g_keyframe_sequence_create(1, 1, M3G_STEP, &ks));
        if (good) {
            const float v = 64.0f;
            EXPECT_EQ(m3g_keyframe_sequence_set_keyframe(ks, 0, 0, &v, 1), M3G_OK);
            good = ok(m3g_animation_controller_create(&ac));
        }
        if (good) good = ok(m3g_animation_track_create(ks, M3G_SHININESS, &tr));
        if (good) {
            m3g_animation_track_set_controller(tr, ac);
            good = ok(m3g_object_add_animation_track(M3G_OBJECT(m), tr));
        }
        if (good) {
            EXPECT_EQ(m3g_appearance_set_material(a, m), M3G_OK);
            EXPECT_EQ(m3g_appearance_set_texture(a, 0, t), M3G_OK);
            good = ok(m3g_object_duplicate(M3G_OBJECT(a), &d));
        }
        if (good) {
            good = ok(m3g_object_animate(d, 0, nullptr));
            if (good) {
                EXPECT_EQ(m3g_material_get_shininess(m), 64.0f); // the shared material
            }
        }
        for (m3g_object *o : {d, M3G_OBJECT(tr), M3G_OBJECT(ac), M3G_OBJECT(ks), M3G_OBJECT(t),
                              M3G_OBJECT(img), M3G_OBJECT(m), M3G_OBJECT(a)})
            m3g_object_unref(o);
        stop_failing_allocations();
        completed = failed_allocations() == failed_before;
        EXPECT_EQ(live_blocks(), 0);
    }
    EXPECT_TRUE(completed);
    EXPECT_GT(n, 8);
}

} // namespace
