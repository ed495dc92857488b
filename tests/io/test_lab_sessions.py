"""Sessions a lab can keep: what `--record` keeps by default, `--record-all`, chunk compression, bytes per topic,
and recovery of a killed compressed recording."""

from __future__ import annotations

import signal
import subprocess
import sys

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from runs import start_run, wait_for_progress

from granchain_ros.io.sessions.inspection import inspect_session
from granchain_ros.io.sessions.recovery import recover
from granchain_ros.nodes.graph import run_graph
from granchain_ros.nodes.recorder import GRAPH_TOPICS, KEPT_TOPICS, TWIN_TOPICS
from granchain_ros.physics import load_scene, simulate


def granchain(*args: str, timeout: float = 180) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "granchain_ros.cli", *args], capture_output=True, text=True,
                          timeout=timeout)  # fmt: skip


def decoded(path, topic: str) -> list:  # noqa: ANN001
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        return [d for _, _, _, d in reader.iter_decoded_messages(topics=[topic])]


def raw_messages(path, topic: str) -> list[bytes]:  # noqa: ANN001
    with open(path, "rb") as f:
        return [m.data for _, _, m in make_reader(f).iter_messages(topics=[topic])]


def payload_bytes(path) -> dict[str, int]:  # noqa: ANN001
    """Bytes of the messages per topic, counted with mcap's own reader (independent of granchain's count)."""
    sizes: dict[str, int] = {}
    with open(path, "rb") as f:
        for _, channel, message in make_reader(f).iter_messages():
            sizes[channel.topic] = sizes.get(channel.topic, 0) + len(message.data)
    return sizes


@pytest.fixture(scope="module")
def paper6(tmp_path_factory):
    folder = tmp_path_factory.mktemp("lab")
    scene = load_scene("paper-6")
    runs = {
        "default": run_graph(scene, record=str(folder / "default.mcap")),
        "zstd": run_graph(scene, record=str(folder / "zstd.mcap"), compression="zstd"),
        "lz4": run_graph(scene, record=str(folder / "lz4.mcap"), compression="lz4"),
        "all": run_graph(scene, record=str(folder / "all.mcap"), record_topics=list(GRAPH_TOPICS)),
    }
    for result in runs.values():
        assert not result.errors and not any(result.gaps.values())
    return scene, folder, runs


def test_a_default_paper6_recording_is_at_most_2_mb_and_keeps_what_a_lab_replays_and_views(paper6):
    scene, folder, runs = paper6
    path = folder / "default.mcap"
    size = path.stat().st_size
    assert size <= 2_000_000, size  # 22 MB before the drive was described and the chain state decimated
    summary = inspect_session(path, sizes=True)
    assert set(summary.topics) == {"/" + t.lstrip("/") for t in KEPT_TOPICS if t not in TWIN_TOPICS}
    assert "/chain/state" not in summary.topics and "/horn/tip_motion" not in summary.topics
    # The vibrometer channels at every sample, as the run measured them.
    for channel in ("input", "output"):
        samples = np.concatenate([np.asarray(m.samples) for m in decoded(path, f"/vibrometer/{channel}/velocity")])
        np.testing.assert_array_equal(samples, getattr(runs["default"], channel))
    # The chain at 1 MS/s: 601 samples over 600 us, those of simulate at t = 0, 1, 2, ... us.
    states = decoded(path, "/chain/state_decimated")
    v = np.concatenate([np.asarray(m.velocity) for m in states]).reshape(-1, scene.spheres)
    sim = simulate(scene)
    assert len(v) == 601 and {m.sample_rate for m in states} == {1.0e6}
    np.testing.assert_array_equal(v, sim.v[::100])
    drive = decoded(path, "/horn/drive")
    assert len(drive) == 1 and drive[0].bursts == 1 and list(drive[0].start) == [0.0]
    # The bytes per topic are those of the messages; most are the two channels' 8 bytes per sample.
    assert summary.sizes == payload_bytes(path)
    assert 60001 * 8 < summary.sizes["/vibrometer/output/velocity"] < 60001 * 8 + 10 * 200  # 10 blocks' headers


def test_record_all_keeps_every_topic_at_full_rate(paper6):
    scene, folder, _ = paper6
    path = folder / "all.mcap"
    summary = inspect_session(path, sizes=True)
    assert {"/chain/state", "/chain/state_decimated", "/horn/drive"} <= set(summary.topics)
    states = decoded(path, "/chain/state")
    u = np.concatenate([np.asarray(m.displacement) for m in states]).reshape(-1, scene.spheres)
    np.testing.assert_array_equal(u, simulate(scene).u)  # every output sample
    assert summary.sizes["/chain/state"] > 10_000_000  # the 10 MB a default recording leaves out
    assert path.stat().st_size > 5 * (folder / "default.mcap").stat().st_size


