"""A fuzzing campaign: one Hypothesis run per case.

Case i of a campaign with seed S is drawn by a Hypothesis run seeded with
case_seed(S, i) that generates exactly one example (max_examples=1; its
all-zero "simplest" example, which Hypothesis always tries first, is
checked once per campaign as case "zero"; it and the near-minimal examples
Hypothesis tries next are rejected with assume()).
When that case fails in a way that is ours (runner.OURS), the same run goes
on to shrink it: Hypothesis proposes simpler specs, the runner classifies
each, and a candidate counts as failing only with the same result class, so
the shrink keeps the cause. The shrink has a budget (renders and seconds);
past it, unseen candidates are left untried (they pass without rendering),
and every candidate already classified answers from a memo, so Hypothesis's
final replay of its minimal example stays consistent. The minimal failing
spec is written as a standalone reproducer (repro.py, the same scene program
the runner ran) and saved in Hypothesis's example database, from which
`--replay` runs every saved failure again.
"""
import json
import os
import time

from hypothesis import HealthCheck, Phase, Verbosity, assume, find, given, seed, settings
from hypothesis.database import DirectoryBasedExampleDatabase, ReadOnlyDatabase

from . import program, runner, strategies, summary


WARM_UP_CALLS = 8


def case_seed(campaign_seed, index):
    return campaign_seed * 1000003 + index


def spec_key(spec):
    return json.dumps(spec, sort_keys=True)


_zero = None


def zero_spec():
    """The spec of Hypothesis's all-zero choice sequence (the simplest scene)."""
    global _zero
    if _zero is None:
        _zero = find(strategies.specs(), lambda s: True, settings=settings(database=None, max_examples=1))
    return _zero


class Failure(AssertionError):
    pass


