"""The paper's metrics on hand-made reports, and the result tools that aggregate them."""

import json
import xml.etree.ElementTree as ET

import pytest
from click.testing import CliRunner

from iflax_tools.exitcodes import BAD_INPUT
from iflax_tools.metrics import planning_time, ssp_term, summarize
from iflax_tools.tools.collect_results import main as collect_cmd
from iflax_tools.tools.curves import main as curves_cmd
from iflax_tools.tools.epoch_metrics import main as epoch_cmd
from iflax_tools.tools.tables import main as tables_cmd

from conftest import ROOT


def report(status="solved", stage="expansion", t=1.0, budget=5.0, osr=0.1, ev=100, nec=50):
    return {"status": status, "stage": stage, "wall_time": t, "budget": budget,
            "selection_ratio": osr, "evaluated": ev, "ssp_evaluated_necessary": nec}


def test_unsolved_counts_full_budget_and_zero_ssp():
    r = report(status="unsolved", stage="none")
    assert planning_time(r, 5.0) == 5.0 and ssp_term(r) == 0.0


def test_a_plan_found_after_the_budget_is_a_failure():
    late = report(t=5.2, budget=5.0)
    assert planning_time(late, 5.0) == 5.0
    assert summarize([late])["failure_rate"] == 1.0 and summarize([late])["stages"]["none"] == 1


def test_ssp_is_capped_at_one():
    assert ssp_term(report(ev=10, nec=50)) == 1.0
    assert ssp_term(report(ev=100, nec=25)) == pytest.approx(0.25)


def test_summarize():
    s = summarize([report(t=1.0), report(status="unsolved", stage="none"), report(stage="restart", t=2.0, osr=0.3)])
    assert s["tasks"] == 3 and s["solved"] == 2
    assert s["failure_rate"] == pytest.approx(1 / 3)
    assert s["wpt"] == pytest.approx((1 + 5 + 2) / 3)
    assert s["wpt_pct"] == pytest.approx(100 * (0.2 + 1 + 0.4) / 3)
    assert s["osr"] == pytest.approx(0.2)
    assert s["stages"]["expansion"] == 1 and s["stages"]["restart"] == 1 and s["stages"]["none"] == 1


def stuck_report(stage, at=0.5, relax_ready=None, t=1.0, status="solved"):
    """A report whose expansion got stuck ``at`` seconds in, with the relaxed plan's call when it had one."""
    calls = [{"branch": "expansion", "start": 0.0, "time": at, "status": "timeout"}]
    if relax_ready is not None:
        calls.append({"branch": "relax", "start": 0.0, "time": relax_ready, "status": "solved"})
    return {**report(status=status, stage=stage, t=t), "stuck": {"at": at}, "calls": calls,
            "branches": {"rollback": {"status": "stuck"}, "restart": {"status": status}}}


def test_recovery_summary_counts_rescues_wins_and_the_wait_for_the_relaxed_plan():
    rows = [report(), stuck_report("restart", at=0.5, relax_ready=0.9), stuck_report("rollback", relax_ready=0.2),
            stuck_report("none", status="unsolved"), stuck_report("restart", t=5.5)]  # the last one came too late
    s = summarize(rows)
    assert s["stuck"] == 4 and s["rescued"] == 2 and s["rescue_rate"] == pytest.approx(0.5)
    assert s["wins"] == {"repair": 0, "restart": 1, "rollback": 1}
    assert s["relax_wait"] == pytest.approx((0.4 + 0.0) / 2)  # a relaxed plan ready before the stuck waits 0
    assert summarize([report()])["stuck"] is None  # rows from before reports said: unknown, not zero


def test_collected_rows_carry_the_recovery_facts_into_a_table(tmp_path):
    d = tmp_path / "reports" / "val" / "iflax"
    d.mkdir(parents=True)
    for i, r in enumerate([stuck_report("restart", relax_ready=0.9), stuck_report("none", status="unsolved"), report()]):
        (d / f"t{i}.json").write_text(json.dumps({**r, "stuck": r.get("stuck")}))
    rows = tmp_path / "rows.jsonl"
    assert CliRunner().invoke(collect_cmd, [str(tmp_path / "reports"), "-o", str(rows)]).exit_code == 0
    first = json.loads(rows.read_text().splitlines()[0])
    assert first["stuck"] is True and first["stuck_at"] == 0.5 and first["relax_ready"] == 0.9
    text = CliRunner().invoke(tables_cmd, [str(rows)]).stdout
    assert "| val | 1 / 2 (0.50) | 0.40 | 0 / 1 / 0 |" in text


