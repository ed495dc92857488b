"""`granchain graph list|echo|hz|params`: look at a running ROS 2 graph on this machine (there is no ros2cli wheel).

- `list`: the nodes, and each topic with its types and its publisher and subscriber counts.
- `echo TOPIC [--count N]`: each message as YAML; numeric arrays longer than `--array-items`
  values are summarised as length, first values, min and max.
- `hz TOPIC [--window N]`: the rate at which messages arrive here (wall-clock time of arrival).
- `params NODE`: each parameter's value, type, description, range and read-only flag, read
  through the node's parameter services (rcl_interfaces ListParameters, GetParameters,
  DescribeParameters).

Any type is decoded, custom ones included, by importing `pkg.msg` for a type `pkg/msg/Name`
(rosidl_runtime_py has no wheel) and walking `get_fields_and_field_types()`. The graph is
whatever this machine's DDS discovery shows (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST by
default, the environment's ROS_DOMAIN_ID): a one-process `granchain run` is private unless
started with `--discoverable`, so only those runs can be looked at.
"""

from __future__ import annotations

import argparse
import array
import importlib
import math
import os
import sys
import time
from collections import deque
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

from ..base.errors import GraphError, OptionError

#: Seconds to wait for discovery: `list` listens this long, the others give up after it. On a loaded
#: machine the nodes of a five-process rig were all discovered only after 2.8 s.
DEFAULT_WAIT = 3.0
#: Values shown of a numeric array before it is summarised.
ARRAY_ITEMS = 8

PARAMETER_TYPES = {
    0: "not set",
    1: "bool",
    2: "integer",
    3: "double",
    4: "string",
    5: "byte array",
    6: "bool array",
    7: "integer array",
    8: "double array",
    9: "string array",
}


@dataclass
class GraphSession:
    """The helper node `granchain graph` looks through, in an rclpy context of its own, and its executor."""

    node: Any
    executor: Any

    def spin(self, seconds: float) -> None:
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=min(0.05, max(0.0, deadline - time.monotonic())))

    def own(self, info: Any) -> bool:
        """Whether an endpoint info belongs to this helper node."""
        return info.node_name == self.node.get_name() and info.node_namespace == self.node.get_namespace()


@contextmanager
def graph_session() -> Iterator[GraphSession]:
    """A context and a helper node (no parameter services, no /rosout) torn down however the block ends."""
    from ..base.env import set_environment_defaults

    set_environment_defaults()
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from rclpy.signals import SignalHandlerOptions

    context = Context()
    rclpy.init(context=context, signal_handler_options=SignalHandlerOptions.NO)
    node = executor = None
    try:
        node = Node(
            f"granchain_graph_{os.getpid()}", context=context, start_parameter_services=False, enable_rosout=False
        )
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)
        yield GraphSession(node, executor)
    finally:
        if executor is not None:
            executor.shutdown()
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown(context=context)


# -- the graph ----------------------------------------------------------------------------------
def node_names(session: GraphSession) -> list[str]:
    """Fully qualified names of the nodes discovered (this helper left out)."""
    own = session.node.get_fully_qualified_name()
    names = []
    for name, namespace in session.node.get_node_names_and_namespaces():
        full = f"{namespace.rstrip('/')}/{name}"
        if full != own:
            names.append(full)
    return sorted(names)


def topics(session: GraphSession) -> list[tuple[str, list[str], int, int]]:
    """(topic, types, publishers, subscribers) of every topic some other node has, by name."""
    rows = []
    for topic, types in session.node.get_topic_names_and_types():
        publishers = [i for i in session.node.get_publishers_info_by_topic(topic) if not session.own(i)]
        subscribers = [i for i in session.node.get_subscriptions_info_by_topic(topic) if not session.own(i)]
        if publishers or subscribers:
            rows.append((topic, list(types), len(publishers), len(subscribers)))
    return sorted(rows)


def _unnamed_endpoints(session: GraphSession) -> int:
    """Endpoints whose node is not known yet (its participant was discovered before its node names)."""
    count = 0
    for topic, _ in session.node.get_topic_names_and_types():
        for info in session.node.get_publishers_info_by_topic(topic) + session.node.get_subscriptions_info_by_topic(
            topic
        ):
            count += info.node_name == "_NODE_NAME_UNKNOWN_"
    return count


def wait_for_discovery(session: GraphSession, wait: float, settle: float = 1.0) -> None:
    """Listen for `wait` seconds, then on (up to `wait` more) while the graph still changes or has unnamed endpoints.

    DDS discovers the participants of a machine one after another, over seconds on a loaded machine.
    """
    session.spin(wait)
    deadline = time.monotonic() + wait
    last, stable_since = None, time.monotonic()
    while time.monotonic() < deadline:
        now = (tuple(node_names(session)), tuple(topics(session)))
        if now != last:
            last, stable_since = now, time.monotonic()
        elif time.monotonic() - stable_since >= settle and not _unnamed_endpoints(session):
            return
        session.spin(0.1)


