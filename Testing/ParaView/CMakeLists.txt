# The plugin, loaded by real pvbatch, runs its proxies.
find_program(VI_PVBATCH pvbatch REQUIRED)
find_program(VI_XVFB_RUN xvfb-run REQUIRED)
foreach(test_name IN ITEMS test_plugin test_struts test_flow)
  add_test(NAME ParaView.${test_name}
    COMMAND "${VI_XVFB_RUN}" -a "${VI_PVBATCH}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/${test_name}.py" "$<TARGET_FILE:VirtualIntervention>"
            "${VI_TEST_DATA_DIR}")
  set_tests_properties(ParaView.${test_name} PROPERTIES TIMEOUT 300 LABELS paraview)
endforeach()

# The plugin in the real GUI (paraview --script): each proxy with a point
# handle, created without setting a point, starts on the input and applies
# to a valid surface; screenshots in this build directory.
find_program(VI_PARAVIEW paraview REQUIRED)
add_test(NAME ParaView.test_gui_defaults
  COMMAND "${CMAKE_COMMAND}" "-DXVFB_RUN=${VI_XVFB_RUN}" "-DPARAVIEW=${VI_PARAVIEW}"
          "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/test_gui_defaults.py" "-DPLUGIN=$<TARGET_FILE:VirtualIntervention>"
          "-DDATA_DIR=${VI_TEST_DATA_DIR}" "-DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}"
          "-DSCREENSHOTS=gui_defaults_stent_tube.png,gui_defaults_stent_real_aorta.png,gui_defaults_bifurcated_abdominal.png,gui_defaults_sidebranch_coronary.png,gui_defaults_bypass_coronary.png,gui_defaults_split_coarctation.png,gui_defaults_morph_coarctation.png,gui_defaults_centerline_coronary.png"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/RunGuiTest.cmake")
set_tests_properties(ParaView.test_gui_defaults PROPERTIES TIMEOUT 600 LABELS paraview)
