/* m3g_jni_errors.c - m3g_status -> Java exception (see m3g_jni_errors.h). */
#include "m3g_jni_errors.h"

#include <stdarg.h>
#include <stdio.h>

const char *m3gjni_exception_class(m3g_status status)
{
    switch (status) {
    case M3G_OK:
        return NULL;
    case M3G_INVALID_VALUE:
        return "java/lang/IllegalArgumentException";
    case M3G_INVALID_INDEX:
        return "java/lang/IndexOutOfBoundsException";
    case M3G_INVALID_OPERATION:
        return "java/lang/IllegalStateException";
    case M3G_NULL_POINTER:
        return "java/lang/NullPointerException";
    case M3G_ARITHMETIC:
        return "java/lang/ArithmeticException";
    case M3G_IO:
        return "java/io/IOException";
    case M3G_NO_MEMORY:
        return "java/lang/OutOfMemoryError";
    }
    /* A status this glue does not know: a core newer than the glue. Still an
     * exception, never silence. */
    return "java/lang/IllegalStateException";
}

static void throw_message(JNIEnv *env, const char *cls_name, const char *msg)
{
    /* Never replace an exception already on its way (it is the first cause). */
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    jclass cls = (*env)->FindClass(env, cls_name);
    if (cls == NULL) {
        return; /* FindClass left NoClassDefFoundError/OutOfMemoryError pending */
    }
    (*env)->ThrowNew(env, cls, msg);
    (*env)->DeleteLocalRef(env, cls);
}

int m3gjni_check(JNIEnv *env, m3g_status status, const char *where, const char *detail_fmt, ...)
{
    if (status == M3G_OK) {
        return 1;
    }
    char msg[512];
    const char *what = m3g_status_string(status);
    int n;
    if (m3gjni_exception_class(status) != NULL && what != NULL &&
        status >= M3G_INVALID_VALUE && status <= M3G_NO_MEMORY) {
        n = snprintf(msg, sizeof msg, "%s: %s", where, what);
    } else {
        n = snprintf(msg, sizeof msg, "%s: unexpected status %d", where, (int)status);
    }
    if (detail_fmt != NULL && n >= 0 && (size_t)n < sizeof msg - 4) {
        va_list ap;
        va_start(ap, detail_fmt);
        msg[n++] = ' ';
        msg[n++] = '(';
        int d = vsnprintf(msg + n, sizeof msg - (size_t)n - 1, detail_fmt, ap);
        va_end(ap);
        if (d >= 0) {
            size_t len = (size_t)n + (size_t)d;
            if (len > sizeof msg - 2) {
                len = sizeof msg - 2; /* truncated detail */
            }
            msg[len] = ')';
            msg[len + 1] = '\0';
        } else {
            msg[n - 2] = '\0';
        }
    }
    throw_message(env, m3gjni_exception_class(status), msg);
    return 0;
}

int m3gjni_check_why(JNIEnv *env, m3g_status status, m3g_reason why, const char *where)
{
    if (status == M3G_OK) {
        return 1;
    }
    if (m3g_reason_status(why) != status) {
        /* Not from the table (a call that reports no reason): the status says it all. */
        return m3gjni_check(env, status, where, NULL);
    }
    char msg[512];
    snprintf(msg, sizeof msg, "%s: %s", where, m3g_reason_string(why));
    throw_message(env, m3gjni_exception_class(status), msg);
    return 0;
}

void m3gjni_throw_npe(JNIEnv *env, const char *where, const char *what)
{
    m3gjni_check(env, M3G_NULL_POINTER, where, "%s", what);
}

void m3gjni_throw_oom(JNIEnv *env, const char *where)
{
    m3gjni_check(env, M3G_NO_MEMORY, where, "native allocation failed in the JNI glue");
}

void m3gjni_throw_internal(JNIEnv *env, const char *where, const char *what)
{
    char msg[256];
    snprintf(msg, sizeof msg, "%s: internal error in the JNI glue (%s)", where, what);
    throw_message(env, "java/lang/IllegalStateException", msg);
}
