# GoogleTest, one executable per domain of Filters/ (Testing/Cxx/<Domain>),
# its tests named <Domain>.<Suite>.<Test> (`ctest -R '^Cutting\.'`). Each
# test has one label (gtest_discover_tests passes a single value through):
#   fast       a few seconds at most: `ctest -L fast` is the edit-compile loop
#   real-data  reads the real meshes of Testing/Data
#   slow       long sweeps (hundreds of cuts, every phantom at two sizes)
# Which tests are slow or read real data is said here by gtest filters.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(viTestUtilities STATIC viTestUtilities.cxx)
target_include_directories(viTestUtilities PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(viTestUtilities PUBLIC VI_TEST_DATA_DIR="${VI_TEST_DATA_DIR}")
target_link_libraries(viTestUtilities PUBLIC
  VirtualIntervention::Filters GTest::gtest GTest::gtest_main Eigen3::Eigen
  VTK::CommonDataModel VTK::CommonTransforms VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::FiltersSources
  VTK::CommonComputationalGeometry VTK::IOGeometry VTK::IOPLY VTK::IOXML)
vi_target_warnings(viTestUtilities)

# vi_add_tests(DOMAIN SOURCES ... [SLOW filter] [REAL_DATA filter] [CGAL])
function(vi_add_tests domain)
  cmake_parse_arguments(PARSE_ARGV 1 arg "CGAL" "SLOW;REAL_DATA" "SOURCES")
  set(target "viTests${domain}")
  add_executable(${target} ${arg_SOURCES})
  target_link_libraries(${target} PRIVATE viTestUtilities)
  if(arg_CGAL)
    target_link_libraries(${target} PRIVATE CGAL::CGAL)
  endif()
  vi_target_warnings(${target})
  # One discovery per label, each filter leaving out the tests of the labels
  # before it, so that every test is discovered once.
  set(taken "")
  foreach(label IN ITEMS slow real-data fast)
    if(label STREQUAL "slow")
      set(wanted "${arg_SLOW}")
      set(timeout 1200)
    elseif(label STREQUAL "real-data")
      set(wanted "${arg_REAL_DATA}")
      set(timeout 900)
    else()
      set(wanted "*")
      set(timeout 600)
    endif()
    if(NOT wanted)
      continue()
    endif()
    set(filter "${wanted}")
    if(taken)
      list(JOIN taken ":" left_out)
      string(APPEND filter "-${left_out}")
    endif()
    gtest_discover_tests(${target} TEST_PREFIX "${domain}." TEST_FILTER "${filter}" DISCOVERY_TIMEOUT 120
      PROPERTIES TIMEOUT ${timeout} LABELS ${label})
    list(APPEND taken "${wanted}")
  endforeach()
endfunction()

vi_add_tests(Core CGAL
  SOURCES Core/TestBoundaryLoops.cxx Core/TestCenterlineGeometry.cxx Core/TestClosestTriangleSearch.cxx
          Core/TestConjugateGradient.cxx Core/TestCorruptedInput.cxx Core/TestDefaultLocations.cxx Core/TestDisjointSets.cxx
          Core/TestIndexedHeap.cxx Core/TestOrientation.cxx Core/TestSurfaceIntegrity.cxx Core/TestSurfaceMesh.cxx
  SLOW "*CorruptedInput*Phantom*:*CorruptedInput*Scaled*"
  REAL_DATA "*Real*")
vi_add_tests(Booleans CGAL
  SOURCES Booleans/JoinChecks.cxx Booleans/TestJoinBranch.cxx Booleans/TestJoinBranchFilter.cxx
  SLOW "*JoinPhantom*Capped*"
  REAL_DATA "*Real*")
vi_add_tests(Centerlines
  SOURCES Centerlines/TestVesselCenterline.cxx Centerlines/TestInletDefault.cxx
  REAL_DATA "*Real*:*Abdominal*:*Vmtk*")
vi_add_tests(Cutting
  SOURCES Cutting/TestSplitByPlane.cxx Cutting/TestMorphTransition.cxx Cutting/TestBridgeTube.cxx
          Cutting/TestRingStitch.cxx Cutting/TestSectionTrace.cxx Cutting/TestSurfacePatch.cxx
          Cutting/TestLoftedTransition.cxx Cutting/TestCutDefaults.cxx Cutting/TestBisectBifurcation.cxx
  SLOW "*RandomCutsKeepEveryPromise*:*BisectionOfPhantom*Capped*:*AsTheSplitLeavesThem*"
  REAL_DATA "*Real*")
vi_add_tests(Devices
  SOURCES Devices/StentChecks.cxx Devices/TestVirtualStent.cxx Devices/TestStentDefaults.cxx
          Devices/TestStentPlacementSearch.cxx Devices/TestVirtualBifurcatedStentGraft.cxx
          Devices/TestVirtualSideBranchStent.cxx Devices/TestBypassGraft.cxx
  SLOW "*StentOfPhantom*:*OpensTheCoarctation*:*StentPlacementSearch*:*BifurcatedStentGraftOfPhantom*Capped*:*SideBranchPhantom*Capped*:*SideBranchTreeAtTheDefaults*Capped*:*RealThoracicAortaCappedAtTheDefaults*:*BypassOfCoronaryStenosis*Capped*:*BypassAtDefaults*Capped*"
  REAL_DATA "*Real*")
vi_add_tests(Flow
  SOURCES Flow/TestCenterlineHemodynamics.cxx Flow/TestFlowDomain.cxx
  SLOW "*TetGenVolumeMesh*:*Gmsh*")
vi_add_tests(Sources
  SOURCES Sources/TestVesselPhantomSource.cxx
  SLOW "*QuarterMillion*:*Fine*")
vi_add_tests(Struts
  SOURCES Struts/TestStrutPatternSource.cxx Struts/TestStrutMapping.cxx Struts/TestStrutRefinement.cxx
          Struts/TestStrutDisplacement.cxx Struts/TestStrutMap.cxx
  SLOW "*TetGen*:*PapersScale*"
  REAL_DATA "*Real*")
