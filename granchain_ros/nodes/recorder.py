"""recorder node: writes topics of the graph into a session (rosbag2-compatible MCAP: one file or a bag folder).

Messages are taken serialized (rclpy's own CDR, untouched) and written with log time = the
time they were received and publish time = their header stamp (simulated time). `topics`
names what to record (relative names are relative to the recorder's namespace, as in any
node; not set: what a lab keeps, `KEPT_TOPICS`: everything but the full-rate streams, the
chain's state at every output sample and sampled tip motion, whose decimated state and drive
description stand in for them); `all` records every topic it can type, custom or standard,
subscribing to each as it appears. Each stream's block sequence numbers are checked; gaps are
counted per topic and stored in the file. Chunks may be compressed (`compression`: zstd or
lz4, which rosbag2, rosbags and Foxglove read). The file is finished on shutdown, Ctrl-C and
SIGTERM; a SIGKILL loses at most the chunk being filled (`granchain recover` salvages the
rest). `path` follows `recording_target`'s rule (NAME.mcap one file, another new name a bag
folder); an existing one is refused unless `overwrite`.
"""

from __future__ import annotations

import importlib
import time
from collections.abc import Callable
from typing import Any

from rclpy.clock import Clock as RosClock
from rclpy.clock import ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message

from ..base.errors import InputError, ParameterError
from ..io import COMPRESSIONS
from ..io.sessions.schemas import qos_dict
from ..io.sessions.writer import SessionWriter
from .chain import DECIMATED_STATE_TOPIC, STATE_TOPIC
from .common import (
    CLOCK_TOPIC,
    DIAGNOSTICS_TOPIC,
    OK,
    WARN,
    GranchainNode,
    clock_qos,
    latched_qos,
    reader_qos,
    spin_node,
    stream_qos,
)
from .function_generator import BURST_TOPIC
from .horn import DRIVE_TOPIC, TIP_TOPIC
from .parameters import Changes, NodeParameters, Others, param
from .spectrum import SPECTRUM_TOPIC
from .twin import INNOVATION_TOPIC, RESIDUAL_TOPIC, SPREAD_TOPIC, TWIN_OUTPUT_TOPIC
from .vibrometer import channel_topic


def simulated_span(topic: str, msg: object, publish_time: int) -> tuple[int, int] | None:
    """The simulated time [ns] a message covers: a block of samples from its stamp to its last sample, another
    message its stamp; None for /diagnostics (stamped by the nodes' wall clocks)."""
    if topic.rstrip("/").endswith("diagnostics"):
        return None
    rate, samples = getattr(msg, "sample_rate", 0.0), getattr(msg, "samples", None)
    count = samples if isinstance(samples, int) else len(samples) if samples is not None else 0
    if isinstance(rate, float) and rate > 0 and count > 1:  # a block (its samples) or a state/spectrum (their count)
        return publish_time, publish_time + round((count - 1) / rate * 1e9)
    return publish_time, publish_time


#: The live twin's topics (granchain run --twin), relative to the rig's namespace: recorded by default (a topic is
#: written once it has a message, so a run without the twin has none of them).
TWIN_TOPICS: dict[str, str] = {
    TWIN_OUTPUT_TOPIC: "granchain_msgs/msg/WaveformBlock",
    RESIDUAL_TOPIC: "granchain_msgs/msg/WaveformBlock",
    INNOVATION_TOPIC: "granchain_msgs/msg/WaveformBlock",  # the assimilating twin's (--assimilate)
    SPREAD_TOPIC: "granchain_msgs/msg/WaveformBlock",
}

