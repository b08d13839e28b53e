"""Torch values as numpy arrays, and the legacy (version 1) model file: a torch.save dict, read here only.

`model_file.read` calls `load` only for such a file, so that reading the current .npz files never imports torch;
`model` saves its weights and optimizer state through `to_numpy` and `optimizer_to_numpy`.
"""

from __future__ import annotations

import numpy as np
import torch

from .exitcodes import MODEL_ERROR, ToolError


def load(path: str):
    """Return what a legacy model file holds, as torch.load reads it; a ToolError (MODEL_ERROR) when it cannot."""
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:
        raise ToolError(f"corrupt model file {path}: {type(err).__name__}", MODEL_ERROR) from None


def to_numpy(value) -> np.ndarray:
    """Return a tensor (or array-like) as a numpy array of its own."""
    return value.detach().cpu().numpy().copy() if isinstance(value, torch.Tensor) else np.asarray(value)


def optimizer_to_numpy(state_dict):
    """Return an optimizer's state_dict with numpy arrays for tensors (None when there is none)."""
    if not state_dict:
        return None
    return {
        "state": {int(i): {k: to_numpy(v) for k, v in state.items()} for i, state in state_dict["state"].items()},
        "param_groups": state_dict["param_groups"],
    }
