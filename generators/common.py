"""Generic instance-set generation: seeds, parallel planner checks, levels by full-problem time, manifests.

A domain generator supplies ``make_instance(seed) -> problem PDDL text`` (deterministic in ``seed``) and
calls `generate`, then `write_set`::

    from iflax_tools.generators import common
    found = common.generate(make_instance, domain_path, count=5, level="easy",
                            bands=(0.1, 1, 2, 5, 10), min_plan_length=7, base_seed=1, jobs=2)
    common.write_set(found, out_dir, "mazenamo", options={"size": 8})

How it works:
- Attempt ``i`` builds its problem from ``attempt_seed(base_seed, i)``; attempts are judged in index
  order and the first ``count`` accepted ones are kept, so the files do not depend on ``jobs``.
- ``bands`` are the level edges in seconds, ``(e0, e1, e2, e3, e4)``: level ``LEVELS[k]`` is
  ``[e_k, e_{k+1}) * time_scale`` of lama-first's wall time on the full problem. An instance is
  rejected when unsolved, outside every band, off the requested level, or its plan is shorter than
  ``min_plan_length`` (an int, or a function of the problem text returning one). Times near an edge are measured three times and the median is used.
- ``level="any"`` does not classify (one planner call with ``any_time_limit``); ``check=False``
  does not call the planner at all (every instance is kept, times are None).
- ``draws`` (a JSONL path) records every measured attempt; a later run with the same seed and checks
  reads its measurements back instead of planning again, so a long generation that was stopped, or one
  asked for more attempts, goes on where it was.
- Times depend on the machine (and wall times on its load): a set is byte-identical across runs when
  every instance's time falls in the same band, which CPU time and the median near edges make likely
  but not certain.
"""

from __future__ import annotations

import hashlib
import json
import os
import resource
import statistics
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path

from iflax_tools.exitcodes import BAD_INPUT, PLANNER_ERROR, UNSOLVED, ToolError
from iflax_tools.files import atomic_write
from iflax_tools.planner import plan
from iflax_tools.processes import child_begins, exit_on_sigterm, fork_pool, stop_pool

LEVELS = ("easy", "medium", "hard", "expert")
ANY = "any"
ALL = "all"  # every level in one pass: each draw is classified once and fills its level's quota
# "cpu": user+sys seconds of Fast Downward and its children, which other load on the machine barely
# changes (the benchmark's wall times were taken on an otherwise idle machine, where the two agree);
# "wall": elapsed seconds, as the benchmark measured them.
CLOCKS = ("cpu", "wall")
EDGE_MARGIN = 0.1  # a time within 10% of a band edge is measured again (median of 3)
MANIFEST = "manifest.json"


@dataclass
class Instance:
    """One generated problem and what the planner measured on it (None fields: not checked)."""

    attempt: int
    seed: int
    text: str = field(repr=False)
    status: str | None = None  # planner status; None when not checked
    level: str | None = None
    time: float | None = None  # the clock's seconds that classify it (see CLOCKS)
    wall_time: float | None = None
    cpu_time: float | None = None
    evaluated: int | None = None
    plan_length: int | None = None
    reason: str = ""  # why it was rejected; "" when accepted
    measured: bool = field(default=False, repr=False)  # planned in this run (not read from the draws log)


@dataclass
class GeneratedSet:
    """The accepted instances (in attempt order) and the generation's parameters and statistics."""

    instances: list
    attempts: int
    rejected: dict  # reason -> count
    params: dict


def attempt_seed(base_seed: int, attempt: int) -> int:
    """Return the seed of attempt ``attempt`` of a set with ``base_seed`` (a stable 63-bit hash)."""
    digest = hashlib.sha256(f"{base_seed}:{attempt}".encode()).digest()
    return int.from_bytes(digest[:8], "big") >> 1


def classify(seconds: float, bands, time_scale: float = 1.0):
    """Return the level whose band holds ``seconds`` (edges scaled by ``time_scale``), or None."""
    edges = [e * time_scale for e in bands]
    for k, level in enumerate(LEVELS):
        if edges[k] <= seconds < edges[k + 1]:
            return level
    return None


def check_bands(bands) -> tuple:
    """Return ``bands`` as a tuple of floats; a ToolError unless it is 5 increasing positive edges."""
    edges = tuple(float(e) for e in bands)
    if len(edges) != len(LEVELS) + 1 or any(b <= a for a, b in zip(edges, edges[1:])) or edges[0] < 0:
        raise ToolError(f"bands must be {len(LEVELS) + 1} increasing edges, got {bands}", BAD_INPUT)
    return edges


def _near_edge(seconds: float, edges) -> bool:
    return any(abs(seconds - e) <= EDGE_MARGIN * e for e in edges)


