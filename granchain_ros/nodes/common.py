"""What every granchain node shares: QoS, parameters declared from one table, health reporting, the main loop.

Names: every topic and service of a node is relative (`chain/state`, `~/fire`), so a rig started
in a namespace (`-r __ns:=/rig1`) keeps its streams to itself. /clock stays `/clock` in the code,
because rclpy's time source listens there: each rig remaps it to its own (`RIG_REMAPS`:
`/clock:=clock`, which rcl expands to `NS/clock`). /diagnostics is global, as in ROS.
"""

from __future__ import annotations

import contextlib
import faulthandler
import os
from collections.abc import Callable, Sequence
from typing import Any

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from lifecycle_msgs.msg import State
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.exceptions import (
    InvalidParameterTypeException,
    InvalidParameterValueException,
)
from rclpy.executors import ExternalShutdownException
from rclpy.lifecycle import LifecycleNodeMixin, LifecycleState, TransitionCallbackReturn
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from ..base.errors import InputError, ParameterError
from ..instruments.visa import InstrumentError
from .parameters import Changes, NodeParameters, P, ParameterSpec, param

#: Depth of the block streams: flow control keeps far fewer blocks in flight than this.
STREAM_DEPTH = 16
#: The simulated time every rig's nodes follow (remapped per rig by RIG_REMAPS) and the global health topic.
CLOCK_TOPIC = "/clock"
DIAGNOSTICS_TOPIC = "/diagnostics"
#: Remappings every node of a rig gets: its own clock, NS/clock in a namespace (/clock in the root one).
RIG_REMAPS = ("-r", "/clock:=clock")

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


def reader_qos(durability: DurabilityPolicy = DurabilityPolicy.TRANSIENT_LOCAL) -> QoSProfile:
    """Readers of sequence-numbered streams: reliable and keep-all, so a reader that falls behind loses nothing.

    A keep-last reader drops the oldest unread block once `depth` are waiting; keep-all keeps
    them, and a reader whose queue is full stops acknowledging, which holds back a publisher
    that paces by acknowledgements (replay). History is not part of QoS matching: these
    readers match the keep-last publishers of `stream_qos`.
    """
    return QoSProfile(reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_ALL, depth=STREAM_DEPTH,
                      durability=durability)  # fmt: skip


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


#: rclpy.Node options of a node in a private graph (one process that no other discovers: `granchain run` without
#: --discoverable): no parameter services and no /rosout, which nothing outside the process could reach.
PRIVATE_NODE_OPTIONS = {"start_parameter_services": False, "enable_rosout": False}


def unheard(node: Node) -> None:
    """In a private graph: drop the node's /parameter_events publisher (nothing outside the process hears it).

    rclpy publishes one event per parameter declared or set, and leaves it out when the node has no such
    publisher (what `destroy_node` does too).
    """
    publisher = getattr(node, "_parameter_event_publisher", None)
    if publisher is not None:
        node._parameter_event_publisher = None
        node.destroy_publisher(publisher)


#: The exit code of an entry point stopped by SIGINT or SIGTERM (every granchain command's).
EXIT_INTERRUPTED = 130
#: A parameter every node reads at start (not declared): true refuses a parameter the node does not have.
STRICT_PARAMETERS = "strict_parameters"
#: Set by `spin_node`: this process runs one node (its executable), so every parameter given is meant for it.
_ONE_NODE_PROCESS = False
#: Set once a node executable (spin_node) is stopping on a signal: its clean-up then takes the safe state without
#: announcing a lifecycle transition (rclpy's own signal handler shuts the context down meanwhile, and a
#: transition caught half-way logged "Failed to complete transition 7, current state is (4, 'finalized')").
_STOPPING_ON_A_SIGNAL = False


