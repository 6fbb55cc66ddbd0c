# The plugin, loaded by real pvbatch, runs its proxies.
find_program(VI_PVBATCH pvbatch REQUIRED)
find_program(VI_XVFB_RUN xvfb-run REQUIRED)
foreach(test_name IN ITEMS test_plugin)
  add_test(NAME ParaView.${test_name}
    COMMAND "${VI_XVFB_RUN}" -a "${VI_PVBATCH}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/${test_name}.py" "$<TARGET_FILE:VirtualIntervention>"
            "${VI_TEST_DATA_DIR}")
  set_tests_properties(ParaView.${test_name} PROPERTIES TIMEOUT 300 LABELS paraview)
endforeach()
