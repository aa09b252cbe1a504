/* tool_gif.h - an animated GIF written frame by frame with giflib: each
 * frame quantised to its own 256-colour map (GifQuantizeBuffer, median
 * cut), shown for a fixed delay, the whole looping forever (the NETSCAPE2.0
 * extension). Built when giflib was found (M3G_TOOLS_WITH_GIF). Tools only. */
#ifndef M3G_TOOL_GIF_H
#define M3G_TOOL_GIF_H

#include <stddef.h>
#include <stdint.h>

typedef struct tool_gif tool_gif;

/* Creates path for frames of width x height (1..65535), each shown for
 * delay_cs hundredths of a second. NULL on failure, the reason in err. */
tool_gif *tool_gif_open(const char *path, int width, int height, int delay_cs, char *err,
                        size_t err_size);

/* Appends one frame of width * height 0xAARRGGBB pixels, top row first
 * (alpha ignored). 1 done; 0 failed, the reason in err. */
int tool_gif_add_frame(tool_gif *gif, const uint32_t *argb, char *err, size_t err_size);

/* Finishes and closes the file, freeing gif (NULL: nothing). 1 done; 0
 * failed, the reason in err. */
int tool_gif_close(tool_gif *gif, char *err, size_t err_size);

#endif
