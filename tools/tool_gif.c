/* tool_gif.c - see tool_gif.h. */
#define _POSIX_C_SOURCE 200809L /* open */
#include "tool_gif.h"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct tool_gif {
    GifFileType *file;
    int width, height, delay_cs;
    GifByteType *planes; /* red, green, blue planes, then the indices */
};

static int gif_error(int code, const char *what, char *err, size_t err_size)
{
    const char *s = GifErrorString(code);
    snprintf(err, err_size, "%s: %s", what, s ? s : "GIF error");
    return 0;
}

tool_gif *tool_gif_open(const char *path, int width, int height, int delay_cs, char *err,
                        size_t err_size)
{
    /* the application extension that makes viewers loop: forever (0) */
    static const GifByteType netscape[] = "NETSCAPE2.0";
    static const GifByteType loop[] = {1, 0, 0};
    tool_gif *g;
    int code = 0, fd;
    size_t n = (size_t)width * (size_t)height;
    if (width < 1 || height < 1 || width > 65535 || height > 65535) {
        snprintf(err, err_size, "a GIF is 1..65535 pixels wide and high");
        return NULL;
    }
    g = calloc(1, sizeof *g);
    if (g)
        g->planes = malloc(4 * n);
    if (!g || !g->planes) {
        free(g);
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    g->width = width;
    g->height = height;
    g->delay_cs = delay_cs;
    /* opened here, not by EGifOpenFileName, which makes the file 0600: the
     * umask decides, as for the PNGs */
    fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    g->file = fd >= 0 ? EGifOpenFileHandle(fd, &code) : NULL;
    if (!g->file) {
        if (fd < 0)
            snprintf(err, err_size, "cannot create the file: %s", strerror(errno));
        else
            gif_error(code, "cannot create the file", err, err_size);
        if (fd >= 0)
            close(fd);
        free(g->planes);
        free(g);
        return NULL;
    }
    EGifSetGifVersion(g->file, 1); /* GIF89a: the delays and the loop need it */
    if (EGifPutScreenDesc(g->file, width, height, 8, 0, NULL) == GIF_ERROR ||
        EGifPutExtensionLeader(g->file, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(g->file, 11, netscape) == GIF_ERROR ||
        EGifPutExtensionBlock(g->file, 3, loop) == GIF_ERROR ||
        EGifPutExtensionTrailer(g->file) == GIF_ERROR) {
        gif_error(g->file->Error, "cannot write the GIF header", err, err_size);
        tool_gif_close(g, NULL, 0);
        return NULL;
    }
    return g;
}

int tool_gif_add_frame(tool_gif *g, const uint32_t *argb, char *err, size_t err_size)
{
    size_t n = (size_t)g->width * (size_t)g->height, i;
    GifByteType *r = g->planes, *gr = r + n, *b = gr + n, *index = b + n;
    GifColorType colors[256];
    GraphicsControlBlock gcb;
    GifByteType ext[4];
    ColorMapObject *map;
    int size = 256, y, ok;
    for (i = 0; i < n; i++) {
        r[i] = (GifByteType)(argb[i] >> 16);
        gr[i] = (GifByteType)(argb[i] >> 8);
        b[i] = (GifByteType)argb[i];
    }
    memset(colors, 0, sizeof colors);
    if (GifQuantizeBuffer((unsigned)g->width, (unsigned)g->height, &size, r, gr, b, index,
                          colors) == GIF_ERROR) {
        snprintf(err, err_size, "cannot quantise the frame to 256 colours");
        return 0;
    }
    /* a GIF colour map has a power-of-two size: the unused entries stay black */
    map = GifMakeMapObject(256, colors);
    if (!map) {
        snprintf(err, err_size, "out of memory");
        return 0;
    }
    memset(&gcb, 0, sizeof gcb);
    gcb.DisposalMode = DISPOSE_DO_NOT; /* every frame covers the whole screen */
    gcb.DelayTime = g->delay_cs;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    ok = EGifPutExtension(g->file, GRAPHICS_EXT_FUNC_CODE, (int)EGifGCBToExtension(&gcb, ext),
                          ext) != GIF_ERROR &&
         EGifPutImageDesc(g->file, 0, 0, g->width, g->height, 0, map) != GIF_ERROR;
    for (y = 0; ok && y < g->height; y++)
        ok = EGifPutLine(g->file, index + (size_t)y * (size_t)g->width, g->width) != GIF_ERROR;
    GifFreeMapObject(map);
    if (!ok)
        return gif_error(g->file->Error, "cannot write the frame", err, err_size);
    return 1;
}

int tool_gif_close(tool_gif *g, char *err, size_t err_size)
{
    int code = 0, ok = 1;
    if (!g)
        return 1;
    if (EGifCloseFile(g->file, &code) == GIF_ERROR) {
        ok = 0;
        if (err)
            gif_error(code, "cannot finish the file", err, err_size);
    }
    free(g->planes);
    free(g);
    return ok;
}
