"""Output primitives: atomic writes, one writer per output (an OS lock that dies with its process), early checks."""

import errno
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from granchain_ros.base.errors import FileError, SweepError
from granchain_ros.base.outputs import (
    Interrupts,
    atomic_output,
    atomic_path,
    check_output,
    hold_output,
    lock_path,
    output_is_held,
    write_atomic,
    write_errors,
)

ROOT = os.geteuid() == 0  # permission bits do not stop root


def start_python(code: str, *args: str) -> subprocess.Popen:
    """A Python process running `code`; returns once it printed its first line ("ready")."""
    proc = subprocess.Popen([sys.executable, "-c", textwrap.dedent(code), *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)  # fmt: skip
    line = proc.stdout.readline()
    if not line.startswith("ready"):
        proc.kill()
        pytest.fail(line + proc.stderr.read())
    return proc


def leftovers(folder, name):
    return sorted(p.name for p in folder.iterdir() if p.name != name)


def test_the_final_name_is_exactly_the_name_asked_for(tmp_path):
    out = tmp_path / "run.dat"
    with atomic_output(out) as f:
        np.savez(f, t=np.arange(3.0))  # a file object: numpy adds no .npz
    assert np.load(out)["t"].tolist() == [0.0, 1.0, 2.0]
    assert leftovers(tmp_path, "run.dat") == []
    with pytest.raises(FileError, match="run.dat: the writer did not write the temporary file"):
        with atomic_path(out) as temporary:
            np.savez(str(temporary), t=np.arange(2.0))  # numpy writes TEMPORARY.npz instead
    assert np.load(out)["t"].tolist() == [0.0, 1.0, 2.0] and leftovers(tmp_path, "run.dat") == []

    import matplotlib.pyplot as plt

    figure = tmp_path / "figure.png"
    with atomic_path(figure) as temporary:
        assert temporary.suffix == ".png" and temporary.parent == tmp_path  # the format follows the suffix
        plt.figure().savefig(temporary)
        plt.close("all")
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and leftovers(tmp_path, "figure.png") == ["run.dat"]
    assert write_atomic(tmp_path / "notes.yaml", "a: 1\n").read_text() == "a: 1\n"


def test_a_failed_or_interrupted_write_leaves_the_old_file_and_no_temporary(tmp_path):
    out = tmp_path / "v.npz"
    out.write_bytes(b"old")
    os.chmod(out, 0o640)
    for failure in (ValueError("bad value"), KeyboardInterrupt()):
        with pytest.raises(type(failure)):
            with atomic_output(out) as f:
                f.write(b"new, half")
                raise failure
        assert out.read_bytes() == b"old" and leftovers(tmp_path, "v.npz") == []
    with atomic_output(out, "w") as f:
        f.write("new")
    assert out.read_text() == "new" and (out.stat().st_mode & 0o777) == 0o640  # permissions kept
    link = tmp_path / "link.npz"
    link.symlink_to(out)
    write_atomic(link, b"through the link")
    assert link.is_symlink() and out.read_bytes() == b"through the link"


def test_a_full_disk_is_one_line_naming_the_file(tmp_path, monkeypatch):
    out = tmp_path / "big.parquet"
    out.write_bytes(b"old")
    with pytest.raises(FileError) as failure:
        with atomic_output(out) as f:
            f.write(b"x")
            raise OSError(errno.ENOSPC, "No space left on device")
    assert failure.value.line() == f"file error: {out}: cannot be written: the disk is full (no space left on device)"
    assert out.read_bytes() == b"old" and leftovers(tmp_path, "big.parquet") == []

    def no_space(fd):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "fsync", no_space)  # delayed allocation: the error comes with fsync
    with pytest.raises(SweepError, match="big.parquet: cannot be written: the disk is full"):
        write_atomic(out, b"new", error=SweepError)
    monkeypatch.undo()
    assert out.read_bytes() == b"old" and leftovers(tmp_path, "big.parquet") == []
    with pytest.raises(FileError, match="/dev/full: cannot be written: the disk is full"):  # a real ENOSPC
        with write_errors("/dev/full"), open("/dev/full", "wb") as f:
            f.write(b"x" * 100_000)
            f.flush()
    with pytest.raises(OSError):  # with errnos given, errors not about space pass unchanged (an input's)
        with write_errors(out, errnos=(errno.ENOSPC,)):
            open(tmp_path / "missing-input.csv")


def test_outputs_that_cannot_be_written_are_refused_before_work_starts(tmp_path):
    assert check_output(tmp_path / "new.npz") == tmp_path / "new.npz"
    bag = tmp_path / "bag"
    bag.mkdir()
    (bag / "metadata.yaml").write_text("rosbag2_bagfile_information: {}\n")
    existing = tmp_path / "kept.mcap"
    existing.write_bytes(b"recorded")
    cases = [
        (f"{tmp_path}/out/", "ends with '/': give a file name"),
        (tmp_path, "is a folder; give a file name"),
        (bag, "is a ROS bag folder"),
        (tmp_path / "missing" / "v.npz", "the folder .*missing does not exist"),
        (existing / "v.npz", "kept.mcap is not a folder"),
        ("/dev/null", "is not a regular file"),
    ]
    for path, problem in cases:
        with pytest.raises(FileError, match=problem):
            check_output(path)
    with pytest.raises(FileError, match=r"kept.mcap: already exists; refusing to replace it \(give --overwrite\)"):
        check_output(existing, overwrite=False, hint="give --overwrite")
    if not ROOT:
        existing.chmod(0o444)
        with pytest.raises(FileError, match="is read-only"):
            check_output(existing)
        locked = tmp_path / "locked"
        locked.mkdir(mode=0o500)
        with pytest.raises(FileError, match="cannot write into the folder .*permission denied"):
            check_output(locked / "v.npz")
    assert leftovers(tmp_path, "") == sorted(["bag", "kept.mcap"] + (["locked"] if not ROOT else []))


