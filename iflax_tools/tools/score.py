"""`score`: add object scores to graph records with a model file, or create an untrained model (--init).

Scoring runs the network in numpy (`iflax_tools.inference`): torch is imported only by --init and --device cuda.
"""

import os
import time
from pathlib import Path

import click

from ..cli import atomic_write, emit, output_option, parse_records, read_input, tool, torch_model, version_option
from ..exitcodes import BAD_INPUT, MODEL_ERROR, ToolError
from ..graph import check_graph, dumps, vocabulary
from ..pddl_task import domains_dir_for, load_domain


# Set before numpy loads: OpenBLAS otherwise starts a thread per core, which made a one-record call 0.24 s
# instead of 0.14 s on two shared cores, and buys nothing on our small matrices.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


def resolve_domain(name: str) -> str:
    """Return the domain file a --domain NAME means: a file path, or domains/<name>/domain.pddl."""
    if os.path.isfile(name):
        return name
    return str(domains_dir_for(name) / "domain.pddl")


@click.command(name="score")
@click.argument("graphs", required=False, default="-", type=click.Path(allow_dash=True))
@click.option("-m", "--model", "model_path", type=click.Path(dir_okay=False), default=None,
              help="Model file (.npz, or a legacy .pt); default: data/models/<domain>.npz by the records' domain.")
@click.option("--init", "init", is_flag=True, help="Create an untrained model (-o) for --domain instead.")
@click.option("--domain", "domain", default=None, help="With --init: a domain name (domains/<name>/) or file.")
@click.option("--hidden", type=int, default=16, show_default=True, help="With --init: latent size.")
@click.option("--steps", type=int, default=3, show_default=True, help="With --init: message-passing rounds K.")
@click.option("--seed", type=int, default=0, show_default=True, help="With --init: weight-initialisation seed.")
@click.option("--device", type=click.Choice(["cpu", "cuda"]), default="cpu", show_default=True,
              help="Where to run the network (cuda falls back to cpu when unavailable).")
@click.option("--each", "each_dir", type=click.Path(file_okay=False), default=None,
              help="Also write each scored record to DIR/<problem stem>.json (for per-task make rules).")
@output_option
@version_option
@tool
def main(graphs, model_path, init, domain, hidden, steps, seed, device, each_dir, output):
    """Write GRAPHS (JSON lines, '-' for stdin) back with "scores" (one per object) and "model" added.

    Each record also gets "scoring_time": this call's wall time from the input's arrival (reading the graphs and
    loading the model included) divided by the number of records, i.e. its share of one batched forward pass. A
    model of another domain scores the records only when their domain declares a mapping onto it
    (domains/<name>/transfer.json, see domains/README.md); the records then also get "transfer", the mapping
    file's path.
    """
    if init:
        if not domain or not output:
            raise ToolError("--init needs --domain NAME and -o MODEL", BAD_INPUT)
        dom = load_domain(resolve_domain(domain))
        torch_model("score --init").init_model(dom.name, vocabulary(dom), hidden, steps, seed).save(output)
        return
    text = read_input(graphs)
    started = time.monotonic()  # from the input's arrival, as plan3r's clock: in a pipe, making the graph is not scoring
    records = parse_records(text, graphs)
    for n, rec in enumerate(records, 1):
        check_graph(rec, f"{graphs} record {n}")
    from .. import model_file  # numpy: only once inputs are known good

    if model_path is None:
        path = model_file.default_path(records[0]["domain_name"])
        if not path.is_file():
            raise ToolError(f"no -m given and no default model {path}", MODEL_ERROR)
        model_path = str(path)

    model = model_file.read(model_path)
    inputs, mapping = model_file.inputs_for(model, records, str(graphs))  # another domain's: its declared mapping
    if device == "cuda":
        torch = torch_model("score --device cuda")
        scores = torch.Model.from_file(model).score(inputs, torch.pick_device(device))
    else:
        from ..inference import score_records

        scores = score_records(model, inputs)
    absolute = os.path.abspath(model_path)
    share = round((time.monotonic() - started) / len(records), 4)
    extra = {"transfer": mapping} if mapping else {}
    scored = [dumps({**rec, "scores": s, "model": absolute, "scoring_time": share, **extra})
              for rec, s in zip(records, scores)]
    if each_dir:
        for rec, line in zip(records, scored):
            atomic_write(Path(each_dir) / f"{Path(rec['problem']).stem}.json", line)
    emit("".join(scored), output)


if __name__ == "__main__":
    main()
