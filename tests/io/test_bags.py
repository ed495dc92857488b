"""Bags and recordings: the file/bag-folder rule, refusals in one line, one writer per recording, a full disk;
rosbag2 records read by rosbags (an independent rosbag2 implementation) and bags it writes read by granchain;
lossless replay; gaps that stay gaps; messages that do not decode skipped per topic."""

from __future__ import annotations

import os
import resource
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer
from rosbags.rosbag2 import Reader as BagReader
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as BagWriter
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from runs import start_run, wait_for_progress

from granchain_ros.io.sessions.inspection import inspect_session
from granchain_ros.io.sessions.reader import iter_session_messages
from granchain_ros.io.sessions.schemas import type_hash

SHARE = Path(sys.prefix) / "share"


def granchain(*args: str, timeout: float = 180, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "granchain_ros.cli", *args], capture_output=True, text=True,
                          timeout=timeout, **kwargs)  # fmt: skip


def one_line(proc: subprocess.CompletedProcess, code: int = 2) -> str:
    assert proc.returncode == code, (proc.returncode, proc.stderr)
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr, proc.stderr
    return proc.stderr


def typestore():
    """rosbags' Kilted types plus granchain's, from the installed .msg files."""
    store = get_typestore(Stores.ROS2_KILTED)
    types = {}
    for path in sorted((SHARE / "granchain_msgs" / "msg").glob("*.msg")):
        types.update(get_types_from_msg(path.read_text(), f"granchain_msgs/msg/{path.stem}"))
    store.register(types)
    return store


def payloads(path: Path) -> dict[str, list[bytes]]:
    out: dict[str, list[bytes]] = {}
    for topic, _type, _log, _pub, data in iter_session_messages(path):
        out.setdefault(topic, []).append(data)
    return out


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    """`run paper-3 --duration 3e-3 --record a.mcap` (the case of issue 18) and the run's channels."""
    folder = tmp_path_factory.mktemp("bags")
    path = folder / "a.mcap"
    proc = granchain("run", "paper-3", "--duration", "3e-3", "--record", str(path), "--out", str(folder / "a.npz"))
    assert proc.returncode == 0, proc.stderr
    return path, np.load(folder / "a.npz")


@pytest.fixture(scope="module")
def bag(tmp_path_factory):
    folder = tmp_path_factory.mktemp("bagfolder")
    proc = granchain("run", "paper-3", "--duration", "2e-4", "--record", str(folder / "rig"))
    assert proc.returncode == 0, proc.stderr
    return folder / "rig"


# -- the rule for names ---------------------------------------------------------------------------------
def test_a_name_without_mcap_is_a_bag_folder_that_rosbags_reads(bag):
    assert sorted(p.name for p in bag.iterdir()) == ["metadata.yaml", "rig_0.mcap"]
    info = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert info["version"] == 9 and info["storage_identifier"] == "mcap"
    assert info["relative_file_paths"] == ["rig_0.mcap"]
    summary = inspect_session(bag)
    listed = {t["topic_metadata"]["name"]: t for t in info["topics_with_message_count"]}
    assert {name: t["message_count"] for name, t in listed.items()} == {k: v[1] for k, v in summary.topics.items()}
    for name, t in listed.items():
        meta = t["topic_metadata"]
        assert meta["type_description_hash"].startswith("RIHS01_") and len(meta["type_description_hash"]) == 71
        assert meta["type_description_hash"] == type_hash(meta["type"])
        assert meta["offered_qos_profiles"] and meta["offered_qos_profiles"][0]["reliability"] == "reliable", name
    assert listed["/vibrometer/output/velocity"]["topic_metadata"]["offered_qos_profiles"][0]["durability"] == (
        "transient_local")  # fmt: skip
    # The same record inside the MCAP file.
    with open(bag / "rig_0.mcap", "rb") as f:
        record = {m.name: m.metadata for m in make_reader(f).iter_metadata()}["rosbag2"]
    assert yaml.safe_load(record["serialized_metadata"])["rosbag2_bagfile_information"] == info
    # rosbags reads the folder and decodes the blocks as granchain does.
    store = typestore()
    with BagReader(bag) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
        blocks = [store.deserialize_cdr(data, c.msgtype) for c, _, data in reader.messages()
                  if c.topic == "/vibrometer/output/velocity"]  # fmt: skip
    assert counts == {k: v[1] for k, v in summary.topics.items()}
    assert [b.sequence for b in blocks] == list(range(len(blocks))) and blocks[0].header.frame_id == "sphere_3"


