# BrickVertex: brick-vertex empty-space skipping for VTK's GPU volume ray caster.
#
# One build tree produces, against ParaView 5.11's bundled VTK 9.2:
#   - the VTK module BrickVertex::RenderingBrickVertex      (Rendering/)
#   - its Python package `brickvertex`                      (Module/)
#   - the ParaView plugin `BrickVertex`                     (Plugin/)
#   - the tests                                             (Testing/)
#   - an install with an exported CMake package BrickVertex (Module/)
cmake_minimum_required(VERSION 3.16)
project(BrickVertex VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# The module is a shared library (vtk_module_build follows BUILD_SHARED_LIBS).
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)
include(CTest)

option(BRICKVERTEX_BUILD_PLUGIN "Build the ParaView plugin" ON)
option(BRICKVERTEX_BUILD_VIEWER "Build the GLFW viewer" ON)

# ParaView's VTK was built for the system interpreter, not whatever python3
# comes first on PATH: find it before ParaView so VTK's Python targets resolve.
set(Python3_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "Python used by ParaView's VTK")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)

# A component list (rather than the bare package) keeps ParaView's Qt checks out.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)
# ParaView's bundled VTK, with the components the module and the tests use
# (requesting glew and opengl makes VTK find GLEW and OpenGL for their targets).
find_package(VTK REQUIRED
  PATHS "${ParaView_DIR}/vtk" NO_DEFAULT_PATH
  COMPONENTS
    CommonCore CommonDataModel CommonMath CommonSystem
    RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2
    glew opengl
    FiltersSources ImagingCore ImagingSources IOImage IOXML IOLegacy
    InteractionStyle RenderingFreeType TestingRendering)

# Warnings for this project's own code only (VTK's headers are system includes).
set(BRICKVERTEX_WARNING_FLAGS -Wall -Wextra)

set(BRICKVERTEX_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/brickvertex")
vtk_module_python_default_destination(BRICKVERTEX_PYTHON_DESTINATION)

# Relative RPATHs: the Python extension and the plugin find the module library
# both in the build tree and after `cmake --install`.
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

#------------------------------------------------------------------------------
# The VTK module. Its vtk.module lives with its sources in Rendering/ because
# vtk_module_build() adds the folder holding each vtk.module as a subdirectory.
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/vtk.module"
  REQUEST_MODULES   BrickVertex::RenderingBrickVertex
  PROVIDES_MODULES  brickvertex_modules
  ENABLE_TESTS      OFF)

vtk_module_build(
  MODULES             ${brickvertex_modules}
  PACKAGE             BrickVertex
  INSTALL_EXPORT      BrickVertex
  INSTALL_HEADERS     ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/brickvertex"
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  CMAKE_DESTINATION   "${BRICKVERTEX_CMAKE_DESTINATION}"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "0")

# Python package `brickvertex` and the exported CMake package.
add_subdirectory(Module)

#------------------------------------------------------------------------------
if (BRICKVERTEX_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    ENABLE_BY_DEFAULT ON
    PROVIDES_PLUGINS  brickvertex_plugins
    REQUIRES_MODULES  brickvertex_plugin_required_modules)
  foreach (module IN LISTS brickvertex_plugin_required_modules)
    if (NOT TARGET "${module}")
      message(FATAL_ERROR "The BrickVertex plugin needs the missing module ${module}.")
    endif ()
  endforeach ()
  paraview_plugin_build(
    RUNTIME_DESTINATION   "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION   "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY  "paraview-plugins"
    PLUGINS_FILE_NAME     "brickvertex.plugins.xml"
    INSTALL_EXPORT        BrickVertexPlugins
    CMAKE_DESTINATION     "${BRICKVERTEX_CMAKE_DESTINATION}"
    PLUGINS               ${brickvertex_plugins}
    TARGET                BrickVertex::plugins)
endif ()

#------------------------------------------------------------------------------
# brickvertex-viewer (GLFW, OpenImageIO): build/bin/brickvertex-viewer.
if (BRICKVERTEX_BUILD_VIEWER)
  add_subdirectory(Apps/Viewer)
endif ()

#------------------------------------------------------------------------------
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
