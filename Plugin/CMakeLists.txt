# The ParaView plugin `BrickVertex`: the VTK module (the mapper and its
# smart-mapper front) and the ParaView module of the "Brick Vertex Volume"
# representation (Representation/: the representation, its statistics and
# its server-manager proxy and XML). Needed on the server (rendering) and on
# the client (the proxy definitions and the proxy class).

# The representation module is built here rather than through
# paraview_add_plugin(MODULE_FILES): that would build it as a package named
# after the plugin, `BrickVertex`, which the VTK module already is.
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  REQUEST_MODULES   BrickVertex::BrickVertexRepresentations
  PROVIDES_MODULES  brickvertex_representation_modules
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES             ${brickvertex_representation_modules}
  PACKAGE             BrickVertexRepresentations
  INSTALL_EXPORT      BrickVertexPlugins # installed with the plugin (root CMakeLists.txt)
  INSTALL_HEADERS     OFF
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  CMAKE_DESTINATION   "${BRICKVERTEX_CMAKE_DESTINATION}")

paraview_add_plugin(BrickVertex
  VERSION            "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  MODULES            BrickVertex::RenderingBrickVertex
                     BrickVertex::BrickVertexRepresentations
  XML_DOCUMENTATION  OFF)
target_compile_options(BrickVertex PRIVATE ${BRICKVERTEX_WARNING_FLAGS})
