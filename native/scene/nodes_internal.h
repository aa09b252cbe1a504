/*
 * nodes_internal.h - structs of Camera, Light and Sprite3D.
 */
#ifndef M3G_NODES_INTERNAL_H
#define M3G_NODES_INTERNAL_H

#include "scene_internal.h"

struct m3g_camera {
    m3g_node node;
    int projection_type;  /* M3G_GENERIC, M3G_PARALLEL, M3G_PERSPECTIVE */
    float fovy;           /* degrees (perspective) or height (parallel) */
    float aspect;
    float near_distance;
    float far_distance;
    m3g_transform generic; /* the GENERIC matrix (identity until set) */
};

struct m3g_light {
    m3g_node node;
    int mode;
    uint32_t color; /* 0x00RRGGBB */
    float intensity;
    float attenuation[3]; /* constant, linear, quadratic */
    float spot_angle;
    float spot_exponent;
};

struct m3g_sprite3d {
    m3g_node node;
    int scaled;
    m3g_object *image;      /* counted, never NULL */
    m3g_object *appearance; /* counted, may be NULL */
    int32_t crop[4];        /* x, y, width, height (negative sizes mirror) */
};

extern const m3g_node_class m3g_class_camera;
extern const m3g_node_class m3g_class_light;
extern const m3g_node_class m3g_class_sprite3d;

/*
 * The projection matrix of a Camera into *out. Returns 0 when it cannot be
 * computed (a PERSPECTIVE or PARALLEL camera with near == far, or animated to
 * a zero field of view / height); *out is then the zero matrix.
 */
int m3g_camera_projection(const m3g_camera *c, m3g_transform *out);

#endif
