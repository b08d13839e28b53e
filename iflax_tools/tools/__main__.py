"""`python -m iflax_tools.tools NAME ARGS...`: run one tool by name (what bin/ launchers call)."""

import importlib
import sys

from . import TOOLS


def main() -> None:
    """Dispatch to the tool named by the first argument."""
    if len(sys.argv) < 2 or sys.argv[1] not in TOOLS:
        sys.stderr.write(f"usage: python -m iflax_tools.tools {{{','.join(sorted(TOOLS))}}} ARGS...\n")
        sys.exit(2)
    name = sys.argv.pop(1)
    module = importlib.import_module(f"iflax_tools.tools.{TOOLS[name]}")
    module.main(prog_name=name)


if __name__ == "__main__":
    main()
