# find_gif.cmake - M3G_TOOLS_WITH_GIF: giflib is there for m3g-render's GIF
# output (then GIF::GIF is its imported target). Included by tools/ and by
# tests/tools/ (each directory needs the imported target in its own scope).
# tool_gif.c quantises with GifQuantizeBuffer, which some giflib releases
# (5.1) left out of the library: checked, not assumed.
find_package(GIF QUIET)
if(GIF_FOUND)
  include(CheckSymbolExists)
  set(CMAKE_REQUIRED_INCLUDES ${GIF_INCLUDE_DIRS})
  set(CMAKE_REQUIRED_LIBRARIES ${GIF_LIBRARIES})
  set(CMAKE_REQUIRED_QUIET ON)
  check_symbol_exists(GifQuantizeBuffer gif_lib.h M3G_GIF_HAS_QUANTIZE)
  unset(CMAKE_REQUIRED_INCLUDES)
  unset(CMAKE_REQUIRED_LIBRARIES)
  unset(CMAKE_REQUIRED_QUIET)
  if(NOT M3G_GIF_HAS_QUANTIZE)
    set(GIF_FOUND FALSE)
  endif()
endif()
set(M3G_TOOLS_WITH_GIF ${GIF_FOUND})