def test_the_type_hash_is_the_one_rclpy_announces(context):
    import rclpy
    from granchain_msgs.msg import WaveformBlock

    node = rclpy.create_node("hash_probe", context=context)
    node.create_publisher(WaveformBlock, "probe", 1)
    info = node.get_publishers_info_by_topic("/probe")[0]
    assert str(info.topic_type_hash) == type_hash("granchain_msgs/msg/WaveformBlock")
    node.destroy_node()


def test_existing_recordings_and_folders_are_refused_in_one_line(tmp_path, bag):
    existing = tmp_path / "old.mcap"
    existing.write_bytes(b"keep me")
    folder = tmp_path / "photos"
    folder.mkdir()
    plain = tmp_path / "notes"
    plain.write_text("keep me too")
    cases = [
        (str(existing), "old.mcap: already exists; refusing to replace it (give --overwrite to replace it)"),
        (str(bag), "rig: is a ROS bag that already exists; refusing to replace it (give --overwrite"),
        (str(folder), "photos: is a folder that is not a ROS bag"),
        (str(plain), "notes: exists and is not a bag folder"),
        (str(tmp_path / "missing" / "x.mcap"), "the folder"),
    ]
    for name, expected in cases:
        line = one_line(granchain("run", "paper-3", "--duration", "1e-5", "--record", name))
        assert line.startswith("granchain: file error: ") and expected in line, line
    assert existing.read_bytes() == b"keep me" and plain.read_text() == "keep me too"
    assert list(folder.iterdir()) == [] and inspect_session(bag).complete
    csv = tmp_path / "export.csv"
    csv.write_text("t,v\n" + "".join(f"{i * 1e-8:.8e},{np.sin(i / 7):.6f}\n" for i in range(200)))
    for command in (["ingest", str(csv)], ["replay", str(bag / "rig_0.mcap"), "--rate", "0"]):
        line = one_line(granchain(*command, "--record", str(existing)))
        assert "old.mcap: already exists" in line, line
    node = subprocess.run([sys.executable, "-c", "import sys; from granchain_ros.nodes.recorder import main; "
                           "sys.exit(main())", "--ros-args", "-p", f"path:={existing}"],
                          capture_output=True, text=True, timeout=60)  # fmt: skip
    assert "old.mcap: already exists" in one_line(node)
    assert existing.read_bytes() == b"keep me"
    replaced = granchain("run", "paper-3", "--duration", "1e-5", "--record", str(existing), "--overwrite")
    assert replaced.returncode == 0, replaced.stderr
    assert inspect_session(existing).complete
    rerecorded = granchain("run", "paper-3", "--duration", "1e-5", "--record", str(bag), "--overwrite")
    assert rerecorded.returncode == 0 and sorted(p.name for p in bag.iterdir()) == ["metadata.yaml", "rig_0.mcap"]


def test_two_runs_on_one_recording_never_both_succeed(tmp_path):
    path = tmp_path / "shared.mcap"
    # 0.5 s simulated (a minute of wall time): still recording while the second run gets through its imports on a
    # loaded machine; it is stopped below as soon as the second has answered.
    first = start_run("paper-3", "--duration", "0.5", "--record", str(path))
    try:
        second = granchain("run", "paper-3", "--duration", "1e-5", "--record", str(path), "--overwrite")
        assert f"is being written by another granchain process (pid {first.pid})" in one_line(second)
    finally:
        first.send_signal(signal.SIGINT)
        first.communicate(timeout=60)
    assert first.returncode == 130 and inspect_session(path).complete


def test_a_full_disk_is_one_line_and_the_recording_stays_recoverable(tmp_path):
    path = tmp_path / "full.mcap"

    def small_disk() -> None:  # writes past 12 MB fail (EFBIG), as on a full disk
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (12 << 20, 12 << 20))

    # Every topic at full rate (a default recording would take many seconds to reach the 12 MB).
    proc = granchain("run", "paper-3", "--duration", "20e-3", "--record", str(path), "--record-all",
                     preexec_fn=small_disk)  # fmt: skip
    # One line of error; before it, on a slow machine, the run's progress lines (drawn after its first second).
    assert proc.returncode == 2 and "Traceback" not in proc.stderr, proc.stderr
    *progress, line = proc.stderr.splitlines()
    assert all(p.startswith("running paper-3 [") for p in progress), proc.stderr
    assert line.startswith(f"granchain: file error: {path}: cannot be written: ") and "larger than" in line, line
    salvaged = tmp_path / "salvaged.mcap"
    recovered = granchain("recover", str(path), str(salvaged))
    assert recovered.returncode == 0, recovered.stderr
    blocks = payloads(salvaged).get("/vibrometer/output/velocity", [])
    assert len(blocks) >= 1 and inspect_session(salvaged).recovered_from == str(path)


