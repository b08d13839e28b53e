"""generators/common.py: seeds, level bands, rejection, --jobs independence and the manifest."""

import json

import pytest

from conftest import TEST_DATA
from iflax_tools.generators import common
from iflax_tools.exitcodes import BAD_INPUT, PLANNER_ERROR, UNSOLVED, ToolError

PIGEONS = TEST_DATA / "pigeons-domain.pddl"
SOLVABLE = (TEST_DATA / "pigeons-3.pddl").read_text()
UNSOLVABLE = (TEST_DATA / "pigeons-unsolvable.pddl").read_text()


def by_parity(seed):
    """A make_instance whose even seeds give a solvable and odd seeds an unsolvable problem."""
    text = SOLVABLE if seed % 2 == 0 else UNSOLVABLE
    return text.replace("(define (problem ", f"(define (problem s{seed}-", 1)


def test_attempt_seeds_are_stable_and_distinct():
    seeds = [common.attempt_seed(7, i) for i in range(1000)]
    assert len(set(seeds)) == 1000
    assert seeds[:3] == [common.attempt_seed(7, i) for i in range(3)]
    assert common.attempt_seed(8, 0) != seeds[0]


def test_classify_uses_half_open_scaled_bands():
    bands = (0.1, 1, 2, 5, 10)
    assert common.classify(0.05, bands) is None
    assert common.classify(0.1, bands) == "easy"
    assert common.classify(1.0, bands) == "medium"
    assert common.classify(9.99, bands) == "expert"
    assert common.classify(10.0, bands) is None
    assert common.classify(1.5, bands, time_scale=2.0) == "easy"
    with pytest.raises(ToolError):
        common.check_bands((1, 2, 3))
    with pytest.raises(ToolError):
        common.check_bands((0.1, 2, 1, 5, 10))


def test_unsolvable_instances_are_rejected_and_order_is_by_attempt():
    found = common.generate(by_parity, PIGEONS, count=3, base_seed=5, jobs=1, any_time_limit=20, progress=False)
    assert [i.seed % 2 for i in found.instances] == [0, 0, 0]
    assert [i.attempt for i in found.instances] == sorted(i.attempt for i in found.instances)
    assert found.rejected == {"not solved (unsolvable)": found.attempts - 3}
    assert all(i.status == "solved" and i.plan_length == 3 and i.evaluated for i in found.instances)


def test_jobs_do_not_change_the_set(tmp_path):
    one = common.generate(by_parity, PIGEONS, count=2, base_seed=3, jobs=1, any_time_limit=20, progress=False)
    two = common.generate(by_parity, PIGEONS, count=2, base_seed=3, jobs=2, any_time_limit=20, progress=False)
    assert [i.text for i in one.instances] == [i.text for i in two.instances]
    paths = common.write_set(two, tmp_path / "set", "pigeons", options={"note": "x"})
    assert [p.rsplit("/", 1)[1] for p in paths] == ["pigeons_problem_0.pddl", "pigeons_problem_1.pddl"]
    assert sorted(p.name for p in (tmp_path / "set").iterdir()) == ["manifest.json", "pigeons_problem_0.pddl",
                                                                    "pigeons_problem_1.pddl"]
    manifest = json.loads((tmp_path / "set" / "manifest.json").read_text())
    assert manifest["format"] == "iflax-instance-set" and manifest["seed"] == 3
    assert manifest["options"] == {"note": "x"} and manifest["generation"]["jobs"] == 2
    entry = manifest["instances"][0]
    assert set(entry) >= {"file", "seed", "attempt", "level", "time", "evaluated", "plan_length"}
    assert (tmp_path / "set" / entry["file"]).read_text() == two.instances[0].text


def test_too_short_plans_and_the_attempt_guard():
    with pytest.raises(ToolError) as err:
        common.generate(by_parity, PIGEONS, count=1, min_plan_length=4, max_attempts=3, any_time_limit=20,
                        progress=False)
    assert err.value.code == UNSOLVED and "plan too short" in str(err.value)


def test_no_check_keeps_everything_without_planning():
    found = common.generate(by_parity, PIGEONS, count=4, base_seed=1, check=False, progress=False)
    assert found.attempts == 4 and all(i.status is None and i.time is None for i in found.instances)


@pytest.mark.parametrize("kwargs", [{"count": 0}, {"jobs": 0}, {"level": "trivial", "bands": (1, 2, 3, 4, 5)},
                                    {"level": "easy"}, {"time_scale": 0},
                                    {"level": "easy", "bands": (0.1, 1, 2, 5, 10), "check": False}])
def test_bad_parameters(kwargs):
    args = {"count": 1, **kwargs}
    with pytest.raises(ToolError) as err:
        common.generate(by_parity, PIGEONS, progress=False, **args)
    assert err.value.code == BAD_INPUT


def test_a_planner_error_stops_at_once():
    with pytest.raises(ToolError) as err:
        common.generate(lambda seed: "(define (problem x) (:domain pigeons) (:objects) (:init (nosuch)) (:goal (and (nosuch))))",
                        PIGEONS, count=1, any_time_limit=20, progress=False)
    assert err.value.code == PLANNER_ERROR and "attempt 0" in str(err.value)


def test_all_levels_fill_quotas_from_one_sequence_of_draws(capsys):
    bands = (0.0, 100.0, 101.0, 102.0, 103.0)  # every solvable draw is 'easy'
    sets = common.generate(by_parity, PIGEONS, count=1, level=common.ALL, bands=bands, base_seed=5,
                           max_attempts=6, progress=False)
    assert set(sets) == set(common.LEVELS)
    assert len(sets["easy"].instances) == 1 and sets["easy"].instances[0].level == "easy"
    assert all(sets[lv].instances == [] for lv in ("medium", "hard", "expert"))
    assert sets["easy"].params["short"] == {"medium": 0, "hard": 0, "expert": 0}
    assert sets["easy"].rejected.get("level easy full", 0) >= 1 and sets["easy"].attempts == 6
    assert "only 0 of 1 'medium'" in capsys.readouterr().err


def test_a_draws_log_is_read_back_instead_of_planning_again(tmp_path):
    log = tmp_path / "new" / "draws.jsonl"
    args = dict(count=2, base_seed=3, jobs=1, any_time_limit=20, progress=False, draws=log)
    first = common.generate(by_parity, PIGEONS, **args)
    lines = log.read_text().splitlines()
    assert len(lines) == first.attempts and {json.loads(x)["attempt"] for x in lines} == set(range(first.attempts))
    again = common.generate(by_parity, PIGEONS, **args)
    assert [i.text for i in again.instances] == [i.text for i in first.instances]
    assert log.read_text().splitlines() == lines  # nothing planned, nothing appended
    # The rerun believes the log: mark the first accepted draw unsolvable and it is skipped.
    kept = first.instances[0].attempt
    edited = [json.dumps({**json.loads(x), "status": "unsolvable"}) if json.loads(x)["attempt"] == kept else x
              for x in lines]
    log.write_text("\n".join(edited) + '\n{"attempt": 9')  # and a torn last line from a killed run
    believed = common.generate(by_parity, PIGEONS, **args)
    assert kept not in [i.attempt for i in believed.instances]
    # Other checks (here a different time limit) measure again.
    common.generate(by_parity, PIGEONS, **{**args, "any_time_limit": 21})
    assert len(log.read_text().splitlines()) > len(lines) + 1
