# ParaView tests (pvbatch/pvpython scripts).
find_program(PVBATCH_EXECUTABLE pvbatch REQUIRED)
set(tests
  TestPluginLoad)
foreach (test IN LISTS tests)
  brickvertex_add_test("ParaView-${test}"
    LABELS paraview
    COMMAND "${PVBATCH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
endforeach ()
