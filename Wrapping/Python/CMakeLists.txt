# The Python package `virtualintervention`, against the system VTK.
vtk_module_wrap_python(
  MODULES             ${vi_modules}
  PYTHON_PACKAGE      virtualintervention
  MODULE_DESTINATION  "${VI_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF
  TARGET              VirtualIntervention::PythonModules)

# VTK 9.1 makes no package file: ours imports the wrapped module.
configure_file(__init__.py
  "${CMAKE_BINARY_DIR}/${VI_PYTHON_DESTINATION}/virtualintervention/__init__.py" COPYONLY)
install(FILES __init__.py DESTINATION "${VI_PYTHON_DESTINATION}/virtualintervention")

# Pure-Python modules of the package, next to the wrapped module: the
# batch planner on Dask and the OpenFOAM hand-off.
foreach(helper IN ITEMS plan.py plan_cases.py openfoam.py)
  configure_file(${helper} "${CMAKE_BINARY_DIR}/${VI_PYTHON_DESTINATION}/virtualintervention/${helper}" COPYONLY)
  install(FILES ${helper} DESTINATION "${VI_PYTHON_DESTINATION}/virtualintervention")
endforeach()
