cmake_minimum_required(VERSION 3.16)
project(VirtualIntervention VERSION 0.1.0 LANGUAGES C CXX)

# Two builds, one source tree: Debian's ParaView carries its own VTK, which
# conflicts with the system VTK, so the plugin is configured in a build tree
# of its own (-DVI_BUILD_PARAVIEW_PLUGIN=ON). The default build makes the VTK
# module, its Python package, the C++ tests, benchmarks and examples.
option(VI_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin (against ParaView's VTK) instead of the VTK module and Python package" OFF)
include(CTest)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(VIDependencies)
include(VIWarnings)
include(VISanitizers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
include(GNUInstallDirs)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
# Relative, so that an installed tree can move: the library sits in lib/,
# the Python module three levels below it.
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../../..")
set(VI_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data")

if(VI_BUILD_PARAVIEW_PLUGIN)
  find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/ParaView/paraview.plugin"
    PROVIDES_PLUGINS  vi_plugins
    ENABLE_BY_DEFAULT ON)
  set(BUILD_SHARED_LIBS ON)
  paraview_plugin_build(
    PLUGINS             ${vi_plugins}
    AUTOLOAD            ${vi_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-plugins")
  if(BUILD_TESTING)
    add_subdirectory(Testing/ParaView)
  endif()
  return()
endif()

# What the module itself needs (vtk.module), its Python wrapping, and what
# the tests and benchmarks read and build their inputs with. The examples
# ask for their own (rendering) in Examples/.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonComputationalGeometry CommonCore CommonDataModel CommonExecutionModel
  FiltersCore FiltersGeneral FiltersModeling ImagingCore
  WrappingPythonCore Python
  OPTIONAL_COMPONENTS CommonTransforms FiltersSources IOGeometry IOPLY IOXML)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
vtk_module_python_default_destination(VI_PYTHON_DESTINATION)
# Where the scripts and tests find the package in this build tree.
file(WRITE "${CMAKE_BINARY_DIR}/python-path.txt" "${CMAKE_BINARY_DIR}/${VI_PYTHON_DESTINATION}\n")

vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES  VirtualIntervention::Filters
  PROVIDES_MODULES vi_modules
  ENABLE_TESTS     OFF)
set(BUILD_SHARED_LIBS ON)  # vtk_module_build of VTK 9.1 reads the variable
vtk_module_build(
  MODULES             ${vi_modules}
  INSTALL_EXPORT      VirtualIntervention
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/VirtualIntervention"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/VirtualIntervention")

add_subdirectory(Wrapping/Python)
add_subdirectory(Examples)
if(BUILD_TESTING)
  add_subdirectory(Testing/Cxx)
  add_subdirectory(Testing/Python)
  add_subdirectory(Testing/Benchmarks)
endif()
