"""The model file: a numpy .npz archive that needs neither torch nor pickle to read.

Layout (format "iflax-model", version 2):
- "meta": a JSON object as uint8 bytes: format, version, domain_name, vocabulary, hparams, history and the
  Adam optimizer's param_groups (null before the first `train-step`);
- "weights/<state_dict key>": the network's tensors, float32;
- "optimizer/<parameter index>/<name>": Adam's per-parameter state (step, exp_avg, exp_avg_sq).

Version 1 files (torch.save, `.pt`) still load, through `model_legacy`: only that path imports torch.
"""

from __future__ import annotations

import json
import os
import zipfile
from importlib.util import find_spec
from dataclasses import dataclass, field

import numpy as np

from .exitcodes import MODEL_ERROR, ToolError
from .files import atomic_write_with, shipped_dir
from .inference import weight_shapes
from .pddl_task import domains_dir_for
from .transfer import for_model

FORMAT = "iflax-model"
VERSION = 2
LEGACY_VERSION = 1  # the torch.save files


def default_path(domain_name: str):
    """Return the shipped model file of a domain, data/models/<domain folder name>.npz (it may not exist): the one
    model that `score`, the API and the UP engine use when given none."""
    return shipped_dir("models") / f"{domains_dir_for(domain_name).name}.npz"


@dataclass
class ModelFile:
    """A model file's content, as plain Python and numpy values."""

    domain_name: str
    vocabulary: dict
    hparams: dict  # hidden, steps, seed
    weights: dict  # state_dict key -> np.ndarray
    optimizer: dict | None = None  # Adam's state_dict: {"state": {index: {name: array}}, "param_groups": [...]}
    history: list = field(default_factory=list)


def write(path, model: ModelFile) -> None:
    """Write a model file atomically (no partial file on failure)."""
    meta = {
        "format": FORMAT,
        "version": VERSION,
        "domain_name": model.domain_name,
        "vocabulary": model.vocabulary,
        "hparams": model.hparams,
        "history": model.history,
        "optimizer_param_groups": model.optimizer["param_groups"] if model.optimizer else None,
    }
    arrays = {"meta": np.frombuffer(json.dumps(meta, sort_keys=True).encode(), dtype=np.uint8)}
    arrays.update({f"weights/{k}": np.asarray(v) for k, v in model.weights.items()})
    for index, state in (model.optimizer or {}).get("state", {}).items():
        arrays.update({f"optimizer/{index}/{name}": np.asarray(v) for name, v in state.items()})
    atomic_write_with(path, lambda f: np.savez(f, **arrays))


def read(path) -> ModelFile:
    """Return the content of a model file (.npz, or a legacy torch .pt); a ToolError (MODEL_ERROR) when the
    file is missing, corrupt, not an iflax model or of an unsupported version."""
    path = str(path)
    if not os.path.isfile(path):
        raise ToolError(f"model file not found: {path}", MODEL_ERROR)
    if _is_torch_file(path):
        model = _read_legacy(path)
    else:
        model = _read_npz(path)
    _check_weights(model, path)
    return model


def _read_legacy(path: str) -> ModelFile:
    if find_spec("torch") is None:
        raise ToolError(f"{path} is a legacy torch model file: reading it needs torch (pip install "
                        "'iflax-tools[train]'), or convert-model it to .npz where torch is", MODEL_ERROR)
    from . import model_legacy  # the one path that imports torch

    data = model_legacy.load(path)
    check_header(data, LEGACY_VERSION, path)
    try:
        return ModelFile(
            domain_name=str(data["domain_name"]),
            vocabulary=dict(data["vocabulary"]),
            hparams=parse_hparams(data["hparams"]),
            weights={k: model_legacy.to_numpy(v) for k, v in data["state_dict"].items()},
            optimizer=model_legacy.optimizer_to_numpy(data.get("optimizer")),
            history=list(data.get("history") or []),
        )
    except (KeyError, TypeError, AttributeError, ValueError) as err:
        raise ToolError(f"corrupt model file {path}: {type(err).__name__}: {str(err)[:120]}", MODEL_ERROR) from None


