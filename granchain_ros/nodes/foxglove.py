"""The Foxglove bridge: a Foxglove WebSocket server (foxglove-sdk) that offers the graph's topics live.

`granchain run|replay|ingest --foxglove [HOST:]PORT` adds this node. It subscribes raw (rclpy's
own CDR, untouched, as the recorder does) to the topics of the graph and offers each as a
Foxglove channel: message encoding `cdr`, schema `ros2msg` with the text a recording stores
(`io.sessions.schemas.schema_text`: the .msg definition and its dependencies), so Foxglove
decodes them as it decodes a recorded MCAP. Each message goes out with log time = its header
stamp (simulated time); every /clock message is broadcast as the server's time (capability
`time`), so Foxglove's timeline follows the rig's clock.

Foxglove's Plot panel draws a message path as a time trace of one number per message; a
block's `samples[]` is an array per message, which Plot can only draw against its index. So
each WaveformBlock topic also has a JSON channel `TOPIC/trace` (schema `TRACE_SCHEMA`): one
message `{"velocity": v}` per sample at `TRACE_RATE` (every k-th sample of the block), logged at
the sample's own time. Those are plotted as `/vibrometer/output/velocity/trace.velocity`.

Costs: nothing is read from ROS until a client subscribes to a channel; then that topic is (and
/clock, for the time), and a message is passed on while a client is subscribed (`has_sinks`).
The SDK never blocks the caller: each client has a queue of `BACKLOG` messages, and past it the
oldest data message is dropped (the SDK counts no drops that Python can read: a client sees them
as a jump in a block's `sequence`); a client whose control queue fills is disconnected. The
recording is a separate reader and is never touched.

`wait`: `subscribed` is set once a client subscribed to a channel; `granchain run` holds the
burst (replay and ingest their first message) until then.
"""

from __future__ import annotations

import json
import math
import struct
import threading
import time
from collections.abc import Callable
from typing import Any

from rclpy.node import Node
from rclpy.parameter import Parameter

from ..base.errors import OptionError
from .common import PRIVATE_NODE_OPTIONS, unheard

#: Where the server listens unless --foxglove names another host (a bare PORT binds this host only).
DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8765
#: Messages queued per client before the SDK drops the oldest (foxglove-sdk's default is 1024).
BACKLOG = 1024
#: Samples per second [Hz] of the `/trace` channels (every k-th sample of a block, k = rate / TRACE_RATE).
TRACE_RATE = 1.0e6
TRACE_SUFFIX = "/trace"
TRACE_SCHEMA = {
    "type": "object",
    "title": "granchain trace point",
    "properties": {"velocity": {"type": "number", "description": "the block's sample at this time [m/s]"}},
}
WAVEFORM = "granchain_msgs/msg/WaveformBlock"
CLOCK = "rosgraph_msgs/msg/Clock"


def parse_address(text: str) -> tuple[str, int]:
    """`[HOST:]PORT` -> (host, port); a bare port binds DEFAULT_HOST. OptionError naming what is allowed."""
    host, sep, port = text.rpartition(":")
    host = host.strip("[]") if sep else DEFAULT_HOST
    try:
        number = int(port)
    except ValueError:
        number = -1
    if not 0 <= number <= 65535 or (sep and not host):
        raise OptionError(f"--foxglove {text!r}: give [HOST:]PORT, a port from 0 to 65535 (e.g. 8765 or "
                          f"{DEFAULT_HOST}:8765)")  # fmt: skip
    return host, number


def stamp_ns(data: bytes) -> int | None:
    """The header stamp [ns] of a CDR message that starts with a std_msgs/Header or a builtin Time (None: too short).

    CDR: 4 bytes of encapsulation (byte 1 odd: little endian), then int32 sec and uint32 nanosec.
    """
    if len(data) < 12:
        return None
    sec, nanosec = struct.unpack_from("<iI" if data[1] & 1 else ">iI", data, 4)
    return sec * 1_000_000_000 + nanosec


