"""Outputs written safely: checked before work starts, by one writer at a time, atomically, one line on failure.

Base layer: imports only `granchain_ros.base.errors`. Each refusal is one `FileError` line (or the
kind the caller names) that names the file, what is wrong and what to do.

For an output written in one go (npz, parquet, rrd, png, yaml, csv)::

    target = check_output(args.out)              # before any work: refuses what cannot be written
    with hold_output(target):                    # a second writer of the same file now refuses
        result = simulate(scene)                 # ... the long part ...
        with atomic_output(target) as f:         # a temporary file next to target
            np.savez(f, t=result.t, v=result.v)  # a file object: numpy adds no ".npz" to the name
    # target is complete (fsync, rename), or untouched when anything failed or was interrupted

- `check_output` refuses a path that ends in ``/``, is a folder or a ROS bag folder, is not a
  regular file, is read-only, already exists (when `overwrite` is False), or whose folder does
  not exist or cannot be written (tried with a real file, so it holds for root and network
  file systems too). A symbolic link is followed: the file it points to is replaced.
- `hold_output` takes an OS lock (``flock``) on a sidecar file ``.NAME.lock`` in the same folder
  holding the writer's pid. The kernel releases it when the process ends, however it ends
  (SIGKILL included), so a lock is never stale; a second writer in another process gets
  ``NAME: is being written by another granchain process (pid N)``. Within one process the lock
  is re-entrant (a command holds it from start to end, and `atomic_output` takes it again
  inside), and a forked child does not keep its parent's lock.
- `atomic_output` (a file object) and `atomic_path` (a temporary path, for writers that insist
  on a name: pyarrow, matplotlib, rerun) write a temporary file in the same folder, then fsync
  it, rename it over the target and fsync the folder. The final name is exactly the one asked
  for. On failure or interruption the temporary is removed and an existing file is untouched;
  temporaries left by a killed writer are removed by the next writer of that output.
- `check_folder` and `hold_folder` do the same for an output folder (figures, reports): the
  folder's lock is the file ``.granchain.lock`` inside it.
- `Interrupts` lets the first SIGINT or SIGTERM stop the work and counts every later one, so
  what was computed is saved whatever signal follows (a Ctrl-C to the process group, then
  SIGTERM).
- `write_errors` turns OSError (a full disk, a quota, a read-only file system, ...) into one line
  naming the file; `atomic_output` and `atomic_path` use it, and streamed outputs (recordings)
  can wrap their writes in it.
"""

from __future__ import annotations

import errno
import fcntl
import os
import re
import secrets
import stat
import threading
from collections.abc import Iterator
from contextlib import contextmanager, nullcontext
from pathlib import Path
from typing import IO, Any

from .errors import FileError, InputError

_WRITE_ERRORS = {
    errno.ENOSPC: "the disk is full (no space left on device)",
    errno.EDQUOT: "the disk quota is exceeded",
    errno.EFBIG: "it would be larger than the file system allows",
    errno.EROFS: "it is on a read-only file system",
    errno.EACCES: "permission denied",
    errno.EPERM: "operation not permitted",
    errno.EIO: "input/output error (a failing disk, or a lost network file system?)",
}
#: OSErrors raised while the caller writes that are taken to come from writing the output.
_SPACE_ERRORS = (errno.ENOSPC, errno.EDQUOT, errno.EFBIG)


def _described(exc: OSError) -> str:
    return _WRITE_ERRORS.get(exc.errno or 0, exc.strerror or str(exc))


@contextmanager
def write_errors(path: str | Path, error: type[InputError] = FileError, errnos: tuple[int, ...] = ()) -> Iterator[None]:
    """Turn an OSError raised inside the block into one `error` line naming `path`.

    With `errnos`, only those errors are turned (the others pass unchanged): use it where the block
    also reads other files, whose errors must not be blamed on the output.
    """
    try:
        yield
    except OSError as exc:
        if errnos and exc.errno not in errnos:
            raise
        raise error(f"{path}: cannot be written: {_described(exc)}") from None


def _target(path: str | Path) -> Path:
    """The file actually written: `path`, or the file a symbolic link at `path` points to."""
    path = Path(path)
    return Path(os.path.realpath(path)) if path.is_symlink() else path


def _is_bag_folder(folder: Path) -> bool:
    """A rosbag2 bag: metadata.yaml, or (a recording not finished) its first file NAME_0.mcap / NAME_0.db3."""
    try:
        return (folder / "metadata.yaml").is_file() or any(
            p.name.endswith(("_0.mcap", "_0.db3")) for p in folder.iterdir()
        )
    except OSError:
        return False