class GranchainNode(Node):
    """A node with checked parameters and a health status on /diagnostics.

    With `private` (a node of a private graph) it has none of the interfaces only other processes
    could use: parameter services, type description service, /rosout, /parameter_events
    (`PRIVATE_NODE_OPTIONS`, `unheard`); its parameters and health work as everywhere.

    Subclasses declare their parameters with `self.params = self.declare_params(XParameters)`, a
    `parameters.NodeParameters` class (docs/nodes.md shows its table), and read them as `self.params.NAME`.
    rclpy applies each descriptor's range and type first, then `ParameterSpec.validate` runs (open
    ends, choices, a node's own check). A refused value, from rclpy or from the check, leaves the
    node running with the old one and sets its health to WARN naming the parameter. A number written as an integer for a
    float parameter (`-p duration:=1`) is taken as that float.
    """

    #: What /diagnostics names as the hardware: the instrument nodes set their instrument's address and identity.
    hardware_id = "granchain"
    #: The node's parameters (`declare_params`), each a typed attribute.
    params: NodeParameters

    def __init__(self, name: str, sim_time: bool = True, private: bool = False, **kwargs: Any) -> None:
        overrides = list(kwargs.pop("parameter_overrides", []))
        if private:
            kwargs.update(PRIVATE_NODE_OPTIONS)
            overrides.insert(0, Parameter("start_type_description_service", value=False))
        super().__init__(name, parameter_overrides=overrides, **kwargs)
        if private:
            unheard(self)
        # The command line and params files win over the overrides given in code (`granchain run` passes the
        # scene's values that way, and `granchain run ... -- --ros-args -p name:=value` changes them).
        with self.handle:
            given = self.handle.get_parameters(Parameter)
        self._parameter_overrides.update(given)
        self._given_parameters = dict(given)
        # use_sim_time: simulated time (/clock) unless the node is a time source; settable either way. In a private
        # graph nothing reads a node's clock (every message carries its simulated time), so no node follows /clock
        # unless told to: one /clock subscription fewer per node, each of which the executor would serve per block.
        if "use_sim_time" not in given and not any(p.name == "use_sim_time" for p in overrides):
            self.set_parameters([Parameter("use_sim_time", value=bool(sim_time) and not private)])
        self._specs: dict[str, ParameterSpec] = {}
        self._frozen: set[str] = set()
        self.add_pre_set_parameters_callback(self._coerce_parameters)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self._diagnostics = self.create_publisher(DiagnosticArray, DIAGNOSTICS_TOPIC, 10)
        self._wall_clock = Clock(clock_type=ClockType.SYSTEM_TIME)
        self._health = (OK, "starting", {})
        self.create_timer(1.0, self._publish_health, clock=Clock(clock_type=ClockType.STEADY_TIME))

    # -- parameters --------------------------------------------------------------------
    def declare_params(self, parameters: type[P]) -> P:
        """Declare every parameter of the `NodeParameters` class (in its table's order); return them bound to this
        node, each read as a typed attribute (`self.params.q_factor`).

        A value refused at start (command line, params file, `parameter_overrides`) raises a
        `ParameterError` naming this node, the parameter, the value and what is allowed.
        """
        self._specs.update({spec.name: spec for spec in parameters.table})  # a check may look at those declared later
        for spec in parameters.table:
            if spec.name in self._parameter_overrides:  # rclpy takes overrides as given: coerce them first
                self._parameter_overrides[spec.name] = spec.coerced(self._parameter_overrides[spec.name])
            default = spec.ros_type if spec.type is list and not spec.default else spec.default
            try:
                self.declare_parameter(spec.name, default, spec.descriptor())
            except (InvalidParameterValueException, InvalidParameterTypeException):
                error = self._refusal_at_start(spec)
                # Nothing of the subclass exists yet: rclpy's own teardown, so that the context's
                # shutdown does not call the subclass's destroy_node on a half-built node.
                Node.destroy_node(self)
                raise error from None
        if _ONE_NODE_PROCESS:  # a process of several nodes (granchain run) gives each the others' parameters too
            self._unknown_parameters(parameters)
        return parameters(self)

    def _unknown_parameters(self, parameters: type[NodeParameters]) -> None:
        """A parameter given (command line, params file) that this node does not have: a WARN naming the nearest one
        it has (rclpy would ignore it silently, so a typo in a params file changed nothing); with the parameter
        `strict_parameters:=true` a ParameterError instead. (`granchain run`: nodes/graph.py, over the graph.)"""
        import difflib

        node = self.get_name()
        try:
            strict = self.strict_parameters()
        except ParameterError:
            Node.destroy_node(self)
            raise
        known = [spec.name for spec in parameters.table]
        for name, value in sorted(self.unknown_parameters().items()):
            nearest = difflib.get_close_matches(name, known, n=1, cutoff=0.0)
            hint = f"the nearest it has is {nearest[0]}" if nearest else "it has none"
            if strict:
                Node.destroy_node(self)
                raise ParameterError(f"{node}: {name}", value, f"is not a parameter of this node ({hint}); "
                                     f"{STRICT_PARAMETERS} is true")  # fmt: skip
            self.get_logger().warning(f"unknown parameter {name} is ignored ({hint}); "
                                      f"-p {STRICT_PARAMETERS}:=true refuses it instead")  # fmt: skip

    def given_parameters(self) -> dict[str, Any]:
        """The parameters given on the command line or in a params file (not those of the code), name: value."""
        return {n: p.value for n, p in self._given_parameters.items() if not n.startswith("qos_overrides.")}

    def unknown_parameters(self) -> dict[str, Any]:
        """The given parameters (`given_parameters`) this node has not declared, name: value."""
        declared = set(self._parameters) | {STRICT_PARAMETERS}
        return {n: v for n, v in self.given_parameters().items() if n not in declared}

    def parameter_names(self) -> list[str]:
        """The names of the node's own parameters (its table's)."""
        return list(self._specs)

    def strict_parameters(self) -> bool:
        """Whether `strict_parameters:=true` was given (an unknown parameter then refused); not a bool: refused."""
        value = self.given_parameters().get(STRICT_PARAMETERS, False)
        if not isinstance(value, bool):
            raise ParameterError(f"{self.get_name()}: {STRICT_PARAMETERS}", value, "must be true or false")
        return value

    def _values(self, pending: Sequence[Parameter] = ()) -> dict[str, Any]:
        """Every declared parameter's value by name, `pending` ones as they would be; overrides or defaults
        for those not declared yet (a node's check may look at a parameter declared after its own)."""
        values = {}
        for name, spec in self._specs.items():
            if self.has_parameter(name):
                parameter = self.get_parameter_or(name)
                values[name] = parameter.value if parameter.type_ != Parameter.Type.NOT_SET else []
            elif name in self._parameter_overrides:
                values[name] = self._parameter_overrides[name].value
            else:
                values[name] = spec.default
        values.update({p.name: p.value if p.type_ != Parameter.Type.NOT_SET else [] for p in pending})
        return values

    def _refusal_at_start(self, spec: ParameterSpec) -> ParameterError:
        """The one-line error for a value rclpy or the check refused while declaring: the check's words."""
        override = self._parameter_overrides.get(spec.name)
        value = override.value if override is not None else spec.default
        try:
            spec.validate(value, self._values())
        except InputError as exc:
            if exc.allowed:
                return ParameterError(f"{self.get_name()}: {exc.key}", exc.value, exc.allowed)
            return ParameterError(f"{self.get_name()}: {exc}")
        return ParameterError(f"{self.get_name()}: {spec.name}", value, spec.type_requirement)

    def begin_run(self) -> None:
        """Refuse further changes of the parameters fixed once the run starts (`Changes.UNTIL_RUN`)."""
        self._frozen.update(n for n, s in self._specs.items() if s.changes is Changes.UNTIL_RUN)

    def _coerce_parameters(self, params: list[Parameter]) -> list[Parameter]:
        """Pre-set callback (set_parameters and the parameter services): integers for floats become floats."""
        return [self._specs[p.name].coerced(p) if p.name in self._specs else p for p in params]

    def _on_set_parameters(self, params: list[Parameter]) -> SetParametersResult:
        for p in params:
            if p.name in self._frozen:
                return SetParametersResult(successful=False, reason=f"{p.name} cannot change while the node runs")
            spec = self._specs.get(p.name)
            if spec is None:
                continue
            try:
                spec.validate(p.value, self._values(params))
            except InputError as exc:
                return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    def set_parameters_atomically(self, parameter_list: list[Parameter]) -> SetParametersResult:
        """rclpy's, reporting WARN on /diagnostics when the change is refused (by rclpy or by a check).

        rclpy's parameter services call this for every request.
        """
        result = super().set_parameters_atomically(parameter_list)
        if not result.successful:
            names = ", ".join(p.name for p in parameter_list)
            self.report(WARN, f"refused {names}: {result.reason}")
        return result

    def set_parameters(self, parameter_list: list[Parameter]) -> list[SetParametersResult]:
        """rclpy's (one parameter at a time, in order), reporting each refusal as `set_parameters_atomically` does."""
        return [self.set_parameters_atomically([p]) for p in parameter_list]

    # -- health ------------------------------------------------------------------------
    def report(self, level: bytes, message: str, quiet: bool = False, **values: Any) -> None:
        """Set the node's health status and publish it at once (logged when it changes, unless `quiet`)."""
        changed = self._health[:2] != (level, message)
        self._health = (level, message, values)
        if not self.context.ok():  # stopping after a signal: neither /diagnostics nor /rosout can be published
            return
        self._publish_health()
        if not changed or quiet:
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

    def health_values(self) -> dict[str, Any]:
        """Key-values every health report carries besides the node's own (the lifecycle state of managed nodes)."""
        return {}

    def _publish_health(self) -> None:
        """/diagnostics, stamped in one time base for every node: the system (wall) clock, whatever use_sim_time."""
        if not self.context.ok():  # stopping after a signal (rclpy shut the context down): nobody can hear it
            return
        level, message, values = self._health
        status = DiagnosticStatus(
            level=level, name=self.get_fully_qualified_name(), message=message, hardware_id=self.hardware_id
        )
        status.values = [KeyValue(key=str(k), value=str(v)) for k, v in {**self.health_values(), **values}.items()]
        array = DiagnosticArray(status=[status])
        array.header.stamp = self._wall_clock.now().to_msg()
        self._diagnostics.publish(array)


