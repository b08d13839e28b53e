"""Problem generators for the benchmark domains (they use the task layer and, for levels, the planner)."""
