# Test harness. Every test runs on private Xvfb displays (Tools/virtual_display.py),
# every image comparison goes through Support/bvImageCompare (OpenImageIO) with
# the project's limits, and baselines are plain PNGs in Data/Baseline/.
#
# Labels: cxx, python, paraview, mpi, data (reads ../shared/data), image, viewer, bench,
# variant, install, fuzz, vtkscenes, extremes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(X11 REQUIRED)

set(BRICKVERTEX_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(BRICKVERTEX_TEST_TEMP_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${BRICKVERTEX_TEST_TEMP_DIR}")
get_filename_component(BRICKVERTEX_DEFAULT_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(BRICKVERTEX_DATA_DIR "${BRICKVERTEX_DEFAULT_DATA_DIR}" CACHE PATH
  "Folder of the shared real data sets (tests skip when it is absent)")
set(BRICKVERTEX_PYTHONPATH
  "${CMAKE_BINARY_DIR}/${BRICKVERTEX_PYTHON_DESTINATION}:${CMAKE_CURRENT_SOURCE_DIR}/Python:${CMAKE_CURRENT_SOURCE_DIR}/Fuzz")
set(BRICKVERTEX_PLUGIN_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/BrickVertex")

# Runs a command on private displays: brickvertex_display(<var> [N]).
set(BRICKVERTEX_DISPLAY_COMMAND
  "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Tools/virtual_display.py")

set(BRICKVERTEX_TEST_ENVIRONMENT
  "BRICKVERTEX_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "BRICKVERTEX_BINARY_DIR=${CMAKE_BINARY_DIR}"
  "BRICKVERTEX_DATA_DIR=${BRICKVERTEX_DATA_DIR}"
  "BRICKVERTEX_IMAGE_COMPARE=$<TARGET_FILE:bv-image-compare>"
  "PYTHONPATH=${BRICKVERTEX_PYTHONPATH}"
  "PV_PLUGIN_PATH=${BRICKVERTEX_PLUGIN_DIR}"
  "VTK_SMP_BACKEND_IN_USE=STDThread"
  # Two tests run at once on two cores: one llvmpipe thread each.
  "LP_NUM_THREADS=1")
if (BRICKVERTEX_BUILD_PLUGIN)
  list(APPEND BRICKVERTEX_TEST_ENVIRONMENT "BRICKVERTEX_PLUGIN=$<TARGET_FILE:BrickVertex>")
endif ()
# Tests set XDG_CACHE_HOME (above); Mesa's shader cache stays in ~/.cache.
set(BRICKVERTEX_MESA_CACHE "")
if (DEFINED ENV{HOME})
  set(BRICKVERTEX_MESA_CACHE "MESA_SHADER_CACHE_DIR=$ENV{HOME}/.cache")
endif ()

# brickvertex_add_test(<name> LABELS ... [DISPLAYS n] [BASELINE] [TEMP_SUBDIR d]
#                      COMMAND ...)
# Registers <name> running COMMAND on its own display(s); with BASELINE the
# arguments "-V Data/Baseline/<name>.png" are appended, and always "-T <tmp>"
# (<tmp>/<d> with TEMP_SUBDIR: a test that runs a suite again under another
# configuration writes its images apart, since both may run at once).
function (brickvertex_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "BASELINE" "DISPLAYS;TIMEOUT;TEMP_SUBDIR"
    "LABELS;COMMAND;ENVIRONMENT")
  if (NOT arg_DISPLAYS)
    set(arg_DISPLAYS 1)
  endif ()
  if (NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif ()
  set(temp "${BRICKVERTEX_TEST_TEMP_DIR}")
  if (arg_TEMP_SUBDIR)
    set(temp "${temp}/${arg_TEMP_SUBDIR}")
    file(MAKE_DIRECTORY "${temp}")
  endif ()
  set(extra -T "${temp}")
  if (arg_BASELINE)
    string(REGEX REPLACE "^[A-Za-z]+-" "" baseline_name "${name}")
    list(APPEND extra -V "${BRICKVERTEX_BASELINE_DIR}/${baseline_name}.png")
  endif ()
  add_test(NAME "${name}"
    COMMAND ${BRICKVERTEX_DISPLAY_COMMAND} --displays ${arg_DISPLAYS} -- ${arg_COMMAND} ${extra})
  # The cost model's device memory (vtkBrickCostCache) of each test in a
  # cache folder of its own, never the user's; Mesa's shader cache where it
  # would be anyway.
  set(cache_home "${BRICKVERTEX_TEST_TEMP_DIR}/cache/${name}")
  set_tests_properties("${name}" PROPERTIES
    LABELS "${arg_LABELS}"
    SKIP_RETURN_CODE 125
    TIMEOUT ${arg_TIMEOUT}
    ENVIRONMENT "${BRICKVERTEX_TEST_ENVIRONMENT};XDG_CACHE_HOME=${cache_home};${BRICKVERTEX_MESA_CACHE};${arg_ENVIRONMENT}"
    # Any VTK error or warning a test did not capture (bvtest.VTKOutput) fails it.
    FAIL_REGULAR_EXPRESSION "ERROR:;Segmentation fault;Error in cache state; ERR\\|; WARN\\|")
endfunction ()

add_subdirectory(Support)
add_subdirectory(Cxx)
add_subdirectory(Python)
if (BRICKVERTEX_BUILD_PLUGIN)
  add_subdirectory(ParaView)
endif ()
if (BRICKVERTEX_BUILD_VIEWER)
  add_subdirectory(Viewer)
endif ()
add_subdirectory(Benchmarks)
add_subdirectory(Fuzz)

# cmake --install into a fresh prefix, then a separate project built against
# it with find_package(BrickVertex), and the installed Python package.
brickvertex_add_test(Install-FindPackage LABELS install TIMEOUT 600
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Install/TestInstall.sh" "${CMAKE_BINARY_DIR}"
    "${BRICKVERTEX_TEST_TEMP_DIR}")
