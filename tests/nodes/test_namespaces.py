"""Namespaces that isolate: two rigs on one machine (multi-process and one-process), each with its own topics and
clock, each equal to its own `simulate`; sessions keep their namespace and replay into another one; ROS arguments
after `--`; use_sim_time settable; frame_id on every header; /diagnostics in one time base."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer
from mcap_ros2.decoder import DecoderFactory

from granchain_ros.io.sessions.inspection import inspect_session
from granchain_ros.physics import load_scene, simulate

REPO = Path(__file__).resolve().parents[2]
TWO_RIGS = REPO / "launch" / "two_rigs.launch.yaml"


@pytest.fixture
def domain(monkeypatch: pytest.MonkeyPatch) -> str:
    """A DDS domain of this test module's own (the other modules' graph tests use theirs)."""
    value = str(151 + os.getpid() % 60)
    monkeypatch.setenv("ROS_DOMAIN_ID", value)
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    return value


def granchain(*args: str, timeout: float = 180) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "granchain_ros.cli", *args], capture_output=True, text=True,
                          timeout=timeout)  # fmt: skip


def decoded(path: Path, topic: str) -> list:
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        return [d for _, _, _, d in reader.iter_decoded_messages(topics=[topic])]


class Listener:
    """An rclpy node of the test's own that takes every block of the given topics (keep-all, reliable)."""

    def __init__(self, topics: dict[str, type]) -> None:
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.node import Node

        from granchain_ros.nodes.common import reader_qos

        self.context = Context()
        rclpy.init(context=self.context)
        self.node = Node("namespace_test_listener", context=self.context)
        self.got: dict[str, list] = {t: [] for t in topics}
        for topic, kind in topics.items():
            qos = 50 if "diagnostics" in topic else reader_qos()
            self.node.create_subscription(kind, topic, self.got[topic].append, qos)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)

    def spin_until(self, done, timeout: float, alive=lambda: True) -> None:  # noqa: ANN001
        deadline = time.monotonic() + timeout
        while not done() and time.monotonic() < deadline and alive():
            self.executor.spin_once(timeout_sec=0.1)

    def close(self) -> None:
        import rclpy

        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)


