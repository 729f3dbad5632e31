#!/usr/bin/python3
"""Run a command on private Xvfb displays.

    virtual_display.py [--displays N] [--if-needed] [--screen WxHxD] -- COMMAND...

Starts N Xvfb servers of its own (display numbers >= 10), runs COMMAND with
DISPLAY set to the first and BRICKVERTEX_DISPLAYS listing all of them (for MPI
ranks, see Tools/rank_display.sh), then stops the servers and exits with the
command's status.

Why private displays: on these machines XOpenDisplay fails intermittently when
several clients connect to one X server in quick succession (measured here:
about 5% of connections with three clients in a tight loop, none with one), and
VTK aborts the process when its own XOpenDisplay fails. A display nobody else
uses removes the contention by design, so concurrent tests and MPI ranks never
share one.

Readiness is signalled by Xvfb itself (it sends SIGUSR1 to its parent when it
starts with SIGUSR1 ignored), so no probing connection is made.
"""

import argparse
import os
import signal
import subprocess
import sys
import time

FIRST_DISPLAY = 10
LAST_DISPLAY = 999
START_TIMEOUT_S = 20.0


class XvfbError(RuntimeError):
    pass


_ready = False


def _on_ready(signum, frame):
    global _ready
    _ready = True


def _ignore_sigusr1():
    # Xvfb signals readiness to its parent only if it inherits SIGUSR1 ignored.
    signal.signal(signal.SIGUSR1, signal.SIG_IGN)
    os.setpgrp()


def start_xvfb(screen, first=FIRST_DISPLAY):
    """Start one Xvfb on the first free display number >= first.

    Returns (display_number, process)."""
    global _ready
    signal.signal(signal.SIGUSR1, _on_ready)
    number = first
    while number <= LAST_DISPLAY:
        # A live lock file means the display is taken; Xvfb itself removes
        # stale locks of dead servers, so only skip locks of live processes.
        lock = "/tmp/.X%d-lock" % number
        if os.path.exists(lock) and _lock_is_live(lock):
            number += 1
            continue
        _ready = False
        proc = subprocess.Popen(
            ["Xvfb", ":%d" % number, "-screen", "0", screen, "-nolisten", "tcp",
             "-noreset"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE, preexec_fn=_ignore_sigusr1)
        deadline = time.monotonic() + START_TIMEOUT_S
        while not _ready and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.005)
        if _ready:
            proc.stderr.close()
            return number, proc
        if proc.poll() is None:
            proc.kill()
            proc.wait()
            raise XvfbError("Xvfb :%d did not become ready in %.0f s" % (number, START_TIMEOUT_S))
        err = proc.stderr.read().decode(errors="replace")
        proc.stderr.close()
        if "already active" in err or "Cannot establish any listening sockets" in err \
                or "server already running" in err:
            number += 1  # lost a race for this number: take the next one
            continue
        raise XvfbError("Xvfb :%d failed to start:\n%s" % (number, err.strip()))
    raise XvfbError("no free X display number in [%d, %d]" % (first, LAST_DISPLAY))


def _lock_is_live(lock):
    try:
        with open(lock) as f:
            pid = int(f.read().strip())
        os.kill(pid, 0)
        return True
    except (OSError, ValueError):
        return False


def stop(procs):
    for proc in procs:
        if proc.poll() is None:
            proc.terminate()
    for proc in procs:
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--displays", type=int, default=1, help="number of displays (default 1)")
    parser.add_argument("--screen", default="1280x1024x24", help="Xvfb screen (default 1280x1024x24)")
    parser.add_argument("--if-needed", action="store_true",
                        help="use the current DISPLAY if one is set")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args(argv)
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no command given")

    env = dict(os.environ)
    if args.if_needed and env.get("DISPLAY"):
        env.setdefault("BRICKVERTEX_DISPLAYS", env["DISPLAY"])
        os.execvpe(command[0], command, env)

    procs, numbers = [], []
    try:
        next_number = FIRST_DISPLAY
        for _ in range(max(1, args.displays)):
            number, proc = start_xvfb(args.screen, next_number)
            procs.append(proc)
            numbers.append(number)
            next_number = number + 1
    except XvfbError as e:
        stop(procs)
        print("virtual_display: %s" % e, file=sys.stderr)
        return 2

    env["DISPLAY"] = ":%d" % numbers[0]
    env["BRICKVERTEX_DISPLAYS"] = " ".join(":%d" % n for n in numbers)
    # OpenMPI's hwloc probes displays :0-:9 at every start; it needs none of them.
    env.setdefault("HWLOC_COMPONENTS", "-gl")
    child = subprocess.Popen(command, env=env)

    def forward(signum, frame):
        if child.poll() is None:
            child.send_signal(signum)

    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, forward)
    try:
        status = child.wait()
    finally:
        stop(procs)
    return status if status >= 0 else 128 - status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
