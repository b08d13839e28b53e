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
    if report.get("stage") == "full" and report.get("method") in ("lama", "seq-opt-lmcut"):
        return f"full-{report['method']}"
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
