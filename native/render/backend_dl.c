/* backend_dl.c - opens the rendering backends' libraries at run time, so
 * that libm3g itself needs neither libOSMesa nor libEGL to load. */
#include "m3g_internal.h"
#include "backend.h"
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void m3g_backend_reason(char *reason, size_t reason_size, const char *fmt, ...)
{
    va_list ap;
    if (!reason || reason_size == 0)
        return;
    va_start(ap, fmt);
    vsnprintf(reason, reason_size, fmt, ap);
    va_end(ap);
}

m3g_status m3g_dl_open(const char *env_var, const char *const *sonames, void **handle,
                       char *reason, size_t reason_size)
{
    const char *chosen = getenv(env_var);
    const char *error = "no library name";
    int i;
    /* RTLD_NODELETE: Mesa (and the LLVM inside it) cannot be unloaded and
     * loaded again in one process; RTLD_LOCAL: OSMesa's gl* and libGLES's
     * never meet. */
    const int flags = RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE;
    *handle = NULL;
    if (chosen && *chosen) {
        *handle = dlopen(chosen, flags);
        if (*handle)
            return M3G_OK;
        error = dlerror();
        m3g_backend_reason(reason, reason_size, "%s (from %s)", error ? error : chosen, env_var);
        return M3G_INVALID_OPERATION;
    }
    for (i = 0; sonames[i]; i++) {
        *handle = dlopen(sonames[i], flags);
        if (*handle)
            return M3G_OK;
        if (i == 0) {
            /* the first name's message is the telling one */
            error = dlerror();
            m3g_backend_reason(reason, reason_size, "%s", error ? error : sonames[0]);
        }
    }
    return M3G_INVALID_OPERATION;
}

m3g_gl_proc m3g_dl_sym(void *handle, const char *name, char *reason, size_t reason_size)
{
    /* POSIX makes dlsym's void * convertible to a function pointer */
    m3g_gl_proc f = (m3g_gl_proc)dlsym(handle, name);
    if (!f)
        m3g_backend_reason(reason, reason_size, "the library has no %s", name);
    return f;
}

void m3g_dl_close(void *handle)
{
    if (handle)
        dlclose(handle);
}
