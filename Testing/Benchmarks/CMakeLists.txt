# Google Benchmark: each filter against what a user would run instead, in
# the same executable. Not a test; run it by hand (see README).
find_package(benchmark REQUIRED)
add_executable(viBenchmarks
  BenchSplitByPlane.cxx
  BenchSurfaceIntegrity.cxx
  BenchVesselCenterline.cxx
  BenchVesselPhantomSource.cxx
  BenchVirtualStent.cxx)
target_include_directories(viBenchmarks PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
target_link_libraries(viBenchmarks PRIVATE
  VirtualIntervention::Filters benchmark::benchmark benchmark::benchmark_main CGAL::CGAL Eigen3::Eigen
  VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::IOGeometry VTK::IOXML)
target_compile_definitions(viBenchmarks PRIVATE VI_TEST_DATA_DIR="${VI_TEST_DATA_DIR}")
vi_target_warnings(viBenchmarks)
