"""`plan`: full-problem baseline through click's runner and as a real subprocess."""

import json

import pytest
from click.testing import CliRunner

from conftest import TEST_DATA, fd_processes_of, published_domain, published_problems, requires_shared, run_tool
from iflax_tools import exitcodes
from iflax_tools.tools.plan import main as plan_cmd

PIGEONS = str(TEST_DATA / "pigeons-domain.pddl")


def invoke(*args, input=None):
    return CliRunner().invoke(plan_cmd, [str(a) for a in args], input=input)


def test_plan_writes_sas_plan_and_report(tmp_path):
    report = tmp_path / "r.json"
    res = invoke("--domain", PIGEONS, TEST_DATA / "pigeons-3.pddl", "--report", report)
    assert res.exit_code == 0, res.output
    lines = res.stdout.splitlines()
    assert len(lines) == 4 and lines[-1] == "; cost = 3 (unit cost)"
    info = json.loads(report.read_text())
    assert info["status"] == "solved" and info["valid"] and info["plan_length"] == 3
    assert info["format"] == "iflax-plan-report" and info["evaluated"] >= 1


def test_plan_from_stdin():
    res = invoke("--domain", PIGEONS, "-", input=(TEST_DATA / "pigeons-3.pddl").read_text())
    assert res.exit_code == 0 and "; cost = 3" in res.stdout


def test_unsolvable_exit_code(tmp_path):
    out = tmp_path / "plan.txt"
    res = invoke("--domain", PIGEONS, TEST_DATA / "pigeons-unsolvable.pddl", "-o", out, "--report", tmp_path / "r.json")
    assert res.exit_code == exitcodes.UNSOLVABLE
    assert not out.exists() and res.stdout == ""
    assert json.loads((tmp_path / "r.json").read_text())["status"] == "unsolvable"


def test_timeout_returns_on_time_and_cleans_up(tmp_path):
    res = run_tool("plan", "--domain", PIGEONS, TEST_DATA / "pigeons-hard.pddl", "--budget", "1",
                   "--report", tmp_path / "r.json")
    assert res.returncode == exitcodes.TIMEOUT
    assert json.loads((tmp_path / "r.json").read_text())["status"] == "timeout"
    # The planner's own wall clock, from start to kill; the tool's interpreter start-up is not budgeted.
    assert json.loads((tmp_path / "r.json").read_text())["wall_time"] < 1.5
    assert fd_processes_of("pigeons-hard.pddl") == []


@pytest.mark.parametrize(
    "problem,extra,code",
    [
        ("(define (problem x) (:domain pigeons) (:objects", ["--domain", PIGEONS], exitcodes.BAD_INPUT),
        ("(define (problem x) (:domain pigeons) (:objects) (:init) (:goal (and)))", ["--domain", "/no/such.pddl"],
         exitcodes.DOMAIN_NOT_FOUND),
        ("(define (problem x) (:domain nosuchdomain) (:objects) (:init) (:goal (and)))", [], exitcodes.DOMAIN_NOT_FOUND),
        ("", ["--domain", PIGEONS], exitcodes.BAD_INPUT),
    ],
    ids=["malformed", "missing-domain", "unknown-domain", "empty-stdin"],
)
def test_bad_input_one_line_code_no_output(tmp_path, problem, extra, code):
    out = tmp_path / "plan.txt"
    res = run_tool("plan", *extra, "-", "-o", out, input=problem)
    assert res.returncode == code
    assert res.stdout == ""
    assert len(res.stderr.strip().splitlines()) == 1 and res.stderr.startswith("plan: ")
    assert not out.exists() and list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", ["--budget", "--time-limit"])  # the old name stays an alias
def test_bad_budget(name):
    res = invoke("--domain", PIGEONS, TEST_DATA / "pigeons-3.pddl", name, "0")
    assert res.exit_code == exitcodes.BAD_INPUT and "--budget" in res.output


@requires_shared
def test_published_8x8_plan_validates(tmp_path):
    dom = published_domain("mazenamo")
    prob = published_problems("mazenamo/8x8_train")[0]
    out = tmp_path / "plan.txt"
    res = run_tool("plan", "--domain", dom, prob, "-o", out, "--budget", "30")
    assert res.returncode == 0, res.stderr
    check = run_tool("validate", "--domain", dom, prob, out)
    assert check.returncode == 0, check.stderr


