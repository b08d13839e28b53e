"""What every tool shares: error-to-exit-code mapping, stdin as '-', atomic -o writes, quiet SIGPIPE.

Only the tools (iflax_tools/tools/) import this module and click.
"""

from __future__ import annotations

import functools
import json
import signal
import sys

import click

from .exitcodes import BAD_INPUT, INTERNAL_ERROR, ToolError
from .files import atomic_write  # also imported from here by the tools
from .pddl_task import read_text


def tool(fn):
    """Wrap a click callback: ToolError -> one stderr line and its exit code; SIGPIPE exits quietly."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        name = click.get_current_context().info_name or fn.__name__
        if hasattr(signal, "SIGPIPE") and _in_main_thread():
            signal.signal(signal.SIGPIPE, signal.SIG_DFL)
        try:
            return fn(*args, **kwargs)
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

    return wrapper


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
    records = []
    for n, line in enumerate(read_input(path).splitlines(), 1):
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
output_option = click.option(
    "-o", "--output", type=click.Path(dir_okay=False), default=None,
    help="Write the artifact here (atomically) instead of stdout.",
)