def check_output(
    path: str | Path, *, overwrite: bool = True, error: type[InputError] = FileError, hint: str = ""
) -> Path:
    """The file `path` will write (a link followed), after checking it can be written; see the module text.

    `hint` is added to the refusal of an existing file when `overwrite` is False (for example
    ``"give --overwrite to replace it"``).
    """
    text = str(path)
    if not text:
        raise error("the output file name is empty")
    if text.endswith(("/", os.sep)):
        raise error(f"{text}: ends with '/': give a file name, not a folder")
    target = _target(path)
    if target.is_dir():
        if _is_bag_folder(target):
            raise error(f"{text}: is a ROS bag folder; give the name of a new file")
        raise error(f"{text}: is a folder; give a file name (inside it, for example {Path(text) / 'out'})")
    if target.exists():
        if not stat.S_ISREG(target.stat().st_mode):
            raise error(f"{text}: exists and is not a regular file (a device, pipe or socket); refusing to replace it")
        if not overwrite:
            raise error(f"{text}: already exists; refusing to replace it" + (f" ({hint})" if hint else ""))
        if not os.access(target, os.W_OK):
            raise error(f"{text}: is read-only; refusing to replace it")
    folder = target.parent
    if not folder.exists():
        raise error(f"{text}: the folder {folder} does not exist")
    if not folder.is_dir():
        raise error(f"{text}: {folder} is not a folder")
    probe = folder / f".{target.name}.{os.getpid()}.{secrets.token_hex(4)}.probe"
    try:
        os.close(os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o600))
        os.unlink(probe)
    except OSError as exc:
        raise error(f"{text}: cannot write into the folder {folder}: {_described(exc)}") from None
    return target


def check_folder(path: str | Path, *, error: type[InputError] = FileError) -> Path:
    """The output folder `path` after checking its files can be written there (the writer creates it when missing).

    Refused: an empty name, a path that exists and is not a folder, a folder (or the nearest
    existing folder above a missing one) that cannot be written (tried with a real file).
    """
    text = str(path)
    if not text:
        raise error("the output folder name is empty")
    folder = Path(os.path.realpath(path))
    if folder.exists() and not folder.is_dir():
        raise error(f"{text}: exists and is not a folder; give the name of a folder for the outputs")
    existing = folder
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        raise error(f"{text}: {existing} is not a folder")
    probe = existing / f".granchain.{os.getpid()}.{secrets.token_hex(4)}.probe"
    try:
        os.close(os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o600))
        os.unlink(probe)
    except OSError as exc:
        raise error(f"{text}: cannot write into the folder {existing}: {_described(exc)}") from None
    return folder


# --------------------------------------------------------------------------- locks


def lock_path(path: str | Path) -> Path:
    """The sidecar lock file of an output: ``.NAME.lock`` in the same folder."""
    target = _target(path)
    return target.with_name(f".{target.name}.lock")


_held: dict[str, list[int]] = {}  # lock file -> [fd, depth], the locks this process holds
_held_guard = threading.Lock()


def _forget_in_child() -> None:
    # A forked child shares its parent's lock (one open file description): close its copy, so the
    # lock goes with the parent. Unlocking here would release the parent's lock.
    for fd, _depth in _held.values():
        try:
            os.close(fd)
        except OSError:
            pass
    _held.clear()


os.register_at_fork(after_in_child=_forget_in_child)


def _holder(fd: int) -> str:
    try:
        text = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
    except OSError:
        text = ""
    return f"pid {text}" if text.isdigit() else "pid unknown"