class ManagedParameters(NodeParameters):
    """The managed nodes' own parameter, last in the function generator's and the vibrometer's tables."""

    autostart: bool = param(True, "configure and activate at start; false: wait for the lifecycle transitions "
                            "(~/change_state)", changes=Changes.NEVER)  # fmt: skip


#: The lifecycle transitions `ManagedNode.drive` takes, by name.
TRANSITIONS = ("configure", "activate", "deactivate", "cleanup", "shutdown")


class ManagedNode(LifecycleNodeMixin, GranchainNode):
    """A managed (lifecycle) node on an instrument, real or simulated (rclpy.lifecycle).

    The subclass implements `configure_instrument` (open it, check its identity), `activate_instrument`
    (arm it), `safe_state` (put it in its safe state, never raising) and `close_instrument`.
    Transitions: configure opens; activate arms; deactivate goes to the safe state; cleanup and
    shutdown go to the safe state and close; an error in a transition goes to the safe state
    and closes (the node is then unconfigured). A transition refused by the instrument
    (an `InstrumentError`) fails: the node stays where it was, its health is ERROR and
    `transition_error` says why. With `autostart` (a parameter, default true) the node
    configures and activates itself at start, so a plain entry point runs by itself; the
    lifecycle services (`~/change_state`, `~/get_state`, ...) drive it otherwise.
    """

    params: ManagedParameters

    def __init__(self, name: str, **kwargs: Any) -> None:
        private = bool(kwargs.get("private", False))
        GranchainNode.__init__(self, name, **kwargs)
        # Private: no lifecycle services either; the graph takes the transitions by calling `drive`.
        LifecycleNodeMixin.__init__(self, enable_communication_interface=not private)
        self.transition_error = ""  # why the last transition failed ("" : it did not)

    # -- what the subclass implements ------------------------------------------------------
    def configure_instrument(self) -> None:
        """Open the instrument and check its identity; InstrumentError when it cannot."""

    def activate_instrument(self) -> None:
        """Arm the instrument; InstrumentError when it cannot."""

    def deactivate_instrument(self) -> None:
        """Stop taking triggers; put the instrument in its safe state (never raises)."""
        self.safe_state()

    def safe_state(self) -> None:
        """The instrument's safe state (0 V dc for a generator); never raises."""

    def close_instrument(self) -> None:
        """The safe state, then close the instrument; never raises."""

    # -- the lifecycle -------------------------------------------------------------------
    @property
    def lifecycle_state(self) -> str:
        """The current lifecycle state: unconfigured, inactive, active, finalized (or a transition's)."""
        return self._state_machine.current_state[1]

    def health_values(self) -> dict[str, Any]:
        return {"lifecycle_state": self.lifecycle_state}

    def autostart(self) -> None:
        """With `autostart`: configure, then activate (a failure is reported, the node stays up)."""
        if self.params.autostart and self.drive("configure") is None:
            self.drive("activate")

    def drive(self, transition: str) -> str | None:
        """Take `transition` (one of TRANSITIONS); None when done, else why it failed."""
        if transition not in TRANSITIONS:
            raise ValueError(f"unknown transition {transition!r}: one of {', '.join(TRANSITIONS)}")
        self.transition_error = ""
        before = self.lifecycle_state
        try:
            result = getattr(self, f"trigger_{transition}")()
        except Exception as exc:  # rcl refuses a transition that is not available from this state
            result, self.transition_error = TransitionCallbackReturn.ERROR, str(exc)
        if result == TransitionCallbackReturn.SUCCESS:
            return None
        return self.transition_error or f"not possible from state {before} (now {self.lifecycle_state})"

    def _transition(self, name: str, action: Callable[[], None]) -> TransitionCallbackReturn:
        try:
            action()
        except InstrumentError as exc:
            self.transition_error = str(exc)
            self.safe_state()
            self.report(ERROR, f"{name} failed: {exc}")
            return TransitionCallbackReturn.FAILURE
        return TransitionCallbackReturn.SUCCESS

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        return self._transition("configure", self.configure_instrument)

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        return self._transition("activate", self.activate_instrument)

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.deactivate_instrument()
        return TransitionCallbackReturn.SUCCESS

    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.close_instrument()
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.close_instrument()
        return TransitionCallbackReturn.SUCCESS

    def on_error(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.close_instrument()
        return TransitionCallbackReturn.SUCCESS

    def destroy_node(self) -> None:
        """Shut down first (safe state, instrument closed) unless already finalized."""
        state_machine = getattr(self, "_state_machine", None)  # absent when the parameters were refused
        running = (State.PRIMARY_STATE_UNCONFIGURED, State.PRIMARY_STATE_INACTIVE, State.PRIMARY_STATE_ACTIVE)
        if state_machine is not None and state_machine.current_state[0] in running:
            if self.context.ok() and not _STOPPING_ON_A_SIGNAL:
                self.drive("shutdown")
            else:  # Ctrl-C: the context is (being) shut down, no transition can be announced; the safe state still
                self.close_instrument()
        super().destroy_node()


def init_ros(args: list[str] | None = None) -> None:
    """rclpy.init with the process's (or the given) arguments; what rcl refuses is an InputError naming it.

    Each --params-file must be an existing file (rcl's own message names neither well).
    """
    import re
    import sys

    from rclpy._rclpy_pybind11 import RCLError

    from ..base.errors import FileError, OptionError

    given = sys.argv if args is None else args
    for flag, value in zip(given, given[1:], strict=False):
        if flag == "--params-file" and not os.path.isfile(value):
            said = "is a folder" if os.path.isdir(value) else "no such file"
            raise FileError(f"{value}: {said} (given to --params-file)")
    import tempfile

    # rcl logs "[ERROR] ... Failed to parse global arguments" to stderr before it raises: the log is held back
    # while rcl starts and shown only when it started (a refusal is the one line below instead).
    with tempfile.TemporaryFile() as held:
        sys.stderr.flush()
        saved = os.dup(2)
        os.dup2(held.fileno(), 2)
        try:
            rclpy.init(args=args)
            failed = None
        except RCLError as exc:
            failed = exc
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        if failed is not None:
            reason = re.sub(r", at [^,]*?:\d+", "", str(failed)).strip()
            raise OptionError(f"--ros-args: {reason}") from None
        held.seek(0)
        logged = held.read()
        if logged:
            sys.stderr.buffer.write(logged)
            sys.stderr.flush()


def _interrupt_by_raising() -> None:
    """SIGINT and SIGTERM raise KeyboardInterrupt from here on (the start-up handler of `granchain_ros` exits at
    once). rclpy.init chains its own handlers to these: a running node stops through its clean-up and exits 130
    with one line (the signal contract of every entry point, docs/robustness.md)."""
    import signal
    import threading

    def interrupt(signum: int, frame: object) -> None:
        raise KeyboardInterrupt

    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, interrupt)


