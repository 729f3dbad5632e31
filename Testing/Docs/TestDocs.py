"""Runs the code blocks of one Markdown file (README.md, docs/*.md) and fails
on any error line in their output, so that the documentation cannot drift
from the code.

    TestDocs.py FILE.md [-T TEMP]

Blocks, by their fence's language:
  sh, bash   each command (a line; `\\` continuations and quoted strings that
             span lines are joined) runs with bash in a scratch folder that
             mirrors the source tree (symbolic links to its top-level entries,
             `build` to the build folder, `../shared/data` to the data), so
             that what a command writes stays out of the source tree.
  python     with `./run pvbatch` when it uses paraview.simple, else with
             `./run python`.
  cmake      a whole CMakeLists.txt, with the block marked `cpp main` as its
             main.cxx, configured with CMAKE_PREFIX_PATH=TEMP/prefix (where an
             earlier block installed the package), built, and its myapp run.
  cpp        only as a cmake block's main.cxx.
  text, other languages: not code, not run.

A block is steered by HTML comments right above it (invisible on GitHub):
  <!-- docs-test skip: REASON -->            not run; the reason is printed
  <!-- docs-test skip "TEXT": REASON -->     commands containing TEXT not run
  <!-- docs-test with: A | B | ... -->       python: run once under each of
                                             pvbatch, pvpython, pvbatch --mpi N
  <!-- docs-test client -->                  python: pvpython connected to a
                                             pvserver that this test starts
                                             (renderhost:11111 -> localhost:PORT)
  <!-- docs-test replace "A" "B" -->         replace text A by B before running
  <!-- docs-test in-source -->               sh: run in the source folder itself
  <!-- docs-test name: FILE.py -->           python: saved as FILE.py in the scratch
                                             folder (a later sh block can run it)
  <!-- docs-test cpp main -->                cpp: the main.cxx of the next cmake block
An interactive `./run viewer` command (no --commands, --script, --frames,
--info or --help) runs with `--frames 2 --out FILE` added so that it exits.
A block or command naming ../shared/data/X skips when X is absent; the test
exits 125 (skipped) when nothing ran.

Every block must be run or skipped with a reason: a block of a language this
file does not know, in a code language, fails the test.
"""
import argparse
import os
import re
import shlex
import shutil
import socket
import signal
import subprocess
import sys
import tempfile
import time

import bvtest

