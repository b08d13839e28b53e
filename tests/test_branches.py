"""3R's branch pool: results read from real forked children, one of them stopped while another's is handled."""

import os
import tempfile
import time

from iflax_tools import processes
from iflax_tools.recovery import Branches


def _send(writer, payload):
    writer.send(("result", payload))
    writer.close()
    os._exit(0)


def _pool_of_two_ready_children():
    pool = Branches(ctx=None, stuck=None, settings=None, deadline=time.monotonic() + 30)
    for name in ("first", "second"):
        reader, writer = processes.FORK.Pipe(duplex=False)
        p = processes.FORK.Process(target=_send, args=(writer, {"from": name}), daemon=True)
        p.start()
        writer.close()
        pool.live[name] = (p, reader, tempfile.mkdtemp(prefix="iflax-test-"))
    conns = [conn for _, conn, _ in pool.live.values()]
    end = time.monotonic() + 10
    while len(processes.wait(conns, timeout=0.1)) < 2 and time.monotonic() < end:
        pass
    assert len(processes.wait(conns, timeout=0)) == 2  # both results are in before the pool reads either
    return pool


def test_a_branch_stopped_while_another_result_is_handled_is_passed_over():
    pool = _pool_of_two_ready_children()
    seen = []
    for name, payload in pool.results(time.monotonic() + 10):
        seen.append((name, payload))
        other = "second" if name == "first" else "first"
        if other in pool.live:
            pool._stop([other])
    assert len(seen) == 1 and seen[0][1] == {"from": seen[0][0]}
    assert pool.live == {}


def test_every_result_in_by_the_deadline_is_read_and_its_branch_finished():
    pool = _pool_of_two_ready_children()
    seen = dict(pool.results(time.monotonic() + 10))
    assert seen == {"first": {"from": "first"}, "second": {"from": "second"}}
    assert pool.live == {}
