/* check_gif.c - check_gif FILE.gif: decodes a GIF with giflib's own reader
 * (DGifSlurp), independent of the writer, and prints what the tools' tests
 * check: the screen size, the frame count, each frame's size and delay,
 * whether the NETSCAPE2.0 loop extension is there, and how many frames
 * differ in RGB from the first. Exit status 1 when the file does not decode. */
#include <gif_lib.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Frame i as RGB (its local colour map, or the global one). 0 on a bad frame. */
static int frame_rgb(const GifFileType *gif, int i, unsigned char *rgb)
{
    const SavedImage *im = &gif->SavedImages[i];
    const ColorMapObject *map = im->ImageDesc.ColorMap ? im->ImageDesc.ColorMap : gif->SColorMap;
    long n = (long)im->ImageDesc.Width * im->ImageDesc.Height, k;
    if (!map || im->ImageDesc.Width != gif->SWidth || im->ImageDesc.Height != gif->SHeight)
        return 0;
    for (k = 0; k < n; k++) {
        int c = im->RasterBits[k];
        if (c >= map->ColorCount)
            return 0;
        rgb[3 * k] = map->Colors[c].Red;
        rgb[3 * k + 1] = map->Colors[c].Green;
        rgb[3 * k + 2] = map->Colors[c].Blue;
    }
    return 1;
}

int main(int argc, char **argv)
{
    int err = 0, i, differ = 0, loop = 0;
    GifFileType *gif;
    unsigned char *first, *other;
    size_t n;
    if (argc != 2) {
        fprintf(stderr, "usage: check_gif FILE.gif\n");
        return 1;
    }
    gif = DGifOpenFileName(argv[1], &err);
    if (!gif || DGifSlurp(gif) == GIF_ERROR) {
        fprintf(stderr, "check_gif: %s: %s\n", argv[1],
                GifErrorString(gif ? gif->Error : err));
        if (gif)
            DGifCloseFile(gif, &err);
        return 1;
    }
    printf("screen %dx%d, %d frames\n", gif->SWidth, gif->SHeight, gif->ImageCount);
    /* giflib files an extension under the image after it */
    for (i = 0; gif->ImageCount > 0 && i < gif->SavedImages[0].ExtensionBlockCount; i++) {
        const ExtensionBlock *b = &gif->SavedImages[0].ExtensionBlocks[i];
        if (b->Function == APPLICATION_EXT_FUNC_CODE && b->ByteCount == 11 &&
            memcmp(b->Bytes, "NETSCAPE2.0", 11) == 0)
            loop = 1;
    }
    printf("loop extension: %s\n", loop ? "yes" : "no");
    n = (size_t)gif->SWidth * (size_t)gif->SHeight * 3;
    first = malloc(n);
    other = malloc(n);
    for (i = 0; first && other && i < gif->ImageCount; i++) {
        GraphicsControlBlock gcb;
        int delay = DGifSavedExtensionToGCB(gif, i, &gcb) == GIF_OK ? gcb.DelayTime : -1;
        if (!frame_rgb(gif, i, i ? other : first)) {
            printf("frame %d: not a full-screen frame\n", i);
            continue;
        }
        printf("frame %d: %dx%d, delay %d\n", i, gif->SavedImages[i].ImageDesc.Width,
               gif->SavedImages[i].ImageDesc.Height, delay);
        if (i && memcmp(first, other, n) != 0)
            differ++;
    }
    printf("frames differing from the first: %d\n", differ);
    free(first);
    free(other);
    DGifCloseFile(gif, &err);
    return 0;
}
