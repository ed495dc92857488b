"""Sources that stand in for the virtual vibrometer: a vibrometer export file, or a recorded session.

Both publish on the vibrometer's own topics (relative to their namespace), so everything
downstream (spectrum, recorder, viewer) runs unchanged. The file source marks its blocks
`measured`; a replay republishes the recorded messages byte for byte, with their original
relative timing scaled by `rate`, and keeps the rig's clock going.

Replay and namespaces: a session remembers the namespace its rig ran in (`/rig1`; older
sessions and other writers' bags: `/`). Each topic under that namespace is republished under
the replay's own namespace (`/rig1/chain/state` -> `chain/state`), so a session recorded in
/rig1 feeds a rig in /rig2; global topics (/diagnostics, /rosout, /parameter_events, /tf,
/tf_static) stay where they were.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

from granchain_msgs.msg import WaveformBlock
from rclpy.clock import Clock as RosClock
from rclpy.clock import ClockType
from rclpy.duration import Duration
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock

from ..base.errors import ParameterError, SceneError
from ..io.sessions.inspection import inspect_session
from ..io.sessions.reader import Skipped, iter_session_messages
from ..io.vibrometer_files import read_export
from .common import CLOCK_TOPIC, OK, WARN, GranchainNode, clock_qos, spin_node, stream_qos
from .convert import stamp, to_field
from .parameters import Changes, NodeParameters, param
from .recorder import GRAPH_TOPICS, message_class, writer_qos
from .vibrometer import CHANNELS, channel_topic

#: Samples per published block (the virtual vibrometer's blocks are of the same order).
BLOCK_SAMPLES = 65536


def _named(path: str, what: str) -> str:
    """A path parameter must be given: -p path:=FILE."""
    if not path.strip():
        raise ParameterError("path", path, f"must name {what} (-p path:=FILE)")
    return path


class FileSourceParameters(NodeParameters):
    """The file source node's parameters (docs/nodes.md shows them)."""

    path: str = param(
        "",
        "the vibrometer export file (CSV, UFF, WAV, NPZ, MAT, HDF5, Parquet)",
        changes=Changes.NEVER,
        check=lambda value, _: _named(value, "the vibrometer export file"),
    )
    sensitivity: float = param(
        0.0,
        "vibrometer sensitivity when the file holds volts; 0: it holds m/s (WAV needs it)",
        "(m/s)/V",
        0.0,
        1.0e6,
        changes=Changes.NEVER,
    )
    output_target: str = param("last_sphere", "target name of the output channel (e.g. sphere_6)")
    channel: str = param(
        "", 'what a one-channel file is; "": output', choices=("", "input", "output"), changes=Changes.NEVER
    )
    block_samples: int = param(BLOCK_SAMPLES, "samples per published block", "", 1, 10**8, changes=Changes.NEVER)


FILE_SOURCE_PARAMETERS = FileSourceParameters.table


class FileSourceNode(GranchainNode):
    """Publishes a vibrometer export; its parameters are `FILE_SOURCE_PARAMETERS` (the table in docs/nodes.md)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("file_source", sim_time=False, **kwargs)
        self.params = p = self.declare_params(FileSourceParameters)
        path, sensitivity, channel, block = p.path, p.sensitivity, p.channel, p.block_samples
        self.export = read_export(path, sensitivity or None)
        if channel and list(self.export.channels) != [channel]:
            if len(self.export.channels) != 1:
                raise ParameterError("channel", channel, f"{path} holds two channels (input and output) already")
            self.export.channels = {channel: next(iter(self.export.channels.values()))}
        self._block = block
        self._next = 0
        self._publishers_by_channel = {
            c: self.create_publisher(WaveformBlock, channel_topic(c), stream_qos()) for c in self.export.channels
        }
        self._clock_pub = self.create_publisher(Clock, CLOCK_TOPIC, clock_qos())
        self.done = False
        self.create_timer(0.002, self._publish_next, clock=RosClock(clock_type=ClockType.STEADY_TIME))
        self.report(OK, f"{path}: {self.export.samples} samples at {self.export.sample_rate:g} Hz, "
                    f"channels {', '.join(self.export.channels)}")  # fmt: skip

    def _publish_next(self) -> None:
        if self.done:
            return
        e = self.export
        k = self._next
        first = k * self._block
        if first >= e.samples:
            self.done = True
            self.report(OK, "done", blocks=k)
            return
        targets = {"input": "horn_tip", "output": self.params.output_target}
        start = e.start + first / e.sample_rate
        for channel, samples in e.channels.items():
            msg = WaveformBlock(sequence=k, sample_rate=e.sample_rate, quantity="velocity", unit="m/s",
                                source=WaveformBlock.SOURCE_MEASURED, target=targets[channel],
                                samples=to_field(samples[first : first + self._block]))  # fmt: skip
            msg.header.stamp = stamp(start)
            msg.header.frame_id = targets[channel]
            self._publishers_by_channel[channel].publish(msg)
        end = min(e.samples, first + self._block)
        self._clock_pub.publish(Clock(clock=stamp(e.start + end / e.sample_rate)))
        self._next += 1


class ReplayParameters(NodeParameters):
    """The replay node's parameters (docs/nodes.md shows them)."""

    path: str = param(
        "",
        "the session to replay: an .mcap file or a bag folder",
        changes=Changes.NEVER,
        check=lambda value, _: _named(value, "the session file or bag folder to replay"),
    )
    rate: float = param(
        1.0, "replay speed against the recorded timing; 0: as fast as the readers take it", "", 0.0, 1.0e6
    )
    loop: bool = param(False, "start again at the end")


