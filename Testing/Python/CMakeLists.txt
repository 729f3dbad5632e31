# Python tests: plain add_test running /usr/bin/python3 (vtk_add_test_python
# needs targets ParaView does not export). bvtest.py is their helper.
set(tests
  TestImport
  TestImageCompareCanFail
  TestGPURayCastShadedMIP
  TestSharedData
  TestBrickRanges
  TestBrickVertexEquality
  TestBrickVertexControls
  TestBrickVertexCaching
  TestBrickVertexFallback
  TestBrickVertexRealData
  TestBrickVertexBaseline
  TestExactBlendModes
  TestExactTransferFunctions
  TestExactScene
  TestExactLifecycle
  TestExactDataExtremes
  TestBadInput
  TestSampleCounting)

set(TestGPURayCastShadedMIP_BASELINE BASELINE)
set(TestBrickVertexBaseline_BASELINE BASELINE)
set(TestSharedData_LABELS data)
set(TestBrickVertexRealData_LABELS data)
foreach (test IN LISTS tests)
  brickvertex_add_test("Python-${test}" ${${test}_BASELINE}
    LABELS python ${${test}_LABELS}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
endforeach ()
