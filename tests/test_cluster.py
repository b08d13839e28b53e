"""--cluster on a real Ray cluster started here (a head on 127.0.0.1 with 2 CPUs): the same solved set and files
as without it, a worker killed mid-task leaves every output exactly once, the tools' own errors keep their exit
codes, and the Makefile's loop runs through it. Real planner, real model, real Ray."""

import json
import os
import re
import secrets
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import BIN, ROOT, fd_processes_of, run_make, run_tool
from iflax_tools import exitcodes
from iflax_tools.planner import parse_plan
from iflax_tools.validator import validate

pytest.importorskip("ray")

MAZES = [ROOT / "data" / "mazenamo" / "train" / f"mazenamo_problem_{i}.pddl" for i in range(20)]
RAY = Path(sys.executable).parent / "ray"
TASK_TITLE = "ray::_on_worker"  # the process title of a Ray worker while it runs one of our tasks


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def head(tmp_path_factory):
    """Return the address of a Ray head with 2 CPUs started for this module (stopped after it)."""
    port = free_port()
    log = open(tmp_path_factory.mktemp("ray") / "head.log", "w")
    # A head from `ray start` wants a token that exists before it starts (a fresh machine has no ~/.ray/auth_token):
    # one for this module, which the tools started here inherit.
    saved_token = os.environ.get("RAY_AUTH_TOKEN")
    os.environ["RAY_AUTH_TOKEN"] = secrets.token_hex(32)
    env = dict(os.environ, RAY_AUTH_MODE="token", RAY_USAGE_STATS_ENABLED="0")
    proc = subprocess.Popen(
        [str(RAY), "start", "--head", f"--port={port}", "--node-ip-address=127.0.0.1", "--num-cpus=2",
         "--include-dashboard=false", "--disable-usage-stats", "--block"],
        stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
    deadline = time.monotonic() + 90
    while True:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=1).close()
            break
        except OSError:
            assert proc.poll() is None and time.monotonic() < deadline, "the Ray head did not start"
            time.sleep(0.5)
    yield f"127.0.0.1:{port}"
    os.killpg(proc.pid, signal.SIGINT)  # `ray start --block` stops its processes at once on SIGINT (on SIGTERM: 30 s)
    try:
        proc.wait(30)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    log.close()
    if saved_token is None:
        os.environ.pop("RAY_AUTH_TOKEN")
    else:
        os.environ["RAY_AUTH_TOKEN"] = saved_token


@pytest.fixture(scope="module")
def scored(tmp_path_factory):
    """Return a file of the 20 mazes' scored records (shipped model)."""
    path = tmp_path_factory.mktemp("scored") / "scored.jsonl"
    graphs = run_tool("pddl2graph", *MAZES)
    res = run_tool("score", "-", input=graphs.stdout)
    assert res.returncode == 0, res.stderr
    path.write_text(res.stdout)
    return path


def reports_of(out: Path) -> dict:
    return {p.stem: json.loads(p.read_text()) for p in out.glob("*.json")}


def test_twenty_mazes_give_the_same_solved_set_and_valid_plans(head, scored, tmp_path):
    here, there = tmp_path / "here", tmp_path / "there"
    local = run_tool("plan3r", "--budget", "20", "--out-dir", here, "--jobs", "2", scored, timeout=300)
    remote = run_tool("plan3r", "--budget", "20", "--out-dir", there, "--cluster", head, scored, timeout=300)
    assert local.returncode == remote.returncode == 0, remote.stderr[-2000:]
    assert remote.stdout == ""
    mine, theirs = reports_of(here), reports_of(there)
    assert len(theirs) == 20 and {s for s, r in theirs.items() if r["status"] == "solved"} == \
        {s for s, r in mine.items() if r["status"] == "solved"}
    for maze in MAZES:
        report = theirs[maze.stem]
        assert report["problem"] == mine[maze.stem]["problem"] and report["domain"] == mine[maze.stem]["domain"]
        assert report["host"] == socket.gethostname() and report["planning_time"] <= 20
        steps = parse_plan((there / f"{maze.stem}.plan").read_text())
        assert steps == report["plan"] and validate(report["domain"], str(maze), steps).valid
    assert sorted(p.name for p in there.iterdir()) == sorted(p.name for p in here.iterdir())


