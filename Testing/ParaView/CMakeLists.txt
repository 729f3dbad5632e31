# ParaView tests: pvbatch/pvpython scripts, one mpiexec run, one client-server
# run and one GUI run. pvtest.py (here) and ../Python/bvtest.py are their
# helpers. Labels: paraview (serial), mpi (mpiexec -n 2 pvbatch), data (reads
# ../shared/data; skips when it is absent).
find_program(PVBATCH_EXECUTABLE pvbatch REQUIRED)
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
find_program(PVSERVER_EXECUTABLE pvserver)
find_program(PARAVIEW_EXECUTABLE paraview)
find_program(MPIEXEC_EXECUTABLE NAMES mpiexec mpirun)

set(brickvertex_paraview_environment
  "PYTHONPATH=${BRICKVERTEX_PYTHONPATH}:${CMAKE_CURRENT_SOURCE_DIR}"
  # LoadDistributedPlugin('BrickVertex') finds the plugin through this file.
  "PV_PLUGIN_CONFIG_FILE=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/brickvertex.plugins.xml")

# brickvertex_add_paraview_test(<test> [BASELINE] [LABELS ...] [ENVIRONMENT ...]
#                               [COMMAND ...])
# Runs Testing/ParaView/<test>.py with pvbatch (or COMMAND followed by it).
function (brickvertex_add_paraview_test test)
  cmake_parse_arguments(PARSE_ARGV 1 arg "BASELINE" "DISPLAYS;TIMEOUT"
    "LABELS;ENVIRONMENT;COMMAND")
  if (NOT arg_COMMAND)
    set(arg_COMMAND "${PVBATCH_EXECUTABLE}")
  endif ()
  if (NOT arg_LABELS)
    set(arg_LABELS paraview)
  endif ()
  set(extra)
  if (arg_BASELINE)
    list(APPEND extra BASELINE)
  endif ()
  if (arg_DISPLAYS)
    list(APPEND extra DISPLAYS ${arg_DISPLAYS})
  endif ()
  if (arg_TIMEOUT)
    list(APPEND extra TIMEOUT ${arg_TIMEOUT})
  endif ()
  brickvertex_add_test("ParaView-${test}" ${extra}
    LABELS ${arg_LABELS}
    ENVIRONMENT ${brickvertex_paraview_environment} ${arg_ENVIRONMENT}
    COMMAND ${arg_COMMAND} "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
endfunction ()

# Loading: LoadPlugin(path) and the plugin manager's listing (name, version,
# description); LoadDistributedPlugin by name through the plugins XML, with
# nothing auto-loaded; auto-load through PV_PLUGIN_PATH and through
# PV_PLUGIN_CONFIG_FILE. (Loading a plugin ParaView has already loaded is an
# error in 5.11, "Plugin load failed: No plugin loaded yet.", so the explicit
# loads run with nothing auto-loaded.)
brickvertex_add_paraview_test(TestPluginLoad
  ENVIRONMENT "PV_PLUGIN_PATH=" "PV_PLUGIN_CONFIG_FILE=")
brickvertex_add_paraview_test(TestPluginLoadDistributed
  ENVIRONMENT "PV_PLUGIN_PATH=" "PV_PLUGIN_CONFIG_FILE=")
brickvertex_add_test(ParaView-TestPluginAutoLoadPath
  LABELS paraview
  ENVIRONMENT ${brickvertex_paraview_environment} "PV_PLUGIN_CONFIG_FILE="
  COMMAND "${PVBATCH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginAutoLoad.py")
brickvertex_add_test(ParaView-TestPluginAutoLoadConfig
  LABELS paraview
  ENVIRONMENT ${brickvertex_paraview_environment} "PV_PLUGIN_PATH="
  COMMAND "${PVBATCH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginAutoLoad.py")

# "Brick Vertex Volume" against ParaView's "Volume", serial; every setting the
# representation forwards reaches the BrickVertex mappers; state files and
# Python trace.
brickvertex_add_paraview_test(TestBrickVertexRepresentation BASELINE)
brickvertex_add_paraview_test(TestBrickVertexForwarding)
brickvertex_add_paraview_test(TestBrickVertexState)

# The same scene with mpiexec -n 2 pvbatch: one private display per rank
# (Tools/rank_display.sh picks it), OpenMPI's hwloc kept off the X displays,
# one llvmpipe thread per rank.
if (MPIEXEC_EXECUTABLE)
  set(brickvertex_mpi_environment
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "HWLOC_COMPONENTS=-gl"
    "OMPI_MCA_rmaps_base_oversubscribe=1")
  brickvertex_add_paraview_test(TestBrickVertexRepresentationMPI
    DISPLAYS 2
    LABELS mpi
    ENVIRONMENT ${brickvertex_mpi_environment}
    COMMAND "${MPIEXEC_EXECUTABLE}" -n 2 --oversubscribe -x LP_NUM_THREADS=1
            "${CMAKE_SOURCE_DIR}/Tools/rank_display.sh" "${PVBATCH_EXECUTABLE}")
  # Compared with the 1-rank baseline of the same scene.
  set_property(TEST ParaView-TestBrickVertexRepresentationMPI APPEND PROPERTY
    ENVIRONMENT "BRICKVERTEX_MPI_BASELINE=${BRICKVERTEX_BASELINE_DIR}/TestBrickVertexRepresentation.png")
endif ()

# The VTK module on its own (/usr/bin/python3): the smart-mapper front and the
# opt-in object-factory override; the override in pvbatch, off and on.
brickvertex_add_paraview_test(TestBrickVertexSmartVolumeMapper
  COMMAND "${Python3_EXECUTABLE}")
brickvertex_add_paraview_test(TestBrickVertexObjectFactory
  COMMAND "${Python3_EXECUTABLE}")
brickvertex_add_test(ParaView-TestBrickVertexObjectFactoryParaViewOff
  LABELS paraview
  ENVIRONMENT ${brickvertex_paraview_environment}
  COMMAND "${PVBATCH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBrickVertexObjectFactoryParaView.py")
brickvertex_add_test(ParaView-TestBrickVertexObjectFactoryParaViewOn
  LABELS paraview
  ENVIRONMENT ${brickvertex_paraview_environment} "BRICKVERTEX_GPU_MAPPER_OVERRIDE=1"
  COMMAND "${PVBATCH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBrickVertexObjectFactoryParaView.py")

# A real scan from ../shared/data (skips with CTest's skip code when absent).
brickvertex_add_paraview_test(TestBrickVertexRepresentationRealData
  LABELS paraview data)

# Client-server: pvserver (first display) and pvpython --url (second one);
# information properties read from the client. And with mpiexec -n 2
# pvserver (a display per rank, one for the client).
if (PVSERVER_EXECUTABLE)
  brickvertex_add_paraview_test(TestBrickVertexClientServer
    DISPLAYS 2
    COMMAND "${Python3_EXECUTABLE}")
  if (MPIEXEC_EXECUTABLE)
    brickvertex_add_test(ParaView-TestBrickVertexClientServerMPI
      DISPLAYS 3
      LABELS mpi
      ENVIRONMENT ${brickvertex_paraview_environment} ${brickvertex_mpi_environment}
                  "BRICKVERTEX_SERVER_RANKS=2" "MPIEXEC=${MPIEXEC_EXECUTABLE}"
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBrickVertexClientServer.py")
  endif ()
endif ()

# The GUI: paraview --script under Xvfb, auto-loaded and loaded as Tools >
# Manage Plugins does.
if (PARAVIEW_EXECUTABLE)
  brickvertex_add_paraview_test(TestBrickVertexGUI
    COMMAND "${Python3_EXECUTABLE}")
endif ()
