"""iflax-tools: learned object pruning for long-horizon PDDL planning, as Unix tools."""

__version__ = "0.1.0"
