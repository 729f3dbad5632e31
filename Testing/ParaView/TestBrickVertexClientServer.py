"""Client-server mode: pvserver renders, pvpython --url connects to it.

Run with /usr/bin/python3 on two private displays (one for the server, one
for the client): starts `pvserver --server-port=P` with nothing auto-loaded,
then runs TestBrickVertexClientServerClient.py in `pvpython --url
cs://localhost:P`, which loads the plugin on both sides, renders "Brick
Vertex Volume" on the server and reads its information properties from the
client. Exit status: the client's."""
import os
import socket
import subprocess
import sys
import threading
import time

import bvtest

HERE = os.path.dirname(os.path.abspath(__file__))
TIMEOUT_S = 240


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


displays = os.environ.get("BRICKVERTEX_DISPLAYS", os.environ.get("DISPLAY", "")).split()
bvtest.check(displays, "no X display")
server_display, client_display = displays[0], displays[-1]

env = dict(os.environ)
# Nothing auto-loaded on either side: the client loads the plugin explicitly.
env["PV_PLUGIN_PATH"] = ""
env["PV_PLUGIN_CONFIG_FILE"] = ""

port = free_port()
server = subprocess.Popen(["pvserver", "--server-port=%d" % port, "--displays=%s" % server_display],
                          env=dict(env, DISPLAY=server_display), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
ready = threading.Event()
server_log = []


def read_server():
    for line in server.stdout:
        server_log.append(line)
        if "Accepting connection" in line:
            ready.set()
    ready.set()


reader = threading.Thread(target=read_server, daemon=True)
reader.start()
if not ready.wait(60) or server.poll() is not None:
    server.kill()
    bvtest.fail("pvserver did not start:\n%s" % "".join(server_log))
print("pvserver listening on port %d (DISPLAY %s)" % (port, server_display))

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