def _ignore_signals() -> None:
    """SIGINT and SIGTERM are ignored from here on (a node stopping after the first one)."""
    import signal
    import threading

    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, signal.SIG_IGN)


def _quiet_half_built_tasks() -> None:
    """Drop one unraisable exception: a signal's KeyboardInterrupt can land inside the constructor of an rclpy
    Task (spin makes one per callback), and the half-built Task's `Future.__del__` then fails with AttributeError
    (no `_exception`) when it is collected: Python prints that as "Exception ignored in ..." with a traceback,
    after the node's one line (seen once in a loaded run of tests/cli/test_start_up_signals.py). Every other
    unraisable exception is printed as before."""
    import sys

    default = sys.unraisablehook

    def hook(unraisable: Any) -> None:
        where = unraisable.object
        if (isinstance(unraisable.exc_value, AttributeError) and getattr(where, "__module__", None) == "rclpy.task"
                and getattr(where, "__qualname__", None) == "Future.__del__"):  # fmt: skip
            return
        default(unraisable)

    sys.unraisablehook = hook


def _interrupted_while_starting() -> int:
    import sys

    print("granchain: interrupted while starting; nothing was begun", file=sys.stderr)
    return EXIT_INTERRUPTED


def spin_node(factory: Callable[[], Node], args: list[str] | None = None) -> int:
    """Run one node until Ctrl-C or shutdown; bad parameters exit 2 with the reason, no traceback."""
    import sys

    from ..base.env import set_environment_defaults

    global _ONE_NODE_PROCESS, _STOPPING_ON_A_SIGNAL
    set_environment_defaults()  # DDS on loopback unless the user says otherwise
    # A node that dies on a fatal signal (a crash in native code: rcl, DDS, a compiled kernel) prints its threads'
    # Python stacks before it goes, so the launcher's log says where; SIGINT and SIGTERM are not affected.
    with contextlib.suppress(OSError, ValueError, AttributeError, RuntimeError):  # a stderr without a descriptor
        faulthandler.enable()
    _interrupt_by_raising()
    _quiet_half_built_tasks()
    try:
        init_ros(args)
    except InputError as exc:  # a missing --params-file, ROS arguments rcl cannot parse: one line
        print(f"granchain: {exc.line()}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return _interrupted_while_starting()
    node = None
    try:
        # The executor first: a Ctrl-C right after the node's first report must not land in its constructor.
        executor = rclpy.get_global_executor()
        _ONE_NODE_PROCESS = True
        node = factory()
        rclpy.spin(node, executor)
    except InputError as exc:  # a parameter refused at start: one line, no traceback
        print(f"granchain: {exc.line()}", file=sys.stderr)
        return 2
    except (KeyboardInterrupt, ExternalShutdownException):  # from its first report on, the node is up: a clean stop
        _STOPPING_ON_A_SIGNAL = True
    except Exception:
        # rclpy's Ctrl-C handler shuts the context down; an executor building its wait set at that moment raises
        # RCLError ("the given context is not valid"): that is the same Ctrl-C, not a failure.
        if rclpy.ok():
            raise
        _STOPPING_ON_A_SIGNAL = True
    finally:
        _ignore_signals()  # the clean-up below is not cut short by a second signal (SIGTERM to the group after ^C)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    # Only a signal (or a shutdown from outside, which only a signal's handler does here) ends a spinning node.
    program = os.path.basename(sys.argv[0]) if sys.argv else ""
    program = program if program.startswith("granchain") else "the node"
    print(f"granchain: interrupted; {program} stopped cleanly", file=sys.stderr)
    return EXIT_INTERRUPTED
