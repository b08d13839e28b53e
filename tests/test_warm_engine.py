"""The warm engine and our own grounder against the driver: same verdicts on real expansion sub-tasks, valid plans,
sound reachability, deadlines."""

import json
import multiprocessing
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

from conftest import ROOT, run_tool
from iflax_tools import planner, reachability, warm_engine
from iflax_tools.expansion import threshold_schedule
from iflax_tools.pddl_task import load_task
from iflax_tools.validator import validate

# Corpora: (training set, problems taken, threshold-schedule steps taken per problem) for every domain, and
# the least number of sub-tasks decided by both engines, solved, and refuted by reachability that a corpus must
# hold. "full" (>= 200 sub-tasks, ~45 s) runs with `make test-all`; "quick" (~50) with `make test`.
# SokoMindPlus's first two sets are often unsolvable with a search that runs for many seconds: its steps 2-3.
CORPORA = {
    "quick": ((("mazenamo/train", 6, slice(0, 5)), ("sokomindplus/train", 3, slice(2, 4)),
               ("logisticsplus/train", 3, slice(0, 5))), {"decided": 45, "solved": 10, "refuted": 6}),
    "full": ((("mazenamo/train", 20, slice(0, 6)), ("sokomindplus/train", 12, slice(2, 4)),
              ("logisticsplus/train", 10, slice(0, 6))), {"decided": 200, "solved": 50, "refuted": 25}),
}
BUDGET = 5.0  # a call that runs out of it on either engine is left out of the comparison


def _problems(split: str, count: int) -> list:
    files = sorted((ROOT / "data" / split).glob("*.pddl"), key=lambda p: int(p.stem.rsplit("_", 1)[-1]))
    return files[:count]


@pytest.fixture(scope="module", params=["quick", pytest.param("full", marks=pytest.mark.slow)])
def corpus(request):
    """Return (the corpus's minimum counts, [(full task, sub-task)]): the first threshold-schedule steps of every
    problem, scored by the shipped model of its domain, i.e. the sub-tasks expansion plans in a real run."""
    spec, least = CORPORA[request.param]
    out = []
    for split, count, steps in spec:
        files = _problems(split, count)
        graphs = run_tool("pddl2graph", *files)
        assert graphs.returncode == 0, graphs.stderr
        scored = run_tool("score", "-", input=graphs.stdout)
        assert scored.returncode == 0, scored.stderr
        for line in scored.stdout.splitlines():
            rec = json.loads(line)
            task = load_task(rec["problem"])
            scores = dict(zip(rec["objects"], rec["scores"]))
            for _, objs in threshold_schedule(scores, task.goal_objects(), task.objects)[steps]:
                out.append((task, task.restrict(objs)))
    return least, out


def _forked_verdicts(corpus, conn):
    out = []
    for engine in ("warm", "ground"):
        with warm_engine.from_scratch():  # ground does not reuse what warm proved of the same SAS tasks
            out.append([planner.plan(task.domain.path, sub, BUDGET, engine=engine) for task, sub in corpus])
    conn.send(out)
    conn.close()


@pytest.fixture(scope="module")
def engines(corpus):
    """Return (minimum counts, [(task, sub, driver result, warm result, ground result)]). The warm and ground
    calls run one after the other in a forked process (the engines fork: no threads there), meanwhile the driver
    calls two at a time here."""
    least, corpus = corpus
    ctx = multiprocessing.get_context("fork")
    reader, writer = ctx.Pipe(duplex=False)
    forked = ctx.Process(target=_forked_verdicts, args=(corpus, writer))
    forked.start()
    writer.close()
    with ThreadPoolExecutor(2) as pool:
        driver = list(pool.map(lambda c: planner.plan(c[0].domain.path, c[1], BUDGET, engine="driver"), corpus))
    warm, ground = reader.recv()
    forked.join()
    return least, [(t, s, d, w, g) for (t, s), d, w, g in zip(corpus, driver, warm, ground)]


@pytest.fixture(scope="module")
def verdicts(engines):
    """Return (minimum counts, [(task, sub, driver result, warm result)])."""
    least, rows = engines
    return least, [row[:4] for row in rows]


def decided(verdicts) -> list:
    """Return the verdicts where both engines finished (solved or unsolvable) within the budget."""
    return [v for v in verdicts if {v[2].status, v[3].status} <= {"solved", "unsolvable"}]


def test_corpus_covers_every_domain_and_both_verdicts(verdicts):
    least, verdicts = verdicts
    assert len(decided(verdicts)) >= least["decided"]
    domains = {t.domain.name for t, *_ in verdicts}
    assert domains == {"mazenamo", "sokomindplus", "difficultlogistics"}
    statuses = {d.status for *_, d, _ in verdicts}
    assert {"solved", "unsolvable"} <= statuses


def test_warm_and_driver_agree_on_solvability(verdicts):
    _, verdicts = verdicts
    disagree = [(s.name, len(s.objects), d.status, w.status, w.message)
                for _, s, d, w in decided(verdicts) if d.status != w.status]
    assert not disagree, disagree[:5]


