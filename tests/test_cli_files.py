"""Atomic artifact writes: no partial file on failure, readable permissions, devices written in place."""

import os
import stat

import pytest

from iflax_tools.files import atomic_write, atomic_write_with


def test_atomic_write_replaces_and_is_readable(tmp_path):
    target = tmp_path / "sub" / "out.txt"
    atomic_write(target, "one\n")
    atomic_write(target, "two\n")
    assert target.read_text() == "two\n"
    assert stat.S_IMODE(target.stat().st_mode) & 0o044  # group/other may read, as for any new file
    assert [p.name for p in target.parent.iterdir()] == ["out.txt"]


def test_failed_write_leaves_nothing(tmp_path):
    def boom(f):
        f.write(b"partial")
        raise RuntimeError("disk full")

    with pytest.raises(RuntimeError):
        atomic_write_with(tmp_path / "model.npz", boom)
    assert list(tmp_path.iterdir()) == []


def test_devices_are_written_in_place_not_replaced():
    atomic_write("/dev/null", "discarded\n")
    mode = os.stat("/dev/null").st_mode
    assert stat.S_ISCHR(mode), "/dev/null must stay a character device"


def test_fifo_is_written_in_place(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    reader = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
    try:
        atomic_write(fifo, "through the pipe\n")
        assert os.read(reader, 100) == b"through the pipe\n"
        assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    finally:
        os.close(reader)