# Worker state, set once per process (fork inherits it, so make_instance need not be picklable).
_JOB: dict = {}


def _init_worker(job: dict) -> None:
    _JOB.clear()
    _JOB.update(job)
    # Pool.terminate sends SIGTERM: raise, so run_killable takes Fast Downward down with us.
    child_begins(on_sigterm=exit_on_sigterm)


def _run_attempt(attempt: int) -> Instance:
    job = _JOB
    seed = attempt_seed(job["base_seed"], attempt)
    text = job["make_instance"](seed)
    inst = Instance(attempt, seed, text)
    if not job["check"]:
        return inst
    known = job["draws"].get(attempt)
    if known and known["seed"] == seed and known["key"] == _draw_key(job, text):
        for name in _DRAW_FIELDS:
            setattr(inst, name, known[name])
        return inst
    inst.measured = True
    res, cpu = _timed_plan(job["domain_path"], text, job["time_limit"])
    inst.status, inst.evaluated = res.status, res.evaluated
    inst.wall_time, inst.cpu_time = round(res.wall_time, 3), round(cpu, 3)
    if res.status == "error":
        inst.reason = res.message
    if not res.solved:
        return inst
    inst.plan_length = len(res.plan)
    times = [(res.wall_time, cpu)]
    pick = 1 if job["clock"] == "cpu" else 0
    if job["level"] != ANY and _near_edge(times[0][pick], job["edges"]):
        for _ in range(2):
            again, cpu = _timed_plan(job["domain_path"], text, job["time_limit"])
            times.append((again.wall_time, cpu) if again.solved else (job["time_limit"],) * 2)
        inst.wall_time = round(statistics.median(t[0] for t in times), 3)
        inst.cpu_time = round(statistics.median(t[1] for t in times), 3)
    inst.time = inst.cpu_time if job["clock"] == "cpu" else inst.wall_time
    return inst


_DRAW_FIELDS = ("status", "time", "wall_time", "cpu_time", "evaluated", "plan_length")


def _draw_key(job: dict, text: str) -> str:
    """Return a digest of everything a measurement depends on: problem, domain file and the checks."""
    what = [text, job["domain_text"], job["time_limit"], job["clock"], job["edges"], job["level"] == ANY]
    return hashlib.sha256(json.dumps(what).encode()).hexdigest()[:16]


def read_draws(path) -> dict:
    """Return attempt -> measurement from a draws log (empty when ``path`` is None or absent); a torn
    last line (a run killed mid-write) is ignored."""
    if path is None or not Path(path).exists():
        return {}
    draws = {}
    for line in Path(path).read_text().splitlines():
        try:
            rec = json.loads(line)
            draws[rec["attempt"]] = rec
        except (json.JSONDecodeError, KeyError, TypeError):
            continue
    return draws


def _log_draw(path, job: dict, inst: Instance) -> None:
    """Append the measurement of a freshly planned attempt to the draws log (errors are not kept)."""
    if path is None or not inst.measured or inst.status == "error":
        return
    rec = {"attempt": inst.attempt, "seed": inst.seed, "key": _draw_key(job, inst.text),
           **{name: getattr(inst, name) for name in _DRAW_FIELDS}}
    with open(path, "a") as log:
        log.write(json.dumps(rec) + "\n")


