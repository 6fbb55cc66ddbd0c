# Google Benchmark: each filter against what a user would run instead, in
# the same executable, sources grouped by the domain of Filters/. Not a
# test; run it by hand (see README).
find_package(benchmark REQUIRED)
add_executable(viBenchmarks
  viBenchPhantoms.cxx
  Booleans/BenchJoinBranch.cxx
  Booleans/BenchJoinBranchCgal.cxx
  Booleans/BenchJoinBranchNef.cxx
  Booleans/JoinBenchCases.cxx
  Core/BenchSurfaceIntegrity.cxx
  Centerlines/BenchVesselCenterline.cxx
  Cutting/BenchBisectBifurcation.cxx
  Cutting/BenchSplitByPlane.cxx
  Devices/BenchVirtualBifurcatedStentGraft.cxx
  Devices/BenchVirtualBypassGraft.cxx
  Devices/BenchVirtualSideBranchStent.cxx
  Devices/BenchVirtualStent.cxx
  Sources/BenchVesselPhantomSource.cxx
  Struts/BenchStrutMap.cxx)
target_link_libraries(viBenchmarks PRIVATE
  VirtualIntervention::Filters benchmark::benchmark benchmark::benchmark_main CGAL::CGAL Eigen3::Eigen
  VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::IOGeometry VTK::IOXML)
target_include_directories(viBenchmarks PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(viBenchmarks PRIVATE VI_TEST_DATA_DIR="${VI_TEST_DATA_DIR}")
vi_target_warnings(viBenchmarks)
