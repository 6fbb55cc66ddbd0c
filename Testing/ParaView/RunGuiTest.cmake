# Runs a script in the real ParaView GUI under Xvfb and fails unless the GUI
# started (it prints "Process started" with --dr), the script printed
# "VI GUI TEST PASSED", and every screenshot it names was written. The GUI's
# exit code says nothing about the script (paraview --script runs it and
# quits with 0), hence this wrapper.
#   cmake -DXVFB_RUN= -DPARAVIEW= -DSCRIPT= -DPLUGIN= -DDATA_DIR= -DOUTPUT_DIR= -DSCREENSHOTS=a.png,b.png -P RunGuiTest.cmake
string(REPLACE "," ";" SCREENSHOTS "${SCREENSHOTS}")
file(MAKE_DIRECTORY "${OUTPUT_DIR}")
foreach(name IN LISTS SCREENSHOTS)
  file(REMOVE "${OUTPUT_DIR}/${name}")
endforeach()
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "VI_PLUGIN=${PLUGIN}" "VI_DATA_DIR=${DATA_DIR}" "VI_OUTPUT_DIR=${OUTPUT_DIR}"
          "${XVFB_RUN}" -a "${PARAVIEW}" --dr "--script=${SCRIPT}" --exit
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 600)
message("${out}")
message("${err}")
if(NOT out MATCHES "Process started")
  message(FATAL_ERROR "The ParaView GUI did not start (exit: ${rc}).")
endif()
if(NOT out MATCHES "VI GUI TEST PASSED")
  message(FATAL_ERROR "The GUI script did not pass (exit: ${rc}).")
endif()
foreach(name IN LISTS SCREENSHOTS)
  if(NOT EXISTS "${OUTPUT_DIR}/${name}")
    message(FATAL_ERROR "No screenshot ${OUTPUT_DIR}/${name}.")
  endif()
  file(SIZE "${OUTPUT_DIR}/${name}" size)
  if(size LESS 5000)
    message(FATAL_ERROR "Screenshot ${OUTPUT_DIR}/${name} is only ${size} bytes.")
  endif()
endforeach()