#: The rig's topics (relative to its namespace; /clock and /diagnostics as the nodes name them) and their types.
GRAPH_TOPICS: dict[str, str] = {
    BURST_TOPIC: "granchain_msgs/msg/ToneBurst",
    DRIVE_TOPIC: "granchain_msgs/msg/DriveSchedule",
    TIP_TOPIC: "granchain_msgs/msg/TipMotion",
    STATE_TOPIC: "granchain_msgs/msg/ChainState",
    DECIMATED_STATE_TOPIC: "granchain_msgs/msg/ChainState",
    channel_topic("input"): "granchain_msgs/msg/WaveformBlock",
    channel_topic("output"): "granchain_msgs/msg/WaveformBlock",
    SPECTRUM_TOPIC: "granchain_msgs/msg/Spectrum",
    **TWIN_TOPICS,
    CLOCK_TOPIC: "rosgraph_msgs/msg/Clock",
    DIAGNOSTICS_TOPIC: "diagnostic_msgs/msg/DiagnosticArray",
}
#: The full-rate streams: the chain's state at every output sample, the tip motion at every step (a paper-6 run of
#: 600 us: 10.1 MB and 10.5 MB). A default recording keeps their stand-ins: the decimated state, the description.
FULL_RATE_TOPICS = (STATE_TOPIC, TIP_TOPIC)
#: What `--record` keeps by default: what a lab replays and views (`--record-all`: GRAPH_TOPICS).
KEPT_TOPICS = tuple(t for t in GRAPH_TOPICS if t not in FULL_RATE_TOPICS)


def message_class(type_name: str) -> type:
    """The rclpy message class of `pkg/msg/Type` (ImportError or AttributeError when it is not installed)."""
    package, _, name = type_name.partition("/msg/")
    if not package or not name or "/" in name:
        raise ImportError(f"{type_name!r} is not a message type name pkg/msg/Type")
    return getattr(importlib.import_module(f"{package}.msg"), name)


def writer_qos(topic: str) -> QoSProfile:
    """The QoS the graph's nodes publish `topic` (a name of GRAPH_TOPICS) with."""
    if topic in (BURST_TOPIC, DRIVE_TOPIC):
        return latched_qos()
    if topic == CLOCK_TOPIC:
        return clock_qos()
    if topic == DIAGNOSTICS_TOPIC:
        return QoSProfile(depth=10)
    return stream_qos()


def matching_reader_qos(offered: list[QoSProfile]) -> QoSProfile:
    """A keep-all reader that matches every publisher of `offered`: reliable and transient-local when all are."""
    reliable = bool(offered) and all(q.reliability == ReliabilityPolicy.RELIABLE for q in offered)
    latched = bool(offered) and all(q.durability == DurabilityPolicy.TRANSIENT_LOCAL for q in offered)
    qos = reader_qos(DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)
    if not reliable:
        qos.reliability = ReliabilityPolicy.BEST_EFFORT
    return qos


def _check_topics(value: list[str], others: Others) -> list[str]:
    from rclpy.exceptions import InvalidTopicNameException
    from rclpy.validate_topic_name import validate_topic_name

    for topic in value:
        try:
            validate_topic_name(topic)
        except InvalidTopicNameException as exc:
            reason = str(exc).splitlines()[0].rstrip(":")
            raise ParameterError("topics", topic, f"is not a topic name: {reason}") from None
    return value


class RecorderParameters(NodeParameters):
    """The recorder node's parameters (docs/nodes.md shows them)."""

    topics: list[str] = param(
        [],
        "topics to record (relative to the namespace, or absolute); not set: what a "
        "lab keeps (all but the full-rate chain state and tip motion)",
        changes=Changes.NEVER,
        allowed="topic names",
        check=_check_topics,
    )
    all: bool = param(
        False, "record every topic it can type (custom or standard), as topics appear", changes=Changes.NEVER
    )
    path: str = param(
        "session.mcap",
        "the recording: NAME.mcap one file; another new name a bag folder NAME/ (metadata.yaml, NAME_0.mcap)",
        changes=Changes.NEVER,
        allowed="a new file or bag name",
    )
    overwrite: bool = param(False, "replace an existing file or bag of that name", changes=Changes.NEVER)
    scene_yaml: str = param("", "the scene to store in the file, as YAML text", changes=Changes.NEVER)
    compression: str = param("none", "chunk compression", choices=COMPRESSIONS, changes=Changes.NEVER)


PARAMETERS = RecorderParameters.table

#: Wall-clock seconds between looks at the graph for topics to record (with `all`, or listed topics of unknown type).
DISCOVERY_PERIOD = 0.2


