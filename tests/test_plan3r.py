"""plan3r on real mazes with the real planner: expansion, each 3R outcome, deploy clean-up, train choice, inputs."""

import json
import subprocess
import time

import pytest
from click.testing import CliRunner

from iflax_tools import api, exitcodes, reachability
from iflax_tools.expansion import Context, plan_objects
from iflax_tools.pddl_task import load_task
from iflax_tools.methods import METHODS, Settings
from iflax_tools.recovery import _restart, relaxed_plan_objects, sketch_set
from iflax_tools.planner import parse_plan, plan
from iflax_tools.rules import load_rules, require_rules
from iflax_tools.tools.plan3r import main
from iflax_tools.validator import validate

from conftest import ROOT, TEST_DATA, fd_processes_of, published_problems, requires_shared, run_tool
from lower_records import plan_based_record, uniform_record

MAZE = TEST_DATA / "lower" / "maze3x3.pddl"
TINY = TEST_DATA / "tiny" / "problem.pddl"
BIG = ROOT / "data" / "mazenamo" / "test" / "12x12-medium" / "mazenamo_problem_0.pddl"  # seconds of search whole


def maze(i):
    return published_problems("mazenamo/8x8_train")[i]


def plan3r(*args, tmp_path):
    report = tmp_path / "report.json"
    proc = run_tool("plan3r", *args, "--report", report, timeout=180)
    info = json.loads(report.read_text()) if report.exists() else None
    return proc, info


def assert_valid(info, proc):
    assert proc.returncode == 0, proc.stderr
    assert info["status"] == "solved" and info["valid"] is True
    steps = parse_plan(proc.stdout)
    assert steps == info["plan"] and proc.stdout.endswith("(unit cost)\n")
    assert validate(info["domain"], info["problem"], steps).valid


