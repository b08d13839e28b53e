"""plan3r over a stream of records: one process plans a whole set into DIR, resumes, runs problems in parallel."""

import json
import subprocess

from conftest import BIN, ROOT, run_tool
from iflax_tools import exitcodes
from iflax_tools.planner import parse_plan
from iflax_tools.validator import validate

PROBLEMS = [ROOT / "data" / "mazenamo" / "train" / f"mazenamo_problem_{i}.pddl" for i in range(3)]


def scored_stream() -> str:
    graphs = run_tool("pddl2graph", *PROBLEMS)
    scored = run_tool("score", "-", input=graphs.stdout)
    assert scored.returncode == 0, scored.stderr
    return scored.stdout


def test_a_set_in_one_pipeline_with_two_jobs(tmp_path):
    out = tmp_path / "plans"
    pipeline = (f"{BIN}/pddl2graph {' '.join(map(str, PROBLEMS))} | {BIN}/score | "
                f"{BIN}/plan3r --budget 20 --out-dir {out} --jobs 2")
    proc = subprocess.run(["bash", "-o", "pipefail", "-c", pipeline], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == ""
    assert "3 problems: 3 solved, 0 already done" in proc.stderr.strip().splitlines()[-1]
    for problem in PROBLEMS:
        report = json.loads((out / f"{problem.stem}.json").read_text())
        steps = parse_plan((out / f"{problem.stem}.plan").read_text())
        assert report["status"] == "solved" and report["plan"] == steps and report["engine"] == "ground"
        assert validate(report["domain"], str(problem), steps).valid


def test_a_rerun_skips_what_is_done(tmp_path):
    out = tmp_path / "plans"
    stream = scored_stream()
    first = run_tool("plan3r", "--budget", "20", "--out-dir", out, "-", input="\n".join(stream.splitlines()[:2]))
    assert first.returncode == 0, first.stderr
    done = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    second = run_tool("plan3r", "--budget", "20", "--out-dir", out, "-", input=stream)
    assert second.returncode == 0, second.stderr
    assert "3 problems: 1 solved, 2 already done" in second.stderr
    assert all(out.joinpath(name).stat().st_mtime_ns == t for name, t in done.items())
    assert len(list(out.glob("*.json"))) == 3


def test_many_records_need_an_out_dir(tmp_path):
    proc = run_tool("plan3r", "--budget", "5", "-", input=scored_stream())
    assert proc.returncode == exitcodes.BAD_INPUT and proc.stdout == ""
    assert len(proc.stderr.strip().splitlines()) == 1 and "--out-dir" in proc.stderr


def test_a_bad_record_gives_its_code_and_the_others_are_planned(tmp_path):
    out = tmp_path / "plans"
    lines = scored_stream().splitlines()
    bad = json.loads(lines[1])
    bad["problem"] = str(tmp_path / "missing_problem.pddl")
    stream = "\n".join([lines[0], json.dumps(bad), lines[2]]) + "\n"
    proc = run_tool("plan3r", "--budget", "20", "--out-dir", out, "--jobs", "2", "-", input=stream)
    assert proc.returncode == exitcodes.BAD_INPUT, proc.stderr
    assert sorted(p.name for p in out.glob("*.json")) == [f"{PROBLEMS[0].stem}.json", f"{PROBLEMS[2].stem}.json"]
    assert "missing_problem" in proc.stderr


def test_a_record_whose_problem_is_not_a_path_is_bad_input(tmp_path):
    proc = run_tool("plan3r", "--budget", "5", "--out-dir", tmp_path / "plans", "-", input='{"problem": 1}\n')
    assert proc.returncode == exitcodes.BAD_INPUT and proc.stdout == ""
    assert 'no "problem" field naming a file' in proc.stderr


def _stderr_on_a_terminal(args: list, stdin: str) -> str:
    """Run a tool with its stderr on a pseudo-terminal; return what it wrote there."""
    import fcntl
    import os
    import pty
    import struct
    import termios

    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))  # a terminal has a size
    proc = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=slave, text=True)
    os.close(slave)
    proc.stdin.write(stdin)
    proc.stdin.close()
    out = b""
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # the terminal's other end closed: the tool is done
            break
        if not chunk:
            break
        out += chunk
    os.close(master)
    assert proc.wait(timeout=120) == 0
    return out.decode(errors="replace")


def test_a_batch_shows_a_progress_bar_on_a_terminal_and_none_when_piped(tmp_path):
    stream = scored_stream()
    shown = _stderr_on_a_terminal([f"{BIN}/plan3r", "--budget", "20", "--out-dir", str(tmp_path / "a"), "-"], stream)
    assert "3/3" in shown and "solved=3" in shown and ("problem/s" in shown or "s/problem" in shown), shown
    assert "mazenamo_problem_0: solved" not in shown  # the bar stands in for the per-problem lines
    piped = run_tool("plan3r", "--budget", "20", "--out-dir", tmp_path / "b", "-", input=stream)
    assert piped.returncode == 0 and "3/3" not in piped.stderr and "mazenamo_problem_0: solved" in piped.stderr
    quiet = _stderr_on_a_terminal([f"{BIN}/plan3r", "--budget", "20", "--out-dir", str(tmp_path / "c"), "--quiet",
                                   "-"], stream)
    assert quiet == ""
