"""The blind refuter beside a sub-task's search (`--refute blind`): it ends a call only with a proof of
unsolvability or a plan, and a refuter that fails otherwise leaves the call to the main search. Real search
binaries, real VAL; the main search is made slow on purpose (h^3 on a maze) so that the refuter decides first."""

import json
import os
import threading
import time
from pathlib import Path

import pytest

from conftest import ROOT, run_tool
from iflax_tools import planner, processes, reachability, warm_engine
from iflax_tools.expansion import threshold_schedule
from iflax_tools.pddl_task import load_task
from iflax_tools.validator import validate

SLOW = "astar(hm(m=3))"  # seconds to evaluate a maze's first state: the refuter ends the call long before


def _sub_tasks():
    """Yield (task, sub-task) of the first real expansion steps on generated training mazes (shipped model)."""
    files = sorted((ROOT / "data" / "mazenamo" / "train").glob("*.pddl"))[:6]
    scored = run_tool("score", "-", input=run_tool("pddl2graph", *files).stdout)
    for line in scored.stdout.splitlines():
        rec = json.loads(line)
        task = load_task(rec["problem"])
        for _, objs in threshold_schedule(dict(zip(rec["objects"], rec["scores"])), task.goal_objects(),
                                          task.objects)[:8]:
            yield task, task.restrict(objs)


@pytest.fixture(scope="module")
def sub_tasks_found():
    """Return {kind: (task, sub-task)} of relaxed-reachable sub-tasks: 'solved', one with a plan; 'unsolvable', one
    without that the slow search alone does not decide within a second (so the refuter decides it, not a race);
    'dead', one without whose first state h^3 finds a dead end at once (so the slow search decides it alone)."""
    found = {}
    for task, sub in _sub_tasks():
        if reachability.goal_reachable(sub) is not True:
            continue
        status = planner.plan(task.domain.path, sub, 20).status
        if status == "unsolvable":
            slow = planner.plan(task.domain.path, sub, 1, config=planner.Configuration(search=SLOW))
            status = "unsolvable" if slow.status == "timeout" else "dead"
        found.setdefault(status, (task, sub))
        if {"solved", "unsolvable", "dead"} <= set(found):
            return found
    pytest.fail(f"not every kind of sub-task among the first steps: {sorted(found)}")


@pytest.fixture(scope="module")
def unsolvable_and_solvable(sub_tasks_found):
    """Return the sub-task that the refuter proves to have no plan, and one that has."""
    return sub_tasks_found["unsolvable"], sub_tasks_found["solved"]


def test_the_refuter_proves_a_reachable_sub_task_unsolvable(unsolvable_and_solvable):
    (task, sub), _ = unsolvable_and_solvable
    result = planner.plan(task.domain.path, sub, 60, config=planner.Configuration(search=SLOW, refute="blind"))
    assert result.status == "unsolvable" and result.proof == "blind search" and result.evaluated > 0


def test_a_plan_the_refuter_finds_is_valid_on_the_full_problem(unsolvable_and_solvable):
    _, (task, sub) = unsolvable_and_solvable
    result = planner.plan(task.domain.path, sub, 60, config=planner.Configuration(search=SLOW, refute="blind"))
    assert result.solved and result.proof is None
    assert validate(task.domain.path, task.path, result.plan).valid


def test_a_refuter_out_of_memory_leaves_the_call_to_the_main_search(unsolvable_and_solvable, monkeypatch):
    """The refuter dies at once (no memory); the call waits for the slow main search, to its deadline."""
    _, (task, sub) = unsolvable_and_solvable
    monkeypatch.setattr(warm_engine, "REFUTER_MEMORY_MB", 1)
    result = planner.plan(task.domain.path, sub, 2, config=planner.Configuration(search=SLOW, refute="blind"))
    assert result.status == "timeout" and result.wall_time >= 1.9


def test_a_late_refuter_proves_the_sub_task_unsolvable_too(unsolvable_and_solvable):
    (task, sub), _ = unsolvable_and_solvable
    result = planner.plan(task.domain.path, sub, 60, config=planner.Configuration(search=SLOW, refute="blind-late"))
    assert result.status == "unsolvable" and result.proof == "blind-late search"


def test_a_refuter_waits_its_floor_and_leaves_a_shorter_call_to_the_main_search(sub_tasks_found, monkeypatch):
    """A refuter whose floor is longer than the call never starts: the main search decides alone."""
    task, sub = sub_tasks_found["dead"]
    monkeypatch.setitem(warm_engine.REFUTERS, "blind-0.5s", ("astar(blind())", 0.0, 300.0, 0))
    result = planner.plan(task.domain.path, sub, 60, config=planner.Configuration(search=SLOW, refute="blind-0.5s"))
    assert result.status == "unsolvable" and result.proof is None and result.wall_time < 60


def test_a_niced_refuter_proves_the_sub_task_unsolvable_too(unsolvable_and_solvable):
    (task, sub), _ = unsolvable_and_solvable
    config = planner.Configuration(search=SLOW, refute="blind-0.5s-niced")
    result = planner.plan(task.domain.path, sub, 60, config=config)
    assert result.status == "unsolvable" and result.proof == "blind-0.5s-niced search"


def test_a_niced_refuter_runs_niced_in_its_own_scheduling_group(unsolvable_and_solvable, monkeypatch):
    """Both searches made slow (h^3) so that both are seen running: the refuter's process, and the autogroup of the
    session it leads, are niced by 10; the main search's are not."""
    _, (task, sub) = unsolvable_and_solvable
    monkeypatch.setitem(warm_engine.REFUTERS, "blind-0.5s-niced", (SLOW, 0.0, 0.0, 10))
    seen, done = {}, threading.Event()

    def watch():
        while not done.is_set():
            for pid in processes.descendants(os.getpid()):
                try:
                    if "hm(m=3)" in Path(f"/proc/{pid}/cmdline").read_text():
                        group = Path(f"/proc/{pid}/autogroup")
                        seen[pid] = (os.getpriority(os.PRIO_PROCESS, pid),
                                     group.read_text().split()[-1] if group.exists() else None)
                except (OSError, ProcessLookupError):
                    pass
            time.sleep(0.05)

    watcher = threading.Thread(target=watch)
    watcher.start()
    try:
        result = planner.plan(task.domain.path, sub, 3, config=planner.Configuration(search=SLOW, refute="blind-0.5s-niced"))
    finally:
        done.set()
        watcher.join()
    assert result.status == "timeout"
    nice = sorted(n for n, _ in seen.values())
    assert nice == [0, 10], seen
    groups = sorted(g for _, g in seen.values() if g is not None)
    assert groups in ([], ["0", "10"]), seen


def test_a_late_command_starts_after_its_delay_and_not_at_all_after_a_decisive_end(tmp_path):
    """`run_first` with delays, as the late refuter uses it: real processes."""
    empty = tmp_path / "empty"
    empty.write_text("")
    # bounds far from the sleeps, so that a loaded machine cannot fail them: only what ended first matters
    index, code, _, elapsed = processes.run_first(
        [["sleep", "60"], ["true"]], 90, [empty, empty], lambda i, c: i == 1, cwd=str(tmp_path), delays=[0.0, 0.5])
    assert (index, code) == (1, 0) and 0.5 <= elapsed < 30
    marker = tmp_path / "started"
    index, _, _, elapsed = processes.run_first(
        [["true"], ["touch", str(marker)]], 90, [empty, empty], lambda i, c: True, cwd=str(tmp_path),
        delays=[0.0, 60.0])
    assert index == 0 and elapsed < 30 and not marker.exists()