class FoxgloveBridge:
    """Offers `topics` ({name as `node` resolves it: type name}) on a Foxglove WebSocket server.

    Not a node of its own (a node costs a run milliseconds to make and destroy): its readers, made
    once a client asks, belong to `node` (`granchain run`'s collector; `bridge_node()` for replay
    and ingest), woken from the SDK's thread by a guard condition. Each is a keep-all reader
    matching its publisher: `offered[topic]` (a QoSProfile), or the QoS the graph's nodes publish
    it with (`recorder.writer_qos`). `close()` stops the server."""

    def __init__(
        self,
        node: Node,
        topics: dict[str, str],
        offered: dict[str, Any] | None = None,
        host: str = DEFAULT_HOST,
        port: int = DEFAULT_PORT,
        announce: Callable[[str], None] | None = None,
    ) -> None:
        import foxglove
        from foxglove import Channel, Context, Schema
        from foxglove.websocket import Capability

        from ..io.sessions.schemas import schema_text
        from .recorder import matching_reader_qos, message_class, writer_qos

        self.node = node
        self.last_subscribe = -math.inf  # time.monotonic() of the last subscription a client made
        self.subscribed = threading.Event()  # set once the ROS reader of a channel a client subscribed to is made
        self.subscriptions_made = 0  # client subscriptions seen (on_subscribe)
        self.passed: dict[str, int] = {}  # messages handed to the SDK per topic (some client subscribed)
        self._fox = Context()
        self._asked: list[str] = []  # channels clients subscribed to, not yet read from ROS (the SDK's thread adds)
        self._lock = threading.Lock()
        bridge = self

        class Listener:
            def on_subscribe(self, client: Any, channel: Any) -> None:
                with bridge._lock:
                    bridge.subscriptions_made += 1
                    bridge._asked.append(channel.topic)
                    bridge.last_subscribe = time.monotonic()
                bridge._wake.trigger()  # the executor's thread makes the reader (_read_asked)

            def on_unsubscribe(self, client: Any, channel: Any) -> None:
                return None

        try:
            self.server = foxglove.start_server(
                name="granchain", host=host, port=port, context=self._fox, capabilities=[Capability.Time],
                supported_encodings=["cdr", "json"], server_listener=Listener(), message_backlog_size=BACKLOG,
            )  # fmt: skip
        except RuntimeError as exc:
            reason = str(exc).removeprefix("FoxgloveError: ")
            raise OptionError(f"--foxglove {host}:{port}: cannot serve there: {reason}") from None
        self.host, self.port = host, self.server.port
        self._channels: dict[str, Any] = {}
        self._traces: dict[str, Any] = {}
        self._readers: dict[str, tuple[type, str, Any]] = {}  # name -> (class, type name, QoS), read when asked
        self._reading: set[str] = set()
        schemas: dict[str, Any] = {}
        for topic, type_name in topics.items():
            name = node.resolve_topic_name(topic)
            if name in self._channels:
                continue
            if type_name not in schemas:
                schemas[type_name] = Schema(name=type_name, encoding="ros2msg", data=schema_text(type_name).encode())
            self._channels[name] = Channel(name, schema=schemas[type_name], message_encoding="cdr",
                                           context=self._fox)  # fmt: skip
            if type_name == WAVEFORM:
                self._traces[name] = Channel(name + TRACE_SUFFIX, schema=TRACE_SCHEMA, context=self._fox)
            self.passed[name] = 0
            qos = matching_reader_qos([(offered or {}).get(topic) or writer_qos(topic)])
            self._readers[name] = (message_class(type_name), type_name, qos)
        # Nothing is read from ROS until a client subscribes: then its topic (and /clock, for the time) is, from
        # the executor's thread, and stream and latched topics give it their history first.
        self._wake = node.create_guard_condition(self._read_asked)
        if announce is not None:
            announce(f"foxglove: serving {len(self._channels)} topics on ws://{self.host}:{self.port}")

    def _read_asked(self) -> None:
        with self._lock:
            asked, self._asked = self._asked, []
        if not asked:
            return
        clocks = [n for n, (_, type_name, _) in self._readers.items() if type_name == CLOCK]
        for channel in (*clocks, *asked):
            name = channel.removesuffix(TRACE_SUFFIX) if channel not in self._readers else channel
            if name in self._reading or name not in self._readers:
                continue
            cls, type_name, qos = self._readers[name]
            self.node.create_subscription(cls, name, self._receiver(name, type_name), qos, raw=True)
            self._reading.add(name)
        self.subscribed.set()

    @property
    def channels(self) -> list[str]:
        return list(self._channels) + [name + TRACE_SUFFIX for name in self._traces]

    def _receiver(self, name: str, type_name: str) -> Callable[[bytes], None]:
        channel, trace = self._channels[name], self._traces.get(name)
        clock = type_name == CLOCK

        def receive(data: bytes) -> None:
            stamp = stamp_ns(data)
            if self.server is None:
                return
            if clock and stamp is not None:
                self.server.broadcast_time(stamp)
            if channel.has_sinks():
                channel.log(data, log_time=stamp)
                self.passed[name] += 1
            if trace is not None and trace.has_sinks():
                self._log_trace(trace, data)

        return receive

    @staticmethod
    def _log_trace(trace: Any, data: bytes) -> None:
        from granchain_msgs.msg import WaveformBlock
        from rclpy.serialization import deserialize_message

        msg = deserialize_message(data, WaveformBlock)
        if not msg.sample_rate > 0:
            return
        start = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        step = max(1, int(round(msg.sample_rate / TRACE_RATE)))
        samples = msg.samples
        for i in range(0, len(samples), step):
            t = start + int(round(i * 1e9 / msg.sample_rate))
            trace.log(json.dumps({"velocity": float(samples[i])}).encode(), log_time=t)

    def close(self) -> None:
        """Stop the server (idempotent); the readers go with their node."""
        if self.server is not None:
            for channel in (*self._channels.values(), *self._traces.values()):
                channel.close()
            self.server.stop()
            self.server = None


