# BrickVertex::RenderingBrickVertex. The folders follow the data flow:
#   Bricks/     per-brick value ranges (CPU, cached)
#   Cull/       which bricks can be non-transparent (GPU transform feedback)
#   EntryExit/  nearest entry and farthest exit of the surviving bricks (GPU)
#   RayCast/    the snippets and uniforms injected into VTK's ray caster
#   Cost/       what frames cost on this device: timed, fitted, remembered
# and the mapper that ties them together sits at the top.
set(classes
  Bricks/vtkBrickRangeBuilder
  Bricks/vtkBrickRangePyramid
  Bricks/vtkBrickScalarMapping
  Cull/vtkBrickVisibilityTable
  Cull/vtkBrickClassifier
  Cull/vtkBrickCuller
  Cull/vtkBrickVisibilityCensus
  Cull/vtkBrickRayTermination
  Cull/vtkBrickCostModel
  EntryExit/vtkBrickEntryExitRenderer
  RayCast/vtkBrickRayCastPass
  RayCast/vtkBrickSampleCounter
  Cost/vtkBrickFrameTimer
  Cost/vtkBrickCostRegression
  Cost/vtkBrickCostExplorer
  Cost/vtkBrickCostCache
  Sources/vtkSparseVolumeSource
  vtkBrickSkippingPolicy
  vtkBrickVertexObjectFactory
  vtkBrickVertexSmartVolumeMapper
  vtkBrickVertexVolumeMapper)

set(private_headers
  Cull/vtkBrickRayWalk.h
  vtkBrickRawGLState.h)

set(shaders
  Cull/vtkBrickCullVS
  Cull/vtkBrickCullGS
  Cull/vtkBrickCullFS
  Cull/vtkBrickVisibilityTest
  Cull/vtkBrickSurvivorVS
  Cull/vtkBrickOccupancyGS
  Cull/vtkBrickOccupancyFS
  EntryExit/vtkBrickEntryExitGS
  EntryExit/vtkBrickEntryExitFS
  RayCast/vtkBrickRayCastDec
  RayCast/vtkBrickRayCastInit
  RayCast/vtkBrickRayCastLeap
  RayCast/vtkBrickRayCastCountDec
  RayCast/vtkBrickRayCastCountImpl)

set(shader_sources)
set(shader_headers)
foreach (shader IN LISTS shaders)
  vtk_encode_string(
    INPUT         "${shader}.glsl"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(BrickVertex::RenderingBrickVertex
  CLASSES         ${classes}
  HEADERS         vtkBrickGPUMemory.h
  SOURCES         ${shader_sources}
  PRIVATE_HEADERS ${shader_headers} ${private_headers})

foreach (dir IN ITEMS Bricks Cull EntryExit RayCast Cost Sources)
  vtk_module_include(BrickVertex::RenderingBrickVertex
    PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${dir}>")
endforeach ()
vtk_module_compile_options(BrickVertex::RenderingBrickVertex
  PRIVATE ${BRICKVERTEX_WARNING_FLAGS})
