set(classes
  vtkBridgeTube
  vtkMorphTransition
  vtkSplitByPlane
  vtkSurfaceIntegrity
  vtkVesselCenterline
  vtkVesselPhantomSource
  vtkVirtualStent)

# Geometry cores: free functions that know nothing of the pipeline, tested
# on their own (Testing/Cxx). Not wrapped, not installed.
set(core_sources
  viBoundaryLoops.cxx
  viBridgeTube.cxx
  viCenterlineExtraction.cxx
  viCenterlineGeometry.cxx
  viConjugateGradient.cxx
  viFilterInput.cxx
  viMeshIntegrity.cxx
  viOpenings.cxx
  viPlaneSplit.cxx
  viRingStitch.cxx
  viSurfaceInput.cxx
  viSurfaceMesh.cxx
  viTransitionMorph.cxx
  viTriangleSurface.cxx
  viTubularStent.cxx
  viVesselPhantom.cxx)
set(core_headers
  viBoundaryLoops.h
  viBridgeTube.h
  viCenterlineExtraction.h
  viCenterlineGeometry.h
  viConjugateGradient.h
  viFilterInput.h
  viMeshIntegrity.h
  viOpenings.h
  viPlaneSplit.h
  viRingStitch.h
  viSurfaceInput.h
  viSurfaceMesh.h
  viTransitionMorph.h
  viTriangleSurface.h
  viTubularStent.h
  viVesselPhantom.h)

vtk_module_add_module(VirtualIntervention::Filters
  CLASSES         ${classes}
  SOURCES         ${core_sources}
  PRIVATE_HEADERS ${core_headers})
vtk_module_link(VirtualIntervention::Filters PRIVATE CGAL::CGAL Eigen3::Eigen)
vtk_module_compile_options(VirtualIntervention::Filters PRIVATE ${VI_WARNING_FLAGS})