def test_perfect_scores_solve_in_the_expansion_stage(tmp_path):
    rec = tmp_path / "rec.json"
    _, used = plan_based_record(MAZE, path=rec)
    proc, info = plan3r(rec, "--budget", "60", tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["stage"] == "expansion" and info["method"] == "iflax"
    assert set(info["objects"]) == used and info["n_all_objects"] == 15
    assert info["selection_ratio"] == pytest.approx(len(used) / 15, abs=1e-6)
    assert [c["branch"] for c in info["calls"]] == ["expansion"] and info["evaluated"] == info["calls"][0]["evaluated"]
    assert info["ssp_evaluated_original"] == info["evaluated"]


@requires_shared
def test_scores_omitting_a_critical_obstacle_are_recovered_by_a_named_branch(tmp_path):
    rec = tmp_path / "rec.json"
    _, used = plan_based_record(maze(0), hit=1.0, miss=0.0, path=rec, omit=("o42",))
    assert "o42" in used  # the lama plan pushes and lifts o42
    # the driver engine: its ~0.15 s per call makes the 0.05 s T1 run out on the first set, before o42's
    # (the warm engine refutes the small sets at once and reaches the full set, o42 included, in time)
    proc, info = plan3r(rec, "--budget", "40", "--t1", "0.05", "--engine", "driver", tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["stage"] in ("repair", "restart", "rollback")
    assert info["branches"][info["stage"]]["winner"] is True
    assert info["stuck"]["n"] == 0 and "o42" not in info["stuck"]["current"]
    assert "o42" in info["objects"]  # Comp brought it back through its cell
    # (no expansion call at all on a machine so loaded that T1 ran out before the first set's call began)
    assert {c["branch"] for c in info["calls"]} >= {"relax", info["stage"]}
    assert "continued" not in info["branches"].get("repair", {})  # the relaxed plan brought o42 to Repair's set


@requires_shared
@pytest.mark.parametrize("early", [False, True])
def test_the_relaxed_plan_starts_at_the_stuck_or_beside_expansion(tmp_path, early):
    rec = tmp_path / "rec.json"
    plan_based_record(maze(0), hit=1.0, miss=0.0, path=rec, omit=("o42",))
    # T1 of half a second: on a loaded machine a forked branch may take tens of milliseconds to make its call
    # (the stuck call not kept: on a loaded machine it could finish before a relaxed plan started at the stuck)
    proc, info = plan3r(rec, "--budget", "40", "--t1", "0.5", "--engine", "driver", "--no-keep-stuck",
                        "--early-relax" if early else "--no-early-relax", tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["early_relax"] is early and info["stage"] in ("repair", "restart", "rollback")
    (relax,) = [c for c in info["calls"] if c["branch"] == "relax"]
    assert relax["status"] == "solved" and relax["translate_time"] > 0 and relax["operators"] > 0
    stuck_at = info["stuck"]["at"]
    assert stuck_at >= 0.5
    assert (relax["start"] < 0.5) if early else (relax["start"] >= stuck_at)


def _everything_first(tmp_path):
    """Return (record, rules file): every object of a 12×12 maze scored 1 (so the first set is the whole problem,
    and Repair's set can only be that set), and rules whose relaxed plan is read off the delete relaxation in a
    fraction of the seconds that set's search takes, so that the kept call is decided while it runs."""
    rec = tmp_path / "rec.json"
    uniform_record(BIG, 1.0, rec)
    rules = json.loads((ROOT / "domains" / "mazenamo" / "rules.json").read_text())
    rules["relaxations"]["DR"] = {"description": "the delete relaxation", "steps": [], "plan": "delete-relaxed"}
    rules["default_relaxation"] = "DR"
    given = tmp_path / "dr.json"
    given.write_text(json.dumps(rules))
    return rec, given


def test_a_stuck_call_on_repairs_own_set_goes_on_as_repair(tmp_path):
    rec, rules = _everything_first(tmp_path)
    proc, info = plan3r(rec, "--budget", "60", "--t1", "0.05", "--rules", rules, tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["keep_stuck"] is True and info["stuck"]["n"] == 0
    assert info["branches"]["repair"]["continued"] is True and "goes on as Repair's search" in proc.stderr
    assert "Restart and Rollback yield the cores to it" in proc.stderr
    (first,) = [c for c in info["calls"] if c["branch"] == "expansion"]  # one call, never started again
    assert first["n_objects"] == info["n_all_objects"] and first["time"] > 0.05
    assert not [c for c in info["calls"] if c["branch"] == "repair"]
    assert not [c for c in info["calls"] if c["branch"] in ("restart", "rollback")
                and c["n_objects"] == info["n_all_objects"]]  # the set Repair holds is nobody else's
    if info["stage"] == "repair":  # (Rollback may plan a smaller set first)
        assert first["status"] == "solved" and info["evaluated"] == first["evaluated"]


def test_without_keep_stuck_repair_starts_the_stuck_set_again(tmp_path):
    rec, rules = _everything_first(tmp_path)
    proc, info = plan3r(rec, "--budget", "60", "--t1", "0.05", "--rules", rules, "--no-keep-stuck",
                        tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["keep_stuck"] is False and info["stuck"]["n"] == 0
    (first,) = [c for c in info["calls"] if c["branch"] == "expansion"]
    assert first["status"] == "timeout" and first["time"] < 1.0
    assert "continued" not in info["branches"].get("repair", {})


def test_a_paused_stuck_call_goes_on_as_rollbacks_search_once_rollback_reaches_its_set(tmp_path):
    """The first set lacks the one cell of the maze the goal cannot be reached without (refuted in milliseconds);
    the second adds it, and grounding nearly the whole maze takes seconds: stuck at T1. One cell of Repair's patch
    (the relaxed path widened by a step) that the plan does not use scores 0, so Repair's set is not the stuck set:
    the stuck call is set aside, and Rollback's first one-by-one set, the first set and that cell, is the stuck set."""
    rec, rules = _everything_first(tmp_path)
    task = load_task(BIG)
    used = plan_objects(task, plan(task.domain.path, task.path, 60).plan)
    cut = [o for o in sorted(used - task.goal_objects()) if not reachability.goal_reachable(
        task.restrict(frozenset(task.objects) - {o}), time.monotonic() + 30)]
    assert cut, "no cell of the plan's path is a cut"
    ctx = Context(task, {}, load_rules(str(rules)))
    patch = sketch_set(task, ctx.rules, relaxed_plan_objects(ctx, None, time.monotonic() + 30), margin=1)
    aside = sorted(patch - used - task.goal_objects() - set(cut))
    assert aside, "Repair's patch holds only the plan's objects"
    record = json.loads(rec.read_text())
    record["scores"] = [0.75 if o == cut[0] else 0.0 if o == aside[0] else 1.0 for o in record["objects"]]
    rec.write_text(json.dumps(record) + "\n")
    stuck_size = len(task.objects) - 1
    proc, info = plan3r(rec, "--budget", "60", "--t1", "0.5", "--rules", rules, "--pause-stuck",
                        tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["pause_stuck"] is True and info["stuck"] is not None, info["stage"]
    assert info["stuck"]["n"] == 1 and len(info["stuck"]["current"]) == stuck_size
    assert "goes on as Rollback's search" in proc.stderr, proc.stderr
    assert info["branches"]["rollback"]["continued"] is True
    on_stuck_set = [c["branch"] for c in info["calls"] if c["n_objects"] == stuck_size]
    assert on_stuck_set.count("expansion") == 1 and "rollback" not in on_stuck_set  # Rollback never plans it again


def test_a_sketch_margin_widens_repairs_patch_by_the_neighbouring_cells():
    task = load_task(MAZE)
    rules = require_rules(task)
    # a relaxed path p0 -> p1 -> p2 through light o1: Comp adds o1's cell's pair, the margin the cells below
    assert sketch_set(task, rules, ["p0", "p1", "p2"]) == {"r", "p0", "p1", "p2", "o1"}
    widened = sketch_set(task, rules, ["p0", "p1", "p2"], margin=1)
    assert widened == {"r", "p0", "p1", "p2", "o1", "p3", "p4", "p5", "o2", "o3", "o4"}  # p3's o2 and o3 with it


@requires_shared
@pytest.mark.parametrize("margin", [None, "0", "2"])
def test_a_sketch_margin_plans_valid_plans_and_the_report_says_so(tmp_path, margin):
    rec = tmp_path / "rec.json"
    plan_based_record(maze(0), hit=1.0, miss=0.0, path=rec, omit=("o42",))
    proc, info = plan3r(rec, "--budget", "40", "--t1", "0.05", "--engine", "driver",
                        *(["--sketch-margin", margin] if margin else []), tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["sketch_margin"] == (int(margin) if margin else 1)  # iflax's default: one step
    assert info["refute"] is None  # iflax's default: no refuter
    assert info["stage"] in ("repair", "restart", "rollback") and info["branches"]["relax"]["status"] == "solved"


def test_the_refuter_is_the_methods_unless_the_run_names_one():
    assert Settings(method="iflax").refuter() is None
    assert Settings(method="iflax", refute="blind-0.5s").refuter() == "blind-0.5s"  # plan3r --refute blind-0.5s
    assert Settings(method="flax").refuter() is None and Settings(method="ploi").refuter() is None
    assert Settings(method="iflax", refute="none").refuter() is None  # plan3r --refute none
    assert Settings(method="iflax").refuter("lama") is None  # no scores: the full problem, lama's way
    assert Settings(method="flax", refute="blind").refuter() == "blind"


def test_restart_adds_another_relaxations_path_when_its_base_holds_no_plan():
    """Generated 12x12 maze 4 of our validation set: RR1 (light obstacles removed) gives a path whose closed set
    holds no plan; RR3's path (heavy ones removed) joins it, and Restart plans a valid plan from the larger base."""
    task = api.load(ROOT / "data" / "mazenamo" / "val12" / "mazenamo_problem_4.pddl")
    rules = require_rules(task)
    calls = []
    ctx = Context(task, api.score(task, ROOT / "data" / "models" / "mazenamo.npz"), rules, on_call=calls.append)
    sketch = relaxed_plan_objects(ctx, None, time.monotonic() + 60)
    base = sketch_set(task, rules, sketch)
    out = _restart(ctx, None, sketch, Settings(restart_rules=("RR3",)), time.monotonic() + 120)
    assert out.status == "solved" and validate(task.domain.path, task.path, out.plan).valid
    first, relaxed = calls[1], calls[2]  # calls[0]: the RR1 relaxed plan above
    assert (first.branch, first.n_objects, first.status) == ("restart", len(base), "unsolvable")
    assert relaxed.branch == "restart" and relaxed.status == "solved" and relaxed.n_objects > len(base)
    assert set(out.objects) >= base and plan_objects(task, out.plan) <= set(out.objects)


def test_t1_share_sets_the_expansion_budget(tmp_path):
    rec = tmp_path / "rec.json"
    plan_based_record(MAZE, path=rec)
    proc, info = plan3r(rec, "--budget", "12", "--t1-share", "0.25", tmp_path=tmp_path)
    assert_valid(info, proc)
    assert (info["t1"], info["t2"]) == (3.0, 9.0)
    proc, info = plan3r(rec, "--budget", "12", "--t1-share", "0.25", "--t1", "2", tmp_path=tmp_path)
    assert (info["t1"], info["t2"]) == (2.0, 10.0)  # seconds given: they rule
    result = CliRunner().invoke(main, [str(rec), "--t1-share", "1.5"])
    assert result.exit_code == exitcodes.BAD_INPUT and "--t1-share" in result.output


@requires_shared
def test_adversarial_scores_still_give_a_valid_plan_through_recovery(tmp_path):
    rec = tmp_path / "rec.json"
    uniform_record(maze(0), 0.99, rec)
    # (the kept call, which would go on as Repair's search here, has its own tests above)
    proc, info = plan3r(rec, "--budget", "40", "--t1", "0.05", "--no-keep-stuck", tmp_path=tmp_path)
    assert_valid(info, proc)
    # Every set above 0.81 is the full one, so Repair re-plans it with the fresh T2 (Restart leaves it to Repair).
    assert info["stage"] in ("restart", "rollback", "repair") and info["stuck"]["current"] and info["calls"][0]["status"] == "timeout"


@requires_shared
def test_deploy_mode_leaves_no_planner_process_alive(tmp_path, monkeypatch):
    marker = tmp_path / "fdtmp"
    marker.mkdir()
    monkeypatch.setenv("TMPDIR", str(marker))
    rec = tmp_path / "rec.json"
    plan_based_record(maze(4), hit=1.0, miss=0.9, path=rec)
    proc, info = plan3r(rec, "--budget", "60", "--t1", "0.05", tmp_path=tmp_path)
    assert_valid(info, proc)
    terminated = [b for b, s in info["branches"].items() if s.get("status") == "terminated"]
    assert terminated, info["branches"]  # someone was still planning when the winner returned
    assert fd_processes_of(str(marker)) == []
    assert list(marker.iterdir()) == []  # and their temporary directories are gone


@requires_shared
def test_train_mode_keeps_the_plan_with_fewest_evaluated_states(tmp_path):
    rec = tmp_path / "rec.json"
    plan_based_record(maze(4), hit=1.0, miss=0.9, path=rec)
    proc, info = plan3r(rec, "--budget", "60", "--t1", "0.05", "--mode", "train", tmp_path=tmp_path)
    assert_valid(info, proc)
    solved = {b: s["evaluated"] for b, s in info["branches"].items() if b != "relax" and s["status"] == "solved"}
    assert len(solved) >= 2 and len(set(solved.values())) >= 2, info["branches"]
    assert info["evaluated"] == min(solved.values()) and solved[info["stage"]] == info["evaluated"]
    assert info["mode"] == "train"


def test_plain_pddl_input_says_so_and_plans_with_lama(tmp_path):
    proc, info = plan3r(MAZE, "--method", "iflax", tmp_path=tmp_path)
    assert_valid(info, proc)
    assert "no scores" in proc.stderr and info["method"] == "lama" and info["stage"] == "full"
    assert info["selection_ratio"] == 1.0


@pytest.mark.parametrize("method", ["lama", "ploi", "flax", "iflax"])
def test_every_method_solves_the_hand_made_maze(tmp_path, method):
    rec = tmp_path / "rec.json"
    plan_based_record(MAZE, hit=1.0, miss=0.3, path=rec)
    proc, info = plan3r(rec, "--method", method, "--budget", "30", "--ssp", tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["method"] == method
    assert info["stage"] == ("full" if method == "lama" else "expansion")
    assert info["ssp_evaluated_necessary"] is not None and info["calls"][-1]["branch"] == "ssp"
    assert info["t1"] == pytest.approx(METHODS[method].t1_share * 30, abs=1e-3)


def test_a_domain_without_rules_recovers_with_rules_inferred(tmp_path):
    from iflax_tools.pddl_task import load_task

    task = load_task(TINY)
    rec = tmp_path / "rec.json"
    objs = sorted(task.objects)
    rec.write_text(json.dumps({"problem": task.path, "domain": task.domain.path, "objects": objs,
                               "scores": [0.5] * len(objs), "goal_objects": []}) + "\n")
    # (no expansion call kept past T1: on so small a task it could finish before the relaxed plan is read)
    proc, info = plan3r(rec, "--budget", "30", "--t1", "0.01", "--no-keep-stuck", tmp_path=tmp_path)
    assert "no rules file: recovery rules inferred" in proc.stderr and info["rules"] == "inferred"
    assert info["rule"] == "DR" and any("inferred" in n for n in info["notes"])
    assert_valid(info, proc)
    assert info["stage"] in ("repair", "restart", "rollback") and info["branches"]["relax"]["status"] == "solved"
    relax_calls = [c for c in info["calls"] if c["branch"] == "relax"]
    assert len(relax_calls) == 1 and relax_calls[0]["message"].startswith("delete-relaxed")


@pytest.mark.parametrize("method", ["ploi", "iflax"])
def test_the_budget_bounds_the_wall_time_with_scoring(method, tmp_path):
    """A record whose scoring took 28 of a 30 s budget leaves the planner 2 s: no stage plans past the budget."""
    rec = tmp_path / "rec.json"
    record = uniform_record(BIG, 1.0, rec)  # every object at once: seconds of search on the whole maze
    rec.write_text(json.dumps({**record, "scoring_time": 28.0}) + "\n")
    proc, info = plan3r(rec, "--method", method, "--budget", "30", tmp_path=tmp_path)
    assert info["planning_time"] < 2.5 and info["wall_time"] < 30.5
    assert all(c["start"] + c["time"] < 2.5 for c in info["calls"])


@pytest.mark.parametrize("method", ["ploi", "flax"])
def test_rules_are_not_inferred_where_expansion_solves(method, tmp_path):
    from iflax_tools.pddl_task import load_task

    task = load_task(TINY)
    rec = tmp_path / "rec.json"
    objs = sorted(task.objects)
    rec.write_text(json.dumps({"problem": task.path, "domain": task.domain.path, "objects": objs,
                               "scores": [1.0] * len(objs), "goal_objects": []}) + "\n")
    proc, info = plan3r(rec, "--method", method, "--budget", "30", tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["stage"] == "expansion" and info["rules"] is None and info["rule"] is None
    assert info["notes"] == [] and "inferred" not in proc.stderr


def test_plan3r_plans_with_a_given_rules_file_and_refuses_a_malformed_one(tmp_path):
    rec = tmp_path / "rec.json"
    plan_based_record(MAZE, hit=1.0, miss=0.3, path=rec)
    given = tmp_path / "mine.json"
    given.write_text((ROOT / "domains" / "mazenamo" / "rules.json").read_text())
    proc, info = plan3r(rec, "--budget", "30", "--rules", given, tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["rules"] == str(given) and info["notes"] == []
    given.write_text('{"format": "iflax-rules", "relaxations": {"X": {}}}')
    report = tmp_path / "bad.json"
    bad = run_tool("plan3r", rec, "--budget", "30", "--rules", given, "--report", report)
    assert bad.returncode == exitcodes.BAD_INPUT and bad.stdout == "" and not report.exists()
    assert len(bad.stderr.strip().splitlines()) == 1 and "malformed rules file" in bad.stderr


def test_unsolved_within_budget_exits_12_with_a_report(tmp_path):
    rec = tmp_path / "rec.json"
    uniform_record(MAZE, 0.99, rec)
    proc, info = plan3r(rec, "--method", "ploi", "--budget", "0.05", tmp_path=tmp_path)
    assert proc.returncode == exitcodes.UNSOLVED and proc.stdout == ""
    assert info["status"] == "unsolved" and info["stage"] == "none" and info["plan"] == []


@pytest.mark.parametrize("args, message", [
    (["--budget", "0"], "--budget must be > 0"),
    (["--budget", "-3"], "--budget must be > 0"),
    (["--t2", "0"], "--t2 must be > 0"),
    (["--gamma", "1"], "--gamma must be in (0, 1)"),
    (["--rule", "RR9"], "unknown relaxation rule 'RR9'"),
    (["--sketch-margin", "-1"], "--sketch-margin must be at least 0"),
    (["--restart-rules", "RR3,RR9"], "unknown relaxation rule 'RR9'"),
])
def test_bad_options_are_one_line_errors(tmp_path, args, message):
    rec = tmp_path / "rec.json"
    uniform_record(MAZE, 0.5, rec)
    out = tmp_path / "plan.txt"
    result = CliRunner().invoke(main, [str(rec), *args, "-o", str(out)])
    assert result.exit_code == exitcodes.BAD_INPUT
    assert result.output.strip().count("\n") == 0 and message in result.output
    assert not out.exists()


def test_malformed_records_are_bad_input(tmp_path):
    rec = tmp_path / "rec.json"
    rec.write_text(json.dumps({"problem": str(MAZE), "objects": ["r"], "scores": [0.1, 0.2]}) + "\n")
    result = CliRunner().invoke(main, [str(rec)])
    assert result.exit_code == exitcodes.BAD_INPUT and "same length" in result.output
    result = CliRunner().invoke(main, ["-"], input="{not json\n")
    assert result.exit_code == exitcodes.BAD_INPUT and "not JSON" in result.output


def test_clock_start_adds_the_end_to_end_time_of_the_users_pipeline(tmp_path):
    """`--clock-start T` (the shell's time before `pddl2graph`) gives end_to_end_time: the whole pipeline's wall
    time, so it covers the planner's clock (wall_time) and everything before plan3r started."""
    report = tmp_path / "r.json"
    cmd = (f"start=$(date +%s.%N); sleep 0.3; {ROOT}/bin/pddl2graph {MAZE} | {ROOT}/bin/score "
           f"| {ROOT}/bin/plan3r --budget 30 --ssp --clock-start $start --report {report} > /dev/null")
    subprocess.run(["bash", "-o", "pipefail", "-c", cmd], check=True, capture_output=True, timeout=120)
    info = json.loads(report.read_text())
    assert info["status"] == "solved" and info["ssp_time"] > 0
    assert info["end_to_end_time"] >= info["wall_time"] + 0.3  # the sleep happened before the pipeline's tools
    res = CliRunner().invoke(main, ["--out-dir", str(tmp_path / "d"), "--clock-start", "0", str(MAZE)])
    assert res.exit_code == exitcodes.BAD_INPUT and "--clock-start" in res.stderr


def pigeons_record(tmp_path):
    """15 pigeons and 15 holes, scored so that the first set lacks hole h14: that sub-task is unsolvable and
    slow to refute (pigeons-hard), the next one is solved at once."""
    graph = run_tool("pddl2graph", TEST_DATA / "pigeons-15.pddl", "--domain", TEST_DATA / "pigeons-domain.pddl")
    assert graph.returncode == 0, graph.stderr
    rec = json.loads(graph.stdout)
    rec["scores"] = [0.5 if o == "h14" else 0.9 for o in rec["objects"]]
    path = tmp_path / "pigeons.json"
    path.write_text(json.dumps(rec) + "\n")
    return path


def test_a_call_cap_lets_expansion_move_on_from_a_sub_task_it_cannot_refute(tmp_path):
    rec = pigeons_record(tmp_path)
    proc, info = plan3r(rec, "--method", "ploi", "--budget", "20", "--call-cap", "5%", tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["call_cap"] == 1.0 and info["stage"] == "expansion"
    assert [(c["n_objects"], c["status"]) for c in info["calls"]] == [(29, "capped"), (30, "solved")]
    assert 1.0 <= info["calls"][0]["time"] < 2.0
    proc, info = plan3r(rec, "--method", "ploi", "--budget", "2", tmp_path=tmp_path)  # no cap: the budget goes there
    assert proc.returncode == exitcodes.UNSOLVED
    assert [(c["n_objects"], c["status"]) for c in info["calls"]] == [(29, "timeout")]
    for bad in ("0", "-1", "x%", "ten"):
        result = CliRunner().invoke(main, [str(rec), "--call-cap", bad])
        assert result.exit_code == exitcodes.BAD_INPUT and "--call-cap" in result.output


def _shipped_record(problem, tmp_path):
    graph = run_tool("pddl2graph", problem)
    scored = run_tool("score", "-", input=graph.stdout)
    assert scored.returncode == 0, scored.stderr
    rec = tmp_path / "rec.json"
    rec.write_text(scored.stdout)
    return rec


def test_expansion_jobs_plan_threshold_steps_at_once(tmp_path):
    """Two steps run side by side; in train mode both finish and the plan with fewer evaluated states wins."""
    rec = _shipped_record(ROOT / "data" / "mazenamo" / "test" / "12x12-medium" / "mazenamo_problem_0.pddl", tmp_path)
    proc, info = plan3r(rec, "--budget", "20", "--expansion-jobs", "2", "--mode", "train", tmp_path=tmp_path)
    assert_valid(info, proc)
    searched = sorted((c for c in info["calls"] if c["branch"] == "expansion" and c["proof"] is None),
                      key=lambda c: c["start"])
    assert len(searched) >= 2
    first, second = searched[:2]
    assert second["start"] < first["start"] + first["time"]  # the second began before the first ended
    assert info["evaluated"] == min(c["evaluated"] for c in searched if c["status"] == "solved")


def test_expansion_jobs_below_one_are_bad_input(tmp_path):
    rec = _shipped_record(MAZE, tmp_path)
    proc, _ = plan3r(rec, "--expansion-jobs", "0", tmp_path=tmp_path)
    assert proc.returncode == exitcodes.BAD_INPUT and "--expansion-jobs" in proc.stderr


def test_refute_blind_runs_beside_each_call_and_the_report_says_so(tmp_path):
    rec = _shipped_record(ROOT / "data" / "mazenamo" / "test" / "12x12-medium" / "mazenamo_problem_0.pddl", tmp_path)
    proc, info = plan3r(rec, "--budget", "20", "--refute", "blind", "--expansion-jobs", "2", tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["refute"] == "blind" and info["expansion_jobs"] == 2


def test_a_relaxation_that_loses_the_goal_fails_its_branches_and_rollback_still_plans(tmp_path):
    """A rules file (inferred or written) whose relaxation removes every cell but the goal's has no relaxed plan:
    Repair and Restart give up, Rollback goes on and the run still returns a valid plan."""
    rules = json.loads((ROOT / "domains" / "mazenamo" / "rules.json").read_text())
    rules["relaxations"] = {"LOSE": {"description": "remove every non-goal cell",
                                     "steps": [{"op": "remove", "select": {"type": "pos", "goal": False}}]}}
    rules["default_relaxation"] = "LOSE"
    given = tmp_path / "lose.json"
    given.write_text(json.dumps(rules))
    rec = tmp_path / "rec.json"
    uniform_record(MAZE, 0.5, rec)
    # train mode: every branch runs to its end, so the relaxed plan's verdict is in the report even where Rollback
    # plans first; and no expansion call kept past T1 to finish first
    proc, info = plan3r(rec, "--budget", "30", "--t1", "0.01", "--rules", given, "--mode", "train",
                        "--no-keep-stuck", tmp_path=tmp_path)
    assert_valid(info, proc)
    assert info["branches"]["relax"]["status"] == "no relaxed plan"
    assert info["branches"]["repair"]["status"] == info["branches"]["restart"]["status"] == "no relaxed plan"
    assert info["stage"] == "rollback"