# -- two rigs at once ---------------------------------------------------------------------------------
def test_two_multi_process_rigs_in_rig1_and_rig2_each_equal_their_own_simulate(domain):
    from diagnostic_msgs.msg import DiagnosticArray
    from granchain_msgs.msg import Spectrum, WaveformBlock

    from granchain_ros.analysis.spectrum import amplitude_spectrum, spectral_lines
    from granchain_ros.nodes.convert import from_field

    amplitudes = {"rig1": 2.0e-6, "rig2": 1.0e-6}
    topics: dict[str, type] = {"/diagnostics": DiagnosticArray}
    for rig in amplitudes:
        topics |= {f"/{rig}/vibrometer/{c}/velocity": WaveformBlock for c in ("input", "output")}
        topics[f"/{rig}/spectrum/output"] = Spectrum
    listener = Listener(topics)
    launch = subprocess.Popen([sys.executable, "-m", "granchain_ros.cli", "launch", str(TWO_RIGS)],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)  # fmt: skip
    scene = load_scene("paper-6")
    samples = scene.time_grid().samples
    try:

        def everything() -> bool:
            return all(
                listener.got[f"/{rig}/spectrum/output"]
                and all(
                    sum(len(m.samples) for m in listener.got[f"/{rig}/vibrometer/{c}/velocity"]) >= samples
                    for c in ("input", "output")
                )  # fmt: skip
                for rig in amplitudes
            )

        listener.spin_until(everything, 300.0, alive=lambda: launch.poll() is None)
        expected = {f"/{r}/{n}" for r in amplitudes for n in ("chain", "horn", "vibrometer")}

        def heard_every_node() -> bool:  # each node reports its health at least once a second
            return {s.name for d in listener.got["/diagnostics"] for s in d.status} >= expected

        listener.spin_until(heard_every_node, 10.0, alive=lambda: launch.poll() is None)
        launch.send_signal(signal.SIGINT)
        output, _ = launch.communicate(timeout=60)
        assert everything(), output
    finally:
        if launch.poll() is None:
            launch.kill()
        listener.close()
    assert launch.returncode == 130, output
    lines = output.splitlines()
    assert not [line for line in lines if "WARN" in line or "ERROR" in line or "Traceback" in line], output
    assert not [line for line in lines if "arrived" in line or "does not continue" in line], output
    for rig, amplitude in amplitudes.items():
        sim = simulate(load_scene("paper-6", {"horn.drive.amplitude": amplitude}))
        for channel, truth in (("output", sim.output), ("input", sim.horn_v)):
            blocks = listener.got[f"/{rig}/vibrometer/{channel}/velocity"]
            assert [m.sequence for m in blocks] == list(range(len(blocks))), (rig, channel)  # no gap, no repeat
            measured = np.concatenate([from_field(m.samples) for m in blocks])
            np.testing.assert_array_equal(measured, truth)  # its own simulate, exactly
        spectrum = listener.got[f"/{rig}/spectrum/output"][0]
        lines = spectral_lines(amplitude_spectrum(sim.output, scene.output_rate))
        assert spectrum.lowest_line == lines.lowest and spectrum.samples == samples  # its own rig's record
    statuses = [s for d in listener.got["/diagnostics"] for s in d.status if s.name.startswith(("/rig1/", "/rig2/"))]
    assert {s.name for s in statuses} >= {f"/{r}/{n}" for r in amplitudes for n in ("chain", "horn", "vibrometer")}
    from diagnostic_msgs.msg import DiagnosticStatus

    bad = [(s.name, s.message) for s in statuses if s.level != DiagnosticStatus.OK]
    assert not bad, bad


