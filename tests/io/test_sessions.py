"""Recording sessions to MCAP: rosbag2 layout, read back by an independent decoder, salvage after SIGKILL."""

import signal

import numpy as np
import pytest
import yaml
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from runs import start_run, wait_for_progress

from granchain_ros.cli import main
from granchain_ros.io.sessions.common import SessionError
from granchain_ros.io.sessions.inspection import inspect_session
from granchain_ros.io.sessions.recovery import recover
from granchain_ros.nodes.graph import run_graph
from granchain_ros.nodes.recorder import KEPT_TOPICS, TWIN_TOPICS
from granchain_ros.physics import load_scene, simulate


def decoded(path, topic):
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        return [(m, d) for _, _, m, d in reader.iter_decoded_messages(topics=[topic])]


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    path = tmp_path_factory.mktemp("sessions") / "paper3.mcap"
    scene = load_scene("paper-3", {"duration": 100e-6})
    result = run_graph(scene, record=str(path))
    return scene, result, path


def test_a_recorded_session_describes_itself(session):
    scene, result, path = session
    summary = inspect_session(path)
    # The graph's topics are relative to the rig's namespace: the root one here. A default recording keeps what a lab
    # keeps (the twin's topics come with --twin).
    kept = {"/" + t.lstrip("/") for t in KEPT_TOPICS if t not in TWIN_TOPICS}
    assert summary.complete and set(summary.topics) == kept
    assert summary.scene == scene.to_yaml() and summary.version
    assert summary.gaps and not any(summary.gaps.values())
    assert summary.topics["/vibrometer/output/velocity"] == ("granchain_msgs/msg/WaveformBlock", 2)
    with open(path, "rb") as f:
        reader = make_reader(f)
        header = reader.get_header()
        info = reader.get_summary()
        names = [m.name for m in reader.iter_metadata()]
    assert header.profile == "ros2" and "rosbag2" in names and "granchain" in names
    assert all(s.encoding == "ros2msg" and s.name.count("/msg/") == 1 for s in info.schemas.values())
    for channel in info.channels.values():
        assert channel.message_encoding == "cdr"
        profiles = yaml.safe_load(channel.metadata["offered_qos_profiles"])
        assert profiles and profiles[0]["reliability"] in ("reliable", "best_effort")


def test_recorded_messages_read_back_with_an_independent_decoder(session):
    scene, result, path = session
    blocks = decoded(path, "/vibrometer/output/velocity")
    assert [d.sequence for _, d in blocks] == [0, 1]
    samples = np.concatenate([np.asarray(d.samples) for _, d in blocks])
    np.testing.assert_array_equal(samples, result.output)
    for message, d in blocks:  # publish time is the header stamp (simulated time), log time the receive time
        assert message.publish_time == d.header.stamp.sec * 10**9 + d.header.stamp.nanosec
        assert message.log_time > 10**18
    spectrum = decoded(path, "/spectrum/output")[0][1]
    assert spectrum.lowest_line == result.spectrum.lowest_line


def test_a_killed_recording_is_salvaged_chunk_by_chunk(tmp_path):
    raw, fixed = tmp_path / "killed.mcap", tmp_path / "recovered.mcap"
    proc = start_run("paper-3", "--duration", "50e-3", "--record", str(raw))
    wait_for_progress(proc, 25.0)  # a quarter of the run recorded (chunks on disk), three quarters to go
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    with pytest.raises(SessionError, match="recover"):
        inspect_session(raw)
    assert main(["inspect", str(raw)]) == 2
    messages, channels = recover(raw, fixed)
    assert messages > 10 and channels >= 6
    summary = inspect_session(fixed)
    assert summary.scene == load_scene("paper-3", {"duration": 50e-3}).to_yaml()
    blocks = decoded(fixed, "/vibrometer/output/velocity")
    assert len(blocks) >= 2
    assert [d.sequence for _, d in blocks] == list(range(len(blocks)))  # nothing lost before the cut
    samples = np.concatenate([np.asarray(d.samples) for _, d in blocks])
    reference = simulate(load_scene("paper-3", {"duration": len(samples) * 10e-9})).output
    np.testing.assert_array_equal(samples, reference[: len(samples)])  # nothing invented


def test_bad_session_files_are_named(tmp_path, capsys):
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not an mcap file at all")
    assert main(["inspect", str(junk)]) == 2
    assert "junk.mcap" in capsys.readouterr().err
    assert main(["recover", str(junk), str(tmp_path / "out.mcap")]) == 2
    assert main(["inspect", str(tmp_path / "missing.mcap")]) == 2
    assert "no such file" in capsys.readouterr().err


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_an_interrupted_recording_is_finished_cleanly(tmp_path, sig):
    path = tmp_path / "stopped.mcap"
    proc = start_run("paper-3", "--duration", "50e-3", "--record", str(path))
    wait_for_progress(proc, 1.0)  # blocks have been recorded (the first line can show 0% on a loaded machine)
    proc.send_signal(sig)
    proc.communicate(timeout=60)
    assert proc.returncode == 130
    summary = inspect_session(path)
    assert summary.complete and not any(summary.gaps.values())
    blocks = decoded(path, "/vibrometer/output/velocity")
    assert [d.sequence for _, d in blocks] == list(range(len(blocks))) and blocks
