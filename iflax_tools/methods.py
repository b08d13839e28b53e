"""The methods of the paper's comparison as data (`METHODS`), and how one run is set (`Settings`): method, budgets,
schedule, relaxation, mode and the levers of `plan3r`."""

from __future__ import annotations

from dataclasses import dataclass

from .expansion import GAMMA, Q_MAX


@dataclass(frozen=True)
class Method:
    """A planner of the paper's comparison, as settings of the one pipeline."""

    name: str
    description: str
    uses_scores: bool
    recovery: str  # none / flax (one sequential repair) / 3r (parallel Repair, Restart, Rollback)
    t1_share: float  # T1 = t1_share * budget unless --t1 is given
    early_relax: bool = False  # 3r: the relaxed plan from t = 0, beside expansion, unless told otherwise
    sketch_margin: int = 0  # neighbour steps that widen the relaxed plan's objects in Repair's patch
    refute: str | None = None  # a refuter beside every sub-task call (fd_output.REFUTERS), or None
    keep_stuck: bool = False  # 3r: the stuck expansion call goes on as Repair's search when Repair's set is its set
    pause_stuck: bool = False  # 3r, kept: otherwise it is paused, and goes on as Rollback's once Rollback reaches it


METHODS = {
    "lama": Method("lama", "lama-first on the full problem", False, "none", 0.0),
    "ploi": Method("ploi", "score-guided expansion until the budget runs out, no recovery", True, "none", 1.0),
    "flax": Method("flax", "expansion for B/6, then one relaxation repair (+ complementary rules), "
                           "then expansion from the repaired set for the rest of the budget", True, "flax", 1 / 6),
    # T1 = B/6 with the relaxed plan from t = 0, Repair's patch widened by one neighbour step, and no refuter
    # beside the calls: chosen on validation (docs/experiments.md, "Recovery levers", "Room beside the relaxed
    # path: Repair's patch widened" and "The refuter's cost in 3R").
    "iflax": Method("iflax", "expansion for T1 = B/6 while the relaxed plan is made beside it, then parallel "
                             "Repair/Restart/Rollback for T2", True, "3r", 1 / 6, early_relax=True, sketch_margin=1,
                    keep_stuck=True),
}
MODES = ("deploy", "train")


@dataclass
class Settings:
    """How to run: method, budgets (seconds), schedule, relaxation rule, mode and extras."""

    method: str = "iflax"
    budget: float = 60.0
    t1: float | None = None
    t2: float | None = None
    q_max: float = Q_MAX
    gamma: float = GAMMA
    rule: str | None = None  # relaxation rule name; None: the domain's default
    mode: str = "deploy"
    fallback_full: bool = False
    ssp: bool = False
    engine: str | None = None  # planner engine; None: planner.DEFAULT_ENGINE
    t1_share: float | None = None  # T1 = t1_share·B (None: the method's share); --t1 in seconds overrides it
    early_relax: bool | None = None  # 3R: the relaxed plan from t = 0, beside expansion; None: the method's
    call_cap: float | None = None  # seconds an expansion step may take before expansion moves on; None: no cap
    expansion_jobs: int = 1  # threshold steps planned at once, each in its own process (1: one after another)
    refute: str | None = None  # a refuter beside every sub-task call (fd_output.REFUTERS) or "none"; None: the
    # method's
    sketch_margin: int | None = None  # Repair's patch: the relaxed plan's objects widened by this many neighbour
    # steps (`sketch_set`); None: the method's
    restart_rules: tuple = ()  # 3R: relaxations whose relaxed plans Restart adds to its base, one at a time, while
    # the base alone holds no plan (each planned in Restart's own process)
    rules_file: str | None = None  # the rules file to plan with; None: the domain's (`rules_for`)
    keep_stuck: bool | None = None  # 3R: keep the stuck expansion call as Repair's search when Repair's set is
    # the stuck set (`recover_3r`); None: the method's
    pause_stuck: bool | None = None  # 3R, the stuck call kept: when Repair's set is not its set, pause it (not stop
    # it) and let it go on as Rollback's search once Rollback reaches its set; None: the method's

    def relax_early(self) -> bool:
        """Return whether 3R's relaxed plan starts at t = 0 (this run's choice, else the method's)."""
        return METHODS[self.method].early_relax if self.early_relax is None else self.early_relax

    def refuter(self, method: str | None = None) -> str | None:
        """Return the refuter beside every sub-task call (this run's choice, else the method's: ``method``, the one
        that runs, where that is not the one asked for), or None."""
        chosen = METHODS[method or self.method].refute if self.refute is None else self.refute
        return None if chosen == "none" else chosen

    def keeps_stuck(self) -> bool:
        """Return whether 3R keeps the stuck expansion call (this run's choice, else the method's)."""
        return METHODS[self.method].keep_stuck if self.keep_stuck is None else self.keep_stuck

    def pauses_stuck(self) -> bool:
        """Return whether 3R pauses a kept stuck call that is not Repair's, for Rollback (this run's choice, else
        the method's); only where the call is kept at all."""
        chosen = METHODS[self.method].pause_stuck if self.pause_stuck is None else self.pause_stuck
        return chosen and self.keeps_stuck()

    def margin(self) -> int:
        """Return the neighbour steps that widen Repair's patch (this run's choice, else the method's)."""
        return METHODS[self.method].sketch_margin if self.sketch_margin is None else self.sketch_margin

    def budgets(self) -> tuple:
        """Return (T1, T2): T1 = share·B (this run's share, else the method's) unless given; T2 = B - T1 unless
        given."""
        share = self.t1_share if self.t1_share is not None else METHODS[self.method].t1_share
        t1 = self.t1 if self.t1 is not None else share * self.budget
        t2 = self.t2 if self.t2 is not None else max(self.budget - t1, 0.0)
        return t1, t2
