# The ParaView plugin `BrickVertex`.
paraview_add_plugin(BrickVertex
  VERSION            "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES            BrickVertex::RenderingBrickVertex
  XML_DOCUMENTATION  OFF)
target_compile_options(BrickVertex PRIVATE ${BRICKVERTEX_WARNING_FLAGS})