# -- replay -------------------------------------------------------------------------------------------------
def test_replay_at_any_rate_records_every_message_again(session, tmp_path):
    path, _ = session
    original = payloads(path)
    again = tmp_path / "b.mcap"
    proc = granchain("replay", str(path), "--rate", "0", "--record", str(again))
    assert proc.returncode == 0, proc.stderr
    total = sum(len(v) for v in original.values())
    assert f"replayed {total} messages on {len(original)} topics" in proc.stdout
    replayed = payloads(again)
    for topic, messages in original.items():
        if topic == "/diagnostics":  # the health of the processes now running is recorded as well
            assert len(replayed[topic]) >= len(messages)
        else:
            assert replayed[topic] == messages, topic  # every message, byte for byte, in order


def test_a_run_fed_by_replay_ends_and_equals_the_recorded_run(session, tmp_path):
    path, recorded = session
    out = tmp_path / "x.npz"
    proc = granchain("run", "paper-3", "--source", f"replay:{path}", "--out", str(out), timeout=90)
    assert proc.returncode == 0, proc.stderr
    assert "sequence gaps                    input 0, output 0" in proc.stdout
    data = np.load(out)
    np.testing.assert_array_equal(data["output"], recorded["output"])
    np.testing.assert_array_equal(data["input"], recorded["input"])


def rewritten(source: Path, target: Path, keep=lambda topic, i: True, extra=None) -> None:  # noqa: ANN001
    """A copy of `source` without the messages `keep` refuses (topic, index on the topic); `extra(writer)` adds more."""
    with open(source, "rb") as f, open(target, "wb") as out:
        reader = make_reader(f)
        summary = reader.get_summary()
        writer = Writer(out, compression=CompressionType.NONE)
        writer.start("ros2", "test")
        schemas = {i: writer.register_schema(s.name, s.encoding, s.data) for i, s in summary.schemas.items()}
        channels = {i: writer.register_channel(c.topic, c.message_encoding, schemas[c.schema_id], dict(c.metadata))
                    for i, c in summary.channels.items()}  # fmt: skip
        for record in reader.iter_metadata():
            writer.add_metadata(record.name, dict(record.metadata))
        seen: dict[str, int] = {}
        for _, channel, message in reader.iter_messages(log_time_order=True):
            index = seen.get(channel.topic, 0)
            seen[channel.topic] = index + 1
            if keep(channel.topic, index):
                writer.add_message(channels[channel.id], message.log_time, message.data, message.publish_time)
        if extra is not None:
            extra(writer, schemas, channels, summary)
        writer.finish()


def test_a_gap_in_a_replayed_session_stays_a_gap_of_nan(session, tmp_path):
    from granchain_msgs.msg import WaveformBlock
    from rclpy.serialization import deserialize_message

    path, recorded = session
    holed = tmp_path / "holed.mcap"
    rewritten(path, holed, keep=lambda topic, i: not (topic == "/vibrometer/output/velocity" and i == 5))
    blocks = [deserialize_message(d, WaveformBlock) for d in payloads(path)["/vibrometer/output/velocity"]]
    first = sum(len(b.samples) for b in blocks[:5])
    lost = len(blocks[5].samples)
    out = tmp_path / "holed.npz"
    proc = granchain("run", "paper-3", "--source", f"replay:{holed}", "--out", str(out), timeout=90)
    assert proc.returncode == 1, proc.stderr
    assert "sequence gaps                    input 0, output 1" in proc.stdout
    assert f"samples missing (NaN)            input 0, output {lost}" in proc.stdout
    assert f"error from run: output: 1 block missing ({lost} samples set to NaN)" in proc.stdout
    output = np.load(out)["output"]
    assert len(output) == len(recorded["output"])  # never closed up
    assert np.isnan(output[first : first + lost]).all() and np.isnan(output).sum() == lost
    keep = ~np.isnan(output)
    np.testing.assert_array_equal(output[keep], recorded["output"][keep])


