"""The scorer's forward pass in numpy: the numbers of `model.ObjectScorer`, without importing torch.

`score` runs this; torch is only needed to train. The layout of the weights is torch's state_dict of
ObjectScorer: each MLP is nn.Sequential(Linear, ReLU, Linear, LayerNorm), so its keys are
"<mlp>.0.*", "<mlp>.2.*" and "<mlp>.3.*", and a Linear's weight is [out, in].
"""

from __future__ import annotations

import numpy as np

LAYER_NORM_EPS = 1e-5  # torch.nn.LayerNorm's default
SCORE_EPS = 1e-7  # keeps scores strictly inside (0, 1) where float32 sigmoid saturates


def input_widths(vocabulary: dict) -> dict:
    """Return the input width of each encoder: node features + graph features, and edge features (at least 1)."""
    return {
        "node_encoder": len(vocabulary["node_features"]) + len(vocabulary["graph_features"]),
        "edge_encoder": max(len(vocabulary["edge_features"]), 1),
    }


def weight_shapes(vocabulary: dict, hidden: int) -> dict:
    """Return the shape of every weight of ObjectScorer, by state_dict key."""
    widths = {**input_widths(vocabulary), "edge_update": 6 * hidden, "node_update": 3 * hidden}
    shapes = {}
    for name, n_in in widths.items():
        shapes.update({
            f"{name}.0.weight": (hidden, n_in), f"{name}.0.bias": (hidden,),
            f"{name}.2.weight": (hidden, hidden), f"{name}.2.bias": (hidden,),
            f"{name}.3.weight": (hidden,), f"{name}.3.bias": (hidden,),
        })
    shapes.update({"decoder.weight": (1, hidden), "decoder.bias": (1,)})
    return shapes


def graph_arrays(record: dict) -> tuple:
    """Return a graph record as arrays: nodes ⊕ graph features [N, F_v+F_g] and edges [E, F_e] (float32),
    senders and receivers [E] (int64)."""
    vocab = record["vocabulary"]
    n, m = len(record["objects"]), len(record["senders"])
    g = record["graph_features"]
    widths = input_widths(vocab)
    nodes = np.asarray([row + g for row in record["node_features"]], dtype=np.float32).reshape(n, widths["node_encoder"])
    if vocab["edge_features"]:
        edges = np.asarray(record["edge_features"], dtype=np.float32).reshape(m, widths["edge_encoder"])
    else:  # a domain with no n-ary predicate still gets one (always zero) edge column
        edges = np.zeros((m, 1), dtype=np.float32)
    senders = np.asarray(record["senders"], dtype=np.int64).reshape(m)
    receivers = np.asarray(record["receivers"], dtype=np.int64).reshape(m)
    return nodes, edges, senders, receivers


def _mlp(w: dict, name: str, x):
    h = np.maximum(x @ w[f"{name}.0.weight"].T + w[f"{name}.0.bias"], 0)
    h = h @ w[f"{name}.2.weight"].T + w[f"{name}.2.bias"]
    mean = h.mean(axis=1, keepdims=True)
    var = ((h - mean) ** 2).mean(axis=1, keepdims=True)  # biased, as torch's LayerNorm
    return (h - mean) / np.sqrt(var + np.float32(LAYER_NORM_EPS)) * w[f"{name}.3.weight"] + w[f"{name}.3.bias"]


def logits(weights: dict, steps: int, nodes, edges, senders, receivers):
    """Return the logits [N] (float32) of a (batched, disjoint) graph, as ObjectScorer.forward."""
    v0 = _mlp(weights, "node_encoder", nodes)  # [N, H]
    e0 = _mlp(weights, "edge_encoder", edges)  # [E, H]
    v, e = v0, e0
    for _ in range(steps):
        x = np.concatenate([v0, v], axis=1)  # [N, 2H]
        e = _mlp(weights, "edge_update", np.concatenate([x[senders], x[receivers], e0, e], axis=1))  # [E, H]
        incoming = np.zeros_like(v)
        np.add.at(incoming, receivers, e)  # [N, H]: the sum of each node's incoming edges
        v = _mlp(weights, "node_update", np.concatenate([x, incoming], axis=1))  # [N, H]
    return (v @ weights["decoder.weight"].T + weights["decoder.bias"])[:, 0]  # [N]


def score_records(model, records: list) -> list:
    """Return one list of scores in (0, 1) per record (``model`` is a model_file.ModelFile).

    Each record gets a forward pass of its own: a record's scores are then the same bits whatever else is in the
    batch, on any CPU (BLAS kernels round differently for matrices of different heights)."""
    steps = model.hparams["steps"]
    return [sigmoid_scores(logits(model.weights, steps, *graph_arrays(r))) for r in records]


def sigmoid_scores(z) -> list:
    """Return the scores in (0, 1) of float32 logits, computed in float64 and kept off 0 and 1."""
    with np.errstate(over="ignore"):  # exp overflows to inf for very negative logits: the score is then 0
        p = 1.0 / (1.0 + np.exp(-np.asarray(z).astype(np.float64)))
    return np.clip(p, SCORE_EPS, 1 - SCORE_EPS).tolist()
