# Python tests: plain add_test running /usr/bin/python3 (vtk_add_test_python
# needs targets ParaView does not export). bvtest.py is their helper.
set(tests
  TestImport
  TestImageCompareCanFail
  TestGPURayCastShadedMIP
  TestSharedData
  TestBrickRanges
  TestBrickRangePyramid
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
  TestSampleCounting
  TestInteriorLeaping
  TestSkippingTolerance)

set(TestGPURayCastShadedMIP_BASELINE BASELINE)
set(TestBrickVertexBaseline_BASELINE BASELINE)
set(TestSharedData_LABELS data)
set(TestSkippingTolerance_LABELS tolerance)
set(TestBrickVertexRealData_LABELS data)
foreach (test IN LISTS tests)
  brickvertex_add_test("Python-${test}" ${${test}_BASELINE}
    LABELS python ${${test}_LABELS}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
endforeach ()

# The image-equality suites again with interior leaping forced wherever a
# culled brick lies between visible ones and the automatic brick size in
# place of each case's own (bvscenes.VARIANT).
foreach (test IN ITEMS TestBrickVertexEquality TestExactBlendModes TestExactTransferFunctions
    TestExactScene TestExactDataExtremes TestBrickVertexRealData)
  brickvertex_add_test("Python-${test}-leap-auto"
    LABELS python variant ${${test}_LABELS}
    ENVIRONMENT "BRICKVERTEX_TEST_VARIANT=leap-auto"
    TEMP_SUBDIR leap-auto
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
endforeach ()

# SetSkippingTolerance on the shared data (issue 14's faint-tail scenes).
brickvertex_add_test("Python-TestSkippingTolerance-data"
  LABELS python data tolerance TIMEOUT 600
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSkippingTolerance.py" data)
