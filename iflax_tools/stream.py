"""Many problems through one tool process: DIR/<stem>.* outputs, resume by skipping done ones, N at a time.

Each problem runs in a forked child when ``jobs`` > 1 (its own budget, its own planner processes; children
die with this process); with one job they run here, one after the other; with a cluster (`cluster.py`) each is
one Ray task, and only its result comes back here to be written. A problem is done when its report file exists:
tools write it last, atomically, so a killed run leaves no half-done problem that looks done.
"""

from __future__ import annotations

import json
import os
import sys
from collections import Counter
from pathlib import Path

from . import exitcodes
from .exitcodes import BAD_INPUT, Interrupted, ToolError
from .files import atomic_write
from .fd_output import format_plan
from .processes import child_begins, start_child, stop, wait

REPORT_SUFFIX = ".json"
NO_PLAN = (exitcodes.UNSOLVED, exitcodes.UNSOLVABLE)


def stem(record: dict) -> str:
    """Return the output name of a record: its problem file's stem."""
    return Path(str(record.get("problem", ""))).stem


class Batch:
    """Records to process into ``out_dir`` with ``jobs`` at a time, and what became of each."""

    def __init__(self, records: list, out_dir, jobs: int = 1, quiet: bool = False):
        stems = [stem(r) for r in records]
        if any(not s for s in stems):
            raise ToolError('a record has no "problem" field', BAD_INPUT)
        repeated = [s for s, n in Counter(stems).items() if n > 1]
        if repeated:
            raise ToolError(f"two records write the same output name: {repeated[0]}", BAD_INPUT)
        self.records, self.out_dir, self.jobs = records, Path(out_dir), jobs
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self.codes: dict = {}  # stem -> exit code of its problem
        self.skipped = 0
        # A bar (done / total, solved so far, ETA) only on a terminal, and never with --quiet; where it shows, it
        # stands in for the per-problem lines (`log_each`).
        self.shows_bar = not quiet and sys.stderr.isatty()
        self.log_each = not quiet and not self.shows_bar
        self._bar = None

    def todo(self) -> list:
        """Return the records whose report is not written yet."""
        out = [r for r in self.records if not (self.out_dir / f"{stem(r)}{REPORT_SUFFIX}").exists()]
        self.skipped = len(self.records) - len(out)
        return out

    def run(self, solve, land, ship=None, cluster=None) -> int:
        """Plan every record not done: ``solve(record) -> result`` here (or, with ``cluster``, the call
        ``ship(record) -> (fn, args)`` on a worker), then ``land(record, result) -> exit code`` here, which writes
        the files. Return the batch's exit code: 0 when every processed problem succeeded, else the first error
        other than no plan (11, 12) in input order, else the first no-plan code."""
        todo = self.todo()
        if self.shows_bar:
            from tqdm import tqdm

            self._bar = tqdm(total=len(todo), desc=f"{self.out_dir.name}", unit="problem", file=sys.stderr,
                             dynamic_ncols=True)
        try:
            if cluster is not None:
                self._run_on(cluster, ship, land, todo)
            elif self.jobs == 1 or len(todo) <= 1:
                for rec in todo:
                    self._done(stem(rec), _guarded(lambda r: land(r, solve(r)), rec))
            else:
                self._run_forked(lambda r: land(r, solve(r)), todo)
        finally:
            if self._bar is not None:
                self._bar.close()
        failed = [self.codes[stem(r)] for r in todo if self.codes.get(stem(r), exitcodes.OK) != exitcodes.OK]
        errors = [c for c in failed if c not in NO_PLAN]
        return (errors or failed or [exitcodes.OK])[0]

    def _done(self, name: str, code: int) -> None:
        self.codes[name] = code
        if self._bar is not None:
            self._bar.set_postfix(solved=sum(c == exitcodes.OK for c in self.codes.values()), refresh=False)
            self._bar.update(1)

    def _run_on(self, cluster, ship, land, todo: list) -> None:
        by_stem = {stem(r): r for r in todo}
        queue, window = list(todo), 2 * cluster.cpus()  # a few queued per CPU; the rest waits here, not in Ray
        while queue or cluster.pending():
            while queue and cluster.pending() < window:
                rec = queue.pop(0)
                try:
                    fn, args = ship(rec)
                    cluster.submit(stem(rec), fn, *args)
                except ToolError as err:  # refused here, before any planning, as without a cluster
                    self._done(stem(rec), _report(rec, err))
            if cluster.pending():
                name, result = cluster.next_done()
                rec = by_stem[name]
                self._done(name, _report(rec, result) if isinstance(result, ToolError) else
                           _guarded(lambda r: land(r, result), rec))

    def _run_forked(self, process, todo: list) -> None:
        live = {}  # sentinel -> (process, stem)
        queue = list(todo)
        try:
            while queue or live:
                while queue and len(live) < self.jobs:
                    rec = queue.pop(0)
                    p = start_child(_child, (process, rec), f"iflax-{stem(rec)}")
                    live[p.sentinel] = (p, stem(rec))
                for sentinel in wait(list(live)):
                    p, name = live.pop(sentinel)
                    p.join()
                    code = p.exitcode
                    self._done(name, code if code is not None and code >= 0 else exitcodes.PLANNER_ERROR)
        finally:
            stop(p for p, _ in live.values())

    def summary(self) -> str:
        """Return one line: how many problems were processed, with which outcome, and how many skipped."""
        names = {exitcodes.OK: "solved", exitcodes.UNSOLVED: "unsolved", exitcodes.UNSOLVABLE: "unsolvable"}
        counts = Counter(names.get(c, f"exit {c}") for c in self.codes.values())
        parts = [f"{n} {what}" for what, n in sorted(counts.items())]
        return f"{len(self.records)} problems: " + ", ".join(parts + [f"{self.skipped} already done"])


def write_outputs(rec: dict, info: dict, out_dir, plan_dir=None) -> None:
    """Write PLAN_DIR/<stem>.plan (when solved; PLAN_DIR defaults to OUT_DIR), then OUT_DIR/<stem>.json, the
    report that marks the problem done; returns None."""
    name = stem(rec)
    if info["status"] == "solved":
        atomic_write(Path(plan_dir or out_dir) / f"{name}.plan", format_plan(info["plan"], info.get("cost")))
    atomic_write(Path(out_dir) / f"{name}{REPORT_SUFFIX}", json.dumps(info, sort_keys=True) + "\n")


def _guarded(process, rec: dict) -> int:
    try:
        return process(rec)
    except ToolError as err:
        return _report(rec, err)


def _report(rec: dict, err: ToolError) -> int:
    sys.stderr.write(f"{stem(rec)}: {err}\n")
    return err.code


def _child(process, rec: dict) -> None:
    child_begins()  # the tool's handlers, inherited, turn SIGINT/SIGTERM into Interrupted here too
    try:
        code = _guarded(process, rec)
    except Interrupted as stop:
        code = stop.code
    except Exception as err:  # a bug: one line, and the code that says so
        sys.stderr.write(f"{stem(rec)}: internal error: {type(err).__name__}: {err}\n"[:500])
        code = exitcodes.INTERNAL_ERROR
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