def wait_for_topic(session: GraphSession, topic: str, wait: float) -> str:
    """The type of `topic` once a publisher of it is discovered; GraphError after `wait` seconds."""
    deadline = time.monotonic() + wait
    while True:
        for name, types, publishers, _ in topics(session):
            if name == topic and publishers:
                return types[0]
        if time.monotonic() >= deadline:
            known = ", ".join(t for t, _, p, _ in topics(session) if p) or "none"
            raise GraphError("topic", topic, f"has no publisher on this machine after {wait:g} s (topics: {known})")
        session.spin(0.1)


def message_type(type_name: str) -> type:
    """The Python class of a ROS type `pkg/msg/Name` (custom packages too), by importing `pkg.msg`."""
    package, _, name = type_name.partition("/msg/")
    try:
        return getattr(importlib.import_module(f"{package}.msg"), name)
    except (ImportError, AttributeError) as exc:
        raise GraphError(
            "type", type_name, f"cannot be imported ({exc}); is its interface package built and on PYTHONPATH?"
        ) from None


def subscriber_qos(session: GraphSession, topic: str) -> Any:
    """A QoS that matches every publisher of `topic` (reliable / transient-local only when all of them are)."""
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    infos = [i for i in session.node.get_publishers_info_by_topic(topic) if not session.own(i)]
    reliable = bool(infos) and all(i.qos_profile.reliability == ReliabilityPolicy.RELIABLE for i in infos)
    latched = bool(infos) and all(i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos)
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=100,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
    )


# -- messages as YAML ---------------------------------------------------------------------------
def _number(x: Any) -> Any:
    """A plain Python number (numpy scalars and one-byte `byte` values included)."""
    if isinstance(x, (bytes, bytearray)) and len(x) == 1:
        return x[0]
    if hasattr(x, "item"):
        return x.item()
    return x


def _summary(values: list, items: int) -> Any:
    numbers = [_number(v) for v in values]
    if len(numbers) <= items or not all(isinstance(v, (int, float)) for v in numbers):
        return numbers
    finite = [v for v in numbers if not (isinstance(v, float) and math.isnan(v))]
    return {
        "length": len(numbers),
        "first": numbers[:items],
        "min": min(finite) if finite else float("nan"),
        "max": max(finite) if finite else float("nan"),
    }


def message_fields(msg: Any, items: int = ARRAY_ITEMS) -> dict[str, Any]:
    """A message as plain data: nested messages as mappings, long numeric arrays summarised."""
    return {name: field_value(getattr(msg, name), items) for name in msg.get_fields_and_field_types()}


def field_value(value: Any, items: int = ARRAY_ITEMS) -> Any:
    if hasattr(value, "get_fields_and_field_types"):
        return message_fields(value, items)
    if isinstance(value, str):
        return value
    if isinstance(value, (bytes, bytearray)):
        return _number(value) if len(value) == 1 else _summary(list(value), items)
    if isinstance(value, (list, tuple, array.array)) or type(value).__name__ == "ndarray":
        values = list(value)
        if values and hasattr(values[0], "get_fields_and_field_types"):
            return [message_fields(v, items) for v in values]
        if values and isinstance(values[0], str):
            return values
        return _summary(values, items)
    return _number(value)


def message_yaml(msg: Any, items: int = ARRAY_ITEMS) -> str:
    import yaml

    return yaml.safe_dump(message_fields(msg, items), sort_keys=False, default_flow_style=None, width=120)


# -- parameters ---------------------------------------------------------------------------------
def parameter_value(value: Any) -> Any:
    """An rcl_interfaces/ParameterValue as a Python value."""
    kind = value.type
    fields = {
        1: "bool_value",
        2: "integer_value",
        3: "double_value",
        4: "string_value",
        5: "byte_array_value",
        6: "bool_array_value",
        7: "integer_array_value",
        8: "double_array_value",
        9: "string_array_value",
    }
    if kind not in fields:
        return None
    raw = getattr(value, fields[kind])
    return list(raw) if kind >= 5 else raw


def describe_value(value: Any, width: int = 60) -> str:
    """A parameter value on one line; a long text shows its first line and its length."""
    if value is None:
        return "(not set)"
    if isinstance(value, str):
        first = value.splitlines()[0] if value else ""
        if "\n" in value or len(value) > width:
            return f"{first[:width]!r}... ({len(value)} characters)"
        return repr(value)
    if isinstance(value, list) and len(value) > ARRAY_ITEMS:
        return f"[{', '.join(map(str, value[:ARRAY_ITEMS]))}, ...] ({len(value)} values)"
    return str(value)