def _read_npz(path: str) -> ModelFile:
    try:
        with np.load(path, allow_pickle=False) as archive:
            if "meta" not in archive.files:
                raise ToolError(f"{path} is not an iflax model file", MODEL_ERROR)
            meta = json.loads(archive["meta"].tobytes())
            check_header(meta, VERSION, path)
            arrays = {name: archive[name] for name in archive.files if name != "meta"}
        return _from_parts(meta, arrays)
    except ToolError:
        raise
    except Exception as err:  # not a zip, a truncated member, bad JSON, missing keys: all mean corrupt
        raise ToolError(f"corrupt model file {path}: {type(err).__name__}", MODEL_ERROR) from None


def _check_weights(model: ModelFile, path: str) -> None:
    try:
        shapes = weight_shapes(model.vocabulary, model.hparams["hidden"])
    except (KeyError, TypeError) as err:
        raise ToolError(f"corrupt model file {path}: malformed vocabulary ({type(err).__name__})", MODEL_ERROR) from None
    want = {k: (shape, np.dtype(np.float32)) for k, shape in shapes.items()}
    got = {k: (tuple(v.shape), v.dtype) for k, v in model.weights.items()}
    bad = sorted(k for k in want.keys() | got.keys() if want.get(k) != got.get(k))
    if bad:
        raise ToolError(f"corrupt model file {path}: weights do not fit the network ({', '.join(bad[:3])})", MODEL_ERROR)


def _is_torch_file(path: str) -> bool:
    # torch.save writes a zip archive too, whose members sit under "<name>/" beside a pickle "data.pkl"
    if not zipfile.is_zipfile(path):
        return False
    try:
        with zipfile.ZipFile(path) as z:
            return any(name.endswith("/data.pkl") for name in z.namelist())
    except (OSError, zipfile.BadZipFile):
        return False


def check_header(meta, version: int, path: str) -> None:
    """Raise a ToolError (MODEL_ERROR) unless ``meta`` names the iflax model format at ``version``."""
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise ToolError(f"{path} is not an iflax model file", MODEL_ERROR)
    if meta.get("version") != version:
        raise ToolError(f"{path}: model file version {meta.get('version')!r} unsupported", MODEL_ERROR)


def _from_parts(meta: dict, arrays: dict) -> ModelFile:
    weights, state = {}, {}
    for name, array in arrays.items():
        kind, _, rest = name.partition("/")
        if kind == "weights":
            weights[rest] = array
        elif kind == "optimizer":
            index, _, key = rest.partition("/")
            state.setdefault(int(index), {})[key] = array
        else:
            raise ValueError(f"unknown array {name}")
    groups = meta["optimizer_param_groups"]
    return ModelFile(
        domain_name=str(meta["domain_name"]),
        vocabulary=dict(meta["vocabulary"]),
        hparams=parse_hparams(meta["hparams"]),
        weights=weights,
        optimizer={"state": state, "param_groups": groups} if groups is not None else None,
        history=list(meta.get("history") or []),
    )


def parse_hparams(hp: dict) -> dict:
    """Return a file's hyper-parameters as ints: hidden, steps, seed (0 when absent)."""
    return {"hidden": int(hp["hidden"]), "steps": int(hp["steps"]), "seed": int(hp.get("seed", 0))}


def inputs_for(model, records: list, where: str) -> tuple:
    """Return (the records in the model's vocabulary, the transfer mapping used or None); a ToolError
    (MODEL_ERROR) when they do not fit the model (`check_records`)."""
    inputs, mapping = for_model(records, model)
    check_records(model, inputs, where)
    return inputs, mapping


def check_records(model, records: list, where: str) -> None:
    """Raise a ToolError (MODEL_ERROR) when a graph record is of another domain or vocabulary than ``model``
    (a ModelFile or a model.Model)."""
    for n, record in enumerate(records, 1):
        if str(record["domain_name"]).lower() != model.domain_name.lower():
            raise ToolError(
                f"{where} record {n}: model is for domain '{model.domain_name}', "
                f"record is for '{record['domain_name']}'",
                MODEL_ERROR,
            )
        if record["vocabulary"] != model.vocabulary:
            raise ToolError(f"{where} record {n}: record's feature vocabulary differs from the model's", MODEL_ERROR)