def test_messages_that_do_not_decode_are_counted_and_skipped_per_topic(bag, tmp_path):
    source = bag / "rig_0.mcap"
    garbled = b"\x00\x01\x00\x00" + b"\xff" * 40  # a header whose string length runs past the message

    def extra(writer, schemas, channels, summary) -> None:  # noqa: ANN001
        output = next(i for i, c in summary.channels.items() if c.topic == "/vibrometer/output/velocity")
        writer.add_message(channels[output], 2**62, garbled, 2**62)
        json_schema = writer.register_schema("notes", "jsonschema", b"{}")
        notes = writer.register_channel("/notes", "json", json_schema, {})
        bare = writer.register_channel("/bare", "cdr", 0, {})
        for i in range(3):
            writer.add_message(notes, 2**62 + i, b'{"note": 1}', 0)
            writer.add_message(bare, 2**62 + i, b"\x00\x01\x00\x00", 0)

    damaged = tmp_path / "damaged.mcap"
    rewritten(source, damaged, extra=extra)
    expected = ["granchain: skipped 3 messages of /bare: the channel has no schema (schema id 0)",
                "granchain: skipped 3 messages of /notes: the channel is encoded as 'json', not CDR",
                "granchain: skipped 1 message of /vibrometer/output/velocity: does not decode as "
                "granchain_msgs/msg/WaveformBlock"]  # fmt: skip
    again = tmp_path / "again.mcap"
    proc = granchain("replay", str(damaged), "--rate", "0", "--record", str(again))
    assert proc.returncode == 0, proc.stderr
    lines = proc.stderr.splitlines()
    assert [line[: len(e)] for line, e in zip(lines, expected, strict=True)] == expected, proc.stderr
    original = payloads(source)
    assert payloads(again)["/vibrometer/output/velocity"] == original["/vibrometer/output/velocity"]
    assert "/notes" not in payloads(again) and "/bare" not in payloads(again)
    viewed = granchain("view", str(damaged), "--out", str(tmp_path / "d.rrd"))
    assert viewed.returncode == 0 and viewed.stderr.splitlines()[-1].startswith(expected[-1]), viewed.stderr
    figures = granchain("figures", str(damaged), "--out", str(tmp_path / "figs"))
    assert figures.returncode == 0 and expected[-1] in figures.stderr, figures.stderr


