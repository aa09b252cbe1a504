# glTF 2.0 import (include/m3g/gltf.h): C++17 over tinygltf (Debian's
# libtinygltf, which parses JSON/GLB and decodes nothing we do not ask for)
# and GLM. Its objects go into libm3g; M3G_GLTF_LIBS (parent scope) is what
# they need at link time. Without M3G_WITH_GLTF a C stub answers every call.
if(M3G_WITH_GLTF)
  find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
  find_library(TINYGLTF_LIBRARY tinygltf REQUIRED)
  find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
  # stb_image decodes PNG/JPEG texture images (what tinygltf itself uses);
  # we call it so that an image's declared size is checked before decoding.
  find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
  find_library(STB_LIBRARY stb REQUIRED)
  file(GLOB M3G_GLTF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(m3g_gltf OBJECT ${M3G_GLTF_SOURCES})
  set_target_properties(m3g_gltf PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                                            CXX_EXTENSIONS OFF CXX_VISIBILITY_PRESET hidden)
  target_include_directories(m3g_gltf PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/native
                             ${GLM_INCLUDE_DIR} ${STB_INCLUDE_DIR})
  target_include_directories(m3g_gltf SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
  target_compile_definitions(m3g_gltf PRIVATE M3G_SHARED_BUILD GLM_FORCE_XYZW_ONLY)
  set(M3G_GLTF_LIBS ${TINYGLTF_LIBRARY} ${STB_LIBRARY} PARENT_SCOPE)
else()
  add_library(m3g_gltf OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/gltf_absent.c)
  target_include_directories(m3g_gltf PRIVATE ${CMAKE_SOURCE_DIR}/include)
  target_compile_definitions(m3g_gltf PRIVATE M3G_SHARED_BUILD)
  set(M3G_GLTF_LIBS "" PARENT_SCOPE)
endif()
if(M3G_FUZZ)
  target_compile_options(m3g_gltf PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_definitions(m3g_gltf PRIVATE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endif()
