"""The whole rig as one node graph in one process: `granchain run`.

One process, one single-threaded executor: the graph is a pipeline (function generator ->
horn -> chain -> vibrometer -> spectrum) with flow control through /clock, so a second
thread would only add locking; and in one process the tip motion reaches the chain without
leaving the machine's memory. Each node is also its own console entry point, so the same
graph can run as separate processes (or with a real instrument in place of one node).

A run in a namespace (`namespace`, or `-r __ns:=NS` among `ros_arguments`) moves every node
and topic of the graph there, with its own clock (`RIG_REMAPS`); the instrument nodes are
managed nodes whose lifecycle transitions the run drives (configure, activate; deactivate and
cleanup at the end), a failed one stopping the run with its name and reason in `errors`.
"""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from granchain_msgs.msg import Spectrum, WaveformBlock
from rclpy.context import Context
from rclpy.duration import Duration
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.signals import SignalHandlerOptions

from ..instruments.lab import LabConfig, section_yaml
from ..io.records import INSTRUMENTS_METADATA
from ..physics.scene import Scene
from ..physics.simulate import BLOCK_STEPS
from .chain import ChainNode
from .common import DIAGNOSTICS_TOPIC, PRIVATE_NODE_OPTIONS, RIG_REMAPS, ManagedNode, reader_qos, unheard
from .convert import from_field, seconds
from .function_generator import FunctionGeneratorNode
from .horn import HornNode
from .recorder import RecorderNode
from .sources import FileSourceNode, ReplayNode
from .spectrum import SPECTRUM_TOPIC, SpectrumNode
from .twin import TwinNode
from .vibrometer import CHANNELS, VibrometerNode, channel_topic
from .visualiser import VisualiserNode

#: Wall-clock seconds the graph may go without progress before `run_graph` gives up.
STALL_TIMEOUT = 30.0
#: Wall-clock seconds a finished source waits for readers in other processes to acknowledge its messages.
DELIVERY_TIMEOUT = 10.0