@pytest.mark.parametrize("compression", ["zstd", "lz4"])
def test_compressed_recordings_hold_the_same_messages_and_others_read_them(paper6, compression):
    _, folder, _ = paper6
    plain, packed = folder / "default.mcap", folder / f"{compression}.mcap"
    summary = inspect_session(packed, sizes=True)
    assert summary.compression == (compression,) and inspect_session(plain, sizes=True).compression == ("none",)
    with open(packed, "rb") as f:
        assert {c.compression for c in make_reader(f).get_summary().chunk_indexes} == {compression}
    assert summary.sizes == payload_bytes(packed)
    same = {t: n for t, n in payload_bytes(plain).items() if t != "/diagnostics"}  # (health: run by run)
    assert {t: n for t, n in summary.sizes.items() if t != "/diagnostics"} == same
    # Byte for byte the same messages as the uncompressed recording (/diagnostics carries wall-clock stamps).
    for topic in ("/vibrometer/output/velocity", "/chain/state_decimated", "/spectrum/output", "/horn/drive"):
        assert raw_messages(plain, topic) == raw_messages(packed, topic), topic
    # rosbags, an independent rosbag2 reader, reads the compressed file too.
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    from granchain_ros.io.sessions.schemas import schema_text

    store = get_typestore(Stores.ROS2_KILTED)
    for name in ("WaveformBlock", "ChainState", "Spectrum", "DriveSchedule", "ToneBurst"):
        text = schema_text(f"granchain_msgs/msg/{name}").split("=" * 80)[0]
        store.register(get_types_from_msg(text, f"granchain_msgs/msg/{name}"))
    with AnyReader([packed], default_typestore=store) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
        output = [reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages()
                  if c.topic == "/vibrometer/output/velocity"]  # fmt: skip
    assert counts == {t: n for t, (_, n) in summary.topics.items()}
    np.testing.assert_array_equal(np.concatenate([m.samples for m in output]),
                                  np.concatenate([np.asarray(m.samples) for m in decoded(plain,
                                                  "/vibrometer/output/velocity")]))  # fmt: skip
    if compression == "zstd":  # it saves little on these floats, but something
        assert packed.stat().st_size < 0.95 * plain.stat().st_size


def test_inspect_prints_bytes_per_topic(paper6, capsys):
    from granchain_ros.cli import main

    _, folder, _ = paper6
    for name in ("default.mcap", "zstd.mcap"):
        path = folder / name
        assert main(["inspect", str(path)]) == 0
        out = capsys.readouterr().out
        sizes = payload_bytes(path)
        assert f"{path.stat().st_size} bytes on disk; {sum(sizes.values())} bytes of messages" in out
        line = next(x for x in out.splitlines() if x.strip().startswith("/chain/state_decimated"))
        assert line.split()[-4:] == [f"{sizes['/chain/state_decimated']}", "bytes,", "gaps", "0"], line


def test_a_killed_compressed_recording_is_salvaged_chunk_by_chunk(tmp_path):
    raw, fixed = tmp_path / "killed.mcap", tmp_path / "recovered.mcap"
    proc = start_run("paper-3", "--duration", "50e-3", "--record", str(raw), "--compression", "zstd")
    wait_for_progress(proc, 25.0)  # a quarter of the run recorded (chunks on disk), three quarters to go
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    recovery = recover(raw, fixed)
    assert recovery.scan.chunks >= 2 and recovery.messages > 10
    with open(raw, "rb") as f:  # the chunks of the killed file were compressed
        assert b"zstd" in f.read(1 << 20)
    blocks = decoded(fixed, "/vibrometer/output/velocity")
    assert len(blocks) >= 2 and [m.sequence for m in blocks] == list(range(len(blocks)))  # nothing lost before the cut
    samples = np.concatenate([np.asarray(m.samples) for m in blocks])
    reference = simulate(load_scene("paper-3", {"duration": len(samples) * 10e-9})).output
    np.testing.assert_array_equal(samples, reference[: len(samples)])  # nothing invented


def test_record_options_without_record_are_one_line_errors():
    for args, option in ((["--record-all"], "--record-all"), (["--compression", "zstd"], "--compression"),
                         (["--record-topics", "/clock"], "--record-topics")):  # fmt: skip
        proc = granchain("run", "paper-3", "--duration", "1e-5", *args)
        assert proc.returncode == 2 and proc.stderr.count("\n") == 1, proc.stderr
        assert proc.stderr.startswith(f"granchain: option error: {option}") and "goes with --record" in proc.stderr
    proc = granchain("run", "paper-3", "--record", "x.mcap", "--compression", "gzip")
    assert proc.returncode == 2 and "gzip" in proc.stderr and proc.stderr.count("\n") == 1
