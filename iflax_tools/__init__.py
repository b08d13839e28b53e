"""iflax-tools: learned object pruning for long-horizon PDDL planning, as Unix tools and as a library.

The tools are `iflax_tools.tools.<tool>` (on the PATH as `plan3r`, `score`, ...); the Python API is
`iflax_tools.api` (load a problem, score it, plan it, get the report as a dict).
"""

__version__ = "0.12.4"