class RecorderNode(GranchainNode):
    """Writes a session; its parameters are `PARAMETERS` (the table in docs/nodes.md)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("recorder", **kwargs)
        self.params = p = self.declare_params(RecorderParameters)
        try:
            self.writer = SessionWriter(p.path, p.scene_yaml, namespace=self.get_namespace(),
                                        overwrite=p.overwrite, compression=p.compression)  # fmt: skip
        except InputError:
            Node.destroy_node(self)  # nothing of this node exists yet (see declare_params)
            raise
        self._all = p.all
        listed = p.topics or ([] if self._all else list(KEPT_TOPICS))
        known = {self.resolve_topic_name(t): t for t in GRAPH_TOPICS}  # resolved name -> the graph's name
        self._wanted: dict[str, str | None] = {}  # resolved name -> type (None: found when it appears)
        for topic in listed:
            name = self.resolve_topic_name(topic)
            self._wanted[name] = GRAPH_TOPICS[known[name]] if name in known else None
        self._types: dict[str, str] = {}  # subscribed: resolved name -> type name
        self.untyped: dict[str, str] = {}  # topics seen whose type cannot be imported here -> why
        for name, type_name in self._wanted.items():
            if type_name is not None:
                self._subscribe(name, type_name, reader_qos(writer_qos(known[name]).durability))
        if self._all or None in self._wanted.values():
            self.create_timer(DISCOVERY_PERIOD, self._discover, clock=RosClock(clock_type=ClockType.STEADY_TIME))
            self._discover()
        what = "every topic it can type" if self._all else f"{len(self._wanted)} topics"
        self.report(OK, f"recording {what} to {self.writer.path}")

    def _subscribe(self, name: str, type_name: str, qos: QoSProfile) -> None:
        msg_type = message_class(type_name)
        self._types[name] = type_name
        self.create_subscription(msg_type, name, self._receiver(name, msg_type), qos, raw=True)

    def _discover(self) -> None:
        """Subscribe to the topics that have appeared and are wanted (all of them, with `all`)."""
        if self.writer.closed:
            return
        for name, types in self.get_topic_names_and_types():
            if name in self._types or name in self.untyped or not types:
                continue
            if not self._all and self._wanted.get(name, "") is not None:
                continue  # not wanted, or wanted and subscribed at start
            try:
                self._subscribe(name, types[0], self._matching_qos(name))
            except (ImportError, AttributeError) as exc:
                self.untyped[name] = f"type {types[0]} is not installed here ({exc})"
                self.report(WARN, f"not recording {name}: {self.untyped[name]}")

    def _matching_qos(self, name: str) -> QoSProfile:
        return matching_reader_qos([i.qos_profile for i in self.get_publishers_info_by_topic(name)])

    def _receiver(self, topic: str, msg_type: type) -> Callable[[bytes], None]:
        type_name = self._types[topic]

        def receive(data: bytes) -> None:
            if self.writer.closed:
                return
            log_time = time.time_ns()
            if topic not in self.writer.topics:
                infos = self.get_publishers_info_by_topic(topic)
                self.writer.add_topic(topic, type_name, [qos_dict(i.qos_profile) for i in infos])
            msg = deserialize_message(data, msg_type)
            stamp = getattr(msg, "header", None)
            stamp = stamp.stamp if stamp is not None else getattr(msg, "clock", None)
            publish_time = stamp.sec * 1_000_000_000 + stamp.nanosec if stamp is not None else log_time
            sequence = getattr(msg, "sequence", None)
            self.writer.write(topic, data, log_time, publish_time, sequence if isinstance(sequence, int) else None,
                              simulated_span(topic, msg, publish_time))  # fmt: skip

        return receive

    def count(self, topic: str) -> int:
        """Messages of `topic` (relative to this node's namespace, or absolute) written so far."""
        stats = self.writer.topics.get(self.resolve_topic_name(topic))
        return stats.count if stats else 0

    def add_metadata(self, name: str, data: dict[str, str]) -> None:
        """Store a metadata record `name` in the session (written at once)."""
        self.writer.add_metadata(name, data)

    def close(self) -> None:
        """Finish the file (idempotent; nothing to finish when the parameters were refused)."""
        writer = getattr(self, "writer", None)
        if writer is not None and not writer.closed:
            writer.close()
            if writer.broken:
                # Not logged: the failed write itself is the one line the command prints.
                self.report(WARN, f"{writer.path}: left unfinished after a failed write; `granchain recover` "
                            "salvages it", quiet=True)  # fmt: skip
            else:
                self.report(OK, f"wrote {writer.path}", gaps=sum(writer.gaps().values()))

    def destroy_node(self) -> None:
        self.close()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return spin_node(RecorderNode, args)
