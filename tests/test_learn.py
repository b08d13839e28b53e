"""`make learn DOMAIN=<name> TRAIN_DIR=<folder>`: a scorer for a domain of one's own from a folder of its problems,
with only the domain file given: the dry run's steps, a real run on a few problems (real planner, real training),
and the refusals (a problem of another domain, a missing domain file). The domain lives in a temporary domains/
folder (IFLAX_DOMAINS), so nothing is written into the project's."""

import json
import os
import shutil
import subprocess

import pytest

from iflax_tools.planner import parse_plan
from iflax_tools.validator import validate

from conftest import ROOT, SHARED, run_tool

PLOI = SHARED / "benchmarks" / "ploi"
requires_ploi = pytest.mark.skipif(not PLOI.is_dir(), reason="../shared/benchmarks/ploi is absent")


def make(tmp_path, *args, dry=False, timeout=600):
    env = {**os.environ, "IFLAX_DOMAINS": str(tmp_path / "domains")}
    cmd = ["make", "--no-print-directory", *(["-n"] if dry else []), "learn", *args, f"RUNS={tmp_path / 'runs'}",
           f"SHIPPED={tmp_path / 'models' / 'mine.npz'}", f"SHIPPED_OFFLINE={tmp_path / 'models' / 'mine-offline.npz'}"]
    return subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=timeout)


def gripper_folder(tmp_path, n):
    (tmp_path / "domains" / "mine").mkdir(parents=True)
    shutil.copy(PLOI / "domains" / "manygripper.pddl", tmp_path / "domains" / "mine" / "domain.pddl")
    folder = tmp_path / "problems"
    folder.mkdir()
    for i in range(n):
        shutil.copy(PLOI / "train" / "manygripper" / f"problem{i}.pddl", folder)
    return folder


@requires_ploi
def test_the_dry_run_names_every_step(tmp_path):
    folder = gripper_folder(tmp_path, 3)
    res = make(tmp_path, "DOMAIN=mine", f"TRAIN_DIR={folder}", "LEARN_EPOCHS=1", dry=True)  # one epoch: a later
    # epoch's dry run needs the earlier one's model
    assert res.returncode == 0, res.stderr
    out = res.stdout
    steps = ["split-problems", "--alias seq-opt-lmcut --fallback-alias lama-first", "budget-from", "train-step",
             "plan3r --mode train", "pick-best"]
    assert all(s in out for s in steps), out[-3000:]
    assert [out.index(s) for s in steps] == sorted(out.index(s) for s in steps)
    assert not (tmp_path / "runs").exists()


@requires_ploi
def test_a_real_run_on_five_problems_ships_a_scorer_that_plans(tmp_path):
    folder = gripper_folder(tmp_path, 5)
    res = make(tmp_path, "DOMAIN=mine", f"TRAIN_DIR={folder}", "LEARN_EPOCHS=2")
    assert res.returncode == 0, res.stdout[-2000:] + res.stderr[-2000:]
    learn = tmp_path / "runs" / "mine-learn"
    train, val = ((learn / f).read_text().split() for f in ("train.txt", "val.txt"))
    assert len(val) == 1 and sorted(train + val) == sorted(f"problem{i}" for i in range(5))
    sources = {json.loads(line)["source"] for line in (learn / "offline" / "labels.jsonl").read_text().splitlines()}
    assert sources <= {"full-seq-opt-lmcut", "full-lama"} and sources
    assert float((learn / "budget.txt").read_text()) >= 1
    assert [p.name for p in sorted((learn / "bilevel").glob("epoch-*"))] == ["epoch-01", "epoch-02"]
    picked = (learn / "pick.txt").read_text().strip()
    assert picked in ("offline", "epoch-01", "epoch-02") and "learn: shipped" in res.stderr
    shipped = tmp_path / "models" / "mine.npz"
    assert shipped.is_file() and (tmp_path / "models" / "mine-offline.npz").is_file()
    env = {**os.environ, "IFLAX_DOMAINS": str(tmp_path / "domains")}
    problem = folder / f"{val[0]}.pddl"
    graph = run_tool("pddl2graph", problem, env=env)
    scored = run_tool("score", "-m", shipped, input=graph.stdout, env=env)
    plan = run_tool("plan3r", "--budget", "30", input=scored.stdout, env=env)
    assert plan.returncode == 0, plan.stderr
    assert validate(tmp_path / "domains" / "mine" / "domain.pddl", problem, parse_plan(plan.stdout)).valid


@requires_ploi
def test_a_problem_of_another_domain_is_refused_in_one_line(tmp_path):
    folder = gripper_folder(tmp_path, 3)
    shutil.copy(PLOI / "train" / "manyferry" / "problem0.pddl", folder / "ferry0.pddl")
    res = make(tmp_path, "DOMAIN=mine", f"TRAIN_DIR={folder}")
    assert res.returncode != 0
    lines = [x for x in res.stderr.splitlines() if x.startswith("split-problems:")]
    assert len(lines) == 1 and "ferry0.pddl is a problem of domain 'ferry'" in lines[0]
    assert not (tmp_path / "runs" / "mine-learn" / "train.txt").exists()


def test_a_missing_domain_file_is_named(tmp_path):
    (tmp_path / "problems").mkdir()
    res = make(tmp_path, "DOMAIN=absent", f"TRAIN_DIR={tmp_path / 'problems'}")
    assert res.returncode != 0 and "learn: no " in res.stderr and "absent/domain.pddl" in res.stderr
