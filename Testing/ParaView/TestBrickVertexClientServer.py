"""Client-server mode: pvserver renders, pvpython --url connects to it.

Run with /usr/bin/python3 on private displays, one per server rank and one
for the client: starts `pvserver --server-port=P` (with
BRICKVERTEX_SERVER_RANKS=N > 1: `mpiexec -n N pvserver`, each rank on its own
display through Tools/rank_display.sh) with nothing auto-loaded, then runs
TestBrickVertexClientServerClient.py in `pvpython --url cs://localhost:P`,
which loads the plugin on both sides, renders "Brick Vertex Volume" on the
server and reads its information properties from the client. Exit status:
the client's."""
import os
import socket
import subprocess
import sys
import time

import bvtest

HERE = os.path.dirname(os.path.abspath(__file__))
TIMEOUT_S = 240


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


ranks = int(os.environ.get("BRICKVERTEX_SERVER_RANKS", "1"))
displays = os.environ.get("BRICKVERTEX_DISPLAYS", os.environ.get("DISPLAY", "")).split()
bvtest.check(len(displays) > ranks, "need %d displays, got %s" % (ranks + 1, displays))
server_displays, client_display = displays[:ranks], displays[-1]

env = dict(os.environ)
# Nothing auto-loaded on either side: the client loads the plugin explicitly.
env["PV_PLUGIN_PATH"] = ""
env["PV_PLUGIN_CONFIG_FILE"] = ""

port = free_port()
command = ["pvserver", "--server-port=%d" % port]
if ranks > 1:
    command = [os.environ.get("MPIEXEC", "mpiexec"), "-n", str(ranks), "--oversubscribe", "-x",
               "LP_NUM_THREADS=1", os.path.join(os.environ["BRICKVERTEX_SOURCE_DIR"], "Tools",
                                                "rank_display.sh")] + command
server = subprocess.Popen(command, env=dict(env, DISPLAY=server_displays[0],
                                            BRICKVERTEX_DISPLAYS=" ".join(server_displays)),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
server_log, ready, reader = bvtest.watch_output(server, "Accepting connection")
if not ready.wait(60) or server.poll() is not None:
    server.kill()
    bvtest.fail("pvserver did not start:\n%s" % "".join(server_log))
print("pvserver (%d rank(s)) listening on port %d (displays %s)" % (ranks, port,
                                                                   " ".join(server_displays)))

client = subprocess.run(["pvpython", "--force-offscreen-rendering", "--url=cs://localhost:%d" % port,
                         os.path.join(HERE, "TestBrickVertexClientServerClient.py")] + sys.argv[1:],
                        env=dict(env, DISPLAY=client_display), timeout=TIMEOUT_S)
try:
    server.wait(timeout=30)  # the server exits when its client disconnects
except subprocess.TimeoutExpired:
    server.kill()
    server.wait()
reader.join(5)
print("pvserver output:\n" + "".join("  " + line for line in server_log))
sys.exit(client.returncode)
