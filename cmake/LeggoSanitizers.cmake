# ASan + UBSan for the whole build (LEGGO_SANITIZE), and coverage
# instrumentation for libFuzzer (LEGGO_FUZZ, clang). Third-party libraries
# are Debian's, uninstrumented; what they report at run time is suppressed
# in tests/sanitizers/ with the library and the reason, never ours.
if(LEGGO_SANITIZE OR LEGGO_FUZZ)
  set(leggo_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  if(LEGGO_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "LEGGO_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
    endif()
    list(APPEND leggo_sanitizers -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${leggo_sanitizers})
  add_link_options(-fsanitize=address,undefined)
endif()
