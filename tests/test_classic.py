"""Standard PDDL beyond typed STRIPS (tests/data/classic: action costs and :metric, negative preconditions and
goals, constants, `either`): `plan` and `validate` pass the files to Fast Downward and VAL untouched and agree
with plain Fast Downward; the pruned pipeline (an untrained model) returns valid plans too, or says in one line
which construct it cannot read. Real planner, real VAL."""

import subprocess
import sys

import pytest

from conftest import TEST_DATA, run_tool
from iflax_tools.planner import fast_downward_driver

CLASSIC = sorted(p.name for p in (TEST_DATA / "classic").iterdir() if p.is_dir())


def files(name):
    return TEST_DATA / "classic" / name / "domain.pddl", TEST_DATA / "classic" / name / "problem.pddl"


def plain_fd(domain, problem, tmp_path):
    """Return (exit code, plan file text) of Fast Downward's own driver on the files, lama-first."""
    plan = tmp_path / "fd.plan"
    proc = subprocess.run([sys.executable, fast_downward_driver(), "--plan-file", str(plan), "--alias", "lama-first",
                           str(domain), str(problem)], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    return proc.returncode, plan.read_text() if plan.exists() else ""


@pytest.mark.parametrize("name", CLASSIC)
def test_plan_and_validate_agree_with_plain_fast_downward(name, tmp_path):
    domain, problem = files(name)
    code, fd_plan = plain_fd(domain, problem, tmp_path)
    assert code == 0 and fd_plan
    (tmp_path / "fd.txt").write_text(fd_plan)
    assert run_tool("validate", "--domain", domain, problem, tmp_path / "fd.txt").returncode == 0
    ours = run_tool("plan", "--domain", domain, problem)
    assert ours.returncode == 0, ours.stderr
    assert ours.stdout.strip().splitlines()[-1] == fd_plan.strip().splitlines()[-1]  # FD's own cost line
    (tmp_path / "ours.txt").write_text(ours.stdout)
    assert run_tool("validate", "--domain", domain, problem, tmp_path / "ours.txt").returncode == 0


def test_a_task_with_action_costs_keeps_its_general_cost_line():
    domain, problem = files("gripper-costs")
    ours = run_tool("plan", "--domain", domain, problem)
    assert ours.returncode == 0 and "(general cost)" in ours.stdout.splitlines()[-1]


@pytest.mark.parametrize("name", CLASSIC)
def test_the_pruned_pipeline_plans_them_with_an_untrained_model(name, tmp_path):
    domain, problem = files(name)
    model = tmp_path / "untrained.npz"
    assert run_tool("score", "--init", "--domain", domain, "-o", model).returncode == 0
    res = subprocess.run(["bash", "-o", "pipefail", "-c",
                          f"pddl2graph --domain {domain} {problem} | score -m {model} | "
                          f"plan3r --domain {domain} --budget 30 > {tmp_path / 'plan.txt'}"],
                         capture_output=True, text=True, timeout=300,
                         env={"PATH": f"{TEST_DATA.parent.parent / 'bin'}:/usr/bin:/bin"})
    assert res.returncode == 0, res.stderr
    assert run_tool("validate", "--domain", domain, problem, tmp_path / "plan.txt").returncode == 0
    if name == "gripper-costs":  # the sub-task's plan has the full task's costs: FD's own cost line says so
        assert "(general cost)" in (tmp_path / "plan.txt").read_text().splitlines()[-1]


def test_a_construct_the_pruned_pipeline_cannot_read_is_named_in_one_line(tmp_path):
    domain, _ = files("lights-negative")
    problem = tmp_path / "p.pddl"
    problem.write_text("(define (problem p) (:domain lights-negative) (:objects s1 - switch l1 l2 - lamp)\n"
                       "  (:init (wired s1 l1)) (:goal (or (on l1) (on l2))))\n")
    res = run_tool("pddl2graph", "--domain", domain, problem)
    assert res.returncode == 40 and res.stdout == ""
    assert len(res.stderr.strip().splitlines()) == 1 and "'or'" in res.stderr and "plan" in res.stderr
    whole = run_tool("plan", "--domain", domain, problem)  # FD reads it: plan passes the file on untouched
    assert whole.returncode == 0, whole.stderr
