"""The object scorer in torch: the encode-process-decode graph network, its training step, legacy .pt model files.

The only module that imports torch: `train-step`, `score --init` and `score --device cuda` use it; plain
`score` runs the same network in numpy (`iflax_tools.inference`). Graph records come from `iflax_tools.graph`,
model files are read and written by `iflax_tools.model_file`.

Network (Battaglia et al. 2018, as in the published reference code):
- encoders: node MLP and edge MLP (Linear-ReLU-Linear-LayerNorm) to `hidden`; a graph's 0-ary
  features are appended to the input of each of its nodes (the paper's graph has no global latent);
- processor: `steps` rounds with weights shared across rounds; each round the edge MLP reads
  [x_sender, x_receiver, e] and the node MLP reads [x, sum of incoming new edges], where x = [v0, v]
  and e = [e0, e_latent] join the encoded inputs to the current latents;
- decoder: a linear layer to one logit per node; score = sigmoid(logit).
"""

from __future__ import annotations

import math
import os
import random

import torch
from torch import nn

from . import model_file
from .exitcodes import BAD_INPUT, ToolError
from .inference import SCORE_EPS, graph_arrays
from .model_file import ModelFile
from .model_legacy import optimizer_to_numpy, to_numpy

DEFAULTS = {"hidden": 16, "steps": 3}

# Our graphs are small: one intra-op thread is as fast as several, is deterministic, and does not
# collapse when the cores are shared with planners running in parallel (spinning OpenMP threads do).
torch.set_num_threads(int(os.environ.get("IFLAX_TORCH_THREADS", "1")))


