"""The command-line tools, one click command per module. TOOLS maps each tool name to its module."""

TOOLS = {
    "plan": "plan",
    "validate": "validate",
    "gen-maze": "gen_maze",
    "gen-soko": "gen_soko",
    "gen-logistics": "gen_logistics",
    "render": "render",
    "pddl2graph": "pddl2graph",
    "score": "score",
    "label": "label",
    "train-step": "train_step",
    "convert-model": "convert_model",
    "relax": "relax",
    "comp": "comp",
    "expand": "expand",
    "plan3r": "plan3r",
    "epoch-metrics": "epoch_metrics",
    "collect-results": "collect_results",
    "tables": "tables",
    "curves": "curves",
    "coverage": "coverage",
}