def _acquire(lock: Path, target: Path, error: type[InputError]) -> int:
    for _attempt in range(20):
        try:
            fd = os.open(lock, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            raise error(f"{target}: cannot create its lock file {lock.name}: {_described(exc)}") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = _holder(fd)
            os.close(fd)
            raise error(f"{target}: is being written by another granchain process ({holder}); wait for it to "
                        "finish, or write to another file") from None  # fmt: skip
        except OSError as exc:
            os.close(fd)
            raise error(f"{target}: cannot lock {lock.name}: {_described(exc)}") from None
        # The last holder removes the lock file as it lets go: a file opened just before that is
        # no longer the lock file; then try again with the one now under that name.
        try:
            current = os.stat(lock).st_ino == os.fstat(fd).st_ino
        except FileNotFoundError:
            current = False
        if current:
            os.ftruncate(fd, 0)
            os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
            return fd
        os.close(fd)
    raise error(f"{target}: its lock file {lock.name} keeps changing; is another program removing it?")


@contextmanager
def hold_output(path: str | Path, error: type[InputError] = FileError) -> Iterator[Path]:
    """Hold the OS lock of output `path` for the block (see the module text); yields the target path."""
    target = _target(path)
    with _hold(lock_path(target), target, error):
        yield target


#: The lock file of an output folder, inside it.
FOLDER_LOCK = ".granchain.lock"


@contextmanager
def hold_folder(path: str | Path, error: type[InputError] = FileError) -> Iterator[Path]:
    """Create output folder `path` (and the folders above it) when missing, and hold its lock for the block.

    The lock file is `FOLDER_LOCK` inside the folder (so only the folder itself must be writable);
    a second granchain process writing into the same folder refuses with one line, as for a file.
    Folders it created that are still empty at the end are removed again.
    """
    folder = Path(os.path.realpath(path))
    created = [f for f in (folder, *folder.parents) if not f.exists()]
    with write_errors(folder, error):
        folder.mkdir(parents=True, exist_ok=True)
    try:
        with _hold(folder / FOLDER_LOCK, folder, error):
            yield folder
    finally:
        for made in created:  # a command refused before it wrote anything leaves no empty folder behind
            try:
                made.rmdir()
            except OSError:
                break


@contextmanager
def _hold(lock: Path, target: Path, error: type[InputError]) -> Iterator[None]:
    key = str(lock.absolute())
    with _held_guard:
        entry = _held.get(key)
        if entry is not None:
            entry[1] += 1
    if entry is None:
        fd = _acquire(lock, target, error)
        with _held_guard:
            _held[key] = [fd, 1]
    try:
        yield
    finally:
        with _held_guard:
            entry = _held.get(key)
            release = entry is not None and entry[1] == 1
            if entry is not None:
                if release:
                    del _held[key]
                else:
                    entry[1] -= 1
        if release:
            try:
                os.unlink(lock)  # while still locked: see _acquire
            except OSError:
                pass
            os.close(entry[0])


def output_is_held(path: str | Path) -> bool:
    """Whether some process (this one included) holds the lock of output `path` now."""
    lock = lock_path(path)
    if str(lock.absolute()) in _held:
        return True
    try:
        fd = os.open(lock, os.O_RDONLY | os.O_CLOEXEC)
    except OSError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)
    return False


# --------------------------------------------------------------------------- atomic writing

_TEMPORARY = re.compile(r"^\.(?P<name>.+)\.(?P<pid>\d+)\.[0-9a-f]{8}\.tmp")


def _remove_stale_temporaries(target: Path) -> None:
    """Remove temporaries of `target` left by writers that no longer run (killed ones)."""
    try:
        entries = list(target.parent.iterdir())
    except OSError:
        return
    for entry in entries:
        match = _TEMPORARY.match(entry.name)
        if match is None or match["name"] != target.name:
            continue
        pid = int(match["pid"])
        if pid == os.getpid():
            continue
        try:
            os.kill(pid, 0)
            continue  # still running (it may be writing without a lock)
        except ProcessLookupError:
            pass
        except PermissionError:
            continue  # another user's running process
        try:
            entry.unlink()
        except OSError:
            pass


def _temporary(target: Path, error: type[InputError]) -> Path:
    """Create an empty temporary file next to `target` (same suffix, target's permissions when it exists)."""
    temporary = target.with_name(f".{target.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp{target.suffix}")
    with write_errors(target, error):
        fd = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o666)
        try:
            if target.exists():
                os.fchmod(fd, stat.S_IMODE(target.stat().st_mode))
        finally:
            os.close(fd)
    return temporary


def _commit(temporary: Path, target: Path, error: type[InputError]) -> None:
    """fsync the temporary, rename it to `target`, fsync the folder (the rename survives a power cut)."""
    with write_errors(target, error):
        fd = os.open(temporary, os.O_RDONLY | os.O_CLOEXEC)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(temporary, target)
        folder = os.open(target.parent, os.O_RDONLY | os.O_DIRECTORY | os.O_CLOEXEC)
        try:
            os.fsync(folder)
        except OSError as exc:
            if exc.errno not in (errno.EINVAL, errno.ENOTSUP):  # some file systems cannot sync a folder
                raise
        finally:
            os.close(folder)


def _discard(temporary: Path) -> None:
    for leftover in [temporary, *temporary.parent.glob(f"{temporary.name}.*")]:
        try:
            leftover.unlink()
        except OSError:
            pass


