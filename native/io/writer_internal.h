/*
 * writer_internal.h - the writer's state and the calls between its files
 * (not installed): writer.c (buffers, failures, byte writer, the walk that
 * orders the objects, sections, entry points) and write_objects.c (one
 * writer per object type).
 */
#ifndef M3G_IO_WRITER_INTERNAL_H
#define M3G_IO_WRITER_INTERNAL_H

#include "io_internal.h"
#include <m3g/writer.h>

/* A growable byte buffer. */
typedef struct wbuf {
    uint8_t *p;
    size_t n, cap;
} wbuf;

/* ---- object table: pointer -> walk state and file index ------------------- */

enum { ST_NEW = 0, ST_OPEN = 1, ST_DONE = 2 };

typedef struct slot {
    m3g_object *obj; /* NULL: empty */
    int state;
    uint32_t index;  /* file ObjectIndex, set after the walk */
    int external;    /* written as an ExternalReference */
} slot;

typedef struct frame {
    m3g_object *obj;
    size_t dep_start, dep_count, next;
} frame;

typedef struct writer {
    const m3g_writer_options *opts;
    slot *table;
    size_t table_cap, table_count;
    m3g_object **order; /* scene objects in file order */
    size_t order_count, order_cap;
    m3g_object **externals;
    size_t external_count, external_cap;
    wbuf ext;  /* ExternalReference objects */
    wbuf objs; /* scene objects */
    /* walk stacks */
    frame *frames;
    size_t frame_count, frame_cap;
    m3g_object **deps;
    size_t dep_count, dep_cap;
    /* current object, for messages and for patching its Length */
    m3g_object *cur;
    const char *field;
    m3g_status st; /* first failure; later writes are skipped */
    char *err;
    size_t err_size;
} writer;

/* ---- failures (writer.c) ------------------------------------------------------ */

/* Records the first failure with a message about the current object
 * (w->cur, w->field); returns the first failure's status. */
m3g_status m3g_wr_fail(writer *w, m3g_status st, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* The same with the message of a status (a buffer that would pass 4 GiB is
 * M3G_INVALID_VALUE). */
m3g_status m3g_wr_fail_status(writer *w, m3g_status st);

/* ---- the byte writer (writer.c) ------------------------------------------------
 *
 * Each appends one field of the basic types (8.1) to the object data
 * (w->objs; m3g_wr_bytes to any buffer), byte by byte in little-endian
 * order, so the output is the same on every host. Nothing is written once
 * a write has failed.
 */

void m3g_wr_bytes(writer *w, wbuf *b, const void *src, size_t n);
void m3g_wr_u8(writer *w, unsigned v);
void m3g_wr_u16(writer *w, unsigned v);
void m3g_wr_u32(writer *w, uint32_t v);
void m3g_wr_i32(writer *w, int32_t v);
void m3g_wr_bool(writer *w, int v);
/* NaN and infinities cannot be stored (a failure naming `field`); -0 and
 * denormals, which the loader refuses, become +0 (the nearest value the
 * format has). */
void m3g_wr_f32(writer *w, const char *field, float f);
void m3g_wr_floats(writer *w, const char *field, const float *f, int n);
/* 0x??RRGGBB -> ColorRGB; 0xAARRGGBB -> ColorRGBA */
void m3g_wr_rgb(writer *w, uint32_t c);
void m3g_wr_rgba(writer *w, uint32_t c);
/* The ObjectIndex of obj (the walk put it before the current object), or
 * null. */
void m3g_wr_ref(writer *w, m3g_object *obj);

/* ---- across the writer's files ----------------------------------------------------- */

/* Appends obj to w->objs: ObjectType, Length, data (write_objects.c). */
m3g_status m3g_io_write_object(writer *w, m3g_object *obj);

#endif
