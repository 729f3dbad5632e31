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
  TestVisibilityCensus
  TestInteriorLeaping
  TestCostLearning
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

# VTK 9.2's own GPU volume regression scenes, re-created (TestVTKScenes.py):
# VTK's mapper against this one, direct and through the factory override.
# One entry per group so that ctest -j2 balances them.
foreach (group IN ITEMS generated-1 generated-2 data-1 data-2 data-3)
  set(labels python vtkscenes)
  if (group MATCHES "^data")
    list(APPEND labels data)
  endif ()
  brickvertex_add_test("Python-TestVTKScenes-${group}"
    LABELS ${labels}
    TEMP_SUBDIR "vtkscenes-${group}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestVTKScenes.py" --group "${group}")
endforeach ()

# The six causes of difference of issue 11 (and the peeled-viewport set-up of
# VTK's scenes, on generated data), one entry per minimal scene: the scene
# functions of TestExactExtremeCauses.py (capitalised "def Name(ctx):").
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/TestExactExtremeCauses.py" cause_lines
  REGEX "^def [A-Z][A-Za-z0-9_]*\\(ctx\\):")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/TestExactExtremeCauses.py")
foreach (line IN LISTS cause_lines)
  string(REGEX REPLACE "^def ([A-Za-z0-9_]+).*" "\\1" case "${line}")
  brickvertex_add_test("Python-TestExactExtremeCauses-${case}"
    LABELS python extremes
    TEMP_SUBDIR "extreme-causes-${case}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestExactExtremeCauses.py" --case "${case}")
endforeach ()
# SetSkippingTolerance on the shared data (issue 14's faint-tail scenes).
brickvertex_add_test("Python-TestSkippingTolerance-data"
  LABELS python data tolerance TIMEOUT 600
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSkippingTolerance.py" data)
