"""One file or a bag folder: where a recording goes, which files a session holds, and the bag's rosbag2 metadata."""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from ...base.errors import FileError
from ...base.outputs import check_output, hold_output
from ...base.paths import inside
from .common import SessionError, open_file
from .schemas import type_hash

BAG_METADATA = "metadata.yaml"
#: A bag's metadata.yaml is a few kB per topic; a larger one is not one.
METADATA_MAX_BYTES = 4 * 2**20


@dataclass(frozen=True)
class RecordingTarget:
    """Where `--record NAME` writes: `NAME.mcap` one file; any other name a bag folder `NAME/NAME_0.mcap`."""

    name: Path  # what was asked for: the file, or the bag folder
    mcap: Path  # the MCAP file written
    bag: Path | None  # the bag folder (None: one file)

    @property
    def metadata(self) -> Path | None:
        """The bag's metadata.yaml (written when the recording is finished)."""
        return self.bag / BAG_METADATA if self.bag is not None else None


def is_bag(path: str | Path) -> bool:
    """Whether `path` is a rosbag2 bag folder (metadata.yaml, or the first file of an unfinished one)."""
    path = Path(path)
    try:
        return path.is_dir() and (
            (path / BAG_METADATA).is_file() or any(p.name.endswith(("_0.mcap", "_0.db3")) for p in path.iterdir())
        )
    except OSError:
        return False


def recording_target(name: str | Path, overwrite: bool = False, error: type[FileError] = FileError) -> RecordingTarget:
    """The rule for a recording's name, checked before anything is written.

    `NAME.mcap` writes one file. Any other name that does not exist yet writes a bag folder:
    `NAME/metadata.yaml` + `NAME/NAME_0.mcap`, as rosbag2 writes. An existing file or bag is
    refused unless `overwrite`; an existing folder that is not a bag, or a file without the
    `.mcap` ending, is always refused (each one line naming the path).
    """
    text = str(name)
    path = Path(text)
    hint = "give --overwrite to replace it"
    if text.endswith(".mcap"):
        if is_bag(path):
            raise error(f"{text}: is a ROS bag folder; refusing to replace it with one file (give a new name)")
        return RecordingTarget(path, check_output(path, overwrite=overwrite, error=error, hint=hint), None)
    if not text or text.endswith(("/", os.sep)):
        return RecordingTarget(path, check_output(path, error=error), None)  # refused with check_output's words
    if path.is_dir():
        if not is_bag(path):
            raise error(f"{text}: is a folder that is not a ROS bag; give a new name (a bag folder is created) "
                        "or NAME.mcap for one file")  # fmt: skip
        if not overwrite:
            raise error(f"{text}: is a ROS bag that already exists; refusing to replace it ({hint})")
        if not os.access(path, os.W_OK):
            raise error(f"{text}: is a read-only bag folder; refusing to replace it")
        return RecordingTarget(path, path / f"{path.name}_0.mcap", path)
    if path.exists() or path.is_symlink():
        raise error(f"{text}: exists and is not a bag folder; a name without .mcap records a bag folder: give a new "
                    "name, or NAME.mcap for one file")  # fmt: skip
    check_output(path, error=error)  # the folder it goes in exists and can be written
    return RecordingTarget(path, path / f"{path.name}_0.mcap", path)


@contextmanager
def reserved_recording(name: str | Path, overwrite: bool = False) -> Iterator[RecordingTarget]:
    """Hold the lock of recording `name` and check it (`recording_target`) before any work; for the block.

    A command holds it from its start to its end: a second command recording the same name
    refuses at once, and the recorder node inside this process takes the same lock again.
    """
    recording_target(name, overwrite, SessionError)  # a name that cannot be recorded is refused before locking
    with hold_output(name, SessionError):
        yield recording_target(name, overwrite, SessionError)  # again, now that no other writer can come between


def clear_bag(folder: Path) -> None:
    """Remove what a bag folder holds of a bag (its metadata and storage files), before it is recorded again."""
    for entry in folder.iterdir():
        if entry.name == BAG_METADATA or entry.suffix in (".mcap", ".db3", ".zstd"):
            entry.unlink()