class Campaign(object):
    def __init__(self, out, database, shrink=True, shrink_renders=40, shrink_seconds=420.0,
                 max_shrinks=12, timeout=120.0, log=None, features=()):
        self.out = out
        # Only scenes with every one of these feature tags (program.features),
        # e.g. ["partitions"] after a change to how partitioned volumes skip.
        self.features = set(features)
        self.runner = runner.Runner(os.path.join(out, "cases"), timeout=timeout)
        self.database = database
        self.shrink = shrink
        self.shrink_renders = shrink_renders
        self.shrink_seconds = shrink_seconds
        self.max_shrinks = max_shrinks
        self.shrunk_signatures = set()
        self.memo = {}
        self.log = log

    def settings(self, phases):
        return settings(max_examples=1, database=self.database, phases=phases, deadline=None,
                        suppress_health_check=list(HealthCheck), verbosity=Verbosity.quiet,
                        report_multiple_bugs=False, print_blob=False)

    def classify(self, spec, name):
        key = spec_key(spec)
        if key not in self.memo:
            record = self.runner.evaluate(spec, name)
            record["features"] = program.features(spec)
            self.memo[key] = record
        return self.memo[key]

    @staticmethod
    def signature(record, spec):
        """What makes two failures likely of one cause (only the first of
        each is shrunk)."""
        reasons = tuple(sorted(set(summary.reason_key(f) for f in record.get("frames") or [])))
        return (record["result"], spec["viewports"] != "one", reasons)

    def case(self, campaign_seed, index):
        """Draw, run and (if ours fails) shrink case `index`. Returns its
        log record."""
        state = {"calls": 0, "case": None, "spec": None, "target": None, "evaluations": 0, "start": None,
                 "minimal": None, "minimal_record": None, "shrinking": False}
        zero = spec_key(zero_spec())

        @self.settings([Phase.generate, Phase.shrink] if self.shrink else [Phase.generate])
        @seed(case_seed(campaign_seed, index))
        @given(strategies.specs())
        def draw(spec):
            key = spec_key(spec)
            state["calls"] += 1
            # Hypothesis starts a run with its simplest examples (all zeros,
            # then novel prefixes extended by zeros) until a few of them
            # are invalid in a row; rejecting the first calls makes the one
            # example of the run a fully random draw.
            assume(key != zero and state["calls"] > WARM_UP_CALLS)
            assume(not self.features or self.features.issubset(program.features(spec)))
            # One raise statement: Hypothesis tells failures apart by where
            # they are raised.
            if fails(spec, key):
                raise Failure(state["target"])

        def fails(spec, key):
            if state["case"] is None:
                state["spec"] = spec
                state["case"] = record = self.classify(spec, "case-%06d" % index)
                if not runner.is_ours(record["result"]):
                    return False
                signature = self.signature(record, spec)
                if signature in self.shrunk_signatures or len(self.shrunk_signatures) >= self.max_shrinks:
                    return False  # not shrunk: a case of that class was already reduced
                self.shrunk_signatures.add(signature)
                state.update(target=record["result"], start=time.time(), shrinking=True, minimal=spec,
                             minimal_record=record)
                return True
            if not state["shrinking"]:
                return False
            if key not in self.memo:
                if (state["evaluations"] >= self.shrink_renders or
                        time.time() - state["start"] > self.shrink_seconds):
                    return False  # over the shrink budget: left untried
                state["evaluations"] += 1
            record = self.classify(spec, "case-%06d-shrink-%03d" % (index, state["evaluations"]))
            if record["result"] != state["target"]:
                return False
            if len(key) <= len(spec_key(state["minimal"])):
                state["minimal"], state["minimal_record"] = spec, record
            return True

        # One database key per case, so that its saved minimal example is
        # replayed by its seed alone (replay()).
        draw._hypothesis_internal_database_key = database_key(case_seed(campaign_seed, index))
        error = None
        try:
            draw()
        except Failure:
            pass
        except Exception as e:  # a Hypothesis error (e.g. Flaky) must not end the campaign
            error = "%s: %s" % (type(e).__name__, str(e)[:300])
        if state["case"] is None:
            return {"index": index, "seed": case_seed(campaign_seed, index), "result": "spec-error",
                    "detail": {"error": error or "no example drawn"}}
        record = dict(state["case"])
        if error:
            record["hypothesis_error"] = error
        record.update(index=index, seed=case_seed(campaign_seed, index), campaign_seed=campaign_seed,
                      spec=state["spec"])
        if state["shrinking"]:
            record["shrink_evaluations"] = state["evaluations"]
            record["shrink_seconds"] = round(time.time() - state["start"], 1)
            record["reproducer"] = self.write_reproducer(index, state["minimal"], state["minimal_record"])
        return record

    def write_reproducer(self, index, spec, record):
        folder = os.path.join(self.out, "repro", "case-%06d-%s" % (index, record["result"]))
        os.makedirs(folder, exist_ok=True)
        title = "bvfuzz reproducer of case %d: %s (%s)" % (index, record["result"], ", ".join(
            "frame %d max %s/255 identical %s" % (k, s["max"], s["identical"])
            for k, s in enumerate(record.get("stats", [])) if s["max"] > 8 or s["identical"] < 0.995)
            or json.dumps(record.get("detail", record.get("problems")))[:300])
        with open(os.path.join(folder, "repro.py"), "w") as f:
            f.write(program.program(spec, title=title, filename=os.path.join(folder, "repro.py")))
        with open(os.path.join(folder, "record.json"), "w") as f:
            json.dump({"spec": spec, "record": record}, f, indent=1, sort_keys=True)
        return os.path.join(folder, "repro.py")

    def replay(self, seeds):
        """The minimal failing examples saved in the example database for
        the cases `seeds`, run again (the database is only read)."""
        records = []
        for case in seeds:
            @settings(max_examples=1000, database=ReadOnlyDatabase(self.database), phases=[Phase.reuse],
                      deadline=None, suppress_health_check=list(HealthCheck), verbosity=Verbosity.quiet)
            @given(strategies.specs())
            def again(spec):
                record = dict(self.classify(spec, "replay-%d-%d" % (case, len(records))))
                record.update(index=len(records), seed=case, spec=spec, replay=True)
                records.append(record)
                if self.log:
                    self.log(record)

            again._hypothesis_internal_database_key = database_key(case)
            again()
        return records


def database_key(case):
    return b"bvfuzz-case-%d" % case


def database(path):
    return DirectoryBasedExampleDatabase(path)
