find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(viTests
  TestBoundaryLoops.cxx
  TestCenterlineGeometry.cxx
  TestSurfaceIntegrity.cxx
  TestSplitByPlane.cxx
  TestSurfaceMesh.cxx
  TestVirtualStent.cxx
  TestVesselCenterline.cxx
  TestVesselPhantomSource.cxx
  viTestUtilities.cxx)
# The tests reach the geometry cores through their private headers.
target_include_directories(viTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
target_compile_definitions(viTests PRIVATE VI_TEST_DATA_DIR="${VI_TEST_DATA_DIR}")
target_link_libraries(viTests PRIVATE
  VirtualIntervention::Filters GTest::gtest GTest::gtest_main CGAL::CGAL Eigen3::Eigen
  VTK::CommonDataModel VTK::CommonTransforms VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::CommonComputationalGeometry VTK::IOGeometry VTK::IOPLY VTK::IOXML)
vi_target_warnings(viTests)
gtest_discover_tests(viTests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900 LABELS cxx)