REPLAY_PARAMETERS = ReplayParameters.table

#: Topics ROS keeps global: a replay republishes them where they were, whatever its namespace.
GLOBAL_TOPICS = ("/diagnostics", "/rosout", "/parameter_events", "/tf", "/tf_static")
#: The name the replay gives the rig's clock (relative: NS/clock in a namespace, /clock in the root one).
RIG_CLOCK = "clock"
#: Messages a replay publishes at most per tick of its 1 ms timer.
BATCH = 8


def replayed_name(topic: str, namespace: str) -> str:
    """The name a recorded `topic` is republished under: relative when it was under the session's `namespace`."""
    if topic in GLOBAL_TOPICS:
        return topic
    prefix = namespace.rstrip("/") + "/"
    return topic[len(prefix) :] if topic.startswith(prefix) and len(topic) > len(prefix) else topic


def replay_qos(profiles: list[dict[str, Any]], relative: str) -> QoSProfile:
    """The QoS a topic is republished with: the recorded publishers' (the first one offered), else the graph's own."""
    if not profiles:
        return writer_qos(relative) if relative in GRAPH_TOPICS else QoSProfile(depth=10)
    p = profiles[0]
    history = HistoryPolicy.KEEP_ALL if str(p.get("history", "")).lower() == "keep_all" else HistoryPolicy.KEEP_LAST
    depth = p.get("depth", 10)
    depth = depth if isinstance(depth, int) and 0 < depth <= 100_000 else 10
    latched = str(p.get("durability", "")).lower() == "transient_local"
    best_effort = str(p.get("reliability", "")).lower() == "best_effort"
    return QoSProfile(
        history=history,
        depth=depth,
        reliability=ReliabilityPolicy.BEST_EFFORT if best_effort else ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
    )


@dataclass
class _Output:
    """One republished topic: its publisher and how many messages it has not yet seen acknowledged."""

    name: str  # as published (relative names under the replay's namespace)
    publisher: Any
    window: int  # messages in flight before the replay waits for every reliable reader's acknowledgement
    unacked: int = 0
    reliable: bool = True
    published: int = 0


