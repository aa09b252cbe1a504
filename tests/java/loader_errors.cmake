# The loader's UnsatisfiedLinkError names the jar folder it looked for and
# why there is none: the classes jar (no library packed, none beside it) on
# this JVM, as a 32-bit ARM JVM whose float ABI nothing states (os.arch
# "arm" on x86-64: /proc/self/exe is no ARM file and sun.arch.abi is unset),
# and on an architecture with no folder.
# -DJAVA= -DCLASSES_JAR= -DPROBE=
cmake_minimum_required(VERSION 3.16)
function(probe out_var)
  execute_process(COMMAND ${JAVA} ${ARGN} -cp ${CLASSES_JAR} ${PROBE}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "probe failed (${rc}):\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()
function(expect text)
  foreach(w IN LISTS ARGN)
    string(FIND "${text}" "${w}" at)
    if(at LESS 0)
      message(FATAL_ERROR "the message does not say \"${w}\":\n${text}")
    endif()
  endforeach()
endfunction()

execute_process(COMMAND uname -m OUTPUT_VARIABLE machine OUTPUT_STRIP_TRAILING_WHITESPACE)
if(machine STREQUAL "x86_64")
  probe(m)
  expect("${m}" "cannot load the M3G JNI library"
         "jar:/native/linux-x86_64/libm3gjni.so: not packed in the jar" "System.loadLibrary")
endif()
probe(m -Dos.arch=arm)
expect("${m}" "32-bit ARM" "linux-armhf" "linux-armel" "-Dorg.openm3g.library")
probe(m -Dos.arch=riscv64)
expect("${m}" "no native folder for os.arch \"riscv64\"")
message(STATUS "loader errors name their folder")
