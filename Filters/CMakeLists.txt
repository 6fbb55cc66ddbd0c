# One module, VirtualIntervention::Filters, its sources grouped by the domain
# of the paper they implement. Public classes (vtk*) are wrapped and
# installed flat, so that users include <vtkSplitByPlane.h>; geometry cores
# (vi*) are free functions that know nothing of the pipeline, tested on
# their own (Testing/Cxx), not wrapped, not installed.
set(vi_domains Core Booleans Centerlines Cutting Devices Flow Sources Struts)

set(Core_classes vtkInterventionArrays vtkSurfaceIntegrity vtkVesselEditAlgorithm)
set(Core_cores
  viBoundaryLoops viCenterlineGeometry viClosestTriangleSearch viConjugateGradient viDefaultLocations viFilterInput
  viMeshIntegrity viMessageCapture viOpenings viOrientation viSurfaceInput viSurfaceMesh viTriangleSurface)
set(Core_headers viCgalKernel.h viConventions.h viDisjointSets.h viIndexedHeap.h viTypes.h)

set(Booleans_classes vtkJoinBranch)
set(Booleans_cores viJoinBranch viJoinInputs)
# One translation unit per CGAL boolean and one for the cleanup (each
# takes a minute and 2-3 GB to compile), behind the one header
# viLocalUnion.h.
set(Booleans_sources viCorefineUnion viJunctionCleanup viNefUnion)
set(Booleans_headers viLocalUnion.h)

set(Centerlines_classes vtkVesselCenterline)
set(Centerlines_cores
  viCenterlineExtraction viCenterlineInput viCenterlinePaths viCenterlines viCubicBSpline viDistanceTransform
  viFastMarching viVoxelModel)
set(Centerlines_headers)

set(Cutting_classes vtkBisectBifurcation vtkBridgeTube vtkMorphTransition vtkSplitByPlane)
set(Cutting_cores viBisectBifurcation viBridgeTube viExactPlane viPlaneSplit viRingStitch viSectionArea viSectionCutter viSectionTrace viSurfacePatch viTransitionMorph)
set(Cutting_headers)

set(Devices_classes vtkVirtualBifurcatedStentGraft vtkVirtualBypassGraft vtkVirtualSideBranchStent vtkVirtualStent)
set(Devices_cores viBifurcatedStentGraft viBypassGraft viSideBranchStent viTubularStent)
set(Devices_headers)

set(Flow_classes vtkCenterlineHemodynamics vtkFlowDomain)
set(Flow_cores viCenterlineHemodynamics viFlowDomain viGmshMesh viTetGenMesh viVolumeMesh)
set(Flow_headers)

set(Struts_classes vtkStrutMap vtkStrutPatternSource)
set(Struts_cores viStrutDisplacement viStrutMap viStrutMapping viStrutPattern viStrutRefinement)
set(Struts_headers)

set(Sources_classes vtkVesselPhantomSource)
set(Sources_cores viBranchLoft viLoftedSurface viPhantomSurface viVesselPhantom)
set(Sources_headers)

set(classes)
set(core_sources)
set(core_headers)
set(include_dirs)
foreach(domain IN LISTS vi_domains)
  foreach(class IN LISTS ${domain}_classes)
    list(APPEND classes "${domain}/${class}")
  endforeach()
  foreach(core IN LISTS ${domain}_cores)
    list(APPEND core_sources "${domain}/${core}.cxx")
    list(APPEND core_headers "${domain}/${core}.h")
  endforeach()
  foreach(source IN LISTS ${domain}_sources)
    list(APPEND core_sources "${domain}/${source}.cxx")
  endforeach()
  foreach(header IN LISTS ${domain}_headers)
    list(APPEND core_headers "${domain}/${header}")
  endforeach()
  list(APPEND include_dirs "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${domain}>")
endforeach()

vtk_module_add_module(VirtualIntervention::Filters
  CLASSES         ${classes}
  SOURCES         ${core_sources}
  PRIVATE_HEADERS ${core_headers})
vtk_module_include(VirtualIntervention::Filters PUBLIC ${include_dirs})
vtk_module_link(VirtualIntervention::Filters PRIVATE CGAL::CGAL Eigen3::Eigen)
vtk_module_compile_options(VirtualIntervention::Filters PRIVATE ${VI_WARNING_FLAGS})
