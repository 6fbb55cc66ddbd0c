# Installs the build into PREFIX and imports the package from there alone.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE result OUTPUT_QUIET)
if(result)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif()
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${PACKAGE_DIR}"
    "${PYTHON}" -c "import vtk, virtualintervention as vi; p = vi.vtkVesselPhantomSource(); p.Update(); assert p.GetOutput().GetNumberOfCells() > 0; print(vi.__file__)"
  RESULT_VARIABLE result OUTPUT_VARIABLE where ERROR_VARIABLE error)
if(result)
  message(FATAL_ERROR "import from the install failed: ${error}")
endif()
string(FIND "${where}" "${PREFIX}" found)
if(found EQUAL -1)
  message(FATAL_ERROR "imported from ${where}, not from ${PREFIX}")
endif()
message(STATUS "imported from ${where}")
