"""The whole rig as one node graph in one process: `granchain run`.

One process, one single-threaded executor: the graph is a pipeline (function generator ->
horn -> chain -> vibrometer -> spectrum) with flow control through /clock, so a second
thread would only add locking; and in one process the tip motion reaches the chain without
leaving the machine's memory. Each node is also its own console entry point, so the same
graph can run as separate processes (or with a real instrument in place of one node).

Which nodes a run needs, and with which parameters, is the table in nodes/rig.py; this module is
the driver that starts them, spins the graph until the record is in, drains the readers and
collects the channels (`run_graph`), in the private session of nodes/session.py.

A run in a namespace (`namespace`, or `-r __ns:=NS` among `ros_arguments`) moves every node
and topic of the graph there, with its own clock (`RIG_REMAPS`); the instrument nodes are
managed nodes whose lifecycle transitions the run drives (configure, activate; deactivate and
cleanup at the end), a failed one stopping the run with its name and reason in `errors`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from granchain_msgs.msg import Spectrum, WaveformBlock
from rclpy.node import Node
from rclpy.parameter import Parameter

from ..instruments.lab import LabConfig
from ..io.records import INSTRUMENTS_METADATA
from ..physics.scene import Scene
from .common import (
    DIAGNOSTICS_TOPIC,
    PRIVATE_NODE_OPTIONS,
    STRICT_PARAMETERS,
    GranchainNode,
    ManagedNode,
    reader_qos,
    unheard,
)
from .convert import from_field, seconds
from .function_generator import FunctionGeneratorNode
from .rig import Expected, RigNode, SourceRig, recorder_node, source_rig, spectrum_node, twin_node, visualiser_node
from .session import RosSession, rig_arguments, ros_session
from .sources import ReplayNode
from .spectrum import SPECTRUM_TOPIC, SpectrumNode
from .twin import TwinNode
from .vibrometer import CHANNELS, channel_topic

#: Wall-clock seconds the graph may go without progress before `run_graph` gives up.
STALL_TIMEOUT = 30.0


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
    twin_residual: np.ndarray | None = None  # m/s, the twin's residual from its t = 0 (assimilating: on the forecast)
    twin_rate: float = 0.0  # Hz, its rate (the measured output's)
    twin_change_at: float | None = None  # s from the twin's t = 0, where its change flag rose (assimilating)

    def save_npz(self, path: str) -> None:
        """Write t, input, output [SI units] and the scene YAML, atomically (exactly `path`, see `outputs`)."""
        from ..base.outputs import atomic_output

        with atomic_output(path) as f:
            np.savez(f, t=self.t, input=self.input, output=self.output, scene=np.array(self.scene.to_yaml()))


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
    foxglove: dict | None = None,
    twin_parameters: dict | None = None,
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
    verlet scene) adds the twin node (nodes/twin.py), driven by the input channel, with its other
    `twin_parameters` (assimilate, members, ...); its residual is in the result, its scene in the
    recording. `foxglove` ({"host", "port", "wait", "announce"}) adds the Foxglove bridge
    (nodes/foxglove.py) on the graph's topics; with "wait" the burst is fired once a client subscribed.
    """
    run = _Run(scene, private=not discoverable)  # private: none of the interfaces only other processes use
    arguments = rig_arguments(namespace, ros_arguments)
    with ros_session(discoverable, log_level, arguments) as session:
        run.session = session
        try:
            run.start_readers(
                recorder_node(record, scene.to_yaml(), overwrite, record_topics, compression) if record else None,
                visualiser_node(rerun) if rerun else None,
                foxglove,
            )
            if run.start_rig(source_rig(scene, source, sensitivity, instruments), twin, twin_parameters):
                run.spin(progress)
            run.drain(instruments)
        except KeyboardInterrupt:
            run.interrupted = True
        finally:
            run.stop()
            if run.foxglove is not None:
                run.foxglove.close()
    return run.result(namespace)


