"""`validate`: exit 0 on a valid plan, INVALID_PLAN with VAL's reason otherwise."""

from click.testing import CliRunner

from conftest import TEST_DATA
from iflax_tools import exitcodes
from iflax_tools.tools.validate import main as validate_cmd

PIGEONS = str(TEST_DATA / "pigeons-domain.pddl")
PROBLEM = str(TEST_DATA / "pigeons-3.pddl")
GOOD = "(place b0 h0)\n(place b1 h1)\n(place b2 h2)\n; cost = 3 (unit cost)\n"


def invoke(*args, input=None):
    return CliRunner().invoke(validate_cmd, [str(a) for a in args], input=input)


def test_valid_plan_from_stdin():
    res = invoke("--domain", PIGEONS, PROBLEM, "-", input=GOOD)
    assert res.exit_code == 0 and res.stdout == ""


def test_invalid_plan(tmp_path):
    bad = tmp_path / "bad.plan"
    bad.write_text("(place b0 h0)\n(place b1 h0)\n(place b2 h2)\n")
    res = invoke("--domain", PIGEONS, PROBLEM, bad)
    assert res.exit_code == exitcodes.INVALID_PLAN
    assert res.stderr.startswith("validate: invalid plan:") and len(res.stderr.strip().splitlines()) == 1


def test_malformed_plan_and_empty_plan():
    assert invoke("--domain", PIGEONS, PROBLEM, "-", input="place b0 h0\n").exit_code == exitcodes.BAD_INPUT
    assert invoke("--domain", PIGEONS, PROBLEM, "-", input="").exit_code == exitcodes.BAD_INPUT
