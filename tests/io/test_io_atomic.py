"""Atomic writes: all or nothing, no temporary files left behind."""

from __future__ import annotations

import errno
import os
import stat

import pytest
from iotiny import tiny_instance

from coroute.io import atomic as atomic_module
from coroute.io import atomic_write_files, atomic_write_text, read_state, write_state


def test_writes_and_creates_parents(tmp_path):
    path = atomic_write_text(tmp_path / "a" / "b" / "f.txt", "héllo\n")
    assert path.read_text(encoding="utf-8") == "héllo\n"
    assert os.listdir(path.parent) == ["f.txt"]


def test_replaces_and_keeps_the_mode(tmp_path):
    path = tmp_path / "f.txt"
    path.write_text("old")
    path.chmod(0o640)
    atomic_write_text(path, "new")
    assert path.read_text() == "new"
    assert stat.S_IMODE(path.stat().st_mode) == 0o640


def test_new_file_is_not_private(tmp_path):
    path = atomic_write_text(tmp_path / "f.txt", "x")
    assert stat.S_IMODE(path.stat().st_mode) == 0o644


@pytest.mark.parametrize("broken", ["fsync", "replace"])
def test_failure_mid_write_keeps_the_old_file(tmp_path, monkeypatch, broken):
    path = tmp_path / "state.yaml"
    write_state(tiny_instance(), path)
    old = path.read_text()

    def boom(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(atomic_module.os, broken, boom)
    with pytest.raises(OSError, match="disk full"):
        atomic_write_text(path, "half")
    monkeypatch.undo()
    assert path.read_text() == old
    assert os.listdir(tmp_path) == ["state.yaml"]
    assert read_state(path) == tiny_instance()


def test_failure_while_writing_the_text(tmp_path):
    path = tmp_path / "f.txt"
    path.write_text("old")

    with pytest.raises(TypeError):
        atomic_write_text(path, 12345)  # not text: fails inside the write
    assert path.read_text() == "old"
    assert os.listdir(tmp_path) == ["f.txt"]


def test_interrupt_also_cleans_up(tmp_path, monkeypatch):
    path = tmp_path / "f.txt"
    monkeypatch.setattr(atomic_module.os, "fsync", lambda fd: (_ for _ in ()).throw(KeyboardInterrupt()))
    with pytest.raises(KeyboardInterrupt):
        atomic_write_text(path, "x")
    monkeypatch.undo()
    assert not path.exists() and os.listdir(tmp_path) == []


def test_several_files_are_all_replaced_or_none(tmp_path, monkeypatch):
    a, b = tmp_path / "a.txt", tmp_path / "b.txt"
    a.write_text("old a")
    b.write_text("old b")
    calls = []

    def fsync_then_fail(fd):
        calls.append(fd)
        if len(calls) == 2:  # the second file's data cannot be made durable: the disk is full
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(atomic_module.os, "fsync", fsync_then_fail)
    with pytest.raises(OSError) as info:
        atomic_write_files({a: "new a", b: "new b"})
    monkeypatch.undo()
    assert info.value.errno == errno.ENOSPC and info.value.filename == str(b)  # the file, not a temporary
    assert (a.read_text(), b.read_text()) == ("old a", "old b")
    assert sorted(os.listdir(tmp_path)) == ["a.txt", "b.txt"]
    assert atomic_write_files({a: "new a", b: b"new b"}) == [a, b]
    assert (a.read_text(), b.read_text()) == ("new a", "new b")


def test_a_parent_that_is_a_file_is_named(tmp_path):
    (tmp_path / "f").write_text("x")
    with pytest.raises(NotADirectoryError) as info:
        atomic_write_text(tmp_path / "f" / "g.txt", "y")
    assert info.value.filename == str(tmp_path / "f")


def test_a_device_or_pipe_is_never_replaced(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    with pytest.raises(OSError, match="not a regular file"):
        atomic_write_text(fifo, "x")
    assert stat.S_ISFIFO(os.stat(fifo).st_mode) and os.listdir(tmp_path) == ["pipe"]
    if os.path.exists("/dev/null"):
        with pytest.raises(OSError, match="not a regular file"):
            atomic_write_text("/dev/null", "x")
        assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
