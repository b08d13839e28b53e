"""`train-step`: update a model on graph records paired with label records (matched by problem path)."""

import sys
from pathlib import Path

import click

from ..cli import read_records, tool, torch_model, version_option, write_json
from ..exitcodes import BAD_INPUT, ToolError
from ..graph import FORMAT as GRAPH_FORMAT, check_graph
from ..labels import FORMAT as LABEL_FORMAT, check_label


def _files(inputs) -> list:
    """Return the record files named: files as given, '-' for stdin, folders as their *.jsonl, sorted."""
    files = []
    for item in inputs:
        path = Path(item)
        if item != "-" and path.is_dir():
            found = sorted(path.glob("*.jsonl"))
            if not found:
                raise ToolError(f"no *.jsonl files in {item}", BAD_INPUT)
            files.extend(map(str, found))
        else:
            files.append(item)
    return files


def pair_records(inputs) -> tuple:
    """Return ([(graph, label)], unmatched graphs, unmatched labels); a later record of a problem wins."""
    graphs, labels = {}, {}
    for path in _files(inputs):
        for n, rec in enumerate(read_records(path), 1):
            where = f"{path} record {n}"
            if rec.get("format") == GRAPH_FORMAT:
                graphs[check_graph(rec, where)["problem"]] = rec
            elif rec.get("format") == LABEL_FORMAT:
                labels[check_label(rec, where)["problem"]] = rec
            else:
                raise ToolError(f"{where}: unknown record format {rec.get('format')!r}", BAD_INPUT)
    pairs = [(g, labels[p]) for p, g in graphs.items() if p in labels]
    return pairs, len(graphs) - len(pairs), len(set(labels) - set(graphs))


@click.command(name="train-step")
@click.argument("files", nargs=-1, required=True, type=click.Path(allow_dash=True))
@click.option("-m", "--model", "model_path", required=True, type=click.Path(dir_okay=False), help="Model to start from.")
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False), help="Where to write the new model.")
@click.option("--lr", type=float, default=1e-3, show_default=True, help="Adam learning rate.")
@click.option("--epochs", type=int, default=1, show_default=True, help="Passes over the pairs.")
@click.option("--batch", type=int, default=16, show_default=True, help="Graphs per optimisation step.")
@click.option("--pos-weight", type=float, default=1.0, show_default=True,
              help="BCE weight of positive objects (1 = the paper's plain BCE; the reference code uses 10).")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the epoch shuffles.")
@click.option("--clip-norm", type=float, default=None, help="Cap the gradient's L2 norm per step (default: no cap).")
@click.option("--metrics", type=click.Path(dir_okay=False), default=None, help="Metrics JSON file (default: stderr).")
@click.option("--device", type=click.Choice(["cpu", "cuda"]), default="cpu", show_default=True,
              help="Where to train (cuda falls back to cpu when unavailable).")
@version_option
@tool
def main(files, model_path, output, lr, epochs, batch, pos_weight, seed, clip_norm, metrics, device):
    """Train on FILES (JSON lines of graph and label records, or folders of *.jsonl; '-' for stdin)."""
    pairs, lone_graphs, lone_labels = pair_records(files)
    if lone_graphs or lone_labels:
        sys.stderr.write(f"train-step: skipped {lone_graphs} graph(s) without a label, "
                         f"{lone_labels} label(s) without a graph\n")
    from ..labels import align_mask
    from ..model_file import check_records

    torch = torch_model("train-step")
    model = torch.load_model(model_path)
    check_records(model, [g for g, _ in pairs], "input")
    examples = [(g, align_mask(g, lab)) for g, lab in pairs]
    result = torch.train(model, examples, lr=lr, epochs=epochs, batch=batch, pos_weight=pos_weight,
                         seed=seed, device=torch.pick_device(device), clip_norm=clip_norm)
    result["skipped_graphs"], result["skipped_labels"] = lone_graphs, lone_labels
    model.save(output)
    write_json(result, metrics)


if __name__ == "__main__":
    main()
