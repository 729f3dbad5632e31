# How the module is packaged for its users:
#   - the Python package `brickvertex` (VTK's wrapping plus the __init__.py it
#     does not generate), importable from /usr/bin/python3 after `import vtk`;
#   - the CMake package BrickVertex, so that another VTK project can
#     find_package(BrickVertex) and link BrickVertex::RenderingBrickVertex.

vtk_module_wrap_python(
  MODULES             ${brickvertex_modules}
  TARGET              BrickVertex::Python
  PYTHON_PACKAGE      brickvertex
  MODULE_DESTINATION  "${BRICKVERTEX_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${BRICKVERTEX_CMAKE_DESTINATION}"
  INSTALL_EXPORT      BrickVertexPython
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)

# __init__.py: import the wrapped VTK modules this one depends on first, so
# that their classes are known when ours are loaded.
set(python_deps)
foreach (module IN LISTS brickvertex_modules)
  get_property(module_depends GLOBAL PROPERTY "_vtk_module_${module}_depends")
  foreach (dep IN LISTS module_depends)
    if (dep MATCHES "^VTK::(.+)$")
      list(APPEND python_deps "vtkmodules.vtk${CMAKE_MATCH_1}")
    endif ()
  endforeach ()
endforeach ()
list(REMOVE_DUPLICATES python_deps)
list(JOIN python_deps "\nimport " BRICKVERTEX_PYTHON_DEPENDENCY_IMPORTS)
set(BRICKVERTEX_PYTHON_DEPENDENCY_IMPORTS "import ${BRICKVERTEX_PYTHON_DEPENDENCY_IMPORTS}")
set(init_py "${CMAKE_BINARY_DIR}/${BRICKVERTEX_PYTHON_DESTINATION}/brickvertex/__init__.py")
configure_file(__init__.py.in "${init_py}" @ONLY)
install(FILES "${init_py}" DESTINATION "${BRICKVERTEX_PYTHON_DESTINATION}/brickvertex")

# find_package(BrickVertex): finds ParaView's VTK, then imports our targets.
include(CMakePackageConfigHelpers)
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${BRICKVERTEX_CMAKE_DESTINATION}"
  FILE_NAME         "BrickVertex-vtk-module-find-packages.cmake"
  MODULES           ${brickvertex_modules})
configure_package_config_file(BrickVertexConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${BRICKVERTEX_CMAKE_DESTINATION}/BrickVertexConfig.cmake"
  INSTALL_DESTINATION "${BRICKVERTEX_CMAKE_DESTINATION}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${BRICKVERTEX_CMAKE_DESTINATION}/BrickVertexConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${BRICKVERTEX_CMAKE_DESTINATION}/BrickVertexConfig.cmake"
  "${CMAKE_BINARY_DIR}/${BRICKVERTEX_CMAKE_DESTINATION}/BrickVertexConfigVersion.cmake"
  DESTINATION "${BRICKVERTEX_CMAKE_DESTINATION}")