def _write_tree(root):
    for method, status in (("lama", "unsolved"), ("iflax", "solved")):
        for task in ("t0", "t1"):
            d = root / "10x10-easy" / method
            d.mkdir(parents=True, exist_ok=True)
            (d / f"{task}.json").write_text(json.dumps(report(status=status, stage="none" if status != "solved" else "repair")))


def test_collect_and_tables(tmp_path):
    _write_tree(tmp_path / "reports")
    rows = tmp_path / "rows.jsonl"
    res = CliRunner().invoke(collect_cmd, [str(tmp_path / "reports"), "-o", str(rows)])
    assert res.exit_code == 0, res.output
    lines = [json.loads(x) for x in rows.read_text().splitlines()]
    assert len(lines) == 4 and {r["method"] for r in lines} == {"lama", "iflax"}
    res = CliRunner().invoke(tables_cmd, [str(rows)])
    assert res.exit_code == 0, res.output
    text = res.stdout
    assert "| 10x10-easy | 5 | 2 | 1.000 | 5.00 | – | 0.000 | 1.00 | – |" in text  # LAMA before iFlax; no E2E
    assert "| Repair | 0 | 2 |" in text and "| Unsolved | 2 | 0 |" in text


def test_sets_come_in_the_order_given(tmp_path):
    for set_name in ("10x10_medium", "10x10_easy", "12x12_easy"):
        d = tmp_path / "reports" / set_name / "lama"
        d.mkdir(parents=True)
        (d / "t.json").write_text(json.dumps(report()))
    rows = tmp_path / "rows.jsonl"
    res = CliRunner().invoke(collect_cmd, [str(tmp_path / "reports"), "--sets", "10x10_easy 10x10_medium 10x10_hard",
                                           "-o", str(rows)])
    assert res.exit_code == 0, res.output
    assert [json.loads(x)["set"] for x in rows.read_text().splitlines()] == ["10x10_easy", "10x10_medium"]


def test_keep_adds_new_reports_to_earlier_rows(tmp_path):
    """A fresh checkout that evaluated one set replaces that set's rows and keeps the committed rows of the others."""
    d = tmp_path / "reports" / "12x12_easy" / "lama"
    d.mkdir(parents=True)
    (d / "t.json").write_text(json.dumps(report(t=2.0)))
    earlier = tmp_path / "rows.jsonl"
    old = {"set": "12x12_easy", "method": "lama", "seed": 0, "task": "t", "wall_time": 9.0}
    other = dict(old, set="10x10_easy")
    dropped = dict(old, set="15x15_easy")
    earlier.write_text("".join(json.dumps(r) + "\n" for r in (old, other, dropped)))
    args = [str(tmp_path / "reports"), "--sets", "10x10_easy 12x12_easy", "--keep", str(earlier), "-o", str(earlier)]
    res = CliRunner().invoke(collect_cmd, args)
    assert res.exit_code == 0, res.output
    rows = [json.loads(x) for x in earlier.read_text().splitlines()]
    assert [(r["set"], r["wall_time"]) for r in rows] == [("10x10_easy", 9.0), ("12x12_easy", 2.0)]
    other_method = dict(old, method="ploi")  # measured by another run: --methods lama must not drop it
    earlier.write_text("".join(json.dumps(r) + "\n" for r in (old, other_method)))
    res = CliRunner().invoke(collect_cmd, args + ["--methods", "lama"])
    assert res.exit_code == 0, res.output
    rows = [json.loads(x) for x in earlier.read_text().splitlines()]
    assert [(r["method"], r["wall_time"]) for r in rows] == [("lama", 2.0), ("ploi", 9.0)]
    missing = tmp_path / "none.jsonl"
    res = CliRunner().invoke(collect_cmd, [str(tmp_path / "reports"), "--keep", str(missing), "-o", str(missing)])
    assert res.exit_code == 0 and len(missing.read_text().splitlines()) == 1
    missing.write_text("{not json\n")
    res = CliRunner().invoke(collect_cmd, [str(tmp_path / "reports"), "--keep", str(missing)])
    assert res.exit_code == BAD_INPUT and "cannot read the rows to keep" in res.stderr