# -- bags of other rosbag2 writers -------------------------------------------------------------------------
def test_a_bag_rosbags_writes_with_granchain_and_standard_messages_replays(session, tmp_path):
    path, recorded = session
    store = typestore()
    imu_type = store.types["sensor_msgs/msg/Imu"]
    written = tmp_path / "rosbags_bag"
    blocks = payloads(path)
    with BagWriter(written, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        connections = {c: writer.add_connection(f"/vibrometer/{c}/velocity", "granchain_msgs/msg/WaveformBlock",
                                                typestore=store) for c in ("input", "output")}  # fmt: skip
        imu = writer.add_connection("/imu", "sensor_msgs/msg/Imu", typestore=store)
        for i, (a, b) in enumerate(zip(blocks["/vibrometer/input/velocity"], blocks["/vibrometer/output/velocity"],
                                       strict=True)):  # fmt: skip
            writer.write(connections["input"], 10**9 + 2 * i, a)
            writer.write(connections["output"], 10**9 + 2 * i + 1, b)
        header = store.types["std_msgs/msg/Header"]
        time_type = store.types["builtin_interfaces/msg/Time"]
        vector = store.types["geometry_msgs/msg/Vector3"]
        quaternion = store.types["geometry_msgs/msg/Quaternion"]
        for i in range(10):
            msg = imu_type(
                header=header(stamp=time_type(sec=i, nanosec=0), frame_id="imu"),
                orientation=quaternion(x=0.0, y=0.0, z=0.0, w=1.0),
                orientation_covariance=np.zeros(9),
                angular_velocity=vector(x=0.1 * i, y=0.0, z=0.0),
                angular_velocity_covariance=np.zeros(9),
                linear_acceleration=vector(x=0.0, y=0.0, z=9.81),
                linear_acceleration_covariance=np.zeros(9),
            )
            writer.write(imu, 2 * 10**9 + i, store.serialize_cdr(msg, "sensor_msgs/msg/Imu"))
    inspected = granchain("inspect", str(written))
    assert inspected.returncode == 0, inspected.stderr
    assert "complete" in inspected.stdout.splitlines()[0] and "INCOMPLETE" not in inspected.stdout
    assert "/imu" in inspected.stdout and "sensor_msgs/msg/Imu" in inspected.stdout
    again = tmp_path / "again.mcap"
    proc = granchain("replay", str(written), "--rate", "0", "--record", str(again))
    assert proc.returncode == 0, proc.stderr
    assert f"replayed {2 * len(blocks['/vibrometer/output/velocity']) + 10} messages on 3 topics" in proc.stdout
    replayed = payloads(again)
    assert len(replayed["/imu"]) == 10 and replayed["/vibrometer/output/velocity"] == blocks[
        "/vibrometer/output/velocity"]  # fmt: skip
    out = tmp_path / "from_rosbags.npz"
    run = granchain("run", "paper-3", "--source", f"replay:{written}", "--out", str(out), timeout=90)
    assert run.returncode == 0, run.stderr
    np.testing.assert_array_equal(np.load(out)["output"], recorded["output"])


def test_a_session_rewritten_by_rosbags_is_complete(bag, tmp_path):
    store = typestore()
    copy = tmp_path / "copy"
    with BagReader(bag) as reader, BagWriter(copy, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        connections = {c.id: writer.add_connection(c.topic, c.msgtype, typestore=store) for c in reader.connections}
        for connection, timestamp, data in reader.messages():
            writer.write(connections[connection.id], timestamp, data)
    summary = inspect_session(copy)
    assert summary.complete and summary.version == "" and summary.library.startswith("rosbags")
    first = granchain("inspect", str(copy)).stdout.splitlines()[0]
    assert "complete, written by rosbags" in first and "INCOMPLETE" not in first
    assert {k: v[1] for k, v in summary.topics.items()} == {k: v[1] for k, v in inspect_session(bag).topics.items()}


def test_recover_salvages_a_killed_bag_with_a_rosbag2_record(tmp_path):

    killed = tmp_path / "killed"
    proc = start_run("paper-3", "--duration", "50e-3", "--record", str(killed))
    wait_for_progress(proc, 25.0)  # a quarter of the run recorded (chunks on disk), three quarters to go
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    assert (killed / "killed_0.mcap").is_file() and not (killed / "metadata.yaml").exists()
    refused = one_line(granchain("inspect", str(killed)))
    assert "without metadata.yaml" in refused and "granchain recover" in refused
    salvaged = tmp_path / "salvaged"
    done = granchain("recover", str(killed), str(salvaged))
    assert done.returncode == 0, done.stderr
    messages = int(done.stdout.split()[1])
    info = yaml.safe_load((salvaged / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert info["message_count"] == messages > 10
    with open(salvaged / "salvaged_0.mcap", "rb") as f:
        record = {m.name: m.metadata for m in make_reader(f).iter_metadata()}["rosbag2"]
    inner = yaml.safe_load(record["serialized_metadata"])["rosbag2_bagfile_information"]
    assert inner["message_count"] == messages
    assert inner["topics_with_message_count"] == info["topics_with_message_count"]
    with BagReader(salvaged) as reader:
        assert sum(c.msgcount for c in reader.connections) == messages
    assert os.path.samefile(salvaged / "salvaged_0.mcap", inspect_session(salvaged).files[0])


def test_the_recorder_with_all_records_every_topic_it_can_type_as_it_appears(context, tmp_path):
    import time

    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import Imu
    from std_msgs.msg import String

    from granchain_ros.nodes.recorder import RecorderNode

    path = tmp_path / "everything.mcap"
    recorder = RecorderNode(context=context, parameter_overrides=[Parameter("path", value=str(path)),
                                                                  Parameter("all", value=True)])  # fmt: skip
    talker = rclpy.create_node("talker", context=context)  # appears after the recorder started
    imu = talker.create_publisher(Imu, "imu", 10)
    notes = talker.create_publisher(String, "/notes", 10)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(recorder)
    executor.add_node(talker)
    deadline = time.monotonic() + 60.0  # the loop ends as soon as both topics have 3 messages
    sent = 0
    while time.monotonic() < deadline and (recorder.count("/imu") < 3 or recorder.count("/notes") < 3):
        executor.spin_once(timeout_sec=0.05)
        if {"/imu", "/notes"} <= set(recorder._types):  # subscribed: from now on nothing is missed
            imu.publish(Imu())
            notes.publish(String(data=f"note {sent}"))
            sent += 1
    executor.shutdown()
    talker.destroy_node()
    recorder.destroy_node()
    summary = inspect_session(path)
    assert summary.topics["/imu"][0] == "sensor_msgs/msg/Imu" and summary.topics["/imu"][1] >= 3
    assert summary.topics["/notes"][0] == "std_msgs/msg/String"
    # Standard topics too (which of these has a message in the few seconds the test runs depends on timing).
    assert {"/rosout", "/parameter_events"} & set(summary.topics)
