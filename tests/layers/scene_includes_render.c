/* Built only by the layer_includes_up test, which expects this to fail to
 * compile: with the scene layer's include path, the renderer's internal
 * header must not be found. */
#include "scene_internal.h"
#include "render_internal.h"