def mlp(n_in: int, hidden: int) -> nn.Sequential:
    """Return the two-layer MLP with LayerNorm used by every encoder and update function."""
    return nn.Sequential(nn.Linear(n_in, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.LayerNorm(hidden))


class ObjectScorer(nn.Module):
    """Encode-process-decode GNN: one logit per node."""

    def __init__(self, node_dim: int, edge_dim: int, graph_dim: int, hidden: int = 16, steps: int = 3):
        super().__init__()
        self.steps = steps
        self.node_encoder = mlp(node_dim + graph_dim, hidden)
        self.edge_encoder = mlp(max(edge_dim, 1), hidden)
        self.edge_update = mlp(6 * hidden, hidden)
        self.node_update = mlp(3 * hidden, hidden)
        self.decoder = nn.Linear(hidden, 1)

    def forward(self, nodes, edges, senders, receivers):
        """Return the logits [N] of a (batched, disjoint) graph."""
        # nodes: [N, F_v + F_g], edges: [E, F_e], senders/receivers: [E]
        v0 = self.node_encoder(nodes)  # [N, H]
        e0 = self.edge_encoder(edges)  # [E, H]
        v, e = v0, e0
        for _ in range(self.steps):
            x = torch.cat([v0, v], dim=1)  # [N, 2H]
            e = self.edge_update(torch.cat([x[senders], x[receivers], e0, e], dim=1))  # [E, H]
            incoming = torch.zeros_like(v).index_add_(0, receivers, e)  # [N, H]
            v = self.node_update(torch.cat([x, incoming], dim=1))  # [N, H]
        return self.decoder(v).squeeze(1)  # [N]


def graph_tensors(record: dict) -> tuple:
    """Return a graph record as CPU tensors (nodes+graph features [N, F_v+F_g], edges [E, F_e], senders, receivers)."""
    return tuple(torch.from_numpy(a) for a in graph_arrays(record))


def collate(graphs: list, device="cpu") -> tuple:
    """Return several graphs' tensors as one disjoint graph, edge indices offset by the nodes before."""
    offsets, total = [], 0
    for nodes, *_ in graphs:
        offsets.append(total)
        total += nodes.shape[0]
    nodes = torch.cat([g[0] for g in graphs]).to(device)  # [N, F_v+F_g]
    edges = torch.cat([g[1] for g in graphs]).to(device)  # [E, F_e]
    senders = torch.cat([g[2] + off for g, off in zip(graphs, offsets)]).to(device)  # [E]
    receivers = torch.cat([g[3] + off for g, off in zip(graphs, offsets)]).to(device)  # [E]
    return nodes, edges, senders, receivers


class Model:
    """A scorer with what makes its file self-describing: domain, vocabulary, hyper-parameters, history."""

    def __init__(self, domain_name: str, vocabulary: dict, hidden=16, steps=3, seed=0):
        self.domain_name = domain_name
        self.vocabulary = vocabulary
        self.hparams = {"hidden": int(hidden), "steps": int(steps), "seed": int(seed)}
        self.history: list = []
        self.optimizer_state = None
        torch.manual_seed(seed)
        self.net = ObjectScorer(
            len(vocabulary["node_features"]), len(vocabulary["edge_features"]),
            len(vocabulary["graph_features"]), hidden, steps,
        )

    def to_file(self) -> ModelFile:
        """Return the model file's content (numpy arrays, plain types)."""
        return ModelFile(
            domain_name=self.domain_name,
            vocabulary=self.vocabulary,
            hparams=dict(self.hparams),
            weights={k: to_numpy(v) for k, v in self.net.state_dict().items()},
            optimizer=optimizer_to_numpy(self.optimizer_state),
            history=list(self.history),
        )

    @classmethod
    def from_file(cls, data: ModelFile) -> "Model":
        """Return the model that a model file's content describes."""
        hp = data.hparams
        model = cls(data.domain_name, data.vocabulary, hp["hidden"], hp["steps"], hp["seed"])
        model.net.load_state_dict({k: torch.tensor(v) for k, v in data.weights.items()})
        model.history = list(data.history)
        if data.optimizer:
            model.optimizer_state = {
                "state": {i: {k: torch.tensor(v) for k, v in state.items()} for i, state in data.optimizer["state"].items()},
                "param_groups": data.optimizer["param_groups"],
            }
        return model

    def save(self, path) -> None:
        """Write the model file (.npz) atomically."""
        model_file.write(path, self.to_file())

    def logits(self, records: list, device="cpu"):
        """Return the logits of all records' nodes in one forward pass, as a tensor [N]."""
        return self.net(*collate([graph_tensors(r) for r in records], device))

    def score(self, records: list, device="cpu") -> list:
        """Return one list of scores in (0, 1) per record, each from a forward pass of its own (batch-invariant,
        as `inference.score_records`)."""
        self.net.to(device).eval()
        with torch.no_grad():
            return [torch.sigmoid(self.logits([r], device).double()).clamp(SCORE_EPS, 1 - SCORE_EPS).cpu()
                    .tolist() for r in records]


def init_model(domain_name: str, vocabulary: dict, hidden=16, steps=3, seed=0) -> Model:
    """Return a new untrained model, with its creation in the history."""
    if hidden < 1 or steps < 0:
        raise ToolError("--hidden must be >= 1 and --steps >= 0", BAD_INPUT)
    model = Model(domain_name, vocabulary, hidden, steps, seed)
    model.history.append({"event": "init", "seed": int(seed)})
    return model


def load_model(path) -> Model:
    """Return the model in a model file (.npz or legacy .pt); a ToolError (MODEL_ERROR) when missing, corrupt or foreign."""
    return Model.from_file(model_file.read(path))


def pick_device(name: str) -> str:
    """Return 'cuda' when asked for and available, else 'cpu' (a note on stderr when falling back)."""
    if name == "cuda":
        if torch.cuda.is_available():
            return "cuda"
        import sys

        sys.stderr.write("note: CUDA not available, using the CPU\n")
    return "cpu"


def _metrics(model: Model, tensors: list, masks: list, pos_weight: float, device) -> dict:
    """Return loss (the training objective), plain BCE, accuracy and recall at 0.5 over examples."""
    model.net.eval()
    with torch.no_grad():
        logits = model.net(*collate(tensors, device))
        target = torch.cat(masks).to(device)
        loss = _loss(logits, target, pos_weight)
        bce = nn.functional.binary_cross_entropy_with_logits(logits, target)
        predicted = (logits >= 0).float()  # score >= 0.5
        positives = target.sum().item()
        recall = ((predicted * target).sum().item() / positives) if positives else 1.0
        accuracy = (predicted == target).float().mean().item()
    return {"loss": loss.item(), "bce": bce.item(), "accuracy": accuracy, "recall": recall}


def _loss(logits, target, pos_weight: float):
    # the paper's U is the mean BCE over objects; over a batch we average over all its objects
    weight = torch.tensor(pos_weight, device=logits.device)
    return nn.functional.binary_cross_entropy_with_logits(logits, target, pos_weight=weight)


def train(model: Model, examples: list, lr=1e-3, epochs=1, batch=16, pos_weight=1.0, seed=0,
          device="cpu", progress=None, clip_norm=None) -> dict:
    """Update the model on (graph, mask) pairs with Adam and BCE; return the metrics before and after.

    ``clip_norm`` caps the gradient's global L2 norm per step (deep message passing, K >= 16, had loss spikes).

    Deterministic on CPU under a fixed seed: the seed fixes the epoch shuffles (and any torch RNG).
    The Adam state is kept in the model file, so successive calls continue one optimisation.
    """
    if not examples:
        raise ToolError("no training examples (no graph record matched a label record)", BAD_INPUT)
    if lr <= 0 or epochs < 0 or batch < 1 or pos_weight <= 0 or (clip_norm is not None and clip_norm <= 0):
        raise ToolError("--lr, --pos-weight and --clip-norm must be > 0, --epochs >= 0, --batch >= 1", BAD_INPUT)
    torch.manual_seed(seed)
    rng = random.Random(seed)
    model.net.to(device)
    tensors = [graph_tensors(g) for g, _ in examples]
    masks = [torch.tensor(ms, dtype=torch.float32) for _, ms in examples]
    before = _metrics(model, tensors, masks, pos_weight, device)
    optimizer = torch.optim.Adam(model.net.parameters(), lr=lr)
    if model.optimizer_state:
        try:
            optimizer.load_state_dict(model.optimizer_state)
        except (ValueError, KeyError):
            pass  # another parameter layout: start Adam afresh
        for group in optimizer.param_groups:
            group["lr"] = lr
    order = list(range(len(examples)))
    curve = []
    for epoch in range(epochs):
        model.net.train()
        rng.shuffle(order)
        total, count = 0.0, 0
        for start in range(0, len(order), batch):
            chunk = order[start:start + batch]
            logits = model.net(*collate([tensors[i] for i in chunk], device))  # [N_batch]
            target = torch.cat([masks[i] for i in chunk]).to(device)  # [N_batch]
            loss = _loss(logits, target, pos_weight)
            optimizer.zero_grad()
            loss.backward()
            if clip_norm is not None:
                nn.utils.clip_grad_norm_(model.net.parameters(), clip_norm)
            optimizer.step()
            total += loss.item() * len(target)
            count += len(target)
        curve.append(total / max(count, 1))
        if progress:
            progress(epoch, curve[-1])
    after = _metrics(model, tensors, masks, pos_weight, device)
    model.net.to("cpu")
    model.optimizer_state = _cpu(optimizer.state_dict())
    metrics = {
        "examples": len(examples),
        "objects": sum(len(ms) for _, ms in examples),
        "positives": int(sum(sum(ms) for _, ms in examples)),
        "epochs": epochs, "lr": lr, "batch": batch, "pos_weight": pos_weight, "seed": seed, "clip_norm": clip_norm,
        "loss_before": before["loss"], "loss_after": after["loss"],
        "bce_before": before["bce"], "bce_after": after["bce"],
        "accuracy_before": before["accuracy"], "accuracy_after": after["accuracy"],
        "recall_before": before["recall"], "recall_after": after["recall"],
        "epoch_losses": curve,
    }
    if math.isnan(after["loss"]):
        raise ToolError("training diverged (loss is NaN); lower --lr", BAD_INPUT)
    model.history.append({"event": "train-step", **{k: v for k, v in metrics.items() if k != "epoch_losses"}})
    return metrics


def _cpu(obj):
    if isinstance(obj, torch.Tensor):
        return obj.detach().cpu().clone()
    if isinstance(obj, dict):
        return {k: _cpu(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_cpu(v) for v in obj]
    return obj
