# VI_SANITIZE=ON builds every target of the tree (the module, its Python
# wrapping, tests, benchmarks, examples) with AddressSanitizer and
# UndefinedBehaviorSanitizer, so that scripts/test-sanitized.sh can run the
# tests against bad input and catch memory errors and undefined behaviour
# that a Release run survives silently. Off, it adds nothing to any command.
option(VI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(VI_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "VI_SANITIZE needs GCC or Clang (-fsanitize=address,undefined).")
  endif()
  # Directory-wide, before any target exists, so that everything built
  # below (including vtk_module_build's and the wrapping's targets) gets it;
  # the frame pointers give the sanitizers' stack traces their callers.
  set(VI_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer)
  add_compile_options(${VI_SANITIZER_FLAGS})
  add_link_options(${VI_SANITIZER_FLAGS})
endif()
