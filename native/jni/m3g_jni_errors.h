/*
 * m3g_jni_errors.h - the one place that turns an m3g_status into a Java
 * exception.
 *
 * Mapping (spec section 0): INVALID_VALUE -> IllegalArgumentException,
 * INVALID_INDEX -> IndexOutOfBoundsException, INVALID_OPERATION ->
 * IllegalStateException, NULL_POINTER -> NullPointerException, ARITHMETIC ->
 * ArithmeticException, IO -> java.io.IOException, NO_MEMORY -> OutOfMemoryError.
 * Message: "Class.method: <m3g_status_string> (detail)", or, for a call that
 * gave its reason (the _ex calls, m3g_reasons.h), "Class.method: <reason
 * message>": the glue never works out why the core said no.
 */
#ifndef M3G_JNI_ERRORS_H
#define M3G_JNI_ERRORS_H

#include <jni.h>
#include <m3g/m3g.h>

/* Java exception class (JNI name) for a status; NULL for M3G_OK. */
const char *m3gjni_exception_class(m3g_status status);

/*
 * Throws the exception for `status` (no-op for M3G_OK) with the message
 * "<where>: <status string>" and, when detail_fmt is not NULL, " (<detail>)".
 * Returns 1 when status is M3G_OK, else 0, so calls read
 *     if (!m3gjni_check(env, s, "Group.addChild", NULL)) return;
 */
int m3gjni_check(JNIEnv *env, m3g_status status, const char *where, const char *detail_fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/*
 * For an _ex call: throws the exception of `status` (no-op for M3G_OK) with
 * the message "<where>: <m3g_reason_string(why)>". Returns 1 when status is
 * M3G_OK, else 0:
 *     m3g_reason why;
 *     m3g_status s = m3g_texture2d_create_ex(img, &t, &why);
 *     if (!m3gjni_check_why(env, s, why, "Texture2D.<init>")) return 0;
 * (the call first: as an argument beside `why`, it might run after `why` is read).
 */
int m3gjni_check_why(JNIEnv *env, m3g_status status, m3g_reason why, const char *where);

/* Shorthand: NULL_POINTER with a detail, for arguments the C API cannot report itself. */
void m3gjni_throw_npe(JNIEnv *env, const char *where, const char *what);
/* Out of memory in the glue itself. */
void m3gjni_throw_oom(JNIEnv *env, const char *where);
/* A broken glue invariant (a peer of the wrong class): IllegalStateException. */
void m3gjni_throw_internal(JNIEnv *env, const char *where, const char *what);

#endif