def test_a_worker_killed_mid_task_leaves_every_output_once(head, scored, tmp_path):
    out = tmp_path / "out"
    proc = subprocess.Popen([str(BIN / "plan3r"), "--method", "lama", "--budget", "20", "--out-dir", str(out),
                             "--cluster", head, str(scored)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    killed, deadline = None, time.monotonic() + 60
    while killed is None and proc.poll() is None and time.monotonic() < deadline:
        busy = [pid for pid in fd_processes_of(TASK_TITLE) if _cmdline(pid).startswith(TASK_TITLE)]
        if busy:
            os.kill(busy[0], signal.SIGKILL)
            killed = busy[0]
        time.sleep(0.02)
    stdout, stderr = proc.communicate(timeout=300)
    assert killed is not None, "no worker was seen running a task"
    assert proc.returncode == 0, stderr[-2000:]
    assert stdout == ""
    assert sorted(reports_of(out)) == sorted(m.stem for m in MAZES)
    assert not [p for p in out.iterdir() if p.suffix not in (".json", ".plan")]  # no temporary file left
    for maze in MAZES:  # each problem landed once
        assert sum(line.startswith(f"plan3r: {maze.stem}: ") for line in stderr.splitlines()) == 1


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return ""


def test_a_task_error_keeps_its_exit_code(head, scored, tmp_path):
    args = ["--budget", "5", "--rule", "RR9", scored]
    local = run_tool("plan3r", *args, "--out-dir", tmp_path / "here")
    remote = run_tool("plan3r", *args, "--out-dir", tmp_path / "there", "--cluster", head)
    assert local.returncode == remote.returncode == exitcodes.BAD_INPUT
    assert sorted(local.stderr.splitlines()[:-1]) == sorted(remote.stderr.splitlines()[:-1])
    assert "RR9" in remote.stderr and not list((tmp_path / "there").iterdir())


def test_plan_many_problems_on_the_cluster(head, tmp_path):
    problems = [*MAZES[:3], tmp_path / "missing_problem.pddl"]
    local = run_tool("plan", *problems, "--out-dir", tmp_path / "here", "--jobs", "2")
    remote = run_tool("plan", *problems, "--out-dir", tmp_path / "there", "--plan-dir", tmp_path / "plans",
                      "--cluster", head)
    assert local.returncode == remote.returncode == exitcodes.BAD_INPUT
    assert "missing_problem" in remote.stderr
    assert sorted(reports_of(tmp_path / "there")) == [m.stem for m in MAZES[:3]]
    for maze in MAZES[:3]:
        steps = parse_plan((tmp_path / "plans" / f"{maze.stem}.plan").read_text())
        assert validate(str(ROOT / "domains" / "mazenamo" / "domain.pddl"), str(maze), steps).valid


def test_a_generator_on_the_cluster_writes_the_same_set(head, tmp_path):
    args = ["--size", "6", "--level", "any", "--count", "3", "--seed", "7"]
    assert run_tool("gen-maze", *args, "-o", tmp_path / "here").returncode == 0
    res = run_tool("gen-maze", *args, "-o", tmp_path / "there", "--cluster", head)
    assert res.returncode == 0, res.stderr
    for here in sorted((tmp_path / "here").glob("*.pddl")):
        assert (tmp_path / "there" / here.name).read_text() == here.read_text()


def _descendants(pid: int) -> set:
    children = {}
    for line in subprocess.run(["ps", "-eo", "pid=,ppid="], capture_output=True, text=True).stdout.splitlines():
        child, parent = map(int, line.split())
        children.setdefault(parent, []).append(child)
    out, todo = set(), [pid]
    while todo:
        p = todo.pop()
        out.add(p)
        todo += children.get(p, [])
    return out


def _listening(pids: set) -> list:
    """Return (local address, process name) of every listening TCP socket of the processes ``pids``."""
    out = []
    for line in subprocess.run(["ss", "-ltnpH"], capture_output=True, text=True).stdout.splitlines():
        fields = line.split()
        for name, pid in re.findall(r'\("([^"]+)",pid=(\d+)', line):
            if int(pid) in pids:
                out.append((fields[3], name))
    return out


def test_a_local_instance_with_jobs_cpus_listens_on_loopback_only(scored, tmp_path):
    lines = scored.read_text().splitlines()[:3]
    stream = tmp_path / "three.jsonl"
    stream.write_text("\n".join(lines) + "\n")
    proc = subprocess.Popen([str(BIN / "plan3r"), "--budget", "20", "--out-dir", str(tmp_path / "out"), "--cluster",
                             "local", "--jobs", "2", str(stream)], stderr=subprocess.PIPE, text=True)
    sockets, deadline = set(), time.monotonic() + 120
    while proc.poll() is None and time.monotonic() < deadline:
        sockets.update(_listening(_descendants(proc.pid)))
        if any(name == "raylet" for _, name in sockets) and any(name == "gcs_server" for _, name in sockets):
            break
        time.sleep(0.2)
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err[-2000:]
    assert "3 problems: 3 solved" in err.splitlines()[-1]
    names = {name for _, name in sockets}
    assert {"raylet", "gcs_server"} <= names, sockets  # the instance's servers were seen listening
    assert all(addr.rsplit(":", 1)[0].strip("[]") in ("127.0.0.1", "::ffff:127.0.0.1", "::1") for addr, _ in sockets), \
        sockets


def test_no_cluster_at_the_address_is_one_line(scored, tmp_path):
    res = run_tool("plan3r", "--budget", "5", "--out-dir", tmp_path / "out", "--cluster", f"127.0.0.1:{free_port()}",
                   scored)
    assert res.returncode == exitcodes.CLUSTER_ERROR and res.stdout == ""
    assert len(res.stderr.strip().splitlines()) == 1 and "cannot use the Ray cluster" in res.stderr
    assert not list((tmp_path / "out").glob("*.json"))


def test_the_loop_and_eval_through_make(head, tmp_path):
    data, runs, results = tmp_path / "data", tmp_path / "runs", tmp_path / "results"
    common = [f"DATA={data}", f"RUNS={runs}", f"RESULTS={results}", "TRAIN_BUDGET=4", "STEP_EPOCHS=3",
              "OFFLINE_EPOCHS=6", "TESTS=generated", "TEST_SETS=tiny:6:any:3", "TEST_COUNT=4", "EVAL_SETS=tiny",
              f"SHIPPED={runs}/mazenamo-bilevel/epoch-01/model.npz", f"CLUSTER={head}",
              "TRAIN_GEN=--size 6 --level any --count 8 --seed 11"]
    subprocess.run([str(BIN / "gen-maze"), "--size", "6", "--level", "any", "--count", "4", "--seed", "12", "-o",
                    str(data / "test" / "tiny")], check=True, capture_output=True, timeout=300)
    run_make(f"{data}/train/manifest.json", *common)
    run_make("epoch", *common)
    epoch = runs / "mazenamo-bilevel" / "epoch-01"
    assert len(list((epoch / "reports").glob("*.json"))) == 8 and (epoch / "model.npz").exists()
    assert json.loads((epoch / "metrics.json").read_text())["tasks"] == 8
    run_make("offline", *common)
    assert len(list((runs / "mazenamo-offline" / "reports").glob("*.json"))) == 8
    run_make("eval", *common, "METHODS=lama flax3r iflax")  # one method of each scorer kind: none, offline, bilevel
    rows = [json.loads(x) for x in (results / "mazenamo-generated.jsonl").read_text().splitlines()]
    assert len(rows) == 3 * 4 and all(r["end_to_end_time"] is None for r in rows)