@contextmanager
def atomic_path(
    path: str | Path, *, error: type[InputError] = FileError, lock: bool = True, overwrite: bool = True
) -> Iterator[Path]:
    """A temporary path next to `path` (same suffix) to write; renamed to `path` when the block succeeds.

    For writers that take a file name. The writer must write exactly that name: numpy's
    ``savez`` adds ``.npz`` to a name without it, so give numpy `atomic_output`'s file object.
    """
    target = check_output(path, overwrite=overwrite, error=error)
    with hold_output(target, error) if lock else nullcontext():
        _remove_stale_temporaries(target)
        temporary = _temporary(target, error)
        try:
            with write_errors(target, error, _SPACE_ERRORS):
                yield temporary
            if not temporary.exists() or (temporary.stat().st_size == 0 and _renamed_by_writer(temporary)):
                raise error(f"{target}: the writer did not write the temporary file {temporary.name} it was given "
                            "(numpy's savez adds .npz to a name without it: give it a file object)")  # fmt: skip
            _commit(temporary, target, error)
        except BaseException:
            _discard(temporary)
            raise


def _renamed_by_writer(temporary: Path) -> bool:
    return any(temporary.parent.glob(f"{temporary.name}.*"))


@contextmanager
def atomic_output(
    path: str | Path,
    mode: str = "wb",
    *,
    error: type[InputError] = FileError,
    lock: bool = True,
    overwrite: bool = True,
    encoding: str = "utf-8",
) -> Iterator[IO[Any]]:
    """A file object (mode ``"wb"`` or ``"w"``) on a temporary file that becomes `path` when the block succeeds.

    See the module text: the lock is held for the block (unless `lock` is False), the file is
    fsynced and renamed, and a failure or interruption leaves an existing `path` untouched.
    """
    if mode not in ("wb", "w"):
        raise ValueError(f"atomic_output writes a new file: mode 'wb' or 'w', not {mode!r}")
    with atomic_path(path, error=error, lock=lock, overwrite=overwrite) as temporary:
        with write_errors(_target(path), error):
            f = open(temporary, mode, encoding=None if "b" in mode else encoding)  # closed below
        try:
            yield f
            with write_errors(_target(path), error):
                f.flush()
        finally:
            try:
                f.close()
            except OSError as exc:  # data that could not be flushed: the disk is full
                raise error(f"{_target(path)}: cannot be written: {_described(exc)}") from None


def write_atomic(path: str | Path, data: bytes | str, *, error: type[InputError] = FileError) -> Path:
    """Write `data` (bytes, or text as UTF-8) to `path` atomically; returns the file written."""
    mode = "wb" if isinstance(data, bytes) else "w"
    with atomic_output(path, mode, error=error) as f:
        f.write(data)
    return _target(path)


# --------------------------------------------------------------------------- interrupts while saving


class Interrupts:
    """SIGINT and SIGTERM for a command that must keep what it computed (a context manager).

    While `raising` (the default), the first signal raises KeyboardInterrupt in the main thread:
    the work stops where it is and the command saves what it has. Every later signal, and every
    signal once `saving()` was called, is only counted, so a second Ctrl-C, or the SIGTERM that
    follows a SIGINT to the whole process group, cannot cut the saving short. `received` counts
    the signals that came. Outside the main thread (where Python runs no signal handlers) it
    changes nothing.

    Nested blocks (the command's own inside the CLI's) share one stop: once any of them has
    raised, the enclosing ones only count too, until the outermost block ends. A second signal
    that comes late, after the inner block saved and ended, therefore cannot cut short the
    summary the command prints about what it saved.
    """

    SIGNALS = ("SIGINT", "SIGTERM")
    _open = 0  # blocks entered in the main thread and not yet left
    _stopping = False  # one of them raised: the others only count

    def __init__(self, raising: bool = True) -> None:
        self.raising = raising
        self.received = 0
        self._previous: dict[int, Any] = {}

    def _handle(self, signum: int, frame: Any) -> None:
        self.received += 1
        if self.raising and not Interrupts._stopping:
            self.raising = False
            Interrupts._stopping = True
            raise KeyboardInterrupt

    def saving(self) -> None:
        """From now on signals are only counted: the outputs are being written."""
        self.raising = False

    def __enter__(self) -> Interrupts:
        import signal

        if threading.current_thread() is threading.main_thread():
            for name in self.SIGNALS:
                number = getattr(signal, name)
                self._previous[number] = signal.signal(number, self._handle)
            Interrupts._open += 1
        return self

    def __exit__(self, *exc: object) -> None:
        import signal

        if self._previous:
            for number, handler in self._previous.items():
                signal.signal(number, handler)
            self._previous.clear()
            Interrupts._open -= 1
            if Interrupts._open == 0:
                Interrupts._stopping = False
