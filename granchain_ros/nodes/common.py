"""What every granchain node shares: QoS, validated parameters, health reporting, the main loop."""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")

import rclpy  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue  # noqa: E402
from rcl_interfaces.msg import SetParametersResult  # noqa: E402
from rclpy.clock import Clock, ClockType  # noqa: E402
from rclpy.exceptions import InvalidParameterValueException  # noqa: E402
from rclpy.executors import ExternalShutdownException  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy  # noqa: E402

from ..errors import SceneError  # noqa: E402

#: Depth of the block streams: flow control keeps far fewer blocks in flight than this.
STREAM_DEPTH = 16

OK = DiagnosticStatus.OK
WARN = DiagnosticStatus.WARN
ERROR = DiagnosticStatus.ERROR


def stream_qos(depth: int = STREAM_DEPTH) -> QoSProfile:
    """Block streams: reliable, keep-last `depth`, transient-local.

    Reliable: no block is dropped while readers keep up (they do: the horn runs only a few
    blocks ahead of /clock). Transient-local: a reader that matches a little late (another
    process, a slow start) still gets the first blocks, so the order nodes start in does not
    lose data.
    """
    return QoSProfile(
        reliability=ReliabilityPolicy.RELIABLE,
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        durability=DurabilityPolicy.TRANSIENT_LOCAL,
    )


def clock_qos() -> QoSProfile:
    """/clock: reliable, volatile (only the newest time matters)."""
    return QoSProfile(reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST, depth=8)


def latched_qos(depth: int = 16) -> QoSProfile:
    """Reliable and transient-local: a late subscriber still gets the settings published before it."""
    return QoSProfile(
        reliability=ReliabilityPolicy.RELIABLE,
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        durability=DurabilityPolicy.TRANSIENT_LOCAL,
    )


Validator = Callable[[Any], Any]


class GranchainNode(Node):
    """A node with validated parameters and a health status on /diagnostics.

    Subclasses declare parameters with `parameter(name, default, check, description)`;
    `check(value)` returns the accepted value or raises `SceneError`, whose text becomes
    the refusal reason. A refused value leaves the node running with the old one.
    """

    def __init__(self, name: str, sim_time: bool = True, **kwargs: Any) -> None:
        overrides = list(kwargs.pop("parameter_overrides", []))
        if sim_time:
            overrides.append(Parameter("use_sim_time", value=True))
        super().__init__(name, parameter_overrides=overrides, **kwargs)
        self._checks: dict[str, Validator] = {}
        self._frozen: set[str] = set()
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self._diagnostics = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self._health = (OK, "starting", {})
        self.create_timer(1.0, self._publish_health, clock=Clock(clock_type=ClockType.STEADY_TIME))

    # -- parameters --------------------------------------------------------------------
    def parameter(self, name: str, default: Any, check: Validator, description: str = "") -> Any:
        """Declare a parameter whose values pass `check`; return its (checked) value."""
        from rcl_interfaces.msg import ParameterDescriptor

        self._checks[name] = check
        try:
            value = self.declare_parameter(name, default, ParameterDescriptor(description=description)).value
        except InvalidParameterValueException:
            # A bad value from the command line or a params file: refuse to start, say why.
            exc = self._last_refusal
            raise SceneError(f"{self.get_name()}: {exc.key}", exc.value, exc.allowed) from None
        return check(value)

    def freeze(self, *names: str) -> None:
        """Refuse further changes of `names` (for example once a run has started)."""
        self._frozen.update(names)

    def _on_set_parameters(self, params: list[Parameter]) -> SetParametersResult:
        for p in params:
            if p.name in self._frozen:
                return SetParametersResult(successful=False, reason=f"{p.name} cannot change while the node runs")
            check = self._checks.get(p.name)
            if check is None:
                continue
            try:
                check(p.value)
            except SceneError as exc:
                self._last_refusal = exc
                self.report(WARN, f"refused {p.name}: {exc}")
                return SetParametersResult(successful=False, reason=str(exc))
        self.on_parameters_changed([p.name for p in params])
        return SetParametersResult(successful=True)

    def on_parameters_changed(self, names: list[str]) -> None:
        """Called after accepted changes (the new values are set right after the callback returns)."""

    # -- health ------------------------------------------------------------------------
    def report(self, level: bytes, message: str, **values: Any) -> None:
        """Set the node's health status and publish it at once (logged when it changes)."""
        changed = self._health[:2] != (level, message)
        self._health = (level, message, values)
        self._publish_health()
        if not changed:
            return
        # rclpy ties a severity to each logging call site: one call per level.
        if level == OK:
            self.get_logger().info(message)
        elif level == WARN:
            self.get_logger().warning(message)
        else:
            self.get_logger().error(message)

    @property
    def health(self) -> tuple[bytes, str, dict]:
        return self._health

    def _publish_health(self) -> None:
        level, message, values = self._health
        status = DiagnosticStatus(
            level=level, name=self.get_fully_qualified_name(), message=message, hardware_id="granchain"
        )
        status.values = [KeyValue(key=str(k), value=str(v)) for k, v in values.items()]
        array = DiagnosticArray(status=[status])
        array.header.stamp = self.get_clock().now().to_msg()
        self._diagnostics.publish(array)


def checked(fn: Callable[..., Any], key: str, *args: Any, **kwargs: Any) -> Validator:
    """A validator from a `granchain_ros.validation` function: checked(number, "frequency", "Hz", 0, 1e9)."""
    return lambda value: fn(value, key, *args, **kwargs)


def backend(visa_meaning: str) -> Validator:
    """A validator for a node's `backend` parameter: sim (the model) or visa (`visa_meaning`)."""

    def check(value: Any) -> str:
        if value not in ("sim", "visa"):
            raise SceneError("backend", value, f"must be sim (the model) or visa ({visa_meaning})")
        return value

    return check


def flag(key: str) -> Validator:
    """A validator for a true/false parameter."""

    def check(value: Any) -> bool:
        if not isinstance(value, bool):
            raise SceneError(key, value, "must be true or false")
        return value

    return check


def spin_node(factory: Callable[[], Node], args: list[str] | None = None) -> int:
    """Run one node until Ctrl-C or shutdown; bad parameters exit 2 with the reason, no traceback."""
    import sys

    rclpy.init(args=args)
    node = None
    try:
        node = factory()
        rclpy.spin(node)
    except SceneError as exc:
        print(f"granchain: parameter error: {exc}", file=sys.stderr)
        return 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0