def test_both_engines_report_the_same_grounded_size_and_a_time_split(verdicts):
    _, verdicts = verdicts
    searched = [(d, w) for _, _, d, w in decided(verdicts) if w.proof is None]
    assert len(searched) >= 10
    for d, w in searched:
        assert {k: getattr(d, k) for k in ("atoms", "variables", "facts", "operators")} == \
               {k: getattr(w, k) for k in ("atoms", "variables", "facts", "operators")}
        assert w.atoms > 0 and w.variables > 0 and w.facts >= w.variables
        assert 0 < w.translate_time and 0 <= w.search_time and w.translate_time + w.search_time <= w.wall_time
    refuted = [w for *_, w in verdicts if w.proof == warm_engine.REACHABILITY]
    assert refuted and all(w.split() == dict.fromkeys(planner.SPLIT) for w in refuted)  # no translator ran


def test_every_warm_plan_is_valid_on_the_full_problem(verdicts):
    least, verdicts = verdicts
    solved = [(t, w) for t, _, _, w in verdicts if w.solved]
    assert len(solved) >= least["solved"]
    for task, result in solved:
        verdict = validate(task.domain.path, task.path, result.plan)
        assert verdict.valid, (task.path, verdict.reason)


def test_ground_and_warm_agree_on_solvability(engines):
    """Our own grounder gives the translator's verdict on every decided sub-task of all three domains."""
    least, rows = engines
    both = [(s, w, g) for _, s, _, w, g in rows if {w.status, g.status} <= {"solved", "unsolvable"}]
    assert len(both) >= least["decided"]
    disagree = [(s.name, len(s.objects), w.status, g.status, g.message) for s, w, g in both if w.status != g.status]
    assert not disagree, disagree[:5]
    searched = [g for _, g in ((w, g) for _, w, g in both) if g.proof is None]
    assert searched and all(g.grounder == "iflax" for g in searched)  # no silent fall-back to the translator
    assert all(0 < g.translate_time and g.operators > 0 and g.variables > 0 for g in searched)
    # The same SAS task as the translator's, so the same search: the same plan after the same evaluated states.
    both_solved = [(w, g) for _, w, g in both if w.solved and g.solved and g.grounder == "iflax"]
    assert both_solved and all(w.plan == g.plan and w.evaluated == g.evaluated for w, g in both_solved)


def test_every_ground_plan_is_valid_on_the_full_problem(engines):
    least, rows = engines
    solved = [(t, g) for t, _, _, _, g in rows if g.solved]
    assert len(solved) >= least["solved"]
    for task, result in solved:
        verdict = validate(task.domain.path, task.path, result.plan)
        assert verdict.valid, (task.path, verdict.reason)


def test_reachability_never_refutes_a_task_fast_downward_solves(verdicts):
    least, verdicts = verdicts
    refuted = 0
    for _, sub, driver, warm in verdicts:
        reachable = reachability.goal_reachable(sub)
        assert reachable is not None, sub.domain.name  # every shipped domain is within the check's reach
        if not reachable:
            refuted += 1
            assert not driver.solved, (sub.name, len(sub.objects))
            assert warm.proof == warm_engine.REACHABILITY
    assert refuted >= least["refuted"]  # unsolvable sub-tasks are decided without a planner call


def test_reachability_ignores_negative_preconditions():
    """LogisticsPlus drives only into unlocked locations, `(not (locked ?l))`: a locked goal hub stays
    reachable in the relaxation (unlocking deletes `locked`, which the relaxation cannot express)."""
    task = load_task(ROOT / "data" / "logisticsplus" / "train" / "difficultlogistics_problem_3.pddl")
    locked = {a for a in task.init if a[0] == "locked"}
    assert locked
    assert reachability.goal_reachable(task) is True
    result = planner.plan(task.domain.path, task, BUDGET, engine="warm")
    assert result.solved


def test_reachability_refutes_a_maze_cut_off_from_its_goal():
    task = load_task(_problems("mazenamo/train", 1)[0])
    goal_cells = {x for atom in task.goal for x in atom[1:] if task.objects.get(x) == "pos"}
    sub = task.restrict(task.goal_objects() | {o for o, t in task.objects.items() if t == "robot"})
    assert goal_cells and reachability.goal_reachable(sub) is False
    result = planner.plan(task.domain.path, sub, BUDGET, engine="warm")
    assert result.status == "unsolvable" and result.proof == warm_engine.REACHABILITY
    assert planner.plan(task.domain.path, sub, BUDGET, engine="driver").status == "unsolvable"


def test_search_options_come_from_the_driver_alias_table():
    options = warm_engine.search_options("lama-first")
    assert options[0] == "--search" and "lazy_greedy" in options[1]


def test_a_slow_translation_is_stopped_at_the_deadline():
    problem = ROOT / "data" / "mazenamo" / "test" / "12x12-medium" / "mazenamo_problem_0.pddl"
    task = load_task(problem)
    start = time.monotonic()
    result = planner.plan(task.domain.path, str(problem), 1.0, engine="warm")
    elapsed = time.monotonic() - start
    assert result.status == "timeout" and "translating" in result.message
    assert elapsed < 1.5


def test_a_bad_problem_is_a_planner_error_not_a_crash(tmp_path):
    domain = ROOT / "domains" / "mazenamo" / "domain.pddl"
    bad = tmp_path / "bad.pddl"
    bad.write_text("(define (problem x) (:domain mazenamo) (:objects r - robot) (:init (nosuch r)) (:goal (and)))")
    result = planner.plan(domain, str(bad), 10, engine="warm")
    assert result.status == "error" and "translator" in result.message