def test_seeds_give_mean_and_spread_and_end_to_end_time_is_averaged(tmp_path):
    """Reports of method@sN are seed N of that method; a table cell is then mean ± SD over its seeds."""
    root = tmp_path / "reports" / "10x10_hard"
    for folder, solved in (("lama", 0), ("iflax", 2), ("iflax@s1", 1), ("iflax@s2", 0)):
        (root / folder).mkdir(parents=True)
        for i in range(2):
            rep = report(status="solved" if i < solved else "unsolved", stage="expansion" if i < solved else "none")
            rep["end_to_end_time"] = 2.0 + i
            (root / folder / f"t{i}.json").write_text(json.dumps(rep))
    rows = tmp_path / "rows.jsonl"
    assert CliRunner().invoke(collect_cmd, [str(tmp_path / "reports"), "-o", str(rows)]).exit_code == 0
    lines = [json.loads(x) for x in rows.read_text().splitlines()]
    assert sorted({(r["method"], r["seed"]) for r in lines}) == [("iflax", 0), ("iflax", 1), ("iflax", 2), ("lama", 0)]
    text = CliRunner().invoke(tables_cmd, [str(rows)]).stdout
    # iFlax FR per seed 0, 0.5, 1 -> 0.500 ± 0.500; WPT 1, 3, 5 -> 3.00 ± 2.00; E2E 2.5 on every seed.
    assert "| 10x10_hard | 5 | 2 | 1.000 | 5.00 | 2.50 | 0.500 ± 0.500 | 3.00 ± 2.00 | 2.50 ± 0.00 |" in text
    assert "iFlax (3 seeds) FR" in text and "| Total | 2 | 6 |" in text


def test_pooled_row_leaves_out_a_seed_that_missed_a_set(tmp_path):
    """Seed 1 ran only the first set: pooling it would mix other tasks into the spread, so the pooled row is seed 0's
    over both sets and says so."""
    rows = tmp_path / "rows.jsonl"
    lines = [{"set": s, "method": "iflax", "seed": seed, "task": f"t{i}", **report(t=t)}
             for s, t, seeds in (("10x10_easy", 1.0, (0, 1)), ("15x15_easy", 3.0, (0,))) for seed in seeds for i in range(2)]
    rows.write_text("".join(json.dumps(r) + "\n" for r in lines))
    text = CliRunner().invoke(tables_cmd, [str(rows)]).stdout
    assert "| *All tasks pooled* | | 4 | 0.000 (seeds with every set: 1 of 2) | 2.00 | – |" in text
    assert "| 10x10_easy | 5 | 2 | 0.000 ± 0.000 | 1.00 ± 0.00 |" in text


def test_a_method_short_of_a_sets_tasks_says_how_many_it_has(tmp_path):
    """While a run goes on, a method may hold 1 of a set's 2 tasks: its cells say so, and the set's n is the most
    tasks any method holds."""
    rows = tmp_path / "rows.jsonl"
    lines = [{"set": "15x15", "method": m, "seed": 0, "task": f"t{i}", **report(t=1.0)}
             for m, tasks in (("lama", 1), ("iflax", 2)) for i in range(tasks)]
    rows.write_text("".join(json.dumps(r) + "\n" for r in lines))
    text = CliRunner().invoke(tables_cmd, [str(rows)]).stdout
    assert "| 15x15 | 5 | 2 | 0.000 (1 of 2) | 1.00 | – | 0.000 | 1.00 | – |" in text
    assert "| *All tasks pooled* | | 2 | 0.000 (1 of 2) | 1.00 | – | 0.000 | 1.00 | – |" in text


def test_epoch_metrics_and_curves(tmp_path):
    for kind in ("bilevel", "offline"):
        for e in (1, 2):
            d = tmp_path / kind / f"epoch-0{e}" / "reports"
            d.mkdir(parents=True)
            (d / "t0.json").write_text(json.dumps(report(osr=0.5 / e)))
            out = tmp_path / kind / f"epoch-0{e}" / "summary.json"
            res = CliRunner().invoke(epoch_cmd, ["--reports", str(d), "-o", str(out)])
            assert res.exit_code == 0, res.output
            assert json.loads(out.read_text())["epoch"] == f"epoch-0{e}"
    svg = tmp_path / "c.svg"
    args = [f"iFlax (bilevel)={tmp_path / 'bilevel'}", f"Flax3R (offline)={tmp_path / 'offline'}"]
    res = CliRunner().invoke(curves_cmd, args + ["-o", str(svg)])
    assert res.exit_code == 0, res.output
    text = svg.read_text()
    assert text.startswith("<svg") and text.count("<polyline") == 6  # 3 panels x 2 series
    assert "iFlax (bilevel)" in text and "Flax3R (offline)" in text
    # the numbers as a table, under the machine factor make calibrate wrote
    (tmp_path / "factor.json").write_text(json.dumps({"factor": 2.5, "measured": "2026-01-02"}))
    table = tmp_path / "c.md"
    res = CliRunner().invoke(curves_cmd, args + ["-o", str(svg), "--markdown", str(table),
                                                 "--machine", str(tmp_path / "factor.json")])
    assert res.exit_code == 0, res.output
    assert table.read_text().startswith("Machine factor 2.50 (`make calibrate`, 2026-01-02)")
    assert "| epoch |" in table.read_text()
    assert CliRunner().invoke(curves_cmd, ["nolabel"]).exit_code == 40
    res = CliRunner().invoke(curves_cmd, [f"R&D<x>={tmp_path / 'bilevel'}", "-o", str(svg)])
    assert res.exit_code == 0, res.output
    labels = [t.text for t in ET.fromstring(svg.read_text()).iter("{http://www.w3.org/2000/svg}text")]
    assert "■ R&D<x>" in labels  # escaped in the file, the same text once parsed


