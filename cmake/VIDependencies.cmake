# Third-party dependencies shared by both builds.
find_program(VI_CCACHE ccache)
if(VI_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${VI_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER "${VI_CCACHE}")
endif()

# CGAL is header-only here; silence its warning about the build type.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

