"""Helpers for the brickvertex-viewer tests (Testing/Viewer).

- run the viewer (BRICKVERTEX_VIEWER, set by CTest) and capture its output;
- parse its --info report and its --record CSV;
- regression checks of image files against Data/Baseline/ with the project's
  comparison (bv-image-compare, through bvtest), with
  BRICKVERTEX_UPDATE_BASELINES=1 rewriting the baselines on purpose;
- FNV-1a checksums computed the way VolumeInfo computes them.
"""
import csv
import os
import shutil
import subprocess
import sys

import bvtest

VIEWER = os.environ.get("BRICKVERTEX_VIEWER")


def viewer_path():
    if not VIEWER or not os.path.exists(VIEWER):
        bvtest.fail("BRICKVERTEX_VIEWER is not set or missing (run the tests through ctest)")
    return VIEWER


def run(args, cwd=None, env=None, timeout=120):
    """Run the viewer; returns the CompletedProcess (text stdout/stderr)."""
    environment = dict(os.environ)
    environment.update(env or {})
    out = subprocess.run([viewer_path()] + [str(a) for a in args], cwd=cwd, env=environment,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         timeout=timeout)
    return out


def run_ok(args, cwd=None, env=None, timeout=120):
    """Run the viewer and fail the test unless it exits with 0."""
    out = run(args, cwd, env, timeout)
    if out.returncode != 0:
        sys.stdout.write(out.stdout)
        sys.stdout.write(out.stderr.replace("ERROR:", "error:"))
        bvtest.fail("brickvertex-viewer %s exited with %d" % (" ".join(map(str, args)), out.returncode))
    return out


def info(args):
    """The viewer's --info report as a dict of strings."""
    out = run_ok(["--info"] + list(args))
    report = {}
    for line in out.stdout.splitlines():
        key, _, value = line.partition(": ")
        report[key] = value
    return report


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def fnv1a64(data):
    """FNV-1a, 64 bit, as VolumeInfo::Checksum (hex with the fnv1a64: prefix)."""
    h = 0xcbf29ce484222325
    for b in bytes(data):
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return "fnv1a64:%016x" % h


def baseline_dir():
    return os.path.join(os.environ.get("BRICKVERTEX_SOURCE_DIR", ""), "Testing", "Data", "Baseline")


def regression_file(png, name):
    """Compare the image file `png` with Data/Baseline/<name>.png (project
    limits). With BRICKVERTEX_UPDATE_BASELINES=1 the baseline is rewritten."""
    baseline = os.path.join(baseline_dir(), name + ".png")
    if os.environ.get("BRICKVERTEX_UPDATE_BASELINES") == "1":
        shutil.copyfile(png, baseline)
        print("baseline updated: %s" % baseline)
        return
    if not os.path.exists(baseline):
        bvtest.fail("baseline %s is missing (create it on purpose with "
                    "BRICKVERTEX_UPDATE_BASELINES=1, see README)" % baseline)
    result = bvtest.compare(png, baseline, bvtest.temp_path(name + ".diff.png"))
    print("%s vs %s: %s" % (name, baseline, bvtest.summary(result)))
    bvtest.check(result["passed"], "%s does not match its baseline" % name)


def temp_dir(name):
    """A fresh folder under the test temporary directory."""
    path = bvtest.temp_path(name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path
