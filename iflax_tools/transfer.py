"""Scoring one domain's problems with a model trained on another: a declared vocabulary mapping, as data.

A domain may ship ``domains/<name>/transfer.json``::

    {"format": "iflax-transfer", "version": 1, "domain": "containers", "model_domain": "mazenamo",
     "predicates": {"isContainer": "isLight", "isTall": null, ...}, "types": {}}

Every predicate and type of the record's vocabulary maps onto the model's: to the name the mapping gives, to
nothing (``null``: the feature is dropped), or, when the mapping does not name it, to the same name (which the
model must have). Several source features mapping to one target are OR-ed. An edge left with no feature is
dropped. Without a declaration, a model of another domain is refused (exit 42), as before.
"""

from __future__ import annotations

import json
from pathlib import Path

from .exitcodes import MODEL_ERROR, ToolError
from .pddl_task import domains_dir_for

FORMAT = "iflax-transfer"
VERSION = 1
FILE_NAME = "transfer.json"


def mapping_file(domain_name: str) -> Path:
    """Return the path where a domain declares its transfer mapping (it may not exist)."""
    return domains_dir_for(domain_name) / FILE_NAME


def load_mapping(domain_name: str, model_domain: str) -> dict | None:
    """Return the declared mapping of ``domain_name`` onto ``model_domain``, or None when none is declared;
    a ToolError (MODEL_ERROR) for a malformed file."""
    path = mapping_file(domain_name)
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as err:
        raise ToolError(f"{path}: not a readable JSON transfer mapping ({err})", MODEL_ERROR) from None
    if not isinstance(data, dict) or data.get("format") != FORMAT or data.get("version") != VERSION:
        raise ToolError(f"{path}: not an {FORMAT} file of version {VERSION}", MODEL_ERROR)
    for key in ("predicates", "types"):
        table = data.get(key, {})
        if not isinstance(table, dict) or not all(v is None or isinstance(v, str) for v in table.values()):
            raise ToolError(f"{path}: \"{key}\" must map names to a name or null", MODEL_ERROR)
    if str(data.get("model_domain", "")).lower() != model_domain.lower():
        return None  # a mapping onto another model's domain says nothing about this one
    return {"path": str(path), "predicates": data.get("predicates", {}), "types": data.get("types", {})}


def _target(column: str, kind: str, mapping: dict) -> str | None:
    """Return the model column a record column maps to (None: dropped)."""
    if kind == "node" and column.startswith("type:"):
        name = column[len("type:"):]
        new = mapping["types"].get(name, name)
        return None if new is None else f"type:{new}"
    parts = column.split(":")
    pred_at = 0 if kind == "edge" else 1  # edge: pred:source:direction; node and graph: source:pred
    pred = parts[pred_at]
    new = mapping["predicates"].get(pred, pred)
    if new is None:
        return None
    parts[pred_at] = new
    return ":".join(parts)


def _column_map(source: list, target: list, kind: str, mapping: dict) -> list:
    index = {name: i for i, name in enumerate(target)}
    out = []
    for column in source:
        new = _target(column, kind, mapping)
        if new is not None and new not in index:
            raise ToolError(f"{mapping['path']}: feature '{column}' has no counterpart in the model "
                            f"(map it to one of the model's names, or to null)", MODEL_ERROR)
        out.append(None if new is None else index[new])
    return out


def _remap_rows(rows: list, columns: list, width: int) -> list:
    out = []
    for row in rows:
        new = [0] * width
        for value, col in zip(row, columns):
            if value and col is not None:
                new[col] = 1
        out.append(new)
    return out


def _names(vocabulary: dict) -> tuple:
    """Return (predicate names, type names) that a graph vocabulary's feature columns mention."""
    preds, types = set(), set()
    for column in vocabulary["node_features"]:
        if column.startswith("type:"):
            types.add(column[len("type:"):])
        else:
            preds.add(column.split(":")[1])
    preds.update(c.split(":")[0] for c in vocabulary["edge_features"])
    preds.update(c.split(":")[1] for c in vocabulary["graph_features"])
    return preds, types


def _model_spelling(record: dict, model) -> dict:
    """Return a record of the model's own domain in the model's spelling: PDDL names are case-insensitive, and a
    domain written by another tool (unified-planning's writer lower-cases) orders its columns otherwise."""
    if record["vocabulary"] == model.vocabulary:
        return record
    mine, theirs = _names(record["vocabulary"]), _names(model.vocabulary)
    spelling = [{n.lower(): n for n in names} for names in theirs]
    if [{n.lower() for n in names} for names in mine] != [set(s) for s in spelling]:
        return record  # not the same names: check_records says what differs
    mapping = {"path": "(the model's spelling)", "predicates": {n: spelling[0][n.lower()] for n in mine[0]},
               "types": {n: spelling[1][n.lower()] for n in mine[1]}}
    return to_model_vocabulary(record, model.domain_name, model.vocabulary, mapping)


def to_model_vocabulary(record: dict, model_domain: str, model_vocabulary: dict, mapping: dict) -> dict:
    """Return a copy of a graph record whose features are in the model's vocabulary (same objects and order)."""
    vocab = record["vocabulary"]
    node_cols = _column_map(vocab["node_features"], model_vocabulary["node_features"], "node", mapping)
    edge_cols = _column_map(vocab["edge_features"], model_vocabulary["edge_features"], "edge", mapping)
    graph_cols = _column_map(vocab["graph_features"], model_vocabulary["graph_features"], "graph", mapping)
    edges = _remap_rows(record["edge_features"], edge_cols, len(model_vocabulary["edge_features"]))
    keep = [i for i, row in enumerate(edges) if any(row)]
    return {
        **record,
        "domain_name": model_domain,
        "vocabulary": model_vocabulary,
        "node_features": _remap_rows(record["node_features"], node_cols, len(model_vocabulary["node_features"])),
        "senders": [record["senders"][i] for i in keep],
        "receivers": [record["receivers"][i] for i in keep],
        "edge_features": [edges[i] for i in keep],
        "graph_features": _remap_rows([record["graph_features"]], graph_cols,
                                      len(model_vocabulary["graph_features"]))[0],
    }


def for_model(records: list, model) -> tuple:
    """Return (records in the model's vocabulary, the mapping file used or None): records of the model's own
    domain pass as they are; records of a domain that declares a mapping onto the model's are translated."""
    own = model.domain_name.lower()
    if all(str(r["domain_name"]).lower() == own for r in records):
        return [_model_spelling(r, model) for r in records], None
    names = {str(r["domain_name"]) for r in records if str(r["domain_name"]).lower() != own}
    if len(names) > 1:
        raise ToolError(f"records of several domains ({', '.join(sorted(names))}) in one input", MODEL_ERROR)
    mapping = load_mapping(names.pop(), model.domain_name)
    if mapping is None:
        return records, None  # check_records then refuses the foreign model, as it always did
    translated = [r if str(r["domain_name"]).lower() == own
                  else to_model_vocabulary(r, model.domain_name, model.vocabulary, mapping) for r in records]
    return translated, mapping["path"]