def bridge_node(context: Any, private: bool) -> Node:
    """A node for the bridge's readers where no node of the command's own can hold them (replay, ingest)."""
    options = PRIVATE_NODE_OPTIONS if private else {}
    node = Node("foxglove_bridge", context=context, parameter_overrides=[Parameter("use_sim_time", value=False)],
                **options)  # fmt: skip
    if private:
        unheard(node)
    return node


def publisher_topics(node: Node) -> tuple[dict[str, str], dict[str, Any]]:
    """({topic: type name}, {topic: QoS}) of what a source node publishes (its parameter and log topics left out)."""
    types, offered = {}, {}
    for publisher in node.publishers:
        name = publisher.topic_name
        if name.startswith(("/rosout", "/parameter_events")):
            continue
        cls = publisher.msg_type
        types[name] = f"{cls.__module__.split('.')[0]}/msg/{cls.__name__}"
        offered[name] = publisher.qos_profile
    return types, offered


#: A client subscribes to the channels it wants one message after another (a waveform and its trace):
#: `wait_for_client` waits this long after the last one before the run starts [s].
SUBSCRIBE_SETTLE = 0.3


def wait_for_client(bridge: FoxgloveBridge, executor: Any, stop: threading.Event) -> None:
    """Spin `executor` until a client has subscribed to one of the bridge's channels and no further subscription
    came for SUBSCRIBE_SETTLE s (so a trace asked for with its waveform gets the first block too), or `stop` is set."""
    while not stop.is_set():
        if bridge.subscribed.is_set():
            with bridge._lock:
                quiet = time.monotonic() - bridge.last_subscribe >= SUBSCRIBE_SETTLE and not bridge._asked
            if quiet:
                return
        executor.spin_once(timeout_sec=0.05)
