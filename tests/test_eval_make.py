"""`make eval` on the published test splits: read in place in either layout, the first TEST_COUNT problems by
number, one pipeline per problem with both clocks, scorer seeds side by side, resumable, and a clear refusal
when the benchmark folder is absent. Real planner, real models."""

import json
import shutil
import subprocess

from conftest import BENCH, ROOT, requires_shared, run_make

SPLIT = BENCH / "test" / "mazenamo" / "10x10_easy"


@requires_shared
def test_eval_reads_the_release_layout_and_reports_both_clocks_per_seed(tmp_path):
    release = tmp_path / "release" / "pddl_files" / "problems" / "mazenamo_problems" / "pddl_10x10_easy"
    release.mkdir(parents=True)
    for number, source in ((100, 50), (9, 51), (10, 52)):  # by number 9, 10 come first; by name 10, 100
        (release / f"mazenamo_problem_{number}.pddl").symlink_to(SPLIT / f"mazenamo_problem_{source}.pddl")
    shipped = tmp_path / "m.npz"
    shutil.copy(ROOT / "data" / "models" / "mazenamo.npz", shipped)
    shutil.copy(ROOT / "data" / "models" / "mazenamo-offline.npz", tmp_path / "m-s1.npz")
    args = [f"BENCHMARK={tmp_path / 'release'}", f"RUNS={tmp_path / 'runs'}", f"RESULTS={tmp_path / 'results'}",
            "PUB_TEST_SETS=10x10_easy:5", "TEST_COUNT=2", f"SHIPPED={shipped}", "EVAL_SEEDS=0 1",
            "METHODS=lama iflax"]
    run_make("eval", *args)
    reports = tmp_path / "runs" / "mazenamo-eval" / "reports" / "10x10_easy"
    assert sorted(p.name for p in reports.iterdir()) == ["iflax", "iflax@s1", "lama"]
    for folder in reports.iterdir():
        assert sorted(p.stem for p in folder.glob("*.json")) == ["mazenamo_problem_10", "mazenamo_problem_9"]
        for path in folder.glob("*.json"):
            rep = json.loads(path.read_text())
            assert rep["budget"] == 5 and rep["end_to_end_time"] >= rep["wall_time"] > 0
    rows = [json.loads(x) for x in (tmp_path / "results" / "mazenamo.jsonl").read_text().splitlines()]
    assert sorted({(r["method"], r["seed"]) for r in rows}) == [("iflax", 0), ("iflax", 1), ("lama", 0)]
    table = (tmp_path / "results" / "mazenamo.md").read_text()
    assert "iFlax (2 seeds) E2E (s)" in table and "| 10x10_easy | 5 | 2 |" in table
    before = {p: p.stat().st_mtime_ns for p in reports.rglob("*.json")}
    run_make("eval-reports", *args)  # a rerun resumes: nothing is planned again
    assert {p: p.stat().st_mtime_ns for p in reports.rglob("*.json")} == before
    # a checkout with no runs/ goes on from the committed rows: with EVAL_RESUME=yes nothing is planned again, and
    # the table keeps every row
    shutil.rmtree(tmp_path / "runs")
    committed = (tmp_path / "results" / "mazenamo.jsonl").read_text()
    run_make("eval", *args, "EVAL_RESUME=yes")
    assert not list((tmp_path / "runs").rglob("*.json"))
    assert (tmp_path / "results" / "mazenamo.jsonl").read_text() == committed
    # the paper's machine: every budget times the factor make calibrate wrote
    (tmp_path / "results" / "machine-factor.json").write_text('{"factor": 2.5, "planner": "lama-fd"}\n')
    dry = run_make("-n", "eval-paper-machine", *args).stdout
    assert "print 5 * 2.5" in dry and "mazenamo-eval-paper-machine" in dry and "mazenamo-paper-machine.jsonl" in dry
    # the SSP re-plan is on unless EVAL_SSP is emptied (a table of FR only)
    shutil.rmtree(tmp_path / "runs")
    assert " --ssp" in run_make("-n", "eval-reports", *args).stdout
    assert " --ssp" not in run_make("-n", "eval-reports", *args, "EVAL_SSP=").stdout


def test_eval_without_the_benchmark_says_so_in_one_line(tmp_path):
    res = subprocess.run(["make", "--no-print-directory", "eval", f"BENCHMARK={tmp_path / 'absent'}",
                          f"RUNS={tmp_path}"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert res.returncode == 2
    line = [x for x in res.stderr.splitlines() if x.startswith("eval:")]
    assert len(line) == 1 and "no published mazenamo test splits" in line[0] and "TESTS=generated" in line[0]
    assert not (tmp_path / "mazenamo-eval").exists()