def vibrometer_samples(scene: Scene) -> tuple[int, float]:
    """(samples per channel, sample rate [Hz]) the vibrometer produces for a whole run."""
    chain_samples = scene.time_grid().samples
    rate = scene.vibrometer.sample_rate or scene.output_rate
    decimation = int(round(scene.output_rate / rate))
    return -(-chain_samples // decimation), scene.output_rate / decimation


def node_parameters(scene: Scene) -> dict[str, list[Parameter]]:
    """Parameters of each node for a scene (what a params file for the graph would hold)."""
    v = scene.vibrometer
    samples, rate = vibrometer_samples(scene)
    return {
        "function_generator": [
            Parameter("frequency", value=scene.drive.frequency),
            Parameter("cycles", value=scene.drive.cycles),
            Parameter("amplitude", value=scene.drive.amplitude),
            Parameter("fire_at", value=-1.0),  # fired by run_graph once the graph is connected
        ],
        "horn": [
            Parameter("resonance", value=scene.has("horn_resonance")),
            Parameter("q_factor", value=scene.q_factor if scene.has("horn_resonance") else 40.0),
            Parameter("resonance_frequency", value=scene.resonance_frequency),
            Parameter("time_step", value=scene.time_grid().dt),
            Parameter("block_steps", value=BLOCK_STEPS),
            Parameter("duration", value=scene.duration),
        ],
        "chain": [Parameter("scene_yaml", value=scene.to_yaml())],
        "vibrometer": [
            Parameter("sample_rate", value=v.sample_rate or 0.0),
            Parameter("bandwidth", value=v.bandwidth or 0.0),
            Parameter("noise", value=v.noise_floor is not None),
            Parameter("noise_floor", value=v.noise_floor or 0.0),
            Parameter("seed", value=v.seed),
            Parameter("range", value=v.range or 2.0),
            Parameter("bits", value=v.bits or 0),
        ],
        "spectrum": [
            Parameter("window", value=samples / rate),
            Parameter("drive_frequency", value=scene.drive.frequency),
        ],
    }


@dataclass
class Channel:
    chunks: list[np.ndarray] = field(default_factory=list)
    start: float | None = None
    sample_rate: float = 0.0
    count: int = 0  # samples, the NaN put in for missing blocks included
    blocks: int = 0  # blocks received
    next_sequence: int = 0
    gaps: int = 0  # blocks missing (sequence numbers skipped)
    missing_samples: int = 0  # samples set to NaN where blocks were missing
    source: str = ""
    target: str = ""


class Collector(Node):
    """Listens to the vibrometer channels, the output spectrum and /diagnostics (of its own rig) for `run_graph`.

    A gap in a channel (a block missing: its sequence number skipped) is never closed up: the
    samples it held are NaN, as many as the next block's stamp says are missing, and counted.
    """

    def __init__(self, private: bool = False, **kwargs: object) -> None:
        options = PRIVATE_NODE_OPTIONS if private else {}
        super().__init__("run_collector", parameter_overrides=[Parameter("use_sim_time", value=not private)],
                         **options, **kwargs)  # fmt: skip
        if private:
            unheard(self)
        self.channels = {c: Channel() for c in CHANNELS}
        self.spectra: list[Spectrum] = []
        self.errors: dict[str, str] = {}
        for c in CHANNELS:
            self.create_subscription(WaveformBlock, channel_topic(c), self._receiver(c), reader_qos())
        self.create_subscription(Spectrum, SPECTRUM_TOPIC, self.spectra.append, reader_qos())
        self.create_subscription(DiagnosticArray, DIAGNOSTICS_TOPIC, self._on_diagnostics, 50)

    def _receiver(self, name: str) -> Callable[[WaveformBlock], None]:
        channel = self.channels[name]

        def receive(msg: WaveformBlock) -> None:
            start = seconds(msg.header.stamp)
            if channel.start is None:
                channel.start, channel.sample_rate = start, msg.sample_rate
                channel.source, channel.target = msg.source, msg.target
            if msg.sequence != channel.next_sequence:
                channel.gaps += max(0, msg.sequence - channel.next_sequence)
                missing = int(round((start - channel.start) * channel.sample_rate)) - channel.count
                if channel.blocks and missing > 0:
                    channel.chunks.append(np.full(missing, np.nan))
                    channel.count += missing
                    channel.missing_samples += missing
            channel.next_sequence = msg.sequence + 1
            samples = from_field(msg.samples).copy()
            channel.chunks.append(samples)
            channel.count += len(samples)
            channel.blocks += 1

        return receive

    def _on_diagnostics(self, msg: DiagnosticArray) -> None:
        namespace = self.get_namespace()
        for status in msg.status:
            node_namespace = status.name.rsplit("/", 1)[0] or "/"
            if status.level == DiagnosticStatus.ERROR and node_namespace == namespace:  # this rig's nodes only
                self.errors[status.name] = status.message


@dataclass
class RunResult:
    scene: Scene
    t: np.ndarray  # s
    input: np.ndarray  # m/s, horn tip velocity as measured
    output: np.ndarray  # m/s, last-sphere velocity as measured
    spectrum: Spectrum | None
    gaps: dict[str, int]  # blocks missing per channel
    errors: dict[str, str]
    interrupted: bool
    wall_time: float  # s
    missing_samples: dict[str, int] = field(default_factory=dict)  # per channel: samples that are NaN (gaps)
    namespace: str = "/"
    #: Wall seconds [s] of each part of the run: "start" (nodes made and taken through their transitions, up to the
    #: fire), "run" (to the last block and the spectrum collected), "end" (the rest: draining, teardown).
    phases: dict[str, float] = field(default_factory=dict)
    twin_residual_rms: float | None = None  # m/s, rms of measured - twin output (with a twin)
    twin_output_rms: float | None = None  # m/s, rms of the measured output over the same samples
    twin_samples: int = 0  # residual samples compared

    def save_npz(self, path: str) -> None:
        """Write t, input, output [SI units] and the scene YAML, atomically (exactly `path`, see `outputs`)."""
        from ..base.outputs import atomic_output

        with atomic_output(path) as f:
            np.savez(f, t=self.t, input=self.input, output=self.output, scene=np.array(self.scene.to_yaml()))


def _restore_env(name: str, value: str | None) -> None:
    if value is None:
        os.environ.pop(name, None)
    else:
        os.environ[name] = value


class _RosSession:
    """One private rclpy context with a single-threaded executor, its nodes and a stop flag."""

    def __init__(self, context: Context, executor: SingleThreadedExecutor, stop: threading.Event) -> None:
        self.context, self.executor, self.stop = context, executor, stop
        self.nodes: list[Node] = []

    def add(self, node: Node) -> Node:
        self.nodes.append(node)
        self.executor.add_node(node)
        return node


def rig_arguments(namespace: str = "/", ros_arguments: Sequence[str] = ()) -> list[str]:
    """The ROS arguments of a rig in this process: its namespace, its own clock (`RIG_REMAPS`), the user's.

    `ros_arguments` are what follows `--ros-args` on a node's command line (`-p name:=value`,
    `-r from:=to`, `--params-file FILE`, `--log-level LEVEL`), with or without `--ros-args`
    before them; they come last, so they win.
    """
    from rclpy.exceptions import InvalidNamespaceException
    from rclpy.validate_namespace import validate_namespace

    from ..base.errors import OptionError

    try:
        validate_namespace(namespace)
    except InvalidNamespaceException as exc:
        raise OptionError("--namespace", namespace, str(exc).splitlines()[0]) from None
    arguments = ["--ros-args", *RIG_REMAPS]
    if namespace != "/":
        arguments += ["-r", f"__ns:={namespace}"]
    user = list(ros_arguments)
    if user and user[0] != "--ros-args":
        user.insert(0, "--ros-args")
    return arguments + user


@contextmanager
def _stderr_kept_back() -> Iterator[None]:
    """Inside the block, what is written to file descriptor 2 is dropped when the block raises, kept otherwise."""
    import sys
    import tempfile

    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as held:
        os.dup2(held.fileno(), 2)
        failed = False
        try:
            yield
        except BaseException:
            failed = True
            raise
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            if not failed:
                held.seek(0)
                text = held.read()
                if text:
                    os.write(2, text)


@contextmanager
def _ros_session(discoverable: bool, log_level: str, arguments: Sequence[str] = ()) -> Iterator[_RosSession]:
    """A context for a graph in this process, torn down however the block ends.

    Unless `discoverable`, its DDS participant discovers no other process
    (ROS_AUTOMATIC_DISCOVERY_RANGE=OFF for it). `arguments` (ROS arguments, `rig_arguments`)
    apply to every node of the context. rclpy installs no signal handlers: Ctrl-C and
    SIGTERM only set `stop`, which the spin loops check, because an exception raised
    asynchronously inside rclpy's C++ (taking a message) would surface as a RuntimeError.
    A ROS argument that rcl cannot parse is an `OptionError`.
    """
    from ..base.env import set_environment_defaults
    from ..base.errors import OptionError

    set_environment_defaults()
    context = Context()
    saved_range = os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE")
    if not discoverable:
        os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "OFF"
    stop = threading.Event()
    previous = {}
    try:
        try:
            with _stderr_kept_back():  # rcl logs its own refusal first: the one line below says it
                rclpy.init(context=context, args=["granchain", "--ros-args", "--log-level", log_level, *arguments],
                           signal_handler_options=SignalHandlerOptions.NO)  # fmt: skip
        except RuntimeError as exc:
            reason = str(exc).split(", at ")[0].removeprefix("failed to initialize rcl: ")
            raise OptionError(f"--ros-args: rcl cannot parse them: {reason}") from None
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                previous[sig] = signal.signal(sig, lambda signum, frame: stop.set())
        session = _RosSession(context, SingleThreadedExecutor(context=context), stop)
        try:
            yield session
        finally:
            for node in session.nodes:
                session.executor.remove_node(node)
                node.destroy_node()
            session.executor.shutdown()
            rclpy.try_shutdown(context=context)
    finally:
        _restore_env("ROS_AUTOMATIC_DISCOVERY_RANGE", saved_range)
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def _recorder(
    context: Context,
    path: str,
    scene_yaml: str,
    overwrite: bool = False,
    topics: Sequence[str] = (),
    compression: str = "none",
    private: bool = False,
) -> RecorderNode:
    extra = [Parameter("topics", value=list(topics))] if topics else []
    return RecorderNode(context=context, private=private, parameter_overrides=[
        Parameter("path", value=str(path)), Parameter("scene_yaml", value=scene_yaml),
        Parameter("overwrite", value=bool(overwrite)), Parameter("compression", value=compression),
        *extra])  # fmt: skip


def _drive(nodes: list[ManagedNode], transitions: Sequence[str], errors: dict[str, str]) -> bool:
    """Take each transition on each managed node, in order; the first that fails goes into `errors` (False)."""
    for transition in transitions:
        for node in nodes:
            reason = node.drive(transition)
            if reason is not None:
                errors[node.get_fully_qualified_name()] = f"transition {transition} failed: {reason}"
                return False
    return True


def run_graph(
    scene: Scene,
    progress: Callable[[float], None] | None = None,
    log_level: str = "warn",
    discoverable: bool = False,
    record: str | None = None,
    source: tuple[str, str] | None = None,
    sensitivity: float | None = None,
    instruments: LabConfig | None = None,
    rerun: dict | None = None,
    namespace: str = "/",
    ros_arguments: Sequence[str] = (),
    overwrite: bool = False,
    record_topics: Sequence[str] = (),
    compression: str = "none",
    twin: Scene | None = None,
) -> RunResult:
    """Start the node graph for `scene`, run it until the scene's duration is simulated, return the channels.

    Ctrl-C stops it cleanly; what arrived so far is returned with `interrupted` set. Unless
    `discoverable`, the graph's DDS participant discovers no other process
    (ROS_AUTOMATIC_DISCOVERY_RANGE=OFF for it), so two runs on one machine never mix their
    streams; with `discoverable` it follows the environment (LOCALHOST by default), and
    `namespace` keeps two discoverable runs apart (each with its own topics and clock).
    `ros_arguments` (`-p name:=value`, `-r from:=to`, `--params-file FILE`, ...) apply to every
    node and win over the scene's values. With `record`, a recorder node writes the topics of
    the graph a lab keeps to that session (`recorder.KEPT_TOPICS`, or `record_topics`, e.g.
    `recorder.GRAPH_TOPICS` for everything at full rate; NAME.mcap one file, another new name a
    bag folder; an existing one is refused unless `overwrite`; chunks compressed with
    `compression`: none, zstd or lz4), finished however the run ends. `source` ("file", PATH)
    or ("replay", SESSION) replaces the virtual rig (function generator, horn, chain,
    vibrometer) by a vibrometer export or a recorded session on the same topics; the spectrum
    node, collector and recorder stay. `instruments` (a lab.yaml) puts real instruments behind
    the same nodes: its function generator behind the function_generator node, its digitizer
    behind the vibrometer node (which then replaces horn, chain and virtual vibrometer). The
    run drives the managed nodes' lifecycle transitions; a failed one, or an instrument fault,
    stops the run and is in `errors`; the recording keeps what arrived before it. A gap in a
    channel is in `gaps` and `errors`, its samples NaN (`missing_samples`). `rerun`
    (visualiser parameters: rrd, spawn, connect, exaggeration) adds the visualiser node. `twin` (a
    verlet scene) adds the twin node (nodes/twin.py), driven by the input channel; its residual rms
    is in the result.
    """
    started = time.perf_counter()
    marks = {"start": started}  # when each phase ended (perf_counter), for `RunResult.phases`
    params = node_parameters(scene)
    interrupted = False
    collector = twin_node = None
    arguments = rig_arguments(namespace, ros_arguments)
    with _ros_session(discoverable, log_level, arguments) as session:
        context, executor = session.context, session.executor
        private = not discoverable  # no other process can reach the nodes: none of the interfaces only they use
        node = {"context": context, "private": private}
        managed: list[ManagedNode] = []  # driven through their lifecycle, in this order
        try:
            # The recorder first, so that it hears every message the others publish.
            recorder = (session.add(_recorder(context, record, scene.to_yaml(), overwrite, record_topics, compression,
                                              private)) if record else None)  # fmt: skip
            collector = session.add(Collector(**node))
            viewer = None
            if rerun:
                viewer = session.add(VisualiserNode(**node, parameter_overrides=[
                    Parameter(k, value=v) for k, v in rerun.items()]))  # fmt: skip
                viewer.describe(scene.name, scene.spheres)
            spectrum_params = list(params["spectrum"])
            chain = None
            replay = None
            lab_fg = instruments.function_generator if instruments is not None else None
            lab_dig = instruments.digitizer if instruments is not None else None
            instrument_nodes: list = []  # nodes on real instruments: a fault of theirs stops the run
            manual = [Parameter("autostart", value=False)]  # the run drives the transitions
            if lab_dig is not None and source is not None:
                raise ValueError("a digitizer in the lab file and a source cannot both feed the vibrometer topics")
            if lab_dig is not None:
                vibrometer = session.add(VibrometerNode(**node, parameter_overrides=[
                    Parameter("backend", value="visa"), Parameter("instrument_yaml", value=section_yaml(lab_dig)),
                    Parameter("scene_yaml", value=scene.to_yaml()), Parameter("records", value=1),
                    Parameter("output_target", value=f"sphere_{scene.spheres}"), *manual]))  # fmt: skip
                instrument_nodes.append(vibrometer)
                managed.append(vibrometer)
                expected, rate, channels = lab_dig.points, lab_dig.sample_rate, list(lab_dig.channels)
            elif source is None:
                expected, rate = vibrometer_samples(scene)
                channels = list(CHANNELS)
                managed.append(session.add(VibrometerNode(**node, parameter_overrides=params["vibrometer"] + manual)))
                chain = session.add(ChainNode(**node, parameter_overrides=params["chain"]))
                session.add(HornNode(**node, parameter_overrides=params["horn"]))
            elif source[0] == "file":
                file_source = session.add(FileSourceNode(**node, parameter_overrides=[
                    Parameter("path", value=source[1]), Parameter("sensitivity", value=float(sensitivity or 0.0)),
                    Parameter("output_target", value=f"sphere_{scene.spheres}")]))  # fmt: skip
                export = file_source.export
                expected, rate, channels = export.samples, export.sample_rate, list(export.channels)
            elif source[0] == "replay":
                replay_params = [Parameter("path", value=source[1]), Parameter("rate", value=0.0)]
                replay = session.add(ReplayNode(topics=[channel_topic(c) for c in CHANNELS], log_skipped=False,
                                                **node, parameter_overrides=replay_params))  # fmt: skip
                samples = replay.channel_samples()
                if not samples:
                    from ..base.errors import FileError

                    raise FileError(f"{source[1]}: holds no vibrometer channel to replay (vibrometer/input/velocity, "
                                    "vibrometer/output/velocity)")  # fmt: skip
                channels, expected = list(samples), min(samples.values())
                rate = replay.sample_rate(channels[-1])  # the spectrum covers the whole replayed record
            else:
                raise ValueError(f"unknown source {source[0]!r}: file or replay")
            generator = None
            if source is None:  # a drive: for the simulated rig, or for the lab's
                generator_params = params["function_generator"] + manual
                if lab_fg is not None:
                    generator_params += [Parameter("backend", value="visa"),
                                         Parameter("instrument_yaml", value=section_yaml(lab_fg))]  # fmt: skip
                generator = session.add(FunctionGeneratorNode(**node, parameter_overrides=generator_params))
                managed.append(generator)
                if lab_fg is not None:
                    instrument_nodes.append(generator)
            if rate is not None:
                spectrum_params = [p for p in spectrum_params if p.name != "window"] + [
                    Parameter("window", value=expected / rate)
                ]
            spectrum = session.add(SpectrumNode(**node, parameter_overrides=spectrum_params))
            if twin is not None:
                twin_node = session.add(TwinNode(**node, parameter_overrides=[
                    Parameter("scene_yaml", value=twin.to_yaml())]))  # fmt: skip
            started_ok = _drive(managed, ("configure", "activate"), collector.errors)
            if started_ok and generator is not None:
                generator.fire(0.0)
            marks["fired"] = time.perf_counter()
            last_progress, last_count = time.perf_counter(), -1
            while started_ok and not session.stop.is_set():
                executor.spin_once(timeout_sec=0.05)
                count = min(collector.channels[c].count for c in channels)
                if count != last_count:
                    last_count, last_progress = count, time.perf_counter()
                    if progress is not None:
                        progress(min(1.0, count / expected))
                if replay is not None:
                    if replay.done and _took_every_block(collector, replay, spectrum, executor):
                        break
                elif count >= expected and collector.spectra:
                    marks["collected"] = time.perf_counter()
                    break
                if chain is not None and chain.done and chain.health[0] == DiagnosticStatus.ERROR:
                    break
                faults = {n.get_fully_qualified_name(): n.fault for n in instrument_nodes if n.fault is not None}
                if faults:
                    for name, fault in faults.items():
                        collector.errors.setdefault(name, fault)
                    deadline = time.perf_counter() + 0.3  # let the recorder take the last health reports
                    while time.perf_counter() < deadline:
                        executor.spin_once(timeout_sec=0.01)
                    break
                if time.perf_counter() - last_progress > STALL_TIMEOUT:
                    collector.errors.setdefault("run", f"no progress for {STALL_TIMEOUT:.0f} s; stopping")
                    break
            interrupted = session.stop.is_set()
            # Recorder and visualiser are served by the same executor: let them take what is still queued
            # (after an interruption too, briefly: what the run returns is in the recording as well).
            output, spectra = collector.channels["output"].next_sequence, len(collector.spectra)
            counts = [node.count for node in (recorder, viewer) if node is not None]
            deadline = time.perf_counter() + (0.5 if interrupted else 2.0)
            while time.perf_counter() < deadline and any(
                count(channel_topic("output")) < output or count(SPECTRUM_TOPIC) < spectra for count in counts
            ):
                executor.spin_once(timeout_sec=0.05)
            if recorder is not None and instruments is not None and generator is not None:
                recorder.add_metadata(INSTRUMENTS_METADATA, _instruments_record(instruments, generator))
            if twin_node is not None:  # the twin takes every block the collector took (bounded)
                _twin_caught_up(twin_node, collector, executor, 0.5 if interrupted else 10.0)
                _readers_took_twin([r for r in (recorder, viewer) if r is not None], twin_node, executor)
            if viewer is not None:
                viewer.drain()
        except KeyboardInterrupt:
            interrupted = True
        finally:
            # The run drives the transitions back too: the instruments to their safe state, then closed.
            for node in reversed(managed):
                if node.lifecycle_state == "active":
                    node.drive("deactivate")
                if node.lifecycle_state == "inactive":
                    node.drive("cleanup")
    channels = collector.channels if collector is not None else {c: Channel() for c in CHANNELS}
    data = {c: np.concatenate(ch.chunks) if ch.chunks else np.zeros(0) for c, ch in channels.items()}
    # A source with only an output channel (a one-column export) leaves `input` empty.
    n = min(len(d) for d in data.values() if len(d)) if any(len(d) for d in data.values()) else 0
    first = channels["output"]
    t = (first.start or 0.0) + np.arange(n) / (first.sample_rate or 1.0)
    errors = dict(collector.errors) if collector is not None else {}
    gaps = {c: ch.gaps for c, ch in channels.items()}
    if any(gaps.values()):
        errors.setdefault("run", "; ".join(
            f"{c}: {ch.gaps} block{'s' * (ch.gaps != 1)} missing ({ch.missing_samples} samples set to NaN)"
            for c, ch in channels.items() if ch.gaps))  # fmt: skip
    return RunResult(
        scene=scene,
        t=t,
        input=data["input"][:n] if len(data["input"]) else np.zeros(0),
        output=data["output"][:n],
        spectrum=collector.spectra[-1] if collector is not None and collector.spectra else None,
        gaps=gaps,
        errors=errors,
        interrupted=interrupted,
        wall_time=time.perf_counter() - started,
        missing_samples={c: ch.missing_samples for c, ch in channels.items()},
        namespace=namespace,
        phases=_phases(marks, time.perf_counter()),
        twin_residual_rms=twin_node.residual_rms if twin_node is not None else None,
        twin_output_rms=twin_node.output_rms if twin_node is not None else None,
        twin_samples=twin_node.residual_count if twin_node is not None else 0,
    )


def _phases(marks: dict[str, float], end: float) -> dict[str, float]:
    """Wall seconds of the run's phases from the times they ended (those not reached are left out)."""
    out, last = {}, marks["start"]
    for name, mark in (("start", "fired"), ("run", "collected")):
        if mark in marks:
            out[name], last = marks[mark] - last, marks[mark]
    out["end"] = end - last
    return out


def _instruments_record(lab: LabConfig, generator: FunctionGeneratorNode) -> dict[str, str]:
    """The session's record of the instruments (`io.records.INSTRUMENTS_METADATA`): the lab file in use and the
    settings the generator was sent, burst by burst."""
    from pathlib import Path

    import yaml

    text = Path(lab.path).read_text() if lab.path and Path(lab.path).is_file() else ""
    return {"lab_path": str(Path(lab.path).resolve()) if lab.path else "", "lab_yaml": text,
            "bursts": yaml.safe_dump(generator.sent, sort_keys=False)}  # fmt: skip


def _twin_caught_up(twin: TwinNode, collector: Collector, executor: object, timeout: float) -> None:
    """Spin until the twin has taken every input and output block the collector has (or `timeout` [s])."""
    deadline = time.perf_counter() + timeout
    while time.perf_counter() < deadline and not twin.done_with(
        collector.channels["input"].next_sequence, collector.channels["output"].next_sequence
    ):
        executor.spin_once(timeout_sec=0.02)


def _readers_took_twin(readers: list, twin: TwinNode, executor: object) -> None:
    """Let the recorder and the visualiser (`readers`: each has `count(topic)`) take the twin's last blocks
    (bounded)."""
    from .twin import RESIDUAL_TOPIC, TWIN_OUTPUT_TOPIC

    deadline = time.perf_counter() + 2.0
    while time.perf_counter() < deadline and any(
        r.count(TWIN_OUTPUT_TOPIC) < twin.published["output"] or r.count(RESIDUAL_TOPIC) < twin.published["residual"]
        for r in readers
    ):
        executor.spin_once(timeout_sec=0.02)


def _took_every_block(collector: Collector, replay: ReplayNode, spectrum: SpectrumNode, executor: object) -> bool:
    """Whether the collector has every replayed block; then (bounded) let the spectrum node take them too."""
    blocks = replay.channel_blocks()
    if any(collector.channels[c].blocks < n for c, n in blocks.items()):
        return False
    deadline = time.perf_counter() + 2.0
    while spectrum.blocks < blocks.get("output", 0) and time.perf_counter() < deadline:
        executor.spin_once(timeout_sec=0.05)
    for _ in range(10):  # the spectrum it published, if any
        executor.spin_once(timeout_sec=0.01)
    return True


def play_source(
    node_factory: Callable[[Context], Node],
    record: str | None = None,
    scene_yaml: str = "",
    discoverable: bool = False,
    log_level: str = "warn",
    namespace: str = "/",
    ros_arguments: Sequence[str] = (),
    overwrite: bool = False,
    compression: str = "none",
) -> tuple[Node, RecorderNode | None, bool]:
    """Run one source node (a replay or a file source) until it is done or Ctrl-C; optionally record.

    Private by default, as `run_graph` is: two sources playing at once (each with its own
    recorder) never mix their streams; with `discoverable` the source feeds nodes in other
    processes on this machine. `namespace` and `ros_arguments` as for `run_graph`; `record`,
    `overwrite` and `compression` as for `run_graph` too: the recorder records what a replay
    republishes (every topic of it), or the rig's topics a lab keeps. Returns (source, recorder, interrupted).
    """
    with _ros_session(discoverable, log_level, rig_arguments(namespace, ros_arguments)) as session:
        # The source first (it publishes only once spun), so the recorder can take the topics it republishes.
        source = node_factory(session.context)
        recorder = None
        if record:
            try:
                recorder = _recorder(session.context, record, scene_yaml, overwrite, getattr(source, "topics", ()),
                                     compression)  # fmt: skip
            except BaseException:
                source.destroy_node()
                raise
            session.add(recorder)
        session.add(source)
        while not session.stop.is_set() and not source.done:
            session.executor.spin_once(timeout_sec=0.01)
        if not session.stop.is_set():
            # Readers in other processes may still be taking large blocks: wait (bounded) until every
            # reliable reader has acknowledged everything, so ending the process loses nothing.
            for publisher in source.publishers:
                publisher.wait_for_all_acked(Duration(seconds=DELIVERY_TIMEOUT))
        if recorder is not None:  # let the recorder take what is still queued (it is served by this executor)
            deadline = time.perf_counter() + DELIVERY_TIMEOUT
            while time.perf_counter() < deadline and not session.stop.is_set() and _recorder_behind(recorder, source):
                session.executor.spin_once(timeout_sec=0.01)
        for _ in range(20):
            session.executor.spin_once(timeout_sec=0.01)
    return source, recorder, session.stop.is_set()


def _recorder_behind(recorder: RecorderNode, source: Node) -> bool:
    """Whether the recorder has not yet written every message a replay published (False for other sources)."""
    published = getattr(source, "published_counts", None)
    if published is None:
        return False
    return any(recorder.count(name) < n for name, n in published().items())
