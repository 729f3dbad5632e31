"""brickvertex-viewer's interactive loop in a visible window, driven through
the XTest extension like a user: wait for the first frame, rotate with a
mouse drag, zoom with the wheel, then keys: Right (moves the opacity window:
a new cull), s (screenshot), k (skipping off: the baseline), q (quit). Checks
the --record CSV, the screenshot and the title bar's figures."""
import ctypes
import os
import subprocess
import time

import bvtest
import viewertest

WIDTH, HEIGHT = 160, 140

x11 = ctypes.CDLL("libX11.so.6")
xtst = ctypes.CDLL("libXtst.so.6")
Window = ctypes.c_ulong
x11.XOpenDisplay.restype = ctypes.c_void_p
x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
x11.XDefaultRootWindow.restype = Window
x11.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
x11.XQueryTree.argtypes = [ctypes.c_void_p, Window, ctypes.POINTER(Window), ctypes.POINTER(Window),
                           ctypes.POINTER(ctypes.POINTER(Window)), ctypes.POINTER(ctypes.c_uint)]
x11.XFetchName.argtypes = [ctypes.c_void_p, Window, ctypes.POINTER(ctypes.c_char_p)]
x11.XFree.argtypes = [ctypes.c_void_p]
x11.XTranslateCoordinates.argtypes = [ctypes.c_void_p, Window, Window, ctypes.c_int, ctypes.c_int,
                                      ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_int),
                                      ctypes.POINTER(Window)]
x11.XStringToKeysym.restype = ctypes.c_ulong
x11.XStringToKeysym.argtypes = [ctypes.c_char_p]
x11.XKeysymToKeycode.restype = ctypes.c_ubyte
x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
x11.XSetInputFocus.argtypes = [ctypes.c_void_p, Window, ctypes.c_int, ctypes.c_ulong]
x11.XSync.argtypes = [ctypes.c_void_p, ctypes.c_int]
xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_ulong]
xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]


def open_display():
    for _ in range(40):  # XOpenDisplay fails now and then here: retry briefly
        display = x11.XOpenDisplay(None)
        if display:
            return display
        time.sleep(0.025)
    bvtest.fail("cannot open X display %r" % os.environ.get("DISPLAY"))


def find_window(display):
    """(window, x, y, title) of the top-level window titled brickvertex-viewer*."""
    root = x11.XDefaultRootWindow(display)
    root_ret, parent = Window(), Window()
    children = ctypes.POINTER(Window)()
    count = ctypes.c_uint()
    if not x11.XQueryTree(display, root, ctypes.byref(root_ret), ctypes.byref(parent),
                          ctypes.byref(children), ctypes.byref(count)):
        return None
    found = None
    for i in range(count.value):
        name = ctypes.c_char_p()
        if x11.XFetchName(display, children[i], ctypes.byref(name)) and name.value:
            title = name.value.decode(errors="replace")
            x11.XFree(name)
            if title.startswith("brickvertex-viewer"):
                x, y, child = ctypes.c_int(), ctypes.c_int(), Window()
                x11.XTranslateCoordinates(display, children[i], root, 0, 0, ctypes.byref(x),
                                          ctypes.byref(y), ctypes.byref(child))
                found = (children[i], x.value, y.value, title)
    if children:
        x11.XFree(children)
    return found


def wait_for(what, condition, timeout=60.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if viewer.poll() is not None and what != "exit":
            bvtest.fail("the viewer exited (%d) while waiting for %s" % (viewer.returncode, what))
        value = condition()
        if value:
            return value
        time.sleep(0.05)
    bvtest.fail("timed out waiting for %s" % what)


def frames():
    return viewertest.read_csv(record) if os.path.exists(record) else []


def key(name):
    code = x11.XKeysymToKeycode(display, x11.XStringToKeysym(name.encode()))
    bvtest.check(code != 0, "no keycode for %s" % name)
    xtst.XTestFakeKeyEvent(display, code, 1, 0)
    xtst.XTestFakeKeyEvent(display, code, 0, 0)
    x11.XSync(display, 0)


work = viewertest.temp_dir("ViewerInteractive")
record = os.path.join(work, "frames.csv")
display = open_display()
viewer = subprocess.Popen([viewertest.viewer_path(), "--demo", "48x48x36", "--size",
                           "%dx%d" % (WIDTH, HEIGHT), "--record", record, "--no-hud"],
                          cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
try:
    wait_for("the first frame", lambda: len(frames()) >= 1)
    window, wx, wy, title = wait_for("the window", lambda: find_window(display))
    cx, cy = wx + WIDTH // 2, wy + HEIGHT // 2
    xtst.XTestFakeMotionEvent(display, -1, cx, cy, 0)
    x11.XSync(display, 0)
    x11.XSetInputFocus(display, window, 2, 0)  # RevertToParent, CurrentTime

    # The title bar's figures.
    title = wait_for("figures in the title", lambda: (lambda t: t if t and "fps" in t[3] else None)(
        find_window(display)))[3]
    print("title: %s" % title)
    bvtest.check("bricks " in title and "cull " in title, "the title lacks figures: %r" % title)

    # Rotate: left drag across the window.
    before = len(frames())
    xtst.XTestFakeButtonEvent(display, 1, 1, 0)
    for step in range(1, 9):
        xtst.XTestFakeMotionEvent(display, -1, cx + 5 * step, cy, 20)
    xtst.XTestFakeButtonEvent(display, 1, 0, 0)
    x11.XSync(display, 0)
    wait_for("frames after the drag", lambda: len(frames()) > before)
    # Zoom: two wheel steps.
    before = len(frames())
    for _ in range(2):
        xtst.XTestFakeButtonEvent(display, 4, 1, 0)
        xtst.XTestFakeButtonEvent(display, 4, 0, 0)
    x11.XSync(display, 0)
    wait_for("frames after the wheel", lambda: len(frames()) > before)

    # Right: a new cull; s: a screenshot; k: skipping off; q: quit.
    culls = int(frames()[-1]["culls"])
    key("Right")
    wait_for("a cull after Right", lambda: int(frames()[-1]["culls"]) > culls)
    key("s")
    shot = os.path.join(work, "brickvertex-001.png")
    wait_for("the screenshot", lambda: os.path.exists(shot) and os.path.getsize(shot) > 0)
    key("k")
    wait_for("a frame without skipping", lambda: frames()[-1]["skipping"] == "0")
    key("q")
    wait_for("exit", lambda: viewer.poll() is not None, timeout=30)
finally:
    if viewer.poll() is None:
        viewer.kill()
    output = viewer.communicate()[0]
print(output.strip())
bvtest.check(viewer.returncode == 0, "the viewer exited with %d" % viewer.returncode)

rows = frames()
labels = [r["label"] for r in rows]
print("%d frames: %s" % (len(rows), ", ".join("%s(%s ms, %s/%s%s)" % (
    r["label"], round(float(r["ms"])), r["visible"], r["total"], "" if r["skipping"] == "1" else ", off")
    for r in rows)))
bvtest.check(set(labels) == {"interactive"}, "unexpected frame labels %s" % set(labels))
bvtest.check(any(r["skipping"] == "1" and r["active"] == "1" and 0 < int(r["visible"]) < int(r["total"])
                 for r in rows), "no frame skipped empty space")
result = bvtest.compare(shot, shot)
bvtest.check(result["passed"] and result["covered"] > 500, "the screenshot is empty: %s" % result)
