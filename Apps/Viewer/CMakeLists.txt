# brickvertex-viewer: a GLFW window with VTK rendering into it through
# vtkGenericOpenGLRenderWindow, OpenImageIO for slice stacks and screenshots,
# and a scripted headless mode (see README, "Viewer").
#
# Everything but main() is the static library bvViewerCore, one job per file:
#   ViewerOptions           the command line
#   VolumeReader            file (or folder, or nothing) -> vtkImageData
#   SliceStackReader        TIFF stacks and folders of slice images (OpenImageIO)
#   VolumeInfo              the --info report (voxel checksum, spacing, origin)
#   TransferFunctionWindow  the opacity window model and its presets
#   VolumeClassifier        the default ("auto") window: background, soft, dense from the histogram
#   CameraFraming           the camera that frames the visible bricks, centred
#   CommandInterpreter      the script language (parsing, help)
#   KeyBindings             keys -> commands
#   FrameRecorder           per-frame figures, frames/s, the --record CSV
#   ImageWriter             screenshots (OpenImageIO)
#   GLFWRenderWindow        the GLFW window/context and the VTK window glue
#   ViewerScene             the VTK scene: volume, brick wireframe, entry/exit view, HUD
#   Viewer                  the application: runs commands, the loops
find_package(glfw3 3.3 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

set(vtk_modules
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath
  VTK::ImagingCore VTK::IOImage VTK::IOXML VTK::InteractionStyle
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)

add_library(bvViewerCore STATIC
  CameraFraming.cxx
  CommandInterpreter.cxx
  FrameRecorder.cxx
  GLFWRenderWindow.cxx
  ImageWriter.cxx
  KeyBindings.cxx
  SliceStackReader.cxx
  TransferFunctionWindow.cxx
  Viewer.cxx
  ViewerOptions.cxx
  ViewerScene.cxx
  VolumeClassifier.cxx
  VolumeInfo.cxx
  VolumeReader.cxx)
target_include_directories(bvViewerCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(bvViewerCore
  PUBLIC  BrickVertex::RenderingBrickVertex ${vtk_modules}
  PRIVATE PkgConfig::OIIO glfw)
target_compile_options(bvViewerCore PRIVATE ${BRICKVERTEX_WARNING_FLAGS})
vtk_module_autoinit(TARGETS bvViewerCore MODULES ${vtk_modules})

add_executable(brickvertex-viewer main.cxx)
target_link_libraries(brickvertex-viewer PRIVATE bvViewerCore)
target_compile_options(brickvertex-viewer PRIVATE ${BRICKVERTEX_WARNING_FLAGS})
vtk_module_autoinit(TARGETS brickvertex-viewer MODULES ${vtk_modules})
set_target_properties(brickvertex-viewer PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
install(TARGETS brickvertex-viewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
