set(classes
  vtkSplitByPlane
  vtkSurfaceIntegrity
  vtkVesselCenterline
  vtkVesselPhantomSource)

# Geometry cores: free functions that know nothing of the pipeline, tested
# on their own (Testing/Cxx). Not wrapped, not installed.
set(core_sources
  viBoundaryLoops.cxx
  viCenterlineExtraction.cxx
  viCenterlineGeometry.cxx
  viConjugateGradient.cxx
  viFilterInput.cxx
  viMeshIntegrity.cxx
  viOpenings.cxx
  viPlaneSplit.cxx
  viSurfaceInput.cxx
  viSurfaceMesh.cxx
  viTriangleSurface.cxx
  viVesselPhantom.cxx)
set(core_headers
  viBoundaryLoops.h
  viCenterlineExtraction.h
  viCenterlineGeometry.h
  viConjugateGradient.h
  viFilterInput.h
  viMeshIntegrity.h
  viOpenings.h
  viPlaneSplit.h
  viSurfaceInput.h
  viSurfaceMesh.h
  viTriangleSurface.h
  viVesselPhantom.h)

vtk_module_add_module(VirtualIntervention::Filters
  CLASSES         ${classes}
  SOURCES         ${core_sources}
  PRIVATE_HEADERS ${core_headers})
vtk_module_link(VirtualIntervention::Filters PRIVATE CGAL::CGAL Eigen3::Eigen)
vtk_module_compile_options(VirtualIntervention::Filters PRIVATE ${VI_WARNING_FLAGS})
