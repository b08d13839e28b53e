"""What every tool shares: error-to-exit-code mapping, stdin as '-', atomic -o writes, quiet SIGPIPE.

Only the tools (iflax_tools/tools/) import this module and click.
"""

from __future__ import annotations

import functools
import json
import math
import signal
import sys
from importlib.util import find_spec

import click

from .exitcodes import BAD_INPUT, INTERNAL_ERROR, USAGE_ERROR, Interrupted, ToolError
from .files import atomic_write, run_folder  # atomic_write: also imported from here by the tools
from .pddl_task import read_text


def version_option(fn):
    """Add --version to a tool's command: it prints "<tool> <package version>" and exits 0."""
    from . import __version__

    return click.version_option(__version__, "--version", message="%(prog)s %(version)s")(fn)


def tool(fn):
    """Wrap a click callback: ToolError -> one stderr line and its exit code; SIGPIPE exits quietly;
    SIGINT and SIGTERM unwind (so every planner is killed on the way out) and exit 130 / 143."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        name = click.get_current_context().info_name or fn.__name__
        previous = {}
        if _in_main_thread():
            if hasattr(signal, "SIGPIPE"):
                signal.signal(signal.SIGPIPE, signal.SIG_DFL)
            for signum in (signal.SIGTERM, signal.SIGINT):
                previous[signum] = signal.signal(signum, _raise_interrupted)
        try:
            with run_folder():
                return fn(*args, **kwargs)
        except (Interrupted, KeyboardInterrupt) as err:
            signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C must not cut the message short
            signal.signal(signal.SIGTERM, signal.SIG_IGN)
            stop = err if isinstance(err, Interrupted) else Interrupted(signal.SIGINT)
            click.echo(f"{name}: interrupted ({stop.signal_name})", err=True)
            sys.exit(stop.code)
        except ToolError as err:
            click.echo(f"{name}: {err}", err=True)
            sys.exit(err.code)
        except BrokenPipeError:
            sys.exit(0)
        except (click.exceptions.Exit, click.ClickException, SystemExit):
            raise
        except Exception as err:  # a bug: still one line, and a code that says so
            click.echo(f"{name}: internal error: {type(err).__name__}: {err}"[:500], err=True)
            sys.exit(INTERNAL_ERROR)
        finally:  # a tool called in-process (tests, CliRunner) leaves the caller's handlers as they were
            for signum, handler in previous.items():
                signal.signal(signum, handler)

    return wrapper


def _raise_interrupted(signum, frame):
    raise Interrupted(signum)


def _in_main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def emit(text: str, output=None) -> None:
    """Write the artifact to ``output`` atomically, or to stdout when no file (or '-') is named."""
    if output and str(output) != "-":
        atomic_write(output, text)
    else:
        sys.stdout.write(text)
        sys.stdout.flush()


def read_input(path) -> str:
    """Return the text of a file or of stdin ('-'); a ToolError when unreadable or empty."""
    text = read_text(path)
    if not text.strip():
        raise ToolError(f"empty input: {'stdin' if str(path) == '-' else path}", BAD_INPUT)
    return text


def read_records(path) -> list:
    """Return the JSON objects of a JSON-lines file or stdin; a ToolError on a malformed line."""
    return parse_records(read_input(path), path)


def parse_records(text: str, path) -> list:
    """Return the JSON objects of a JSON-lines text read from ``path``; a ToolError on a malformed line."""
    records = []
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except json.JSONDecodeError as err:
            raise ToolError(f"line {n} of {path} is not JSON: {err.msg}", BAD_INPUT) from None
        if not isinstance(rec, dict):
            raise ToolError(f"line {n} of {path} is not a JSON object", BAD_INPUT)
        records.append(rec)
    return records


def write_json(data, path) -> None:
    """Write one JSON object atomically to ``path``, or as one line on stderr when ``path`` is None."""
    line = json.dumps(data, sort_keys=True) + "\n"
    if path:
        atomic_write(path, line)
    else:
        sys.stderr.write(line)


domain_option = click.option(
    "--domain", "domain", type=click.Path(dir_okay=False), default=None,
    help="Domain file; default: domains/<name>/ by the problem's (:domain), else domain.pddl beside it.",
)
# The choices are planner.ENGINES, spelled out: importing the planner here would cost every tool ~14 ms.
engine_option = click.option(
    "--engine", type=click.Choice(["warm", "ground", "driver"]), default=None,
    help="Planner engine: ground (our own grounder, the translator where a task is beyond typed STRIPS; "
         "the default, or $IFLAX_ENGINE), warm (FD's translator in this process, search binary per task) or "
         "driver (Fast Downward's fast-downward.py per task, the reference).",
)
cluster_option = click.option(
    "--cluster", envvar="IFLAX_CLUSTER", default=None, metavar="ADDRESS",
    help="Plan each problem of the batch as a task on a Ray cluster: local (a Ray instance here with --jobs "
         "CPUs), auto, or HOST:PORT of a running head ($IFLAX_CLUSTER). Files are written here, as without it.",
)


def torch_model(what: str):
    """Return the torch model module (iflax_tools.model); a ToolError (USAGE_ERROR) naming the extra to install
    when torch is not installed (scoring and planning never need it)."""
    if find_spec("torch") is None:
        raise ToolError(f"{what} needs torch: pip install 'iflax-tools[train]'", USAGE_ERROR)
    from . import model

    return model


DEFAULT_BUDGET = 60.0  # seconds: plan, expand and plan3r alike


def budget_option(help_text: str = "Total wall-clock budget B (seconds).", default: float = DEFAULT_BUDGET,
                  old_name: str | None = None):
    """Return the --budget option (seconds; ``old_name`` is kept as an alias of the tool's earlier spelling)."""
    names = ["--budget"] + ([old_name] if old_name else [])
    return click.option(*names, "budget", type=float, default=default, show_default=True, help=help_text)


def check_schedule(budget, q_max=None, gamma=None, t1=None, t2=None) -> None:
    """Raise a ToolError (BAD_INPUT) for a non-positive budget or a threshold schedule that cannot work."""
    if not budget > 0:
        raise ToolError(f"--budget must be > 0 seconds, got {budget:g}", BAD_INPUT)
    for name, value in (("--t1", t1), ("--t2", t2)):
        if value is not None and not value > 0:
            raise ToolError(f"{name} must be > 0 seconds, got {value:g}", BAD_INPUT)
    if q_max is not None and not 0 < q_max <= 1:
        raise ToolError(f"--q-max must be in (0, 1], got {q_max:g}", BAD_INPUT)
    if gamma is not None and not 0 < gamma < 1:
        raise ToolError(f"--gamma must be in (0, 1), got {gamma:g}", BAD_INPUT)


def check_jobs(jobs: int) -> None:
    """Raise a ToolError (BAD_INPUT) unless --jobs is at least 1."""
    if jobs < 1:
        raise ToolError(f"--jobs must be >= 1, got {jobs}", BAD_INPUT)


def cap_seconds(text: str | None, budget: float) -> float | None:
    """Return a --call-cap value in seconds: SECONDS, or N% of the budget; a ToolError (BAD_INPUT) unless > 0."""
    if text is None:
        return None
    try:
        value = float(text[:-1]) * budget / 100 if text.endswith("%") else float(text)
    except ValueError:
        value = math.nan
    if not value > 0:
        raise ToolError(f"--call-cap must be seconds or a share of the budget (e.g. 0.5 or 10%), > 0: got {text}",
                        BAD_INPUT)
    return round(value, 6)


def batch_options(what: str):
    """Return a decorator adding --out-dir, --plan-dir, --jobs, --cluster and --quiet: a batch of ``what`` into DIR."""
    options = [
        click.option("--out-dir", type=click.Path(file_okay=False), default=None,
                     help=f"Plan every {what}: DIR/<stem>.plan (when solved) and DIR/<stem>.json; done ones are "
                          "skipped."),
        click.option("--plan-dir", type=click.Path(file_okay=False), default=None,
                     help="With --out-dir: write the plans here instead (the reports stay in DIR)."),
        click.option("--jobs", type=int, default=1, show_default=True,
                     help="With --out-dir: problems planned at once (with --cluster local: the local instance's "
                          "CPUs)."),
        cluster_option,
        click.option("--quiet", is_flag=True,
                     help="With --out-dir: no progress bar (shown only on a terminal) and no per-problem lines."),
    ]
    return stacked(options)


def stacked(options: list):
    """Return a decorator applying click ``options`` so that --help lists them in the given order."""

    def decorate(fn):
        for option in reversed(options):
            fn = option(fn)
        return fn

    return decorate


output_option = click.option(
    "-o", "--output", type=click.Path(dir_okay=False), default=None,
    help="Write the artifact here (atomically) instead of stdout.",
)
