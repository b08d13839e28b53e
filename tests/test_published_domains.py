"""Two-way VAL compatibility of our domain files with the published ones: same vocabulary, and a plan
found with either domain file is valid under the other, on a sample of the published training problems."""

import pytest

from conftest import published_domain, published_problems, requires_shared
from iflax_tools.pddl_task import DOMAINS_DIR, load_domain, load_task
from iflax_tools.planner import plan
from iflax_tools.validator import validate

# published domain name -> our domain folder (difficultlogistics is our logisticsplus, by alias)
OURS = {name: DOMAINS_DIR / folder / "domain.pddl"
        for name, folder in (("mazenamo", "mazenamo"), ("sokomindplus", "sokomindplus"),
                             ("difficultlogistics", "logisticsplus"))}
SAMPLE = ([("mazenamo", "mazenamo/8x8_train", i) for i in (0, 61, 133, 199)]
          + [("mazenamo", "mazenamo/10x10_train", 3)]
          + [("sokomindplus", "sokomindplus/train", i) for i in (0, 57, 123, 199)]
          # 10 and 107 have a locked hub
          + [("difficultlogistics", "difficultlogistics/train", i) for i in (0, 10, 107, 199)])


@requires_shared
@pytest.mark.parametrize("name", ["sokomindplus", "difficultlogistics"])  # mazenamo: test_mazenamo_domain
def test_vocabulary_matches_the_published_domain(name):
    ours, theirs = load_domain(OURS[name]), load_domain(published_domain(name))
    assert (ours.name, ours.types, ours.predicates) == (theirs.name, theirs.types, theirs.predicates)


@requires_shared
@pytest.mark.parametrize("name,split,index", SAMPLE)
def test_plans_are_interchangeable(name, split, index):
    problem = published_problems(split)[index]
    ours, theirs = OURS[name], published_domain(name)
    assert load_task(problem).domain.path == str(ours)  # lookup by (:domain), or its alias, finds ours
    for found_with, checked_with in ((ours, theirs), (theirs, ours)):
        res = plan(found_with, problem, 60)
        assert res.solved, res.message
        verdict = validate(checked_with, problem, res.plan)
        assert verdict.valid, verdict.reason