def describe_range(descriptor: Any) -> str:
    for ranges in (descriptor.floating_point_range, descriptor.integer_range):
        if ranges:
            r = ranges[0]
            step = f" step {r.step:g}" if r.step else ""
            return f"range [{r.from_value:g}, {r.to_value:g}]{step}"
    return ""


#: Seconds a service call waits for its answer before it asks again (within the command's --wait).
CALL_RETRY = 2.0


def _call(session: GraphSession, service_type: type, name: str, request: Any, wait: float) -> Any:
    """The service's answer to `request` (the parameter services' requests are reads: safe to send again), or None
    after `wait` seconds. A server is "ready" once it sees our requests, which can be before our reader of its
    answers is matched: the first answer is then lost (the likely cause of a loaded CI run's 30 s without an
    answer, the node listed), so an unanswered request is sent again every CALL_RETRY seconds."""
    client = session.node.create_client(service_type, name)
    try:
        deadline = time.monotonic() + wait
        while not client.service_is_ready():
            if time.monotonic() >= deadline:
                return None
            session.spin(0.1)
        while True:
            future = client.call_async(request)
            left = deadline - time.monotonic()
            session.executor.spin_until_future_complete(future, timeout_sec=max(min(left, CALL_RETRY), 1.0))
            if future.done():
                return future.result()
            client.remove_pending_request(future)
            if time.monotonic() >= deadline:
                return None
    finally:
        session.node.destroy_client(client)


def node_parameters(session: GraphSession, node: str, wait: float) -> list[tuple[str, Any, Any]]:
    """(name, value, descriptor) of each parameter of `node`, by name; GraphError when it does not answer."""
    from rcl_interfaces.srv import DescribeParameters, GetParameters, ListParameters

    listed = _call(session, ListParameters, f"{node}/list_parameters", ListParameters.Request(), wait)
    if listed is None:
        session.spin(0.5)
        known = ", ".join(node_names(session)) or "none"
        raise GraphError("node", node, f"answers no parameter service here after {wait:g} s (nodes: {known})")
    names = sorted(listed.result.names)
    values = _call(session, GetParameters, f"{node}/get_parameters", GetParameters.Request(names=names), wait)
    described = _call(
        session, DescribeParameters, f"{node}/describe_parameters", DescribeParameters.Request(names=names), wait
    )
    if values is None or described is None or len(described.descriptors) != len(names):
        raise GraphError("node", node, "listed its parameters but did not answer get/describe_parameters")
    if len(values.values) == len(names):
        got = [parameter_value(v) for v in values.values]
    else:  # one parameter declared without a value empties the whole answer: ask for each alone
        got = []
        for name in names:
            one = _call(session, GetParameters, f"{node}/get_parameters", GetParameters.Request(names=[name]), wait)
            got.append(parameter_value(one.values[0]) if one is not None and one.values else None)
    return list(zip(names, got, described.descriptors, strict=True))


# -- the commands -------------------------------------------------------------------------------
def cmd_list(args: argparse.Namespace) -> int:
    with graph_session() as session:
        wait_for_discovery(session, args.wait)
        nodes, rows = node_names(session), topics(session)
    print(f"nodes ({len(nodes)}):")
    for name in nodes:
        print(f"  {name}")
    print(f"topics ({len(rows)}):")
    width = max((len(t) for t, *_ in rows), default=0)
    type_width = max((len(", ".join(types)) for _, types, *_ in rows), default=0)
    for topic, types, publishers, subscribers in rows:
        counts = f"{publishers} publisher{'s' * (publishers != 1)}, {subscribers} subscriber{'s' * (subscribers != 1)}"
        print(f"  {topic:<{width}}  {', '.join(types):<{type_width}}  {counts}")
    if not nodes:
        print("(nothing discovered: a `granchain run` graph is private unless started with --discoverable)")
    return 0


def cmd_echo(args: argparse.Namespace) -> int:
    with graph_session() as session:
        type_name = wait_for_topic(session, args.topic, args.wait)
        msg_type = message_type(type_name)
        shown = [0]

        def show(msg: Any) -> None:
            if args.count and shown[0] >= args.count:
                return
            sys.stdout.write(message_yaml(msg, args.array_items) + "---\n")
            sys.stdout.flush()
            shown[0] += 1

        session.node.create_subscription(msg_type, args.topic, show, subscriber_qos(session, args.topic))
        try:
            while not (args.count and shown[0] >= args.count):
                session.executor.spin_once(timeout_sec=0.1)
        except KeyboardInterrupt:
            pass
    return 0