def test_an_epoch_that_solved_nothing_has_metrics(tmp_path):
    """Every training task unsolved: no labels, the model carries over (mk/loop.mk), and the epoch still has its
    metrics, so the loop goes on."""
    for kind in ("epoch-01", "offline"):
        (tmp_path / kind / "reports").mkdir(parents=True)
    (tmp_path / "epoch-01" / "reports" / "t0.json").write_text(json.dumps(report(status="unsolved", stage="none")))
    (tmp_path / "epoch-01" / "labels.jsonl").write_text("")
    (tmp_path / "offline" / "labels.jsonl").write_text(json.dumps(
        {"problem": "/x/t0.pddl", "objects": ["a"], "mask": [1]}) + "\n")
    out = tmp_path / "m.json"
    res = CliRunner().invoke(epoch_cmd, [str(tmp_path / "epoch-01"), "--offline", str(tmp_path / "offline"),
                                         "-o", str(out)])
    assert res.exit_code == 0, res.output
    assert json.loads(out.read_text())["failure_rate"] == 1.0


def test_empty_inputs_are_errors(tmp_path):
    res = CliRunner().invoke(collect_cmd, [str(tmp_path)])
    assert res.exit_code == 40 and "no reports" in res.stderr
    assert CliRunner().invoke(epoch_cmd, []).exit_code == 40


def test_tables_set_the_papers_numbers_beside_ours(tmp_path):
    root = tmp_path / "reports" / "10x10_hard"
    for folder, solved in (("lama", 0), ("iflax", 1)):
        (root / folder).mkdir(parents=True)
        for i in range(2):
            ok = i < solved
            (root / folder / f"t{i}.json").write_text(json.dumps(report(status="solved" if ok else "unsolved",
                                                                         stage="expansion" if ok else "none")))
    rows = tmp_path / "rows.jsonl"
    assert CliRunner().invoke(collect_cmd, [str(tmp_path / "reports"), "-o", str(rows)]).exit_code == 0
    res = CliRunner().invoke(tables_cmd, [str(rows), "--paper", str(ROOT / "data" / "paper" / "results.jsonl")])
    assert res.exit_code == 0, res.output
    # ours: LAMA fails both (WPT 5.00), iFlax one (WPT (1 + 5) / 2); the paper: 0.250 / 4.27 and 0.035 / 1.04
    assert "| 10x10_hard | 1.000 / 0.250 | 5.00 / 4.27 | 0.500 / 0.035 | 3.00 / 1.04 |" in res.stdout
    assert "| *Average over these sets* (WPT as % of budget) | 1.000 / 0.250 | 100.0 % / 85.4 % |" in res.stdout
    # --paper-as sets one of ours beside a paper method of another name: here iFlax beside the paper's PLOI (0.251)
    res = CliRunner().invoke(tables_cmd, [str(rows), "--paper", str(ROOT / "data" / "paper" / "results.jsonl"),
                                          "--paper-as", "iflax=ploi", "--paper-as", "lama=flax"])
    assert res.exit_code == 0, res.output
    assert "| 10x10_hard | 1.000 / 0.104 | 5.00 / 1.90 | 0.500 / 0.251 | 3.00 / 1.90 |" in res.stdout
    res = CliRunner().invoke(tables_cmd, [str(rows), "--paper-as", "iflax"])
    assert res.exit_code == 2 and "OURS=THEIRS" in res.stderr