class _Run:
    """One run of the graph: its nodes by name, the collector, the phases' marks; `run_graph` drives it."""

    def __init__(self, scene: Scene, private: bool) -> None:
        self.scene, self.private = scene, private
        self.started = time.perf_counter()
        self.marks = {"start": self.started}  # when each phase ended (perf_counter), for `RunResult.phases`
        self.session: RosSession | None = None
        self.interrupted = False
        self.collector: Collector | None = None
        self.nodes: dict[str, Node] = {}
        self.managed: list[ManagedNode] = []  # driven through their lifecycle, in this order
        self.instrument_nodes: list[ManagedNode] = []  # nodes on real instruments: a fault of theirs stops the run
        self.expected = Expected(0, None, [])
        self.foxglove_wait = False  # hold the burst until a Foxglove client subscribed
        self.foxglove = None  # the Foxglove bridge (nodes/foxglove.py), its readers on the collector

    def add(self, rig_node: RigNode) -> Node:
        node = self.session.add(rig_node.build(self.session.context, self.private))
        self.nodes[rig_node.name] = node
        if rig_node.managed:
            self.managed.append(node)
        if rig_node.instrument:
            self.instrument_nodes.append(node)
        return node

    def start_readers(self, recorder: RigNode | None, visualiser: RigNode | None, foxglove: dict | None) -> None:
        """The recorder first, so that it hears every message the others publish; the collector; the visualiser;
        the Foxglove bridge."""
        if recorder is not None:
            self.add(recorder)
        self.collector = self.session.add(Collector(context=self.session.context, private=self.private))
        if visualiser is not None:
            self.add(visualiser).describe(self.scene.name, self.scene.spheres)
        if foxglove is not None:
            from .foxglove import FoxgloveBridge
            from .recorder import GRAPH_TOPICS

            self.foxglove_wait = bool(foxglove.get("wait"))
            self.foxglove = FoxgloveBridge(self.collector, dict(GRAPH_TOPICS), host=foxglove["host"],
                                           port=foxglove["port"], announce=foxglove.get("announce"))  # fmt: skip

    def start_rig(self, rig: SourceRig, twin: Scene | None, twin_parameters: dict | None = None) -> bool:
        """Make the source's nodes, the spectrum and the twin; take the managed nodes through configure and
        activate; fire the drive. False when a transition failed (it is in `errors`)."""
        scene = self.scene
        for rig_node in reversed(rig.nodes):  # downstream first: each node's readers are there before it
            self.add(rig_node)
        self.expected = rig.expected(self.nodes)
        self.add(spectrum_node(scene, self.expected))
        if twin is not None:
            node = self.add(twin_node(twin, twin_parameters))
            node.stop_event = self.session.stop  # Ctrl-C stops its feeding between slices (nodes/twin.py)
            built = node.params
            if "recorder" in self.nodes:  # the recording holds the twin's scene, its provenance, how it ran
                from .twin import ENSEMBLE_PARAMETERS, twin_metadata

                ran = {"assimilate": built.assimilate}  # as the node took them (-p twin:members:=... included)
                ran.update({k: getattr(built, k) for k in ENSEMBLE_PARAMETERS} if built.assimilate else {})
                self.nodes["recorder"].add_metadata("granchain_twin", twin_metadata(twin, ran))
        unknown_parameters(list(self.nodes.values()))  # every node is there: what none of them has is said now
        started_ok = _drive(self.managed, ("configure", "activate"), self.collector.errors)
        generator = self.nodes.get("function_generator")
        if started_ok and self.foxglove_wait:
            from .foxglove import wait_for_client

            wait_for_client(self.foxglove, self.session.executor, self.session.stop)
        if started_ok and generator is not None and not self.session.stop.is_set():
            generator.fire(0.0)
        self.marks["fired"] = time.perf_counter()
        return started_ok

    def spin(self, progress: Callable[[float], None] | None) -> None:
        """Spin until the record and its spectrum are in, a replay is done, the chain fails, an instrument faults,
        the graph stalls or a signal stops it."""
        session, collector, expected = self.session, self.collector, self.expected
        executor = session.executor
        chain, replay, spectrum = self.nodes.get("chain"), self.nodes.get("replay"), self.nodes["spectrum"]
        last_progress, last_count = time.perf_counter(), -1
        while not session.stop.is_set():
            executor.spin_once(timeout_sec=0.05)
            count = min(collector.channels[c].count for c in expected.channels)
            if count != last_count:
                last_count, last_progress = count, time.perf_counter()
                if progress is not None:
                    progress(min(1.0, count / expected.samples))
            if replay is not None:
                if replay.done and _took_every_block(collector, replay, spectrum, executor):
                    break
            elif count >= expected.samples and collector.spectra:
                self.marks["collected"] = time.perf_counter()
                break
            if chain is not None and chain.done and chain.health[0] == DiagnosticStatus.ERROR:
                break
            if self._instrument_fault():
                break
            if time.perf_counter() - last_progress > STALL_TIMEOUT:
                collector.errors.setdefault("run", f"no progress for {STALL_TIMEOUT:.0f} s; stopping")
                break

    def _instrument_fault(self) -> bool:
        """Whether a node on a real instrument has faulted (its fault then in `errors`)."""
        faults = {n.get_fully_qualified_name(): n.fault for n in self.instrument_nodes if n.fault is not None}
        if not faults:
            return False
        for name, fault in faults.items():
            self.collector.errors.setdefault(name, fault)
        deadline = time.perf_counter() + 0.3  # let the recorder take the last health reports
        while time.perf_counter() < deadline:
            self.session.executor.spin_once(timeout_sec=0.01)
        return True

    def drain(self, instruments: LabConfig | None) -> None:
        """Let the recorder, the visualiser and the twin take what is still queued; the instruments' record."""
        self.interrupted = self.session.stop.is_set()
        executor, collector = self.session.executor, self.collector
        recorder, viewer, twin = self.nodes.get("recorder"), self.nodes.get("visualiser"), self.nodes.get("twin")
        # Recorder and visualiser are served by the same executor: let them take what is still queued
        # (after an interruption too, briefly: what the run returns is in the recording as well).
        output, spectra = collector.channels["output"].next_sequence, len(collector.spectra)
        counts = [node.count for node in (recorder, viewer) if node is not None]
        deadline = time.perf_counter() + (0.5 if self.interrupted else 2.0)
        while time.perf_counter() < deadline and any(
            count(channel_topic("output")) < output or count(SPECTRUM_TOPIC) < spectra for count in counts
        ):
            executor.spin_once(timeout_sec=0.05)
        generator = self.nodes.get("function_generator")
        if recorder is not None and instruments is not None and generator is not None:
            recorder.add_metadata(INSTRUMENTS_METADATA, _instruments_record(instruments, generator))
        if twin is not None:  # the twin takes every block the collector took (bounded)
            _twin_caught_up(twin, collector, executor, 0.5 if self.interrupted else 10.0)
            _readers_took_twin([r for r in (recorder, viewer) if r is not None], twin, executor)
        if viewer is not None:
            viewer.drain()

    def stop(self) -> None:
        """The run drives the transitions back too: the instruments to their safe state, then closed."""
        for node in reversed(self.managed):
            if node.lifecycle_state == "active":
                node.drive("deactivate")
            if node.lifecycle_state == "inactive":
                node.drive("cleanup")

    def result(self, namespace: str) -> RunResult:
        """The channels (gaps as NaN), the last spectrum, the errors and the phases' times."""
        collector, twin = self.collector, self.nodes.get("twin")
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
            scene=self.scene,
            t=t,
            input=data["input"][:n] if len(data["input"]) else np.zeros(0),
            output=data["output"][:n],
            spectrum=collector.spectra[-1] if collector is not None and collector.spectra else None,
            gaps=gaps,
            errors=errors,
            interrupted=self.interrupted,
            wall_time=time.perf_counter() - self.started,
            missing_samples={c: ch.missing_samples for c, ch in channels.items()},
            namespace=namespace,
            phases=_phases(self.marks, time.perf_counter()),
            twin_residual_rms=twin.residual_rms if twin is not None else None,
            twin_output_rms=twin.output_rms if twin is not None else None,
            twin_samples=twin.residual_count if twin is not None else 0,
            twin_residual=twin.residual if twin is not None else None,
            twin_rate=twin.measured_rate if twin is not None else 0.0,
            twin_change_at=twin.flagged_at if twin is not None else None,
        )