def rate_line(arrivals: deque) -> str:
    """`average rate ... min ... max ... std dev ... window N` of a window of arrival times [s]."""
    gaps = [b - a for a, b in zip(list(arrivals)[:-1], list(arrivals)[1:], strict=True)]
    mean = sum(gaps) / len(gaps)
    std = math.sqrt(sum((g - mean) ** 2 for g in gaps) / len(gaps))
    rate = 1.0 / mean if mean > 0 else math.inf
    return (
        f"average rate: {rate:.3f} Hz  min: {min(gaps):.6f} s  max: {max(gaps):.6f} s  "
        f"std dev: {std:.6f} s  window: {len(arrivals)}"
    )


def cmd_hz(args: argparse.Namespace) -> int:
    if args.window < 2:
        raise OptionError("--window", args.window, "must be at least 2 messages")
    with graph_session() as session:
        type_name = wait_for_topic(session, args.topic, args.wait)
        arrivals: deque = deque(maxlen=args.window + 1)
        count = [0]

        def arrived(_: bytes) -> None:
            arrivals.append(time.monotonic())
            count[0] += 1

        session.node.create_subscription(
            message_type(type_name), args.topic, arrived, subscriber_qos(session, args.topic), raw=True
        )
        started = last_report = time.monotonic()
        reported = 0
        try:
            while not (args.duration and time.monotonic() - started >= args.duration):
                session.executor.spin_once(timeout_sec=0.05)
                if time.monotonic() - last_report >= 1.0:
                    last_report = time.monotonic()
                    if count[0] == reported:
                        print("no new messages")
                    elif len(arrivals) >= 2:
                        print(rate_line(arrivals))
                    reported = count[0]
                    sys.stdout.flush()
        except KeyboardInterrupt:
            pass
    if len(arrivals) >= 2:
        print(rate_line(arrivals))
    print(f"{count[0]} messages on {args.topic} ({type_name}) in {time.monotonic() - started:.1f} s")
    return 0


def cmd_params(args: argparse.Namespace) -> int:
    node = args.node if args.node.startswith("/") else "/" + args.node
    with graph_session() as session:
        rows = node_parameters(session, node, args.wait)
    print(f"{node} ({len(rows)} parameters)")
    width = max((len(name) for name, *_ in rows), default=0)
    for name, value, descriptor in rows:
        details = [PARAMETER_TYPES.get(descriptor.type, str(descriptor.type))]
        if text := describe_range(descriptor):
            details.append(text)
        if descriptor.read_only:
            details.append("read-only")
        if descriptor.additional_constraints:
            details.append(descriptor.additional_constraints)
        description = f"  {descriptor.description}" if descriptor.description else ""
        print(f"  {name:<{width}} = {describe_value(value)}  ({'; '.join(details)}){description}")
    return 0


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add `granchain graph list|echo|hz|params` to the command's subparsers."""
    p = subparsers.add_parser(
        "graph",
        help="look at a running ROS 2 graph on this machine: list, echo, hz, params",
        description="Look at a discoverable ROS 2 graph on this machine (a `granchain run` graph only with "
        "--discoverable).",
    )
    sub = p.add_subparsers(dest="graph_command", required=True)

    def wait_option(q: argparse.ArgumentParser) -> None:
        q.add_argument(
            "--wait",
            type=float,
            default=DEFAULT_WAIT,
            metavar="S",
            help=f"seconds to wait for discovery (default {DEFAULT_WAIT:g})",
        )

    q = sub.add_parser("list", help="nodes, and topics with types and publisher/subscriber counts")
    wait_option(q)
    q.set_defaults(func=cmd_list)

    q = sub.add_parser("echo", help="print a topic's messages as YAML (long arrays summarised)")
    q.add_argument("topic", metavar="TOPIC")
    q.add_argument("--count", type=int, default=0, metavar="N", help="stop after N messages (default: Ctrl-C)")
    q.add_argument(
        "--array-items",
        type=int,
        default=ARRAY_ITEMS,
        metavar="N",
        help=f"values shown before an array is summarised (default {ARRAY_ITEMS})",
    )
    wait_option(q)
    q.set_defaults(func=cmd_echo)

    q = sub.add_parser("hz", help="rate at which a topic's messages arrive (wall-clock time)")
    q.add_argument("topic", metavar="TOPIC")
    q.add_argument("--window", type=int, default=100, metavar="N", help="messages in the rate window (default 100)")
    q.add_argument("--duration", type=float, default=0.0, metavar="S", help="stop after S seconds (default: Ctrl-C)")
    wait_option(q)
    q.set_defaults(func=cmd_hz)

    q = sub.add_parser("params", help="a node's parameters: values, types, ranges, descriptions")
    q.add_argument("node", metavar="NODE", help="node name, e.g. /function_generator")
    wait_option(q)
    q.set_defaults(func=cmd_params)
