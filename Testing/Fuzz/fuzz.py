#!/usr/bin/python3
"""./run fuzz: differential scenes, VTK's GPU ray caster against BrickVertex's.

    ./run fuzz [--seed S] [--cases N] [--jobs J] [--out DIR] [--no-shrink]
               [--shrink-renders K] [--max-shrinks M] [--timeout SEC] [--feature TAG]
    ./run fuzz --replay SEED [SEED ...]   the saved minimal failures of those cases
    ./run fuzz --spec record.json          one spec (a reproducer's record.json)

Draws N scenes (Hypothesis, bvfuzz.strategies) from seed S, renders each
with both mappers in child processes (bvfuzz.runner), compares by the
project's rule, shrinks what fails (bvfuzz.campaign) and writes, under OUT
(default build/fuzz/seed-S): log.jsonl (one line per case: seed, spec,
features, result, fallback reasons, image stats), summary.json, summary.md
(by result, by fallback reason, by feature), cases/ (the scene programs and
images of every case that did not pass) and repro/ (a standalone reproducer
per shrunk failure: `./run python repro/.../repro.py`). Hypothesis's example
database is build/fuzz/hypothesis-db. J worker processes (default 1), each
on a private X display. --feature TAG (repeatable) draws only scenes with
that feature tag, to aim a campaign at a change (e.g. --feature partitions).
Exit status 1 if any case failed in a way that is
BrickVertex's (or the generator's), else 0.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))

from bvfuzz import campaign, runner, summary  # noqa: E402


def arguments(argv=None):
    p = argparse.ArgumentParser(prog="./run fuzz", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seed", type=int, default=1, help="campaign seed (default 1)")
    p.add_argument("--cases", type=int, default=100, help="number of cases (default 100)")
    p.add_argument("--start", type=int, default=0, help="first case index (default 0)")
    p.add_argument("--jobs", type=int, default=1, help="worker processes, one X display each (default 1)")
    p.add_argument("--out", help="output folder (default build/fuzz/seed-S)")
    p.add_argument("--database", help="Hypothesis example database (default build/fuzz/hypothesis-db)")
    p.add_argument("--no-shrink", action="store_true", help="do not shrink failures")
    p.add_argument("--shrink-renders", type=int, default=40, help="child runs per shrink (default 40)")
    p.add_argument("--shrink-seconds", type=float, default=420.0, help="seconds per shrink (default 420)")
    p.add_argument("--max-shrinks", type=int, default=12, help="failures shrunk per worker (default 12)")
    p.add_argument("--timeout", type=float, default=120.0, help="seconds per child process (default 120)")
    p.add_argument("--keep", action="store_true", help="keep the folders of passing cases")
    p.add_argument("--feature", action="append", default=[], metavar="TAG",
                   help="draw only scenes with this feature tag (a row of the summary's "
                        "'by feature' table, e.g. partitions, edit:partitions, blend:mip); repeatable")
    p.add_argument("--replay", type=int, nargs="+", metavar="SEED",
                   help="run the saved minimal failures of these case seeds again")
    p.add_argument("--spec", help="run one spec (a reproducer's record.json)")
    p.add_argument("--worker", type=int, help=argparse.SUPPRESS)
    p.add_argument("-T", dest="temp", help="a test's temporary folder: OUT and the database go there")
    return p.parse_args(argv)


def build_dir():
    return os.environ.get("BRICKVERTEX_BUILD_DIR", os.path.join(ROOT, "build"))


def worker(args):
    """Cases index % jobs == worker, appended to OUT/log-W.jsonl."""
    log_path = os.path.join(args.out, "log-%d.jsonl" % args.worker)
    fuzz = campaign.Campaign(args.out, campaign.database(args.database), shrink=not args.no_shrink,
                             shrink_renders=args.shrink_renders, shrink_seconds=args.shrink_seconds,
                             max_shrinks=args.max_shrinks, timeout=args.timeout, features=args.feature)
    with open(log_path, "a") as log:
        def write(record):
            log.write(json.dumps(record, sort_keys=True) + "\n")
            log.flush()
            print("case %6s seed %-12s %-22s %5.1fs %s" % (
                record.get("index"), record.get("seed"), record["result"], record.get("seconds", 0),
                (record.get("frames") or [{}])[0].get("reason", "")), flush=True)
            if record["result"] == "pass" and not args.keep and record.get("folder"):
                shutil.rmtree(record["folder"], ignore_errors=True)

        fuzz.log = write
        if args.spec:
            with open(args.spec) as f:
                spec = json.load(f)
            spec = spec.get("spec", spec)
            record = fuzz.classify(spec, "spec")
            record.update(index=0, seed=None, spec=spec)
            write(record)
            return
        if args.replay:
            fuzz.replay(args.replay)
            return
        if args.worker == 0 and args.start == 0:
            record = dict(fuzz.classify(campaign.zero_spec(), "zero"))
            record.update(index="zero", seed=None, spec=campaign.zero_spec())
            write(record)
        for index in range(args.start, args.start + args.cases):
            if index % args.jobs == args.worker:
                write(fuzz.case(args.seed, index))


def main(argv=None):
    args = arguments(argv)
    base = os.path.join(args.temp, "fuzz") if args.temp else os.path.join(build_dir(), "fuzz")
    args.out = os.path.abspath(args.out or os.path.join(base, "seed-%d" % args.seed))
    args.database = os.path.abspath(args.database or os.path.join(base, "hypothesis-db"))
    tool = os.path.join(build_dir(), "bin", "bv-image-compare")
    os.environ.setdefault("BRICKVERTEX_IMAGE_COMPARE", tool)
    os.environ.setdefault("BRICKVERTEX_SOURCE_DIR", ROOT)
    if args.worker is not None:
        worker(args)
        return 0
    os.makedirs(args.out, exist_ok=True)
    for name in os.listdir(args.out):
        if name.startswith("log-") and name.endswith(".jsonl"):
            os.remove(os.path.join(args.out, name))
    jobs = 1 if (args.replay or args.spec) else max(1, args.jobs)
    env = dict(os.environ)
    if jobs > 1:
        env["LP_NUM_THREADS"] = "1"  # one llvmpipe thread per worker
    start = time.time()
    passthrough = [a for a in (argv if argv is not None else sys.argv[1:])]
    procs = [subprocess.Popen([sys.executable, os.path.join(ROOT, "Tools", "virtual_display.py"), "--",
                               sys.executable, os.path.abspath(__file__)] + passthrough +
                              ["--worker", str(w), "--jobs", str(jobs), "--out", args.out,
                               "--database", args.database], env=env)
             for w in range(jobs)]
    codes = [p.wait() for p in procs]
    records = []
    for w in range(jobs):
        path = os.path.join(args.out, "log-%d.jsonl" % w)
        if os.path.exists(path):
            with open(path) as f:
                records += [json.loads(line) for line in f if line.strip()]
    records.sort(key=lambda r: (-1 if r.get("index") == "zero" else r.get("index") or 0))
    with open(os.path.join(args.out, "log.jsonl"), "w") as f:
        for r in records:
            f.write(json.dumps(r, sort_keys=True) + "\n")
    result = summary.summarise(records)
    result.update(seed=args.seed, wall_seconds=round(time.time() - start, 1), jobs=jobs,
                  worker_exit_codes=codes)
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(result, f, indent=1, sort_keys=True)
    title = "bvfuzz seed %d: cases %d..%d, %d job(s), %.0f s wall" % (
        args.seed, args.start, args.start + args.cases - 1, jobs, result["wall_seconds"])
    text = summary.markdown(result, title)
    with open(os.path.join(args.out, "summary.md"), "w") as f:
        f.write(text)
    print(text)
    print("log: %s" % os.path.join(args.out, "log.jsonl"))
    bad = result["ours"] + sum(1 for r in records if r["result"] in runner.GENERATOR)
    if any(codes) or len(records) == 0:
        print("ERROR: a fuzz worker failed (exit codes %s)" % codes)
        return 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
