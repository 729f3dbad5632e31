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
  TestInteriorLeaping)

set(TestGPURayCastShadedMIP_BASELINE BASELINE)
set(TestBrickVertexBaseline_BASELINE BASELINE)
set(TestSharedData_LABELS data)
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
# VTK's scenes, on generated data), one entry per minimal scene.
foreach (case IN ITEMS Peeled_viewport_one_volume_two_renderers Cause1_uint32_narrow_far Cause1_int32_far Cause1_float64_beyond_float32
    Cause2_inf_in_empty_brick Cause2_offset_float_with_inf Cause3_iso_cropping_contour_at_min_cell_data
    Cause3_iso_cropping_transform_after_composite Cause4_mip_gradient_linear_brick2
    Cause5_independent_2_components_gradient Cause5_independent_4_components_gradient
    Cause6_origin_5e7_unit_spacing Cause6_origin_1e4_spacing_2e_4)
  brickvertex_add_test("Python-TestExactExtremeCauses-${case}"
    LABELS python extremes
    TEMP_SUBDIR "extreme-causes-${case}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestExactExtremeCauses.py" --case "${case}")
endforeach ()
