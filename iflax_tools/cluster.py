"""Independent problems on a Ray cluster: one Ray task per problem, its files sent along as data.

ADDRESS is ``local`` (a Ray instance started on this machine with ``--jobs`` CPUs, stopped at the end; every one of
its servers listens on 127.0.0.1 only, see `LOOPBACK_ENV`), or what ``ray.init(address=...)`` takes for a running
cluster (``auto``, ``HOST:PORT``). A task whose worker process or node dies is run again on another worker by Ray
(up to MAX_RETRIES times); a task that fails for its own reasons returns its ToolError as data, so the tool reports
it as it would without a cluster. Results come back to the submitting process, which alone writes files: nothing is
written twice, and a file system shared with the workers is not needed. Only this module imports ray, and only when a cluster is asked for.
"""

from __future__ import annotations

import atexit
import contextlib
import hashlib
import os
import shutil
import signal
import socket
import tempfile
from pathlib import Path

from .exitcodes import CLUSTER_ERROR, INTERNAL_ERROR, ToolError

ENV_VAR = "IFLAX_CLUSTER"
LOCAL = "local"
MAX_RETRIES = 3  # re-runs of a task whose worker died; a task's own errors are never retried
PROBE_TIMEOUT_S = 10.0
# Ray resolves a node address of 127.0.0.1 into the machine's outward address and then listens on every interface;
# with clustering off (the switch Ray keeps for macOS and Windows, read when ray is imported and inherited by the
# processes it starts) the node's address is the loopback one, and GCS, raylet, workers and agents bind to it.
LOOPBACK_ENV = {"RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0"}


def host() -> str:
    """Return this machine's host name (reports say where they were planned)."""
    return socket.gethostname()


class Cluster:
    """A connection to a Ray cluster (or a local Ray instance) that runs module-level calls as tasks."""

    def __init__(self, address: str, cpus: int = 1):
        os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
        # Send the cluster's token (~/.ray/auth_token, or $RAY_AUTH_TOKEN): a head started by `ray start` wants it,
        # and one without authentication ignores it. Read when ray is imported.
        os.environ.setdefault("RAY_AUTH_MODE", "token")
        if address == LOCAL:
            os.environ.update(LOOPBACK_ENV)
        try:
            import ray
        except ImportError:
            raise ToolError("--cluster needs ray: pip install 'iflax-tools[cluster]'", CLUSTER_ERROR) from None
        self.ray, self.address = ray, address
        kwargs = {"log_to_driver": False, "logging_level": "ERROR", "include_dashboard": False}
        if address == LOCAL:
            kwargs.update(address="local", num_cpus=cpus, _node_ip_address="127.0.0.1")  # a new instance
        else:
            _probe(address)
            kwargs["address"] = address
        _errors_to_stderr(ray)
        handlers = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
        try:
            ray.init(**kwargs)
        except Exception as err:  # ConnectionError, ValueError, RuntimeError: all mean no cluster to use
            raise ToolError(f"cannot use the Ray cluster at {address}: {_first_line(err)}", CLUSTER_ERROR) from None
        finally:  # ray.init installs its own handlers; the tool's turn a stop into Interrupted and clean exits
            for signum, handler in handlers.items():
                if handler is not None:
                    signal.signal(signum, handler)
        self._task = ray.remote(num_cpus=1, max_retries=MAX_RETRIES)(_on_worker)
        self._pending: dict = {}  # ObjectRef -> key

    def cpus(self) -> int:
        """Return how many CPUs the cluster has (at least 1)."""
        return max(1, int(self.ray.cluster_resources().get("CPU", 1)))

    def submit(self, key, fn, *args) -> None:
        """Run ``fn(*args)`` (a module-level function, importable on the workers) as one task named ``key``."""
        self._pending[self._task.remote(fn, *args)] = key

    def shared(self, value):
        """Return a handle of ``value`` put once into the cluster's object store (pass it to `submit`)."""
        return self.ray.put(value)

    def pending(self) -> int:
        """Return how many submitted tasks have not been collected yet."""
        return len(self._pending)

    def next_done(self) -> tuple:
        """Wait for one submitted task; return (key, result). A task's ToolError (sent back as data), and a task
        lost after every retry (CLUSTER_ERROR), are returned as ToolError values, not raised."""
        (ref,), _ = self.ray.wait(list(self._pending), num_returns=1)
        key = self._pending.pop(ref)
        try:
            kind, value = self.ray.get(ref)
        except self.ray.exceptions.RayError as err:
            return key, ToolError(f"lost on the cluster after {MAX_RETRIES} retries: {_first_line(err)}",
                                  CLUSTER_ERROR)
        return key, (ToolError(value[1], value[0]) if kind == "error" else value)

    def cancel(self) -> None:
        """Cancel the tasks not collected yet (their workers are stopped); returns None."""
        for ref in self._pending:
            with contextlib.suppress(Exception):
                self.ray.cancel(ref, force=True)
        self._pending.clear()

    def close(self) -> None:
        """Cancel what is still running and disconnect (a local instance is stopped)."""
        self.cancel()
        self.ray.shutdown()