def _timed_plan(domain_path, text, time_limit):
    """Return (PlanResult, CPU seconds of the planner's processes); one planner at a time per process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    res = plan(domain_path, text, time_limit, engine="driver")  # the draws logs' levels were measured so
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return res, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def _judge(inst: Instance, job: dict) -> Instance:
    """Set ``inst.level`` and ``inst.reason`` ('' when accepted) from its measurements."""
    if not job["check"]:
        return inst
    if inst.status == "error":  # a broken domain or planner: every further attempt would fail too
        raise ToolError(f"planner failed on attempt {inst.attempt}: {inst.reason}", PLANNER_ERROR)
    if inst.status != "solved":
        inst.reason = f"not solved ({inst.status})"
    elif inst.plan_length < _min_length(job["min_plan_length"], inst.text):
        inst.reason = "plan too short"
    elif job["level"] != ANY:
        inst.level = classify(inst.time, job["bands"], job["time_scale"])
        if inst.level is None:
            inst.reason = "outside the bands"
        elif job["level"] != ALL and inst.level != job["level"]:
            inst.reason = f"level {inst.level}"
    return inst


def _min_length(need, text: str) -> int:
    """Return the minimum plan length: ``need`` itself, or ``need(text)`` when it is a function."""
    return need(text) if callable(need) else need


def generate(make_instance, domain_path, *, count: int, level: str = ANY, bands=None,
             min_plan_length: int = 0, time_scale: float = 1.0, base_seed: int = 0, jobs: int = 1,
             check: bool = True, max_attempts: int | None = None, any_time_limit: float = 60.0,
             clock: str = "cpu", progress: bool = True, draws=None, cluster=None):
    """Return the first ``count`` accepted instances in attempt order; a ToolError (UNSOLVED) after
    ``max_attempts`` (default ``max(200, 100 * count)``) attempts without enough of them.

    With ``level=ALL`` return ``{level: GeneratedSet}``, up to ``count`` instances of every level from
    one sequence of draws (each draw is planned once), instead of one GeneratedSet; a level still short
    after ``max_attempts`` keeps what was found (``params["short"]``) instead of failing.
    ``draws``: the path of a draws log to read measurements from and append new ones to (None: none).
    ``cluster``: an `iflax_tools.cluster.Cluster` to plan the draws on (their times are the workers')."""
    if count < 1:
        raise ToolError("--count must be >= 1", BAD_INPUT)
    if jobs < 1:
        raise ToolError("--jobs must be >= 1", BAD_INPUT)
    if time_scale <= 0:
        raise ToolError("--time-scale must be > 0", BAD_INPUT)
    if level not in LEVELS + (ANY, ALL):
        raise ToolError(f"unknown level '{level}' (choose from {', '.join(LEVELS + (ANY, ALL))})", BAD_INPUT)
    if level != ANY and bands is None:
        raise ToolError(f"no level bands for this size: only --level {ANY}", BAD_INPUT)
    if level != ANY and not check:
        raise ToolError(f"--no-check needs --level {ANY}: levels come from the planner's time", BAD_INPUT)
    if clock not in CLOCKS:
        raise ToolError(f"unknown clock '{clock}' (choose from {', '.join(CLOCKS)})", BAD_INPUT)
    edges = check_bands(bands) if bands is not None else None
    if level == ANY:
        time_limit = any_time_limit
    else:
        hi = edges[LEVELS.index(level) + 1 if level != ALL else -1] * time_scale
        # past this it is certainly harder than the level asked for (cpu: leave room for a busy machine;
        # not for ALL, whose limit is the top edge of the hardest level and whose misses cost the most)
        time_limit = hi * (3.0 if clock == "cpu" and level != ALL else 1.2) + 2.0
    quota = {lv: count for lv in LEVELS} if level == ALL else {level: count}
    max_attempts = max_attempts or max(200, 100 * count * len(quota))
    job = {
        "make_instance": make_instance, "domain_path": str(domain_path), "base_seed": int(base_seed),
        "check": check, "level": level, "bands": edges, "time_scale": time_scale,
        "edges": [e * time_scale for e in edges] if edges else [], "time_limit": time_limit,
        "min_plan_length": min_plan_length, "clock": clock,
    }
    if draws:
        try:  # fail before any planning, not after the first draw
            Path(draws).parent.mkdir(parents=True, exist_ok=True)
            open(draws, "a").close()
        except OSError as err:
            raise ToolError(f"cannot write the draws log {draws}: {err.strerror}", BAD_INPUT) from None
    job["draws"] = read_draws(draws)
    job["domain_text"] = Path(domain_path).read_text()  # read once: the draws' keys, and sent to cluster workers
    params = {
        "base_seed": int(base_seed), "count": count, "level": level, "bands": list(edges) if edges else None,
        "time_scale": time_scale, "check": check,
        "min_plan_length": "per instance" if callable(min_plan_length) else min_plan_length,
        "time_limit": time_limit, "jobs": jobs, "max_attempts": max_attempts, "clock": clock,
    }
    accepted, rejected = {lv: [] for lv in quota}, {}
    bar = _progress_bar(count * len(quota), level, progress)
    attempts = 0
    try:
        for inst in _attempts(job, jobs, max_attempts, cluster):
            attempts += 1
            _log_draw(draws, job, inst)
            _judge(inst, job)
            key = inst.level if level == ALL else level
            if not inst.reason and len(accepted[key]) == count:
                inst.reason = f"level {key} full"
            if inst.reason:
                rejected[inst.reason] = rejected.get(inst.reason, 0) + 1
            else:
                accepted[key].append(inst)
                bar.update(1)
            bar.set_postfix(attempts=attempts, refresh=False)
            if all(len(v) == count for v in accepted.values()):
                break
    finally:
        bar.close()
    short = {lv: len(v) for lv, v in accepted.items() if len(v) < count}
    if short and level == ALL:
        # Rare levels may not fill within max_attempts: keep what was found and say so in each manifest.
        sys.stderr.write("generate: after %d attempts only %s\n" % (
            attempts, ", ".join(f"{n} of {count} '{lv}'" for lv, n in short.items())))
        params = {**params, "short": short}
    elif short:
        why = ", ".join(f"{k}: {v}" for k, v in sorted(rejected.items()))
        got = ", ".join(f"{len(accepted[lv])} of {count} '{lv}'" for lv in short)
        raise ToolError(f"only {got} instances after {attempts} attempts ({why}); "
                        f"try another --time-scale or level", UNSOLVED)
    sets = {lv: GeneratedSet(v, attempts, rejected, {**params, "level": lv, "drawn_with": level})
            for lv, v in accepted.items()}
    return sets if level == ALL else sets[level]


def _attempts(job: dict, jobs: int, max_attempts: int, cluster=None):
    """Yield the attempts' instances in index order, running up to ``jobs`` of them at once (with a
    `iflax_tools.cluster.Cluster`: two per cluster CPU, as Ray tasks)."""
    if cluster is not None:
        yield from _cluster_attempts(job, cluster, max_attempts)
        return
    if jobs == 1:
        _init_worker_inline(job)
        for i in range(max_attempts):
            yield _run_attempt(i)
        return
    pool = fork_pool(jobs, _init_worker, (job,))  # workers start with SIGTERM held; _init_worker lets it in
    try:
        window, nxt = {}, 0
        while nxt < min(jobs * 2, max_attempts):
            window[nxt] = pool.apply_async(_run_attempt, (nxt,))
            nxt += 1
        for i in range(max_attempts):
            inst = window.pop(i).get()
            if nxt < max_attempts:
                window[nxt] = pool.apply_async(_run_attempt, (nxt,))
                nxt += 1
            yield inst
    finally:
        stop_pool(pool)  # the consumer may stop early: attempts still running are not needed


def _cluster_attempts(job: dict, cluster, max_attempts: int):
    sent = cluster.shared(job)  # once into the object store, not once per attempt
    window, done, nxt = 2 * cluster.cpus(), {}, 0
    try:
        for i in range(max_attempts):
            while nxt < max_attempts and cluster.pending() + len(done) < window:
                cluster.submit(nxt, _cluster_attempt, sent, nxt)
                nxt += 1
            while i not in done:
                key, inst = cluster.next_done()
                done[key] = inst
            inst = done.pop(i)
            if isinstance(inst, ToolError):
                raise inst
            yield inst
    finally:
        cluster.cancel()  # the consumer may stop early: attempts still running are not needed


def _cluster_attempt(job: dict, attempt: int) -> Instance:
    """On a worker: return attempt ``attempt`` of ``job``, its domain read from a local copy of the text."""
    from iflax_tools.cluster import received

    _init_worker_inline(dict(job, domain_path=received("domain.pddl", job["domain_text"])))
    return _run_attempt(attempt)


def _init_worker_inline(job: dict) -> None:
    _JOB.clear()
    _JOB.update(job)


class _NoBar:
    def update(self, *_):
        pass

    def set_postfix(self, **_):
        pass

    def close(self):
        pass


def _progress_bar(count: int, level: str, progress: bool):
    if not progress:
        return _NoBar()
    from tqdm import tqdm

    # disable=None: tqdm switches itself off when stderr is not a terminal
    return tqdm(total=count, desc=f"generating {level}", unit="inst", file=sys.stderr, disable=None)


def problem_file(domain_name: str, index: int) -> str:
    """Return the file name of instance ``index`` of a set, as the published benchmark names them."""
    return f"{domain_name}_problem_{index}.pddl"


def write_set(found: GeneratedSet, out_dir, domain_name: str, options: dict | None = None) -> list:
    """Write the problems atomically into ``out_dir`` and ``manifest.json`` beside them; return the paths."""
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise ToolError(f"not a directory: {out}", BAD_INPUT)
    out.mkdir(parents=True, exist_ok=True)
    paths, entries = [], []
    for i, inst in enumerate(found.instances):
        name = problem_file(domain_name, i)
        atomic_write(out / name, inst.text)
        paths.append(str(out / name))
        entry = {k: v for k, v in asdict(inst).items() if k not in ("text", "reason", "measured")}
        entries.append({"file": name, **entry})
    manifest = {
        "format": "iflax-instance-set", "version": 1, "domain": domain_name,
        "seed": found.params["base_seed"], "options": dict(options or {}), "generation": found.params,
        "attempts": found.attempts, "rejected": found.rejected, "instances": entries,
    }
    atomic_write(out / MANIFEST, json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return paths


def cpu_jobs() -> int:
    """Return a sensible default for --jobs: the CPUs this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:
        return max(1, os.cpu_count() or 1)
