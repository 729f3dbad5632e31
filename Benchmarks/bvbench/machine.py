"""Facts about the machine and the software of a run."""
import os
import platform
import re
import subprocess
import time


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def git_commit(folder):
    try:
        out = subprocess.run(["git", "-C", folder, "rev-parse", "--short", "HEAD"],
                             stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        commit = out.stdout.strip()
        dirty = subprocess.run(["git", "-C", folder, "status", "--porcelain", "--untracked-files=no"],
                               stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout.strip()
        return commit + ("+changes" if dirty else "") if commit else None
    except OSError:
        return None


def mesa_version(gl_version):
    match = re.search(r"Mesa ([0-9][0-9.]*\S*)", gl_version or "")
    return match.group(1) if match else None


def facts(gl=None, source_dir=None):
    """Machine, OpenGL and software facts; `gl` is Stage.capabilities()."""
    import vtk
    gl = gl or {}
    return {
        "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
        "host_cpu": cpu_model(),
        "cpu_count": os.cpu_count(),
        "os": _os_release(),
        "kernel": platform.release(),
        "python": platform.python_version(),
        "vtk": vtk.vtkVersion.GetVTKVersion(),
        "gl_vendor": gl.get("vendor"),
        "gl_renderer": gl.get("renderer"),
        "gl_version": gl.get("version"),
        "mesa": mesa_version(gl.get("version")),
        "lp_num_threads": os.environ.get("LP_NUM_THREADS"),
        "smp_backend": os.environ.get("VTK_SMP_BACKEND_IN_USE"),
        "commit": git_commit(source_dir) if source_dir else None,
        "load_average_start": list(os.getloadavg()),
    }


def _os_release():
    try:
        with open("/etc/os-release") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    return line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    return platform.platform()