def test_killed_planner_is_a_planner_error_and_leaves_nothing(tmp_path):
    """Kill Fast Downward's search process under a running `plan`: one line, exit 30, no process left."""
    import os
    import signal
    import subprocess
    import time

    from conftest import BIN

    env = dict(os.environ, TMPDIR=str(tmp_path))
    out = tmp_path / "plan.txt"
    proc = subprocess.Popen([str(BIN / "plan"), "--domain", PIGEONS, str(TEST_DATA / "pigeons-hard.pddl"),
                             "--budget", "60", "-o", str(out), "--report", str(tmp_path / "r.json")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    deadline = time.monotonic() + 30
    search = []
    while not search and time.monotonic() < deadline:
        time.sleep(0.1)
        search = [p for p in fd_processes_of(str(tmp_path)) if "bin/downward" in
                  open(f"/proc/{p}/cmdline", "rb").read().replace(b"\0", b" ").decode(errors="replace")]
    assert search, "the search process never started"
    for pid in search:
        os.kill(pid, signal.SIGKILL)
    stdout, stderr = proc.communicate(timeout=30)
    assert proc.returncode == exitcodes.PLANNER_ERROR
    assert stdout == "" and len(stderr.strip().splitlines()) == 1
    assert stderr.strip().splitlines()[-1].startswith("plan: error:")
    assert not out.exists()
    assert json.loads((tmp_path / "r.json").read_text())["status"] == "error"
    assert fd_processes_of(str(tmp_path)) == []


def test_many_problems_into_a_folder_resume_and_give_the_worst_code(tmp_path):
    out, problems = tmp_path / "out", [TEST_DATA / "pigeons-3.pddl", TEST_DATA / "pigeons-unsolvable.pddl"]
    res = invoke("--domain", PIGEONS, *problems, "--out-dir", out, "--plan-dir", tmp_path / "plans")
    assert res.exit_code == exitcodes.UNSOLVABLE and res.stdout == ""
    assert sorted(p.name for p in out.iterdir()) == ["pigeons-3.json", "pigeons-unsolvable.json"]
    assert [p.name for p in (tmp_path / "plans").iterdir()] == ["pigeons-3.plan"]
    again = invoke("--domain", PIGEONS, *problems, "--out-dir", out)
    assert "2 already done" in again.stderr


@pytest.mark.parametrize("extra", [[], ["--plan-dir", "p"]])
def test_many_problems_or_a_plan_dir_need_an_out_dir(extra):
    res = invoke("--domain", PIGEONS, TEST_DATA / "pigeons-3.pddl", TEST_DATA / "pigeons-3.pddl", *extra)
    assert res.exit_code == exitcodes.BAD_INPUT and "--out-dir" in res.stderr and res.stdout == ""


@pytest.mark.parametrize("engine", ["warm", "driver"])
def test_a_search_and_translator_options_of_ones_own_run_and_the_report_says_what_ran(engine, tmp_path):
    res = run_tool("plan", "--domain", PIGEONS, TEST_DATA / "pigeons-3.pddl", "--search", "astar(lmcut())",
                   "--translate-options", "--invariant-generation-max-candidates 10", "--engine", engine,
                   "--report", tmp_path / "r.json")
    assert res.returncode == 0, res.stderr
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["method"] == "search" and report["search"] == "astar(lmcut())" and report["alias"] is None
    assert report["translate_options"] == ["--invariant-generation-max-candidates", "10"] and report["valid"]
    bad = run_tool("plan", "--domain", PIGEONS, TEST_DATA / "pigeons-3.pddl", "--search", "astar(nosuch())",
                   "--engine", engine)
    assert bad.returncode == exitcodes.PLANNER_ERROR and len(bad.stderr.strip().splitlines()) <= 2


def gripper(n: int) -> str:
    balls = " ".join(f"ball{i}" for i in range(n))
    return (f"(define (problem gripper-costs-{n}) (:domain gripper-costs)\n"
            f"  (:objects rooma roomb - room {balls} - ball left right - gripper)\n"
            f"  (:init (= (total-cost) 0) (at-robby rooma) (free left) (free right) "
            + " ".join(f"(at ball{i} rooma)" for i in range(n)) + ")\n"
            "  (:goal (and " + " ".join(f"(at ball{i} roomb)" for i in range(n)) + "))\n"
            "  (:metric minimize (total-cost)))\n")


def test_a_fallback_alias_plans_what_the_first_configuration_cannot_and_the_report_says_so(tmp_path):
    """Optimal A* with LM-cut cannot prove a 40-ball Gripper plan optimal in seconds; lama-first plans it at once."""
    domain = TEST_DATA / "classic" / "gripper-costs" / "domain.pddl"
    big, small = tmp_path / "big.pddl", tmp_path / "small.pddl"
    big.write_text(gripper(40))
    small.write_text(gripper(2))
    out = tmp_path / "out"
    proc = run_tool("plan", "--domain", domain, big, small, "--alias", "seq-opt-lmcut", "--fallback-alias",
                    "lama-first", "--budget", "8", "--out-dir", out, timeout=120)
    assert proc.returncode == 0, proc.stderr
    first, second = (json.loads((out / f"{n}.json").read_text()) for n in ("big", "small"))
    assert first["status"] == "solved" and first["alias"] == "lama-first" and first["valid"] is True
    assert first["first_try"]["alias"] == "seq-opt-lmcut" and first["first_try"]["status"] == "timeout"
    assert second["alias"] == "seq-opt-lmcut" and "first_try" not in second
    bad = run_tool("plan", big, "--domain", domain, "--fallback-alias", "no-such-alias")
    assert bad.returncode == exitcodes.BAD_INPUT and len(bad.stderr.strip().splitlines()) == 1
