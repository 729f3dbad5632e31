# C++ tests: one driver, one TestXxx.cxx per test with int TestXxx(int, char*[]).
set(tests
  TestGLCapabilities
  TestGPURayCastBaseline
  TestBrickCullOracle
  TestBrickVertexMapper
  TestBrickVertexGLState
  TestBrickVertexSoak
  TestBrickGPUMemory
  TestBrickCostLearning)

set(test_sources)
foreach (test IN LISTS tests)
  list(APPEND test_sources "${test}.cxx")
endforeach ()
create_test_sourcelist(driver_sources BrickVertexCxxTests.cxx ${test_sources})
add_executable(BrickVertexCxxTests ${driver_sources})
target_link_libraries(BrickVertexCxxTests PRIVATE
  bvTestSupport
  BrickVertex::RenderingBrickVertex
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  VTK::glew VTK::opengl)
target_compile_options(BrickVertexCxxTests PRIVATE ${BRICKVERTEX_WARNING_FLAGS})
vtk_module_autoinit(TARGETS BrickVertexCxxTests
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# name -> whether it compares against Data/Baseline/<name>.png
set(TestGPURayCastBaseline_BASELINE BASELINE)
set(TestBrickVertexMapper_BASELINE BASELINE)
foreach (test IN LISTS tests)
  brickvertex_add_test("Cxx-${test}" ${${test}_BASELINE}
    LABELS cxx
    COMMAND $<TARGET_FILE:BrickVertexCxxTests> ${test})
endforeach ()