def test_curves_pool_seeds_into_a_mean_line_with_a_band_and_a_table(tmp_path):
    for seed, osr in (("s0", 0.2), ("s1", 0.4)):
        for e in (1, 2):
            d = tmp_path / seed / f"epoch-0{e}" / "reports"
            d.mkdir(parents=True)
            (d / "t0.json").write_text(json.dumps(report(osr=osr / e)))
            res = CliRunner().invoke(epoch_cmd, ["--reports", str(d), "-o", str(d.parent / "summary.json")])
            assert res.exit_code == 0, res.output
    svg, table = tmp_path / "c.svg", tmp_path / "c.md"
    res = CliRunner().invoke(curves_cmd, [f"bilevel={tmp_path / 's0'},{tmp_path / 's1'}", "-o", str(svg),
                                          "--markdown", str(table)])
    assert res.exit_code == 0, res.output
    text = svg.read_text()
    assert text.count("<polyline") == 3 and text.count("<polygon") == 3  # a mean line and a band per panel
    rows = table.read_text().splitlines()
    assert rows[2].startswith("| 1 |") and "0.300 (0.200–0.400)" in rows[2]  # epoch 1's OSR: mean (min–max)


def test_readme_tables_rebuild_a_marked_table_from_its_rows(tmp_path, monkeypatch):
    from iflax_tools.tools.readme_tables import main as readme_cmd

    def row(method, seed, task, ok):
        return {**report(status="solved" if ok else "unsolved", stage="expansion" if ok else "none"),
                "method": method, "seed": seed, "set": "10x10_hard", "task": task}

    rows = [row("lama", 0, "t0", False), row("lama", 0, "t1", False),
            row("iflax", 0, "t0", True), row("iflax", 0, "t1", False),
            row("iflax", 1, "t0", True), row("iflax", 1, "t1", True)]
    (tmp_path / "rows.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    (tmp_path / "factor.json").write_text(json.dumps({"factor": 2.5, "measured": "2026-01-02"}))
    page = tmp_path / "page.md"
    page.write_text("# Results\n\n<!-- readme-tables rows.jsonl --methods lama,iflax --paper-domain mazenamo -->\n"
                    "| an old table |\n<!-- end readme-tables -->\n\nafter\n")
    monkeypatch.chdir(tmp_path)
    paper = str(ROOT / "data" / "paper" / "results.jsonl")
    res = CliRunner().invoke(readme_cmd, [str(page), "--machine", "factor.json", "--paper", paper])
    assert res.exit_code == 0, res.output
    text = page.read_text()
    # LAMA fails both (WPT 100 %); iFlax fails 1 of 2 with seed 0 (WPT (1 + 5) / 2 of 5 s) and none with seed 1
    # (1 s of 5): FR 0.250 ± 0.354 over seeds, WPT 40.0 %; the paper's 10x10 hard: 0.250 / 85.4 %, 0.035 / 20.8 %
    assert "| LAMA | 1.000 / 0.250 | 100.0 / 85.4 |" in text
    assert "| iFlax | 0.250 ± 0.354 / 0.035 | 40.0 / 20.8 |" in text
    assert "1 set, 2 tasks a set, 1 or 2 scorer seeds; machine factor 2.50 (`make calibrate`, 2026-01-02)" in text
    assert "an old table" not in text and text.endswith("<!-- end readme-tables -->\n\nafter\n")
    # a second run leaves the page as it is
    assert CliRunner().invoke(readme_cmd, [str(page), "--machine", "factor.json", "--paper", paper]).exit_code == 0
    assert page.read_text() == text
    # a method that has not run every set yet says over how many sets its mean is
    more = [{**r, "set": "10x10_expert"} for r in rows if r["method"] == "lama"]
    (tmp_path / "rows.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows + more))
    page.write_text("<!-- readme-tables rows.jsonl --methods lama,iflax -->\n<!-- end readme-tables -->\n")
    assert CliRunner().invoke(readme_cmd, [str(page), "--machine", "factor.json"]).exit_code == 0
    text = page.read_text()
    assert "| LAMA | 1.000 | 100.0 |" in text and "| iFlax (1 of 2 sets) | 0.250 ± 0.354 |" in text
    page.write_text("<!-- readme-tables rows.jsonl --colour red -->\n<!-- end readme-tables -->\n")
    res = CliRunner().invoke(readme_cmd, [str(page)])
    assert res.exit_code == 40 and "--colour" in res.stderr
    page.write_text("<!-- readme-tables rows.jsonl --methods ploi -->\n<!-- end readme-tables -->\n")
    res = CliRunner().invoke(readme_cmd, [str(page)])
    assert res.exit_code == 40 and "no rows of ploi" in res.stderr
    assert page.read_text().startswith("<!-- readme-tables rows.jsonl --methods ploi -->")
