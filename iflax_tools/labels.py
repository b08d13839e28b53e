"""Plans -> label records: the 0/1 mask of the objects a plan uses as action arguments (the paper's m)."""

from __future__ import annotations

from .exitcodes import BAD_INPUT, ToolError

FORMAT = "iflax-label"
VERSION = 1
REPORT_FORMAT = "iflax-plan-report"


def plan_arguments(steps: list) -> list:
    """Return the argument names of every plan step, in order (action names dropped)."""
    args = []
    for step in steps:
        args.extend(step.strip().strip("()").split()[1:])
    return args


def source_of(report: dict) -> str:
    """Return where a report's plan came from: 'full-<method>' for a full-problem plan (full-lama, or
    full-seq-opt-lmcut), else 'plan3r:<stage>'."""
    if report.get("stage") == "full":
        return f"full-{report.get('method', 'lama')}"
    return f"plan3r:{report.get('stage')}"


def label_record(problem: str, objects: list, steps: list, source: str, constants=()) -> dict:
    """Return the label record of a plan over ``objects`` (matched case-insensitively, FD lower-cases).

    A ToolError when the plan names something that is neither an object nor a domain constant.
    """
    lower = {o.lower(): i for i, o in enumerate(objects)}
    known_constants = {c.lower() for c in constants}
    mask = [0] * len(objects)
    for arg in plan_arguments(steps):
        i = lower.get(arg.lower())
        if i is not None:
            mask[i] = 1
        elif arg.lower() not in known_constants:
            raise ToolError(f"plan names '{arg}', which is no object of {problem}", BAD_INPUT)
    return {
        "format": FORMAT,
        "version": VERSION,
        "problem": problem,
        "objects": list(objects),
        "mask": mask,
        "source": source,
        "plan_length": len(steps),
    }


def check_label(record: dict, where: str = "record") -> dict:
    """Return the record if it is a well-formed label record; a ToolError (BAD_INPUT) otherwise."""
    if record.get("format") != FORMAT or record.get("version") != VERSION:
        raise ToolError(f"{where}: not a version-{VERSION} label record", BAD_INPUT)
    for key in ("problem", "objects", "mask"):
        if key not in record:
            raise ToolError(f"{where}: label record lacks {key}", BAD_INPUT)
    if len(record["objects"]) != len(record["mask"]):
        raise ToolError(f"{where}: label of {record['problem']} has {len(record['mask'])} mask entries "
                        f"for {len(record['objects'])} objects", BAD_INPUT)
    return record


def align_mask(graph: dict, label: dict) -> list:
    """Return the label's 0/1 mask reordered to the graph's objects; a ToolError when names differ."""
    if label["objects"] == graph["objects"]:
        mask = label["mask"]
    else:
        by_name = {o.lower(): m for o, m in zip(label["objects"], label["mask"])}
        missing = [o for o in graph["objects"] if o.lower() not in by_name]
        if missing or len(by_name) != len(graph["objects"]):
            raise ToolError(f"label and graph of {graph['problem']} list different objects", BAD_INPUT)
        mask = [by_name[o.lower()] for o in graph["objects"]]
    if len(mask) != len(graph["objects"]) or any(m not in (0, 1) for m in mask):
        raise ToolError(f"label of {graph['problem']} has a malformed mask", BAD_INPUT)
    return [float(m) for m in mask]
