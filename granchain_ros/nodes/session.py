"""One private rclpy context per run: its executor, its nodes, the signals, the ROS arguments of a rig.

`ros_session` is what `granchain run` (nodes/graph.py) and the source commands (`play_source`:
granchain replay, granchain ingest) run their nodes in: a context of its own with a
single-threaded executor, undiscoverable by other processes unless asked, torn down however the
block ends. `rig_arguments` are the ROS arguments of a rig in this process (its namespace, its
own clock, the user's).
"""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager

import rclpy
from rclpy.context import Context
from rclpy.duration import Duration
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from .common import RIG_REMAPS
from .recorder import RecorderNode
from .rig import recorder_node

#: Wall-clock seconds a finished source waits for readers in other processes to acknowledge its messages.
DELIVERY_TIMEOUT = 10.0


def _restore_env(name: str, value: str | None) -> None:
    if value is None:
        os.environ.pop(name, None)
    else:
        os.environ[name] = value


class RosSession:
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
def ros_session(discoverable: bool, log_level: str, arguments: Sequence[str] = ()) -> Iterator[RosSession]:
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
        session = RosSession(context, SingleThreadedExecutor(context=context), stop)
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
    foxglove: dict | None = None,
) -> tuple[Node, RecorderNode | None, bool]:
    """Run one source node (a replay or a file source) until it is done or Ctrl-C; optionally record.

    Private by default, as `run_graph` (nodes/graph.py) is: two sources playing at once (each with its own
    recorder) never mix their streams; with `discoverable` the source feeds nodes in other
    processes on this machine. `namespace` and `ros_arguments` as for `run_graph`; `record`,
    `overwrite` and `compression` as for `run_graph` too: the recorder records what a replay
    republishes (every topic of it), or the rig's topics a lab keeps. `foxglove` (as for `run_graph`) adds the
    Foxglove bridge on the source's topics; with "wait" the source starts once a client subscribed.
    Returns (source, recorder, interrupted).
    """
    with ros_session(discoverable, log_level, rig_arguments(namespace, ros_arguments)) as session:
        # The source first (it publishes only once spun), so the recorder can take the topics it republishes.
        source = node_factory(session.context)
        recorder = None
        if record:
            try:
                recorder = recorder_node(record, scene_yaml, overwrite, getattr(source, "topics", ()),
                                         compression).build(session.context, private=False)  # fmt: skip
            except BaseException:
                source.destroy_node()
                raise
            session.add(recorder)
        bridge = None
        if foxglove is not None:
            from .foxglove import FoxgloveBridge, bridge_node, publisher_topics, wait_for_client

            holder = session.add(bridge_node(session.context, private=not discoverable))
            try:
                types, offered = publisher_topics(source)
                bridge = FoxgloveBridge(holder, types, offered, host=foxglove["host"], port=foxglove["port"],
                                        announce=foxglove.get("announce"))  # fmt: skip
            except BaseException:
                source.destroy_node()
                raise
        try:
            if bridge is not None and foxglove.get("wait"):
                wait_for_client(bridge, session.executor, session.stop)
            session.add(source)
            _play(session, source, recorder)
        finally:
            if bridge is not None:
                bridge.close()
    return source, recorder, session.stop.is_set()


def _play(session: RosSession, source: Node, recorder: RecorderNode | None) -> None:
    """Spin until the source is done (or a signal), then let the readers take what is in flight (bounded)."""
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


def _recorder_behind(recorder: RecorderNode, source: Node) -> bool:
    """Whether the recorder has not yet written every message a replay published (False for other sources)."""
    published = getattr(source, "published_counts", None)
    if published is None:
        return False
    return any(recorder.count(name) < n for name, n in published().items())
