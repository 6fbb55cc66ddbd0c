# Warnings for the project's own code (not for third-party headers).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(VI_WARNING_FLAGS -Wall -Wextra -Wno-unused-parameter)
endif()
function(vi_target_warnings target)
  target_compile_options(${target} PRIVATE ${VI_WARNING_FLAGS})
endfunction()
