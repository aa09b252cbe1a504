# Checks of a jar's native libraries, shared by jar_natives.cmake (the jar
# as built) and jar_gather.cmake (cross-built libraries gathered into one).

# The jar folder of the host's architecture, as
# org.openm3g.desktop.NativeFolder names it; "" for a host it has none for.
function(m3g_host_folder out_var)
  execute_process(COMMAND uname -m OUTPUT_VARIABLE machine OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(folder "")
  if(machine STREQUAL "x86_64")
    set(folder linux-x86_64)
  elseif(machine STREQUAL "aarch64")
    set(folder linux-aarch64)
  endif()
  set(${out_var} "${folder}" PARENT_SCOPE)
endfunction()

# Unpacks `jar` into the emptied folder `dir`.
function(m3g_unpack_jar jar dir)
  file(REMOVE_RECURSE "${dir}")
  file(MAKE_DIRECTORY "${dir}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xf "${jar}" WORKING_DIRECTORY "${dir}"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cannot unpack ${jar}")
  endif()
endfunction()

# Fails unless the unpacked jar in `dir` holds native/<folder>/<name> equal,
# byte for byte, to `src`. `context` is added to the failure's message.
function(m3g_expect_native dir folder name src context)
  set(entry native/${folder}/${name})
  if(NOT EXISTS "${dir}/${entry}")
    file(GLOB_RECURSE have RELATIVE "${dir}" "${dir}/native/*")
    message(FATAL_ERROR "the jar has no ${entry}; its native/ entries: ${have}\n${context}")
  endif()
  file(SHA256 "${dir}/${entry}" a)
  file(SHA256 "${src}" b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "the jar's ${entry} is not ${src}\n${context}")
  endif()
endfunction()