class ReplayNode(GranchainNode):
    """Republishes a session; its parameters are `REPLAY_PARAMETERS` (the table in docs/nodes.md).

    `topics` (default: every recorded topic whose type is installed here) is a constructor
    argument, not a parameter: names as recorded (absolute, what `granchain inspect` lists) or
    relative to the session's namespace. Messages that do not decode as their type (garbled
    CDR), channels without a schema or not in CDR (JSON) and types not installed here are
    skipped and counted per topic (`skipped`), never republished.

    Lossless at any rate: each topic's messages in flight are bounded by its publisher's
    history, and past half of it the replay waits (without blocking the executor) until every
    reliable reader has acknowledged them, so a keep-all reader (the recorder, the spectrum
    node, `granchain run`'s collector) gets every message.
    """

    def __init__(self, topics: list[str] | None = None, log_skipped: bool = True, **kwargs: Any) -> None:
        super().__init__("replay", sim_time=False, **kwargs)
        self.params = self.declare_params(ReplayParameters)
        path = self.params.path
        summary = inspect_session(path, strict=False)
        self.session_namespace = summary.namespace
        self.skipped = Skipped()
        wanted = None if topics is None else set(topics)
        classes: dict[str, type | None] = {}
        self._messages: list[tuple[int, int, int, bytes]] = []  # (output, log time, publish time, data)
        self._outputs: list[_Output] = []
        index: dict[str, int] = {}
        #: Per republished name of a WaveformBlock topic: [messages, samples, sample rate of the first, Hz].
        self.waveforms: dict[str, list[int]] = {}
        found: set[str] = set()
        profiles = summary.qos
        for topic, type_name, log_time, publish_time, data in iter_session_messages(path, None, self.skipped):
            name = replayed_name(topic, summary.namespace)
            if wanted is not None and topic not in wanted and name not in wanted:
                continue
            found.add(topic)
            if type_name not in classes:
                try:
                    classes[type_name] = message_class(type_name)
                except (ImportError, AttributeError):
                    classes[type_name] = None
            cls = classes[type_name]
            if cls is None:
                self.skipped.add(topic, f"its type {type_name} is not installed here")
                continue
            try:
                msg = deserialize_message(data, cls)
            except Exception as exc:  # noqa: BLE001 - rclpy raises its own errors for bad CDR
                self.skipped.add(topic, f"does not decode as {type_name} ({' '.join(str(exc).split())[:200]})")
                continue
            if name not in index:
                qos = replay_qos(profiles.get(topic, []), name)
                window = max(1, qos.depth // 2) if qos.history != HistoryPolicy.KEEP_ALL else BATCH
                index[name] = len(self._outputs)
                self._outputs.append(_Output(name, self.create_publisher(cls, name, qos), window,
                                             reliable=qos.reliability == ReliabilityPolicy.RELIABLE))  # fmt: skip
            if isinstance(msg, WaveformBlock):
                counts = self.waveforms.setdefault(name, [0, 0, msg.sample_rate])
                counts[0] += 1
                counts[1] += len(msg.samples)
            self._messages.append((index[name], log_time, publish_time, data))
        if wanted is not None:
            missing = sorted(t for t in wanted if t not in found and not any(
                replayed_name(f, summary.namespace) == t for f in found))  # fmt: skip
            if not self._messages:
                raise SceneError("replay.topics", sorted(wanted), f"none of these topics is in {path} (it holds "
                                 f"{', '.join(sorted(summary.topics))})")  # fmt: skip
            if missing:
                self.report(WARN, f"not in {path}: {', '.join(missing)}")
        if not self._messages:
            raise SceneError("replay", path, "holds no message that can be replayed here" +
                             (f" ({'; '.join(self.skipped.lines())})" if self.skipped else ""))  # fmt: skip
        self._has_clock = RIG_CLOCK in index
        self._clock_pub = None if self._has_clock else self.create_publisher(Clock, RIG_CLOCK, clock_qos())
        self._index = 0
        self._t0: float | None = None
        self.done = False
        self.published = 0
        self.waits = 0  # ticks that waited for acknowledgements
        self.create_timer(0.001, self._tick, clock=RosClock(clock_type=ClockType.STEADY_TIME))
        for line in self.skipped.lines():  # `granchain replay` prints them itself (log_skipped False)
            self.report(WARN, line, quiet=not log_skipped)
        self.report(OK, f"replaying {len(self._messages)} messages on {len(self._outputs)} topics")

    @property
    def topics(self) -> list[str]:
        """The names republished (relative ones are under this node's namespace)."""
        return [o.name for o in self._outputs]

    def published_counts(self) -> dict[str, int]:
        """Messages published so far per republished name (the generated clock left out)."""
        return {o.name: o.published for o in self._outputs}

    def channel_samples(self) -> dict[str, int]:
        """Samples per vibrometer channel in the replayed messages."""
        return {c: self.waveforms[channel_topic(c)][1] for c in CHANNELS if channel_topic(c) in self.waveforms}

    def sample_rate(self, channel: str = "output") -> float | None:
        """The sample rate [Hz] of a vibrometer channel's first replayed block (None: not replayed)."""
        counts = self.waveforms.get(channel_topic(channel))
        return counts[2] if counts else None

    def channel_blocks(self) -> dict[str, int]:
        """Blocks (messages) per vibrometer channel in the replayed messages."""
        return {c: self.waveforms[channel_topic(c)][0] for c in CHANNELS if channel_topic(c) in self.waveforms}

    def _acknowledged(self, output: _Output) -> bool:
        """Whether `output` may publish again: fewer than its window in flight, or all acknowledged now."""
        if not output.reliable or output.unacked < output.window:
            return True
        if output.publisher.wait_for_all_acked(Duration(seconds=0)):
            output.unacked = 0
            return True
        return False

    def _tick(self) -> None:
        if self.done:
            return
        rate = self.params.rate
        now = time.perf_counter()
        if self._t0 is None:
            self._t0 = now
        first_log = self._messages[0][1]
        for _ in range(BATCH):  # a few per tick: readers keep up, queues stay short
            if self._index >= len(self._messages):
                if self.params.loop:
                    self._index, self._t0 = 0, now
                    continue
                self.done = True
                self.report(OK, "done", published=self.published)
                return
            output_index, log_time, publish_time, data = self._messages[self._index]
            if rate > 0 and (log_time - first_log) * 1e-9 / rate > now - self._t0:
                return
            output = self._outputs[output_index]
            if not self._acknowledged(output):
                self.waits += 1
                return
            output.publisher.publish(data)
            output.unacked += 1
            output.published += 1
            if self._clock_pub is not None:
                self._clock_pub.publish(Clock(clock=stamp(publish_time * 1e-9)))
            self.published += 1
            self._index += 1


def main_file_source(args: list[str] | None = None) -> int:
    return spin_node(FileSourceNode, args)


def main_replay(args: list[str] | None = None) -> int:
    return spin_node(ReplayNode, args)
