# The image comparison (one implementation for every test) and C++ test helpers.
add_library(bvTestSupport STATIC bvImageCompare.cxx bvTestRendering.cxx)
target_include_directories(bvTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(bvTestSupport
  PUBLIC  PkgConfig::OIIO VTK::CommonCore VTK::RenderingCore
  PRIVATE X11::X11)
target_compile_options(bvTestSupport PRIVATE ${BRICKVERTEX_WARNING_FLAGS})
set_target_properties(bvTestSupport PROPERTIES POSITION_INDEPENDENT_CODE ON)

# bv-image-compare: the same comparison for Python tests and by hand.
add_executable(bv-image-compare bvImageCompareTool.cxx)
target_link_libraries(bv-image-compare PRIVATE bvTestSupport)
target_compile_options(bv-image-compare PRIVATE ${BRICKVERTEX_WARNING_FLAGS})
set_target_properties(bv-image-compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
