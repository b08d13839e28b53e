"""The one exit-code table of the toolchain.

Blocks follow Fast Downward's driver/returncodes.py: 0-9 success, 10-19 no plan,
20-29 out of resources, 30-39 planner errors; 40-49 are iflax-tools' own input errors.
The README's table says the same as EXIT_CODES, row for row (`tests/test_exitcodes.py` holds them equal).
"""

import signal

OK = 0
INTERNAL_ERROR = 1
USAGE_ERROR = 2  # click's own code for bad options
UNSOLVABLE = 11  # the task was proved to have no plan
UNSOLVED = 12  # no plan found and none proved impossible (every stage gave up)
OUT_OF_MEMORY = 22
TIMEOUT = 23
PLANNER_ERROR = 30  # Fast Downward or VAL crashed, was killed, or could not be run
CLUSTER_ERROR = 31  # --cluster: no Ray, no cluster at the address, or a task lost after every retry
BAD_INPUT = 40  # malformed PDDL, empty stdin, unreadable or unknown record
DOMAIN_NOT_FOUND = 41  # no domain file for the problem, or an unknown domain name
MODEL_ERROR = 42  # missing or corrupt model file, or a model built for another domain
INVALID_PLAN = 43  # a plan that VAL rejects on the full problem
NO_RULES = 44  # the domain declares no rules for the requested operation
INTERRUPTED = 130  # SIGINT (Ctrl-C), as a shell reports a process killed by it
TERMINATED = 143  # SIGTERM (timeout, Slurm, kill)

EXIT_CODES = {
    OK: "success: plan found and validated, or artifact written",
    INTERNAL_ERROR: "unexpected internal error (a bug: please report it)",
    USAGE_ERROR: "bad command-line usage",
    UNSOLVABLE: "the planner proved the task unsolvable",
    UNSOLVED: "no plan within the budget, and the task was not proved unsolvable",
    OUT_OF_MEMORY: "the planner ran out of memory",
    TIMEOUT: "the wall-clock budget ran out",
    PLANNER_ERROR: "Fast Downward or VAL failed, crashed or was killed",
    CLUSTER_ERROR: "--cluster: ray missing, no Ray cluster at the address, or a task lost after every retry",
    BAD_INPUT: "malformed input: PDDL, JSON record, plan file or empty stdin",
    DOMAIN_NOT_FOUND: "no domain file found for the problem",
    MODEL_ERROR: "missing or corrupt model, or a model for another domain or vocabulary",
    INVALID_PLAN: "the plan is not valid for the full problem",
    NO_RULES: "the domain has no relaxation or complementary rules",
    INTERRUPTED: "interrupted by SIGINT (Ctrl-C); every planner it started is killed",
    TERMINATED: "terminated by SIGTERM; every planner it started is killed",
}


class Interrupted(BaseException):
    """A signal that stops the tool: raised by its handler, so cleanup (finally, except BaseException) runs."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.code = INTERRUPTED if signum == signal.SIGINT else TERMINATED
        self.signal_name = signal.Signals(signum).name


class ToolError(Exception):
    """An error with a one-line message and the exit code the tool should end with."""

    def __init__(self, message: str, code: int = BAD_INPUT):
        super().__init__(message)
        self.code = code