@contextlib.contextmanager
def connected(address, cpus: int = 1):
    """Yield a Cluster for ``address`` (None: yield None, nothing is started) and close it on the way out."""
    if not address:
        yield None
        return
    cluster = Cluster(address, cpus)
    try:
        yield cluster
    finally:
        cluster.close()


def _on_worker(fn, *args):
    """Run on a worker: ("ok", result), or ("error", (code, message)) for a ToolError or a bug."""
    try:
        return "ok", fn(*args)
    except ToolError as err:
        return "error", (err.code, str(err))
    except Exception as err:  # a bug: the same one line as a tool prints
        return "error", (INTERNAL_ERROR, f"internal error on {host()}: {type(err).__name__}: {err}"[:500])


_WORKER_DIR: list = []  # this worker's folder of received files, made on first use


def received(name: str, text: str) -> str:
    """On a worker: return the path of a local file with ``text`` (written once per worker and content), named
    ``name`` inside a folder of its own, so a planner or VAL that reads files finds it."""
    if not _WORKER_DIR:
        _WORKER_DIR.append(tempfile.mkdtemp(prefix="iflax-worker-"))
        atexit.register(shutil.rmtree, _WORKER_DIR[0], True)
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    path = Path(_WORKER_DIR[0]) / digest / name
    if not path.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(path.suffix + f".{os.getpid()}.tmp")
        tmp.write_text(text)
        os.replace(tmp, path)
    return str(path)


def _errors_to_stderr(ray) -> None:
    """Make the driver print the cluster's error messages (a worker died, a task is retried) on stderr: Ray
    prints them on stdout, which carries only artifacts. A Ray without this private hook is left as it is."""
    worker = getattr(getattr(ray, "_private", None), "worker", None)
    original = getattr(worker, "print_to_stdstream", None)
    if original is None or getattr(original, "iflax_stderr", False):
        return

    def to_stderr(data, *args, **kwargs):
        return original({**data, "is_err": True}, *args, **kwargs)

    to_stderr.iflax_stderr = True
    worker.print_to_stdstream = to_stderr


def _probe(address: str) -> None:
    """Raise a ToolError (CLUSTER_ERROR) unless HOST:PORT accepts a connection: ray.init waits minutes for one
    that does not. Other address forms (auto, ray://...) are left to Ray."""
    host_port = address.rsplit(":", 1)
    if "://" in address or len(host_port) != 2 or not host_port[1].isdigit():
        return
    try:
        socket.create_connection((host_port[0], int(host_port[1])), timeout=PROBE_TIMEOUT_S).close()
    except OSError as err:
        raise ToolError(f"cannot use the Ray cluster at {address}: {err.strerror or err}", CLUSTER_ERROR) from None


def _first_line(err: Exception) -> str:
    text = str(err).strip() or type(err).__name__
    return text.splitlines()[0][:300]