def test_two_discoverable_one_process_runs_in_two_namespaces(tmp_path, domain):
    from granchain_msgs.msg import WaveformBlock

    amplitudes = {"/rigA": 1.4e-6, "/rigB": 0.7e-6}
    listener = Listener({f"{ns}/vibrometer/output/velocity": WaveformBlock for ns in amplitudes})
    runs = {
        ns: subprocess.Popen(
            [
                sys.executable,
                "-m",
                "granchain_ros.cli",
                "run",
                "paper-3",
                "--duration",
                "0.2",  # minutes of wall time: the test stops each run once its own process has discovered it
                "--set",
                f"horn.drive.amplitude={a}",
                "--discoverable",
                "--namespace",
                ns,
                "--out",
                str(tmp_path / f"{ns[1:]}.npz"),
                "--record",
                str(tmp_path / f"{ns[1:]}.mcap"),
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )  # fmt: skip
        for ns, a in amplitudes.items()
    }
    seen = listener.got
    try:
        # Discovery takes however long this machine needs: wait for it (no race with the run's end), then stop
        # each run with Ctrl-C, which keeps what was computed.
        listener.spin_until(lambda: all(len(m) >= 5 for m in seen.values()), 240.0,
                            alive=lambda: all(r.poll() is None for r in runs.values()))  # fmt: skip
        # What the listener took while it kept up: from here it stops reading until the runs end, and a reader
        # in another process that falls more than the streams' 16 blocks behind loses the oldest (docs/ros.md).
        taken = {topic: list(blocks) for topic, blocks in seen.items()}
        for r in runs.values():
            if r.poll() is None:
                r.send_signal(signal.SIGINT)
        outputs = {ns: r.communicate(timeout=60) for ns, r in runs.items()}
        listener.spin_until(lambda: False, 0.5)
    finally:
        for r in runs.values():
            if r.poll() is None:
                r.kill()
        listener.close()
    for ns, amplitude in amplitudes.items():
        out, err = outputs[ns]
        assert runs[ns].returncode == 130, err
        assert "sequence gaps                    input 0, output 0" in out and "WARN" not in err, err
        data = np.load(tmp_path / f"{ns[1:]}.npz")
        samples = len(data["output"])
        scene = load_scene("paper-3", {"horn.drive.amplitude": amplitude})
        sim = simulate(scene.replaced({"duration": (samples + 2) * scene.output_interval}))
        assert samples > 1000
        np.testing.assert_array_equal(data["output"], sim.output[:samples])  # what was computed, kept exactly
        np.testing.assert_array_equal(data["input"], sim.horn_v[:samples])
        summary = inspect_session(tmp_path / f"{ns[1:]}.mcap")
        assert summary.complete and not any(summary.gaps.values())
        assert (
            summary.namespace == ns
            and f"{ns}/chain/state_decimated" in summary.topics
            and f"{ns}/clock" in summary.topics
        )
        assert not [t for t in summary.topics if t.startswith(tuple(o for o in amplitudes if o != ns))]
        assert "/diagnostics" in summary.topics  # global, as in ROS
        # Discoverable: a process of its own (this test) saw the run's output under its namespace. Joining a
        # running graph, it takes what is published from then on (and the 16 blocks the stream keeps for late
        # readers): its first blocks contiguous, no gap. Only the first five are held to that: the listener waits
        # for both rigs, and while it waits for the later one the other may publish hundreds of blocks; on a
        # loaded machine (CI, two runs on two cores) a reader that falls more than 16 behind loses the oldest, as
        # the stream's QoS documents (docs/ros.md), so a gap later in a long take is the contract, not a fault.
        blocks = taken[f"{ns}/vibrometer/output/velocity"][:5]
        first = blocks[0].sequence
        assert len(blocks) == 5 and [m.sequence for m in blocks] == list(range(first, first + 5))


# -- sessions and namespaces ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def rig1_session(tmp_path_factory):
    folder = tmp_path_factory.mktemp("rig1")
    path = folder / "rig1.mcap"
    # Every topic, the tip motion sampled (the horn's stream for a measured or external drive) among them.
    proc = granchain("run", "paper-3", "--duration", "2e-4", "--namespace", "/rig1", "--record", str(path),
                     "--record-all", "--out", str(folder / "rig1.npz"), "--", "--ros-args", "-p",
                     "publish:=samples")  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    return path, np.load(folder / "rig1.npz")


def test_a_session_recorded_in_rig1_replays_into_a_run_in_rig2(rig1_session, tmp_path):
    path, recorded = rig1_session
    summary = inspect_session(path)
    assert summary.namespace == "/rig1" and "/rig1/vibrometer/output/velocity" in summary.topics
    out = tmp_path / "rig2.npz"
    proc = granchain("run", "paper-3", "--duration", "2e-4", "--namespace", "/rig2", "--source", f"replay:{path}",
                     "--out", str(out), "--record", str(tmp_path / "rig2.mcap"))  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    np.testing.assert_array_equal(np.load(out)["output"], recorded["output"])
    again = inspect_session(tmp_path / "rig2.mcap")
    assert again.namespace == "/rig2"
    assert again.topics["/rig2/vibrometer/output/velocity"] == summary.topics["/rig1/vibrometer/output/velocity"]
    replayed = tmp_path / "replayed"
    proc = granchain("replay", str(path), "--rate", "0", "--namespace", "/rig2", "--record", str(replayed))
    assert proc.returncode == 0, proc.stderr
    bag = inspect_session(replayed)
    for topic, (type_name, count) in summary.topics.items():
        if topic != "/diagnostics":
            assert bag.topics[topic.replace("/rig1/", "/rig2/")] == (type_name, count), topic


def old_style(source: Path, target: Path) -> None:
    """`source` rewritten as sessions were before namespaces: the granchain record without a namespace."""
    with open(source, "rb") as f, open(target, "wb") as out:
        reader = make_reader(f)
        summary = reader.get_summary()
        writer = Writer(out, compression=CompressionType.NONE)
        writer.start("ros2", "granchain 0.1.0")
        schemas = {i: writer.register_schema(s.name, s.encoding, s.data) for i, s in summary.schemas.items()}
        channels = {i: writer.register_channel(c.topic, c.message_encoding, schemas[c.schema_id],
                                               {"offered_qos_profiles": c.metadata["offered_qos_profiles"]})
                    for i, c in summary.channels.items()}  # fmt: skip
        for record in reader.iter_metadata():
            metadata = dict(record.metadata)
            metadata.pop("namespace", None)
            writer.add_metadata(record.name, metadata)
        for _, channel, message in reader.iter_messages(log_time_order=True):
            writer.add_message(channels[channel.id], message.log_time, message.data, message.publish_time)
        writer.finish()


def test_sessions_recorded_before_namespaces_still_inspect_replay_and_view(tmp_path):
    current = tmp_path / "current.mcap"
    proc = granchain("run", "paper-3", "--duration", "1e-4", "--record", str(current), "--record-all", "--out",
                     str(tmp_path / "a.npz"))  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    old = tmp_path / "old.mcap"
    old_style(current, old)
    summary = inspect_session(old)
    assert summary.namespace == "/" and "/chain/state" in summary.topics and "namespace" not in summary.metadata[
        "granchain"]  # fmt: skip
    inspected = granchain("inspect", str(old))
    assert inspected.returncode == 0 and "/vibrometer/output/velocity" in inspected.stdout
    out = tmp_path / "from_old.npz"
    proc = granchain("run", "paper-3", "--duration", "1e-4", "--namespace", "/rig3", "--source", f"replay:{old}",
                     "--out", str(out))  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    np.testing.assert_array_equal(np.load(out)["output"], np.load(tmp_path / "a.npz")["output"])
    viewed = granchain("view", str(old), "--out", str(tmp_path / "old.rrd"))
    assert viewed.returncode == 0, viewed.stderr
    assert "waveforms/output 10001" in viewed.stdout and "waveforms/input 10001" in viewed.stdout


# -- ROS arguments -----------------------------------------------------------------------------------------
def test_ros_arguments_after_two_dashes_reach_every_node(tmp_path):
    out = tmp_path / "args.npz"
    proc = granchain("run", "paper-3", "--duration", "1e-4", "--out", str(out), "--record", str(tmp_path / "a.mcap"),
                     "--record-all", "--", "--ros-args", "-p", "amplitude:=7.0e-7", "-r",
                     "__ns:=/from_args")  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    # The command line wins over the scene: the generator fired 0.7 um, what simulate gives for that amplitude.
    truth = simulate(load_scene("paper-3", {"duration": 1e-4, "horn.drive.amplitude": 7.0e-7}))
    np.testing.assert_array_equal(np.load(out)["output"], truth.output)
    assert "/from_args/chain/state" in inspect_session(tmp_path / "a.mcap").topics
    bad = granchain("run", "paper-3", "--", "--ros-args", "-p", "broken")
    assert bad.returncode == 2 and bad.stderr.startswith("granchain: option error: --ros-args: rcl cannot parse")
    assert bad.stderr.count("\n") == 1
    for args, expected in ((["simulate", "paper-3", "--", "--ros-args"], "granchain simulate: takes no ROS arguments"),
                           (["run", "paper-3", "--", "-p", "a:=1"], "after -- come ROS arguments"),
                           (["run", "paper-3", "--namespace", "rig 1"], "--namespace = 'rig 1'")):  # fmt: skip
        proc = granchain(*args)
        assert proc.returncode == 2 and expected in proc.stderr and proc.stderr.count("\n") == 1, proc.stderr


def test_use_sim_time_is_settable_either_way():
    import rclpy
    from rclpy.context import Context

    from granchain_ros.nodes.chain import ChainNode
    from granchain_ros.nodes.horn import HornNode

    for args, horn, chain in (([], True, False), (["--ros-args", "-p", "use_sim_time:=false"], False, False),
                              (["--ros-args", "-p", "use_sim_time:=true"], True, True)):  # fmt: skip
        context = Context()
        rclpy.init(context=context, args=args)
        try:
            nodes = [HornNode(context=context), ChainNode(context=context)]
            assert [n.get_parameter("use_sim_time").value for n in nodes] == [horn, chain], args
            for n in nodes:
                n.destroy_node()
        finally:
            rclpy.try_shutdown(context=context)


def test_headers_name_the_measured_point_and_diagnostics_share_one_time_base(rig1_session):
    path, _ = rig1_session
    frames = {topic: {d.header.frame_id for d in decoded(path, topic)} for topic in (
        "/rig1/vibrometer/input/velocity", "/rig1/vibrometer/output/velocity", "/rig1/horn/tip_motion",
        "/rig1/chain/state", "/rig1/spectrum/output", "/rig1/function_generator/burst")}  # fmt: skip
    assert frames == {
        "/rig1/vibrometer/input/velocity": {"horn_tip"},
        "/rig1/vibrometer/output/velocity": {"sphere_3"},
        "/rig1/horn/tip_motion": {"horn_tip"},
        "/rig1/chain/state": {"chain"},
        "/rig1/spectrum/output": {"sphere_3"},
        "/rig1/function_generator/burst": {"horn_tip"},
    }
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        health = [(m.log_time, d) for _, _, m, d in reader.iter_decoded_messages(topics=["/diagnostics"])]
    names = {s.name for _, d in health for s in d.status}
    assert {"/rig1/chain", "/rig1/horn", "/rig1/vibrometer", "/rig1/function_generator"} <= names
    for log_time, d in health:  # every node, sim-time or not, stamps its health with the system clock
        stamp = d.header.stamp.sec * 10**9 + d.header.stamp.nanosec
        assert abs(stamp - log_time) < 3600 * 10**9, [s.name for s in d.status]  # wall time (~1.7e18 ns), not sim time


def test_graph_sees_a_namespaced_rig_by_its_full_names(domain, capsys):
    import threading

    import rclpy
    import yaml
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor

    from granchain_ros.cli import main
    from granchain_ros.nodes.function_generator import FunctionGeneratorNode

    context = Context()
    rclpy.init(context=context, args=["--ros-args", "-r", "__ns:=/rig7", "-r", "/clock:=clock"])
    generator = FunctionGeneratorNode(context=context)  # fires at t = 0 by itself: a latched burst
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(generator)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        deadline = time.monotonic() + 60.0  # listed again until the node shows (one listing: 3-6 s of discovery)
        while True:
            assert main(["graph", "list"]) == 0
            out = capsys.readouterr().out
            if "  /rig7/function_generator\n" in out or time.monotonic() > deadline:
                break
        assert "  /rig7/function_generator\n" in out and "/rig7/function_generator/burst" in out
        # --wait 30: each command is a new participant; it answers as soon as discovery completes
        assert main(["graph", "echo", "/rig7/function_generator/burst", "--count", "1", "--wait", "30"]) == 0
        burst = [m for m in yaml.safe_load_all(capsys.readouterr().out) if m][0]
        assert burst["header"]["frame_id"] == "horn_tip" and burst["frequency"] == 73000.0
        assert main(["graph", "params", "/rig7/function_generator", "--wait", "30"]) == 0
        lines = {line.split()[0]: line for line in capsys.readouterr().out.splitlines()[1:]}
        assert "= True" in lines["autostart"] and "read-only" in lines["autostart"]
    finally:
        executor.shutdown()
        spinner.join(timeout=5)
        generator.destroy_node()
        rclpy.try_shutdown(context=context)
