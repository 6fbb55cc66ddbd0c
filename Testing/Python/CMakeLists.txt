# pytest on the wrapped package, from the build tree and from an install.
set(vi_python_path "${CMAKE_BINARY_DIR}/${VI_PYTHON_DESTINATION}")
add_test(NAME Python.filters
  COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider -m "not slow" "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(Python.filters PROPERTIES
  ENVIRONMENT "PYTHONPATH=${vi_python_path};VI_TEST_DATA_DIR=${VI_TEST_DATA_DIR}"
  TIMEOUT 600 LABELS fast)

# The batch runner on Dask clusters (test_plan.py's slow marker), under Xvfb
# where it is installed so that the variants' pictures are drawn too.
find_program(VI_XVFB_RUN xvfb-run)
set(vi_display_wrapper)
if(VI_XVFB_RUN)
  set(vi_display_wrapper "${VI_XVFB_RUN}" -a)
endif()
add_test(NAME Python.plan
  COMMAND ${vi_display_wrapper} "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider -m slow
    "${CMAKE_CURRENT_SOURCE_DIR}/test_plan.py")
set_tests_properties(Python.plan PROPERTIES
  ENVIRONMENT "PYTHONPATH=${vi_python_path};VI_TEST_DATA_DIR=${VI_TEST_DATA_DIR}"
  TIMEOUT 900 LABELS slow)

# After `cmake --install`, the package imports with nothing from the build tree.
set(vi_install_prefix "${CMAKE_BINARY_DIR}/test-install")
add_test(NAME Python.install
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${vi_install_prefix}
    -DPYTHON=${Python3_EXECUTABLE} -DPACKAGE_DIR=${vi_install_prefix}/${VI_PYTHON_DESTINATION}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/InstallAndImport.cmake")
set_tests_properties(Python.install PROPERTIES TIMEOUT 300 LABELS fast)

# simpleFoam (Testing/Python/test_flow.py), when OpenFOAM is installed: on
# the Tube phantom against Poiseuille, then before and after a stent on the
# CoronaryStenosis and Coarctation phantoms against the 1D model; a few
# minutes each.
add_test(NAME Python.openfoam
  COMMAND "${Python3_EXECUTABLE}" -m pytest -q -s -p no:cacheprovider
    "${CMAKE_CURRENT_SOURCE_DIR}/test_flow.py" -k "simplefoam and not stent_in")
add_test(NAME Python.openfoam_stent
  COMMAND "${Python3_EXECUTABLE}" -m pytest -q -s -p no:cacheprovider
    "${CMAKE_CURRENT_SOURCE_DIR}/test_flow.py" -k "stent_in_simplefoam")
set_tests_properties(Python.openfoam Python.openfoam_stent PROPERTIES
  ENVIRONMENT "PYTHONPATH=${vi_python_path};VI_SLOW_TESTS=1"
  TIMEOUT 900 LABELS slow)