def unknown_parameters(nodes: Sequence[Node]) -> None:
    """The ROS arguments of `granchain run` reach every node of its one process, so a parameter is unknown when no
    node that got it has it (`-p bitz:=12`, a typo in a params file): one WARN line for each, naming the nearest
    parameter of the nodes that got it (`the nearest is vibrometer's bits`); with `strict_parameters:=true` a
    ParameterError instead. A node executable checks its own (`GranchainNode._unknown_parameters`)."""
    import difflib

    from rclpy.logging import get_logger

    from ..base.errors import ParameterError

    checked = [n for n in nodes if isinstance(n, GranchainNode)]
    strict = any([node.strict_parameters() for node in checked])  # (each node's value checked)
    unknown: dict[str, tuple[Any, list[GranchainNode]]] = {}
    taken: set[str] = set()
    for node in checked:
        missing = node.unknown_parameters()
        taken.update(n for n in node.given_parameters() if n not in missing)
        for name, value in missing.items():
            unknown.setdefault(name, (value, []))[1].append(node)
    for name in sorted(set(unknown) - taken):
        value, got = unknown[name]
        owners = {spec: node.get_name() for node in reversed(got) for spec in node.parameter_names()}
        nearest = difflib.get_close_matches(name, list(owners), n=1, cutoff=0.0)
        hint = f"the nearest is {owners[nearest[0]]}'s {nearest[0]}" if nearest else "they have none"
        if strict:
            raise ParameterError(name, value, f"is not a parameter of any node of the graph ({hint}); "
                                 f"{STRICT_PARAMETERS} is true")  # fmt: skip
        get_logger("run").warning(f"unknown parameter {name} is ignored: no node of the graph has it ({hint}); "
                                  f"-p {STRICT_PARAMETERS}:=true refuses it instead")  # fmt: skip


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
    from .twin import TWIN_PUBLISHED

    deadline = time.perf_counter() + 2.0
    while time.perf_counter() < deadline and any(
        r.count(topic) < twin.published[key] for r in readers for key, topic in TWIN_PUBLISHED.items()
    ):
        executor.spin_once(timeout_sec=0.02)
    if twin.flagged_at is not None:  # let the recorder take the twin's change report (/diagnostics WARN) too
        deadline = time.perf_counter() + 0.3
        while time.perf_counter() < deadline:
            executor.spin_once(timeout_sec=0.01)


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
