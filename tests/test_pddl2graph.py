"""`pddl2graph`: problems to graph records on stdout, stdin, -o, errors, and no torch import."""

import json
import subprocess
import sys

from click.testing import CliRunner

from conftest import ROOT, TEST_DATA, published_domain, published_problems, requires_shared, run_tool
from iflax_tools.exitcodes import BAD_INPUT, DOMAIN_NOT_FOUND
from iflax_tools.tools.pddl2graph import main

TINY = TEST_DATA / "tiny" / "problem.pddl"
TINY_DOMAIN = TEST_DATA / "tiny" / "domain.pddl"


def records(text):
    return [json.loads(line) for line in text.splitlines()]


def test_one_record_per_problem_in_order():
    result = CliRunner().invoke(main, [str(TINY), str(TINY)])
    assert result.exit_code == 0, result.output
    recs = records(result.stdout)
    assert len(recs) == 2 and recs[0] == recs[1]
    assert recs[0]["problem"] == str(TINY)


def test_stdin_and_explicit_domain():
    result = CliRunner().invoke(main, ["--domain", str(TINY_DOMAIN), "-"], input=TINY.read_text())
    assert result.exit_code == 0, result.output
    (rec,) = records(result.stdout)
    assert rec["problem"] == "-" and rec["objects"][0] == "Key"


def test_output_file(tmp_path):
    out = tmp_path / "g.jsonl"
    result = CliRunner().invoke(main, [str(TINY), "-o", str(out)])
    assert result.exit_code == 0 and result.stdout == ""
    assert records(out.read_text())[0]["domain_name"] == "tiny"


def test_errors_are_one_line_with_nothing_on_stdout(tmp_path):
    bad = tmp_path / "bad.pddl"
    bad.write_text("(define (problem x) (:domain tiny) (:objects a - room")
    out = tmp_path / "g.jsonl"
    for args, code in [
        ([str(tmp_path / "missing.pddl")], BAD_INPUT),
        ([str(bad), "--domain", str(TINY_DOMAIN), "-o", str(out)], BAD_INPUT),
        ([str(TINY), str(bad), "--domain", str(TINY_DOMAIN), "-o", str(out)], BAD_INPUT),
        ([str(TINY), "--domain", str(tmp_path / "nodomain.pddl")], DOMAIN_NOT_FOUND),
    ]:
        result = CliRunner().invoke(main, args)
        assert result.exit_code == code, (args, result.output)
        assert result.stdout == ""
        assert len(result.stderr.strip().splitlines()) == 1 and result.stderr.startswith("pddl2graph: ")
    assert not out.exists()


def test_pddl2graph_does_not_import_torch():
    code = ("import sys; from iflax_tools.tools.pddl2graph import main; "
            "sys.argv = ['pddl2graph', sys.argv[1]]\n"
            "try:\n    main(prog_name='pddl2graph')\n"
            "except SystemExit:\n    pass\n"
            "assert 'torch' not in sys.modules, 'torch was imported'\n"
            "sys.stderr.write('no-torch-ok')")
    proc = subprocess.run([sys.executable, "-c", code, str(TINY)], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert "no-torch-ok" in proc.stderr and records(proc.stdout)[0]["domain_name"] == "tiny"


@requires_shared
def test_real_subprocess_on_published_problems():
    problems = published_problems("mazenamo/8x8_train")[:3]
    proc = run_tool("pddl2graph", "--domain", published_domain("mazenamo"), *problems)
    assert proc.returncode == 0, proc.stderr
    recs = records(proc.stdout)
    assert [r["problem"] for r in recs] == [str(p) for p in problems]
    assert all(r["domain_name"] == "mazenamo" for r in recs)
