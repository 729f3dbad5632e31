# Tests of brickvertex-viewer (Apps/Viewer), label `viewer`:
#   TestViewerUnits        the viewer's models without a window (C++)
#   TestViewerScripted     scripted mode: opacity edits, skipping toggle, baselines, --record
#   TestViewerViews        entry/exit view (PNG and EXR), brick wireframe, keys, --frames/--out
#   TestViewerReaders      every reader path: write, read back with --info, compare
#   TestViewerBadInput     bad files, bad scripts, no GL 3.2 context, no display
#   TestViewerInteractive  the visible window's event loop, driven with XTest
#   TestViewerFirstFrame   the first frame of each shared scan is large and centred (data)
add_executable(TestViewerUnits TestViewerUnits.cxx)
target_link_libraries(TestViewerUnits PRIVATE bvViewerCore)
target_compile_options(TestViewerUnits PRIVATE ${BRICKVERTEX_WARNING_FLAGS})
vtk_module_autoinit(TARGETS TestViewerUnits MODULES VTK::RenderingOpenGL2)
brickvertex_add_test(Viewer-TestViewerUnits
  LABELS viewer cxx
  COMMAND $<TARGET_FILE:TestViewerUnits>)

set(tests
  TestViewerScripted
  TestViewerViews
  TestViewerReaders
  TestViewerBadInput
  TestViewerInteractive
  TestViewerFirstFrame)
set(TestViewerFirstFrame_LABELS data)
set(TestViewerFirstFrame_TIMEOUT 900)
foreach (test IN LISTS tests)
  if (NOT DEFINED ${test}_TIMEOUT)
    set(${test}_TIMEOUT 300)
  endif ()
  brickvertex_add_test("Viewer-${test}"
    LABELS viewer python ${${test}_LABELS}
    TIMEOUT ${${test}_TIMEOUT}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py"
    ENVIRONMENT
      "BRICKVERTEX_VIEWER=$<TARGET_FILE:brickvertex-viewer>"
      "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}:${BRICKVERTEX_PYTHONPATH}")
endforeach ()