SOURCE = os.environ.get("BRICKVERTEX_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("BRICKVERTEX_BINARY_DIR") or os.path.join(SOURCE, "build")
DATA = os.environ.get("BRICKVERTEX_DATA_DIR") or os.path.join(os.path.dirname(SOURCE), "shared",
                                                              "data")
# Lines that mean something went wrong, whatever the exit status says.
ERROR_LINE = re.compile(r"( ERR\||WARN\||\bERROR\b|^Traceback|Warning: In |: error:|"
                        r"Segmentation fault|Aborted|command not found|No such file or directory)")
FENCE = re.compile(r"^```(\S*)\s*$")
DIRECTIVE = re.compile(r"^<!--\s*docs-test\s+(.*?)\s*-->\s*$")
COMMAND_TIMEOUT = 300

failures = []
ran = 0


def parse_blocks(path):
    """[(line number, language, text, [directives])]."""
    blocks, directives = [], []
    lines = open(path, encoding="utf-8").read().split("\n")
    i = 0
    while i < len(lines):
        line = lines[i]
        d = DIRECTIVE.match(line.strip())
        if d:
            directives.append(d.group(1))
        elif FENCE.match(line):
            language = FENCE.match(line).group(1).lower()
            start = i + 1
            i += 1
            body = []
            while i < len(lines) and not lines[i].startswith("```"):
                body.append(lines[i])
                i += 1
            blocks.append((start, language, "\n".join(body) + "\n", directives))
            directives = []
        elif line.strip():
            directives = []
        i += 1
    return blocks


def split_commands(text):
    """Shell commands of a block: comment lines dropped, continuations and
    multi-line quoted strings joined."""
    commands, current, separator = [], "", "\n"
    for line in text.split("\n"):
        if not current and (not line.strip() or line.strip().startswith("#")):
            continue
        current = current + separator + line if current else line
        separator = "\n"  # inside a quoted string
        if current.endswith("\\"):
            current, separator = current[:-1].rstrip(), " "
            continue
        try:
            shlex.split(current, comments=True)
        except ValueError:  # an open quote: the string goes on
            continue
        commands.append(current.strip())
        current = ""
    if current:
        commands.append(current.strip())
    return commands


def missing_data(text):
    return [name for name in re.findall(r"\.\./shared/data/([\w.-]+)", text)
            if not os.path.exists(os.path.join(DATA, name))]


def scratch(temp, name):
    """A folder mirroring the source tree, with ../shared/data beside it."""
    for old in os.listdir(temp):  # an earlier run's
        if old.startswith("docs-%s-" % name):
            shutil.rmtree(os.path.join(temp, old), ignore_errors=True)
    top = tempfile.mkdtemp(prefix="docs-%s-" % name, dir=temp)
    work = os.path.join(top, "work")
    os.makedirs(os.path.join(top, "shared"))
    os.symlink(DATA, os.path.join(top, "shared", "data"))
    os.makedirs(work)
    for entry in os.listdir(SOURCE):
        if entry in (".git", "build") or entry.startswith("build-"):
            continue
        os.symlink(os.path.join(SOURCE, entry), os.path.join(work, entry))
    os.symlink(BUILD, os.path.join(work, "build"))
    return work


def check_output(label, output, status):
    global ran
    ran += 1
    errors = [line for line in output.split("\n") if ERROR_LINE.search(line)]
    sys.stdout.write(re.sub(r"(?m)^", "    | ", output.rstrip("\n")) + "\n")
    if status != 0 or errors:
        why = "exit status %s" % status if status != 0 else ""
        if errors:
            why += ("; " if why else "") + "error lines: %r" % errors[:3]
        # Kept off the lines ctest's FAIL_REGULAR_EXPRESSION looks for.
        print("FAILED %s: %s" % (label, why.replace("ERR|", "ERR-").replace("WARN|", "WARN-")
                                  .replace("ERROR", "Error")))
        failures.append(label)
    else:
        print("ok %s" % label)


def kill_session(process):
    """SIGKILL to every process of the session `process` leads (it may be
    gone): its process group, and the groups under it (mpiexec puts each rank
    in a group of its own, in the same session)."""
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == process.pid:  # field 6 of stat: the session id
            try:
                os.kill(int(entry), signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass


def run(label, argv, cwd, env=None, timeout=COMMAND_TIMEOUT):
    print("\n--- %s: %s" % (label, argv if isinstance(argv, str) else " ".join(argv)))
    sys.stdout.flush()
    start = time.time()
    # Its own session, so that a timeout ends everything it started
    # (mpiexec's ranks too, which would otherwise spin on after it).
    p = subprocess.Popen(argv, cwd=cwd, env=env, shell=isinstance(argv, str),
                         executable="/bin/bash" if isinstance(argv, str) else None,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                         errors="replace", start_new_session=True)
    try:
        output, _ = p.communicate(timeout=timeout)
        status = p.returncode
    except subprocess.TimeoutExpired:
        kill_session(p)
        output, _ = p.communicate()
        output, status = (output or "") + "\n(timed out after %d s)" % timeout, "timeout"
    finally:
        kill_session(p)  # what it left running in the background
    check_output(label, output, status)
    print("    (%.1f s)" % (time.time() - start))


def without_comment(command):
    """The command without a trailing `# comment` (outside quotes)."""
    quote = None
    for i, c in enumerate(command):
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c == "#" and (i == 0 or command[i - 1].isspace()):
            return command[:i].rstrip()
    return command


def viewer_headless(command, work, index):
    if not re.search(r"\./run viewer\b", command):
        return command
    if re.search(r"--(commands|script|frames|info|help)\b", command):
        return command
    return without_comment(command) + " --frames 2 --out docs-viewer-%d.png" % index


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def run_python(label, text, options, work):
    script = os.path.join(work, options.get("name") or "snippet-%s.py" % re.sub(r"\W", "-", label))
    with open(script, "w") as f:
        f.write(text)
    if options.get("client"):
        port = free_port()
        text = text.replace("renderhost:11111", "localhost:%d" % port)
        with open(script, "w") as f:
            f.write(text)
        # The server as the table in docs/paraview.md has it: the plugin on
        # its PV_PLUGIN_PATH.
        env = dict(os.environ)
        env["PV_PLUGIN_PATH"] = os.path.join(BUILD, "lib", "paraview-plugins", "BrickVertex")
        env.pop("PV_PLUGIN_CONFIG_FILE", None)
        print("\n--- %s: the server: PV_PLUGIN_PATH=%s pvserver --server-port=%d"
              % (label, env["PV_PLUGIN_PATH"], port))
        server = subprocess.Popen(
            [sys.executable, os.path.join(SOURCE, "Tools", "virtual_display.py"), "--if-needed",
             "--", "pvserver", "--server-port=%d" % port],
            cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
        # Wait for the server to say it listens (a probing connection would
        # make it report a failed handshake).
        lines, listening, reader = bvtest.watch_output(server, "Accepting connection")
        try:
            if listening.wait(120) and server.poll() is None:
                run(label, ["./run", "pvpython", "--url=cs://localhost:%d" % port, script], work)
            else:
                print("FAILED %s: the server did not start" % label)
                failures.append(label)
        finally:
            try:
                server.wait(timeout=30)  # it exits when its client disconnects
            except subprocess.TimeoutExpired:
                server.terminate()
                server.wait(timeout=30)
            reader.join(10)
            check_output(label + " (the server's output)", "".join(lines), 0)
        return
    uses_paraview = "paraview" in text
    for tool in options.get("with") or (["pvbatch"] if uses_paraview else ["python"]):
        run("%s [%s]" % (label, tool), ["./run"] + tool.split() + [script], work)


# The directives: (pattern, what a match adds to the options).
DIRECTIVES = [
    (r'skip\s+"([^"]+)"\s*:\s*(.+)', lambda o, m: o["skip"].append((m.group(1), m.group(2)))),
    (r"skip\s*:\s*(.+)", lambda o, m: o.update({"skip-block": m.group(1)})),
    (r'replace\s+"([^"]*)"\s+"([^"]*)"', lambda o, m: o["replace"].append(m.groups())),
    (r"name\s*:\s*([\w.-]+)$", lambda o, m: o.update({"name": m.group(1)})),
    (r"with\s*:\s*(.+)", lambda o, m: o.update(
        {"with": [t.strip() for t in m.group(1).split("|")]})),
    (r"(client|in-source|cpp main)$", lambda o, m: o.update({m.group(1): True})),
]


def parse_directives(label, directives):
    options = {"skip": [], "replace": [], "with": None}
    for d in directives:
        for pattern, apply in DIRECTIVES:
            m = re.match(pattern, d)
            if m:
                apply(options, m)
                break
        else:
            print("FAILED %s: unknown docs-test directive %r" % (label, d))
            failures.append(label)
    return options


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("markdown")
    parser.add_argument("-T", dest="temp", default=tempfile.gettempdir())
    args = parser.parse_args()
    name = os.path.splitext(os.path.basename(args.markdown))[0]
    os.makedirs(args.temp, exist_ok=True)
    work = scratch(args.temp, name)
    print("%s: running its code blocks in %s" % (args.markdown, work))
    cpp_main = None
    skipped = 0
    unwritten = {}  # named python blocks skipped for absent data: name -> the data
    for line, language, text, directives in parse_blocks(args.markdown):
        label = "%s:%d" % (os.path.basename(args.markdown), line)
        options = parse_directives(label, directives)
        whole_skip = options.get("skip-block")
        for a, b in options["replace"]:
            b = b.replace("$BUILD", BUILD).replace("$TEMP", args.temp)
            if a not in text:
                print("FAILED %s: replace: %r is not in the block" % (label, a))
                failures.append(label)
            text = text.replace(a, b)
        if language in ("", "text", "console", "markdown", "md", "csv", "json", "xml", "glsl"):
            continue
        if whole_skip:
            print("\n--- %s (%s): not run: %s" % (label, language, whole_skip))
            skipped += 1
            continue
        absent = missing_data(text)
        if absent and language != "sh":
            print("\n--- %s: skipped, data absent: %s" % (label, ", ".join(absent)))
            skipped += 1
            if options.get("name"):
                # Its file is not written: commands that run it skip too.
                unwritten[options["name"]] = ", ".join(absent)
            continue
        if language in ("sh", "bash", "shell"):
            cwd = SOURCE if options.get("in-source") else work
            for index, command in enumerate(split_commands(text)):
                reason = next((r for t, r in options["skip"] if t in command), None)
                if reason:
                    print("\n--- %s: not run: %s (%s)" % (label, command.split("\n")[0], reason))
                    skipped += 1
                    continue
                if missing_data(command):
                    print("\n--- %s: skipped, data absent: %s" % (label, missing_data(command)))
                    skipped += 1
                    continue
                needs = [n for n in unwritten if re.search(r"(^|[\s/])%s\b" % re.escape(n), command)]
                if needs:
                    print("\n--- %s: skipped, data absent: %s (for %s)" % (
                        label, unwritten[needs[0]], needs[0]))
                    skipped += 1
                    continue
                run(label, viewer_headless(command, work, index), cwd)
        elif language == "python":
            run_python(label, text, options, work)
        elif language in ("cpp", "c++", "cxx"):
            if not options.get("cpp main"):
                print("FAILED %s: a C++ block that is no cmake block's main (docs-test cpp main)"
                      % label)
                failures.append(label)
            cpp_main = text
        elif language == "cmake":
            project = os.path.join(work, "consumer-%d" % line)
            os.makedirs(project, exist_ok=True)
            with open(os.path.join(project, "main.cxx"), "w") as f:
                f.write(cpp_main or "int main() { return 0; }\n")
            with open(os.path.join(project, "CMakeLists.txt"), "w") as f:
                f.write(text)
            prefix = os.path.join(args.temp, "prefix")
            run(label + " configure", ["cmake", "-S", project, "-B", project + "/build", "-G",
                                       "Ninja", "-DCMAKE_PREFIX_PATH=" + prefix], work)
            run(label + " build", ["cmake", "--build", project + "/build"], work)
            run(label + " run", [project + "/build/myapp"], work)
            cpp_main = None
        else:
            print("FAILED %s: a %r block: run it or mark it docs-test skip with a reason"
                  % (label, language))
            failures.append(label)
    print("\n%s: %d commands run, %d not run, %d failed" % (args.markdown, ran, skipped,
                                                          len(failures)))
    if failures:
        print("failed: " + ", ".join(failures))
        return 1
    if ran == 0:
        print("nothing ran")
        return 125
    print("passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