def session_files(path: str | Path) -> list[Path]:
    """The MCAP files of a session: the file itself, or a bag folder's files in the order its metadata.yaml lists.

    A folder without metadata.yaml (a bag whose recording was killed, or not a bag), a bag
    stored otherwise than in MCAP, or a listed file that is missing is a `SessionError`.
    """
    path = Path(path)
    if not path.is_dir():
        if not path.exists():
            raise SessionError(f"{path}: no such file or bag folder")
        return [open_file(path)]
    metadata = path / BAG_METADATA
    if not metadata.is_file():
        first = sorted(path.glob("*.mcap"))
        hint = f"; `granchain recover {first[0]} salvaged.mcap` salvages it" if first else ""
        raise SessionError(f"{path}: is a folder without {BAG_METADATA} (an unfinished bag, or not a bag){hint}")
    try:
        if metadata.stat().st_size > METADATA_MAX_BYTES:
            raise ValueError("too large")
        info = yaml.safe_load(metadata.read_text())["rosbag2_bagfile_information"]
        storage = info.get("storage_identifier", "mcap")
        names = list(info["relative_file_paths"])
        if not isinstance(storage, str) or not all(isinstance(n, str) for n in names):  # (str() of an alias bomb)
            raise TypeError("a file name that is not text")
    except (OSError, ValueError, yaml.YAMLError, TypeError, KeyError, AttributeError, UnicodeDecodeError):
        raise SessionError(f"{metadata}: is not a rosbag2 metadata file (rosbag2_bagfile_information with "
                           "relative_file_paths)") from None  # fmt: skip
    if storage != "mcap":
        raise SessionError(f"{path}: is a bag stored as {storage!r}; granchain reads MCAP bags (storage mcap) only")
    if not names:
        raise SessionError(f"{metadata}: lists no files")
    files = []
    for name in names:
        file = path / name
        if os.path.isabs(name) or ".." in Path(name).parts or not inside(file, path):
            raise SessionError(f"{path}: its {BAG_METADATA} lists {name!r}, which is outside the bag folder; a bag's "
                               "files lie inside it")  # fmt: skip
        if not file.is_file():
            alternative = path / Path(name).name  # rosbag2 of some releases lists paths with the bag's name
            if not alternative.is_file():
                raise SessionError(f"{path}: its {BAG_METADATA} lists {name}, which is not in the folder")
            file = alternative
        files.append(file)
    return files


@dataclass
class TopicStats:
    type_name: str
    count: int = 0
    gaps: int = 0  # sequence numbers skipped
    next_sequence: int | None = None
    qos_profiles: list[dict[str, Any]] = field(default_factory=list)
    first: int | None = None  # ns, log time of the first message
    last: int = 0


def rosbag2_metadata(topics: dict[str, TopicStats], files: list[str], custom: dict[str, str] | None = None) -> dict:
    """The rosbag2 bag information (version 9) for `topics` written into `files` (names relative to the bag)."""
    firsts = [s.first for s in topics.values() if s.first is not None]
    start = min(firsts) if firsts else 0
    end = max((s.last for s in topics.values()), default=0)
    count = sum(s.count for s in topics.values())
    duration = max(0, end - start)
    return {
        "version": 9,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": duration},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": count,
        "topics_with_message_count": [
            {
                "topic_metadata": {
                    "name": topic,
                    "type": s.type_name,
                    "serialization_format": "cdr",
                    "offered_qos_profiles": s.qos_profiles,
                    "type_description_hash": type_hash(s.type_name),
                },
                "message_count": s.count,
            }
            for topic, s in topics.items()
        ],  # fmt: skip
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": list(files),
        "files": [
            {
                "path": name,
                "starting_time": {"nanoseconds_since_epoch": start},
                "duration": {"nanoseconds": duration},
                "message_count": count,
            }
            for name in files
        ],  # fmt: skip
        "custom_data": dict(custom or {}),
        "ros_distro": "kilted",
    }


def rosbag2_yaml(information: dict) -> str:
    """A bag's information as rosbag2 writes it: `rosbag2_bagfile_information:` and the mapping."""
    return yaml.safe_dump({"rosbag2_bagfile_information": information}, sort_keys=False)
