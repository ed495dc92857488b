"""Damaged session files: recover checks every chunk's CRC, skips and counts damaged ones; files cut anywhere and
garbage or schemaless files are one SessionError naming the file (no struct.error, KeyError or nameless OSError)."""

import random
import struct

import pytest
from mcap.writer import CompressionType, Writer

from granchain_ros.cli import main
from granchain_ros.io.sessions.common import SessionError
from granchain_ros.io.sessions.inspection import inspect_session
from granchain_ros.io.sessions.reader import iter_session_messages
from granchain_ros.io.sessions.recovery import recover
from granchain_ros.io.sessions.scan import ScanReport, iter_records
from granchain_ros.io.sessions.writer import SessionWriter

MESSAGES = 400


def payload(i: int) -> bytes:
    return b"\x00\x01\x00\x00" + b"sample %05d " % i * 10


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    """A finished session of small chunks (about 16), its bytes and the offsets and lengths of its chunks."""
    path = tmp_path_factory.mktemp("damage") / "whole.mcap"
    writer = SessionWriter(path, scene_yaml="name: tiny\n", chunk_size=4096)
    writer.add_topic("/a", "std_msgs/msg/String", [])
    writer.add_topic("/b", "std_msgs/msg/String", [])
    for i in range(MESSAGES):
        writer.write("/a" if i % 2 else "/b", payload(i), log_time=10**18 + i, publish_time=i, sequence=i // 2)
    writer.close()
    data = path.read_bytes()
    chunks, position = [], 8
    while position < len(data):
        opcode, length = struct.unpack_from("<BQ", data, position)
        if opcode == 0x06:
            chunks.append((position, length))
        if opcode == 0x02:
            break
        position += 9 + length
    assert len(chunks) >= 10
    return path, data, chunks


def messages(path):
    return [(topic, data) for topic, _type, _log, _pub, data in iter_session_messages(path)]


def test_a_whole_session_is_recovered_completely(session, tmp_path):
    path, _, chunks = session
    recovery = recover(path, tmp_path / "copy.mcap")
    assert tuple(recovery) == (MESSAGES, 2)  # unpacks as (messages, channels), as before
    assert recovery.scan.chunks == len(chunks) and recovery.scan.damaged_chunks == 0 and recovery.scan.complete
    assert messages(tmp_path / "copy.mcap") == messages(path)
    assert inspect_session(tmp_path / "copy.mcap").scene == "name: tiny\n"


@pytest.mark.parametrize("which", [0, 3, -1])
def test_a_chunk_with_64_flipped_bytes_is_skipped_counted_and_never_copied(session, tmp_path, which):
    path, data, chunks = session
    start, length = chunks[which]
    damaged = bytearray(data)
    middle = start + 9 + length // 2
    for i in range(middle, middle + 64):
        damaged[i] ^= 0xFF
    broken = tmp_path / "flipped.mcap"
    broken.write_bytes(damaged)
    with pytest.raises(SessionError, match="flipped.mcap: a chunk fails its CRC check .* `granchain recover`"):
        messages(broken)
    recovery = recover(broken, tmp_path / "salvaged.mcap")
    assert recovery.scan.damaged_chunks == 1 and recovery.scan.chunks == len(chunks) - 1
    assert any("fails its CRC check" in p for p in recovery.scan.problems)
    assert any("skipped 1 damaged chunk" in line for line in recovery.lines())
    salvaged = messages(tmp_path / "salvaged.mcap")
    original = messages(path)
    assert 0 < len(salvaged) < MESSAGES and set(salvaged) <= set(original)  # nothing corrupted was copied
    # Even with the first chunk (which defines the channels) gone, the summary's channels keep the rest.
    assert recovery.messages == len(salvaged) and recovery.channels == 2


def test_a_chunk_with_a_damaged_length_is_skipped_and_reading_goes_on(session, tmp_path):
    path, data, chunks = session
    damaged = bytearray(data)
    damaged[chunks[4][0] + 4] ^= 0x40  # its length now runs far past the end of the file
    broken = tmp_path / "length.mcap"
    broken.write_bytes(damaged)
    recovery = recover(broken, tmp_path / "salvaged.mcap")
    assert recovery.scan.damaged_chunks == 1 and recovery.scan.chunks == len(chunks) - 1
    assert set(messages(tmp_path / "salvaged.mcap")) < set(messages(path))


def test_files_cut_anywhere_are_named_and_recover_what_precedes_the_cut(session, tmp_path):
    path, data, chunks = session
    cut_file = tmp_path / "cut.mcap"
    first_chunk_end = chunks[0][0] + 9 + chunks[0][1]
    offsets = [0, 1, 4, 7, 8, 9, 17, 40, 74, first_chunk_end - 1, first_chunk_end + 5, len(data) // 2,
               len(data) - 40, len(data) - 9, len(data) - 8, len(data) - 1]  # fmt: skip
    offsets += random.Random(18).sample(range(len(data)), 20)
    recovered_before = -1
    for cut in sorted(offsets):
        cut_file.write_bytes(data[:cut])
        for read in (inspect_session, messages):
            with pytest.raises(SessionError) as failure:
                read(cut_file)
            assert str(cut_file) in failure.value.line() and "\n" not in failure.value.line(), cut
        try:
            recovery = recover(cut_file, tmp_path / "salvaged.mcap")
        except SessionError as exc:
            assert cut < first_chunk_end and str(cut_file) in exc.line()
            continue
        kept = messages(tmp_path / "salvaged.mcap")
        assert set(kept) <= set(messages(path)) and len(kept) == recovery.messages >= recovered_before
        recovered_before = recovery.messages
        assert recovery.scan.damaged_chunks == 0  # a cut is not damage: only the tail is incomplete
    assert recovered_before == MESSAGES  # cut in the summary: every message is still there


def test_short_and_garbage_files_name_the_file_in_the_command_line(tmp_path, capsys):
    cases = {
        "empty.mcap": (b"", "is empty"),
        "one.mcap": (b"\x89", r"is cut short \(1 byte\): an MCAP file starts with 8 bytes of magic"),
        "four.mcap": (b"\x89MCA", r"is cut short \(4 bytes\)"),
        "eight.mcap": (b"\x89MCAP0\r\n", r"is cut short \(8 bytes, a finished MCAP file has at least 75\)"),
        "text.mcap": (b"not an mcap file at all", "is not an MCAP file"),
    }
    for name, (content, problem) in cases.items():
        path = tmp_path / name
        path.write_bytes(content)
        with pytest.raises(SessionError, match=problem) as failure:
            inspect_session(path)
        assert failure.value.line().startswith(f"file error: {path}: ")
        assert main(["inspect", str(path)]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and str(path) in err and "Traceback" not in err
        with pytest.raises(SessionError, match=str(path)):
            recover(path, tmp_path / "out.mcap")
    assert not (tmp_path / "out.mcap").exists()


def test_random_damage_gives_a_session_error_or_a_verified_copy(session, tmp_path):
    path, data, _ = session
    rng = random.Random(1818)
    broken = tmp_path / "random.mcap"
    for _ in range(60):
        damaged = bytearray(data)
        for _ in range(rng.randrange(1, 30)):
            damaged[rng.randrange(len(damaged))] = rng.randrange(256)
        broken.write_bytes(damaged)
        for read in (inspect_session, messages):
            try:
                read(broken)
            except SessionError as exc:
                assert str(broken) in exc.line()
        recovery = recover(broken, tmp_path / "salvaged.mcap")
        kept = messages(tmp_path / "salvaged.mcap")
        assert len(kept) == recovery.messages and set(kept) <= set(messages(path))


@pytest.mark.parametrize("schema_id, problem", [(0, "has no schema"), (7, "refers to schema 7")])
def test_a_channel_without_its_schema_is_a_session_error(tmp_path, schema_id, problem):
    path = tmp_path / "schemaless.mcap"
    with open(path, "wb") as f:
        writer = Writer(f, compression=CompressionType.NONE)
        writer.start("ros2", "test")
        schema = writer.register_schema("std_msgs/msg/String", "ros2msg", b"string data\n")
        good = writer.register_channel("/ok", "cdr", schema)
        bare = writer.register_channel("/bare", "cdr", schema_id)
        writer.add_message(good, 1, payload(0), 1)
        writer.add_message(bare, 2, b"garbage", 2)
        writer.finish()
    for read in (inspect_session, messages):
        with pytest.raises(SessionError, match=f"schemaless.mcap: channel 2 \\(/bare\\) {problem}"):
            read(path)
    recovery = recover(path, tmp_path / "salvaged.mcap")
    assert (recovery.messages, recovery.channels, recovery.dropped_channels, recovery.lost_messages) == (1, 1, 1, 1)
    assert messages(tmp_path / "salvaged.mcap") == [("/ok", payload(0))]


def test_recover_never_overwrites_its_source_and_reports_the_scan(session, tmp_path):
    path, data, chunks = session
    copy = tmp_path / "same.mcap"
    copy.write_bytes(data)
    with pytest.raises(SessionError, match="is the file being recovered"):
        recover(copy, copy)
    assert copy.read_bytes() == data
    report = ScanReport(copy)
    records = list(iter_records(copy, report))
    assert report.complete and report.chunks == len(chunks) and report.tail_bytes == 0
    assert sum(type(r).__name__ == "Message" for r in records) == MESSAGES
