"""relax: relaxed PDDL on stdout, rule choice, listing, and the no-rules error."""

from click.testing import CliRunner

from iflax_tools import exitcodes
from iflax_tools.pddl_task import DOMAINS_DIR, load_domain, parse_task
from iflax_tools.tools.relax import main

from conftest import TEST_DATA, run_tool

MAZE = TEST_DATA / "lower" / "maze3x3.pddl"
TINY = TEST_DATA / "tiny" / "problem.pddl"


def test_default_rule_is_rr1_and_output_is_canonical_pddl():
    result = CliRunner().invoke(main, [str(MAZE)])
    assert result.exit_code == 0, result.output
    task = parse_task(result.output, load_domain(DOMAINS_DIR / "mazenamo" / "domain.pddl"))
    assert "o1" not in task.objects and "o2" not in task.objects and ("posEmpty", "p1") in task.init
    assert task.to_pddl() == result.output


def test_rule_option_and_list():
    rr2 = CliRunner().invoke(main, [str(MAZE), "--rule", "RR2"])
    assert rr2.exit_code == 0 and " o3 " not in rr2.output and "o4 o8 - obstacle" in rr2.output
    listing = CliRunner().invoke(main, [str(MAZE), "--list"])
    assert listing.output.splitlines()[0].startswith("RR1 (default)\t") and len(listing.output.splitlines()) == 5


def test_relax_reads_stdin_as_a_real_tool():
    proc = run_tool("relax", "--rule", "rr4", "-", input=MAZE.read_text())
    assert proc.returncode == 0 and "isheavy" not in proc.stdout.lower() and proc.stderr == ""


def test_domain_without_rules_and_unknown_rule_are_one_line_errors(tmp_path):
    result = CliRunner().invoke(main, [str(TINY)])
    assert result.exit_code == exitcodes.NO_RULES and "has no rules" in result.output
    out = tmp_path / "x.pddl"
    result = CliRunner().invoke(main, [str(MAZE), "--rule", "RR7", "-o", str(out)])
    assert result.exit_code == exitcodes.BAD_INPUT and "unknown relaxation rule" in result.output
    assert not out.exists()
