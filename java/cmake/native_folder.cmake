# m3g_native_folder(<library> <out_var> <error_var>): the m3g.jar folder of a
# JNI library, read from its ELF header, so a cross-built library lands in
# the folder of the ABI it was really built for (and the choice agrees with
# org.openm3g.desktop.NativeFolder, which reads the running JVM's header):
#   EM_X86_64 -> linux-x86_64, EM_386 -> linux-x86, EM_AARCH64 -> linux-aarch64,
#   EM_ARM -> linux-armhf with EF_ARM_ABI_FLOAT_HARD (0x400) in e_flags,
#             linux-armel with EF_ARM_ABI_FLOAT_SOFT (0x200) (EABI 5).
# On failure <out_var> is empty and <error_var> says why.
function(m3g_native_folder lib out_var err_var)
  set(${out_var} "" PARENT_SCOPE)
  if(NOT EXISTS "${lib}")
    set(${err_var} "${lib}: no such file" PARENT_SCOPE)
    return()
  endif()
  file(READ "${lib}" h LIMIT 52 HEX)
  string(LENGTH "${h}" n)
  if(n LESS 104 OR NOT h MATCHES "^7f454c46")
    set(${err_var} "${lib}: not an ELF file" PARENT_SCOPE)
    return()
  endif()
  # Byte i is h[2i, 2i+1]; a little-endian field is read backwards.
  string(SUBSTRING "${h}" 8 2 class)   # EI_CLASS: 01 ELF32, 02 ELF64
  string(SUBSTRING "${h}" 10 2 data)   # EI_DATA: 01 little-endian, 02 big-endian
  if(NOT data STREQUAL "01")
    set(${err_var} "${lib}: big-endian ELF, no jar folder for it" PARENT_SCOPE)
    return()
  endif()
  string(SUBSTRING "${h}" 36 2 m0)
  string(SUBSTRING "${h}" 38 2 m1)
  math(EXPR machine "0x${m1}${m0}")
  if(machine EQUAL 62 AND class STREQUAL "02")
    set(${out_var} linux-x86_64 PARENT_SCOPE)
  elseif(machine EQUAL 3 AND class STREQUAL "01")
    set(${out_var} linux-x86 PARENT_SCOPE)
  elseif(machine EQUAL 183 AND class STREQUAL "02")
    set(${out_var} linux-aarch64 PARENT_SCOPE)
  elseif(machine EQUAL 40 AND class STREQUAL "01")
    # e_flags at offset 36 (ELF32): EABI version in the top byte.
    string(SUBSTRING "${h}" 72 2 f0)
    string(SUBSTRING "${h}" 74 2 f1)
    string(SUBSTRING "${h}" 78 2 f3)
    math(EXPR float_bits "0x${f1}${f0} & 0x600")
    math(EXPR eabi "0x${f3}")
    if(eabi LESS 5)
      set(${err_var} "${lib}: ARM ELF of EABI version ${eabi}, which records no float ABI"
          PARENT_SCOPE)
    elseif(float_bits EQUAL 1024) # 0x400
      set(${out_var} linux-armhf PARENT_SCOPE)
    elseif(float_bits EQUAL 512) # 0x200
      set(${out_var} linux-armel PARENT_SCOPE)
    else()
      set(${err_var} "${lib}: ARM ELF whose e_flags name no float ABI" PARENT_SCOPE)
    endif()
  else()
    set(${err_var} "${lib}: ELF machine ${machine} (class ${class}) has no jar folder" PARENT_SCOPE)
  endif()
endfunction()