def test_an_unwritable_folder_is_found_by_writing_a_probe(tmp_path, monkeypatch):
    real_open = os.open

    def refuse_probes(path, *args, **kwargs):  # what a read-only folder does, for root too
        if str(path).endswith(".probe"):
            raise PermissionError(errno.EACCES, "Permission denied", str(path))
        return real_open(path, *args, **kwargs)

    monkeypatch.setattr(os, "open", refuse_probes)
    with pytest.raises(FileError) as failure:
        check_output(tmp_path / "v.npz")
    assert failure.value.line() == f"file error: {tmp_path / 'v.npz'}: cannot write into the folder {tmp_path}: " \
        "permission denied"  # fmt: skip


HOLDER = """
    import sys, time
    from granchain_ros.base.outputs import hold_output
    with hold_output(sys.argv[1]):
        print("ready", flush=True)
        time.sleep(60)
"""


def test_a_second_writer_refuses_and_the_lock_dies_with_its_process(tmp_path):
    out = tmp_path / "shared.npz"
    holder = start_python(HOLDER, str(out))
    try:
        assert output_is_held(out)
        with pytest.raises(FileError) as failure:
            with hold_output(out):
                pass
        assert failure.value.line() == (f"file error: {out}: is being written by another granchain process (pid "
                                        f"{holder.pid}); wait for it to finish, or write to another file")  # fmt: skip
        with pytest.raises(FileError, match="is being written by another granchain process"):
            write_atomic(out, b"mine")
        assert not out.exists()
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait(timeout=30)
    assert not output_is_held(out)  # SIGKILL leaves no stale lock (the lock file may stay)
    with hold_output(out):
        with hold_output(out):  # re-entrant within a process
            write_atomic(out, b"mine")
        assert output_is_held(out)
    assert out.read_bytes() == b"mine" and not lock_path(out).exists()


OVERWRITER = """
    import sys, time
    from granchain_ros.base.outputs import atomic_output
    with atomic_output(sys.argv[1]) as f:
        f.write(b"new " * 1_000_000)
        f.flush()
        print("ready", flush=True)
        time.sleep(60)
        f.write(b"never")
"""


def test_sigkill_during_an_overwrite_leaves_the_old_file_intact(tmp_path):
    out = tmp_path / "v.npz"
    out.write_bytes(b"the old result")
    writer = start_python(OVERWRITER, str(out))
    writer.send_signal(signal.SIGKILL)
    writer.wait(timeout=30)
    assert out.read_bytes() == b"the old result"
    assert any(name.endswith(".tmp.npz") for name in leftovers(tmp_path, "v.npz"))  # the killed writer's
    write_atomic(out, b"the new result")  # the lock is free; the dead writer's temporary is removed
    assert out.read_bytes() == b"the new result" and leftovers(tmp_path, "v.npz") == []


FORKER = """
    import os, sys, time
    from granchain_ros.base.outputs import hold_output
    with hold_output(sys.argv[1]):
        child = os.fork()
        if child == 0:
            time.sleep(60)
            os._exit(0)
        print("ready", child, flush=True)
        time.sleep(60)
"""


def test_a_forked_child_does_not_keep_its_parents_lock(tmp_path):
    out = tmp_path / "v.npz"
    proc = subprocess.Popen([sys.executable, "-c", textwrap.dedent(FORKER), str(out)], stdout=subprocess.PIPE,
                            text=True)  # fmt: skip
    line = proc.stdout.readline().split()
    assert line[0] == "ready"
    child = int(line[1])
    try:
        assert output_is_held(out)
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
        deadline = time.monotonic() + 60  # ends as soon as the lock is released
        while output_is_held(out) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not output_is_held(out)  # the child (still running) closed its copy of the lock
        write_atomic(out, b"ok")
    finally:
        os.kill(child, signal.SIGKILL)


def test_a_late_second_signal_after_the_inner_block_saved_is_only_counted():
    """The CLI's block around a command's own: the command's first signal stops the work; a second
    one that comes after the command's block ended (while it prints its summary) must not raise."""
    stopped = False
    with Interrupts() as outer:
        try:
            with Interrupts() as inner:
                os.kill(os.getpid(), signal.SIGTERM)
                for _ in range(10_000_000):  # the handler runs between bytecodes: well within this loop
                    pass
        except KeyboardInterrupt:
            stopped = True
        os.kill(os.getpid(), signal.SIGINT)  # late: the inner block has ended
        for _ in range(1000):
            pass
    assert stopped and inner.received == 1 and outer.received == 1
    with pytest.raises(KeyboardInterrupt):  # the next command stops on its first signal again
        with Interrupts():
            os.kill(os.getpid(), signal.SIGINT)
            for _ in range(10_000_000):
                pass
