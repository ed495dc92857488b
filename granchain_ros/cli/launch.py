"""`granchain launch FILE.launch.yaml [name:=value ...]`: ROS 2 YAML launch files without the launch wheel.

There is no wheel of ros2/launch, so this module reads the part of the ROS 2 YAML launch
format a rig needs and starts each node as a process, the way `ros2 launch` does:

- `arg` (name, default, description): a launch argument, set on the command line as
  `name:=value`; `$(var name)` substitutes it in any value that follows.
- `node` (pkg, exec, name, namespace, param, remap, output, args, ros_args): one process,
  `EXEC [args] [--ros-args ros_args] --ros-args -r __node:=NAME -r __ns:=NS -p name:=value
  --params-file FILE -r from:=to`, in the order launch_ros builds it.
- `group` (a list of actions, or `children:`) with `push-ros-namespace` (namespace): a scope;
  namespaces pushed inside it nest and are popped at its end, like launch arguments declared in it.

Every other action, key or substitution of the format is refused with one line naming it
(`LaunchFileError`, exit 2) rather than ignored, so a file that runs here means the same under
`ros2 launch` on a full ROS install. The keys are the ones the format's own parsers read
(`FORMAT_KEYS`); the shipped launch files are held to `SUPPORTED_KEYS` by a test.

Running: each node's output lines are printed prefixed with its name (`[horn] ...`,
`[rig1/horn] ...` in a namespace); Ctrl-C and SIGTERM are passed to every node (SIGINT, then
SIGTERM and SIGKILL for one that does not stop); when a node exits with a non-zero code the
others are stopped and the launch exits with that code.
"""

from __future__ import annotations

import argparse
import os
import re
import shlex
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

import yaml

from ..base.errors import LaunchFileError, OptionError

PACKAGE = "granchain_ros"

#: Keys of each entity of the ROS 2 YAML launch format, as the format's parsers read them:
#: ros2/launch launch/launch/action.py (`if`, `unless` of every action), actions/declare_launch_argument.py
#: (`arg`), actions/execute_process.py (the process keys of `node`), actions/group_action.py (`group`);
#: ros2/launch_ros launch_ros/launch_ros/actions/node.py (`node`, its `param` and `remap` entries) and
#: actions/push_ros_namespace.py (`push-ros-namespace`, also spelled `push_ros_namespace`);
#: ros2/launch launch_yaml/launch_yaml/entity.py (`children` of a YAML entity).
FORMAT_KEYS: dict[str, frozenset[str]] = {
    "arg": frozenset({"name", "default", "description", "choice", "if", "unless"}),
    "node": frozenset(
        {
            "pkg",
            "exec",
            "name",
            "namespace",
            "param",
            "remap",
            "args",
            "ros_args",
            "exec_name",
            "node-name",
            "output",
            "cwd",
            "launch-prefix",
            "on_exit",
            "respawn",
            "respawn_delay",
            "respawn_max_retries",
            "sigterm_timeout",
            "sigkill_timeout",
            "shell",
            "emulate_tty",
            "env",
            "if",
            "unless",
        }
    ),
    "param": frozenset({"name", "value", "type", "param", "from", "allow_substs"}),
    "remap": frozenset({"from", "to"}),
    "group": frozenset({"children", "scoped", "forwarding", "keep", "if", "unless"}),
    "push-ros-namespace": frozenset({"namespace", "if", "unless"}),
}
FORMAT_KEYS["push_ros_namespace"] = FORMAT_KEYS["push-ros-namespace"]

#: The subset `granchain launch` runs (each a subset of FORMAT_KEYS); everything else is refused.
SUPPORTED_KEYS: dict[str, frozenset[str]] = {
    "arg": frozenset({"name", "default", "description"}),
    "node": frozenset({"pkg", "exec", "name", "namespace", "param", "remap", "output", "args", "ros_args"}),
    "param": frozenset({"name", "value", "from"}),
    "remap": frozenset({"from", "to"}),
    "group": frozenset({"children"}),
    "push-ros-namespace": frozenset({"namespace"}),
    "push_ros_namespace": frozenset({"namespace"}),
}
ACTIONS = ("arg", "node", "group", "push-ros-namespace", "push_ros_namespace")
#: `output` values: every line goes to the screen, prefixed; no launch log file is kept.
OUTPUTS = ("screen", "both")

#: Seconds a node gets to stop after SIGINT, then after SIGTERM, before the next signal.
SIGINT_TIMEOUT = 5.0
SIGTERM_TIMEOUT = 5.0


# -- the description ----------------------------------------------------------------------------
@dataclass(frozen=True)
class LaunchArgument:
    name: str
    default: str | None
    description: str


@dataclass
class NodeAction:
    """One `node` of a launch file, substitutions done: what to start and with which ROS arguments."""

    package: str | None
    executable: str
    name: str | None
    namespace: str | None  # absolute; None: the node's own (the root namespace)
    parameters: list[tuple[str, str]] = field(default_factory=list)  # ("-p", "n:=v") / ("--params-file", path)
    remappings: list[tuple[str, str]] = field(default_factory=list)
    arguments: list[str] = field(default_factory=list)
    ros_arguments: list[str] = field(default_factory=list)
    where: str = "node"

    @property
    def full_name(self) -> str:
        """`/namespace/name` (the executable's name when the file names no node)."""
        base = self.name or self.executable
        if self.namespace in (None, "/"):
            return f"/{base}"
        return f"{self.namespace}/{base}"

    @property
    def label(self) -> str:
        """The output prefix: the full name without its leading slash (`horn`, `rig1/horn`)."""
        return self.full_name.lstrip("/")

    def ros_args(self) -> list[str]:
        """The arguments after the executable, in launch_ros's order."""
        args = list(self.arguments)
        if self.ros_arguments:
            args += ["--ros-args", *self.ros_arguments]
        args.append("--ros-args")
        if self.name is not None:
            args += ["-r", f"__node:={self.name}"]
        if self.namespace is not None:
            args += ["-r", f"__ns:={self.namespace}"]
        for flag, value in self.parameters:
            args += [flag, value]
        for source, target in self.remappings:
            args += ["-r", f"{source}:={target}"]
        return args


@dataclass
class LaunchDescription:
    path: str
    arguments: list[LaunchArgument]  # declared, in file order
    nodes: list[NodeAction]


# -- namespaces (launch_ros.utilities.namespace_utils) ------------------------------------------
def prefix_namespace(base: str | None, namespace: str | None) -> str | None:
    """`namespace` under `base` when relative; an absolute `namespace` stands alone; trailing '/' dropped."""
    if base is None and namespace is None:
        return None
    if namespace is None:
        combined = base
    elif not base or namespace.startswith("/"):
        combined = namespace
    else:
        combined = ("" if base == "/" else base) + "/" + namespace
    return combined if combined == "/" else combined.rstrip("/")


def absolute_namespace(namespace: str | None) -> str | None:
    if namespace is None or namespace.startswith("/"):
        return namespace
    return "/" + namespace


def _check_namespace(namespace: str, where: str) -> str:
    from rclpy.exceptions import InvalidNamespaceException
    from rclpy.validate_namespace import validate_namespace

    try:
        validate_namespace(namespace)
    except InvalidNamespaceException as exc:
        raise LaunchFileError(where, namespace, f"is not a valid ROS namespace ({str(exc).splitlines()[0]})") from None
    return namespace


def _check_node_name(name: str, where: str) -> str:
    from rclpy.exceptions import InvalidNodeNameException
    from rclpy.validate_node_name import validate_node_name

    try:
        validate_node_name(name)
    except InvalidNodeNameException as exc:
        raise LaunchFileError(where, name, f"is not a valid ROS node name ({str(exc).splitlines()[0]})") from None
    return name


# -- reading the file ---------------------------------------------------------------------------
def substitute(text: str, config: Mapping[str, str], where: str) -> str:
    """`text` with each `$(var NAME)` replaced by the launch argument NAME; other substitutions are refused."""
    out, i = [], 0
    while (start := text.find("$(", i)) >= 0:
        out.append(text[i:start])
        end = text.find(")", start)
        body = text[start + 2 : end] if end >= 0 else text[start + 2 :]
        if end < 0 or "$(" in body:
            raise LaunchFileError(where, text, "has a $( without its ) or a nested substitution")
        words = body.split()
        if not words or words[0] != "var":
            raise LaunchFileError(where, text, f"$({body}): granchain launch substitutes only $(var NAME)")
        if len(words) != 2:
            raise LaunchFileError(where, text, "$(var NAME) takes one argument name")
        if words[1] not in config:
            raise LaunchFileError(where, text, f"no launch argument {words[1]!r} is declared before this point")
        out.append(config[words[1]])
        i = end + 1
    out.append(text[i:])
    return "".join(out)


def _keys(entity: Any, kind: str, where: str) -> dict:
    """`entity` as a mapping whose keys are all in the supported subset of `kind`."""
    if not isinstance(entity, dict):
        raise LaunchFileError(where, entity, f"must be a mapping of {kind} keys")
    for key in entity:
        if key in SUPPORTED_KEYS[kind]:
            continue
        supported = ", ".join(sorted(SUPPORTED_KEYS[kind]))
        if key in FORMAT_KEYS[kind]:
            raise LaunchFileError(
                f"{where}.{key}: a key of the ROS 2 launch format that granchain launch does not run "
                f"(it runs {kind} keys {supported})"
            )
        raise LaunchFileError(f"{where}.{key}: not a key of the ROS 2 launch format's {kind} (supported: {supported})")
    return entity


def _text(entity: dict, key: str, where: str, config: Mapping[str, str] | None, required: bool = True) -> str | None:
    """A string key (substitutions done when `config` is given); None when absent and not required."""
    if key not in entity:
        if required:
            raise LaunchFileError(f"{where}: needs {key}")
        return None
    value = entity[key]
    if not isinstance(value, str):
        raise LaunchFileError(f"{where}.{key}", value, "must be a string (the launch format reads text here; quote it)")
    return substitute(value, config, f"{where}.{key}") if config is not None else value


def _yaml_value(text: str, name: str, where: str) -> Any:
    """A substituted parameter text read as YAML, the way launch_ros types it when the file gives no type."""
    try:
        value = yaml.safe_load(text) if text else ""
    except yaml.YAMLError:
        raise LaunchFileError(where, text, f"parameter {name}: is not valid YAML") from None
    if isinstance(value, str) and _looks_numeric(value):
        raise LaunchFileError(
            where,
            text,
            f"parameter {name}: ros2 launch reads this as a string, not a number (YAML 1.1 wants a dot and a signed "
            "exponent: 2.0e-6, 7.3e+4 or 73000.0)",
        )
    return value


def _looks_numeric(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return text.strip().lower() not in ("nan", "inf", "-inf", "+inf", "infinity", "-infinity")


def _parameter_value(raw: Any, name: str, where: str, config: Mapping[str, str]) -> Any:
    """A `value` of a `param` entry: a YAML scalar or a list of them, strings substituted and YAML-read."""
    if isinstance(raw, str):
        value = _yaml_value(substitute(raw, config, where), name, where)
    elif isinstance(raw, list):
        if not raw:
            raise LaunchFileError(where, raw, f"parameter {name}: an empty list has no type (ROS 2 refuses it)")
        value = [_yaml_value(substitute(v, config, where), name, where) if isinstance(v, str) else v for v in raw]
    else:
        value = raw
    items = value if isinstance(value, list) else [value]
    kinds = {type(v) for v in items}
    if not kinds <= {bool, int, float, str} or len(kinds) != 1:
        raise LaunchFileError(
            where, raw, f"parameter {name}: must be a bool, integer, float or string, or a list of one of those kinds"
        )
    return value


def render_parameter(value: Any) -> str:
    """A parameter value as `-p name:=VALUE` text that rcl reads back with the same type."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return "'" + value.replace("'", "''") + "'"
    return "[" + ", ".join(render_parameter(v) for v in value) + "]"


@dataclass
class _Scope:
    config: dict[str, str]
    namespace: str | None


class _Reader:
    """Walks a launch file's actions in order, as launch visits them: arguments set, namespaces pushed, nodes kept."""

    def __init__(self) -> None:
        self.declared: list[LaunchArgument] = []
        self.nodes: list[NodeAction] = []

    def children(self, entity: Any, where: str) -> list:
        if isinstance(entity, dict):
            _keys(entity, "group", where)
            entity = entity.get("children")
        if not isinstance(entity, list):
            raise LaunchFileError(where, entity, "must be a list of actions")
        return entity

    def actions(self, entries: list, scope: _Scope, where: str) -> None:
        for index, entry in enumerate(entries):
            at = f"{where}[{index}]"
            if not isinstance(entry, dict) or len(entry) != 1:
                raise LaunchFileError(at, entry, "must be one action: a mapping with one key (arg, node, group, ...)")
            ((kind, body),) = entry.items()
            at = f"{at}.{kind}"
            if kind not in ACTIONS:
                raise LaunchFileError(f"{at}: granchain launch runs only the actions {', '.join(ACTIONS[:4])}")
            if kind == "arg":
                self.argument(body, scope, at)
            elif kind == "node":
                self.node(body, scope, at)
            elif kind == "group":
                inner = _Scope(dict(scope.config), scope.namespace)  # scoped: popped at the group's end
                self.actions(self.children(body, at), inner, at)
            else:
                entity = _keys(body, kind, at)
                pushed = _text(entity, "namespace", at, scope.config)
                scope.namespace = _check_namespace(absolute_namespace(prefix_namespace(scope.namespace, pushed)), at)

    def argument(self, body: Any, scope: _Scope, where: str) -> None:
        entity = _keys(body, "arg", where)
        name = _text(entity, "name", where, None)
        default = _text(entity, "default", where, scope.config, required=False)
        description = _text(entity, "description", where, None, required=False) or ""
        self.declared.append(LaunchArgument(name, entity.get("default"), description))
        if name not in scope.config:
            if default is None:
                raise LaunchFileError(f"{where}: launch argument {name!r} has no default; give {name}:=VALUE")
            scope.config[name] = default

    def node(self, body: Any, scope: _Scope, where: str) -> None:
        entity = _keys(body, "node", where)
        config = scope.config
        name = _text(entity, "name", where, config, required=False)
        if name is not None:
            _check_node_name(name, f"{where}.name")
        namespace = absolute_namespace(
            prefix_namespace(scope.namespace, _text(entity, "namespace", where, config, required=False))
        )
        if namespace is not None:
            _check_namespace(namespace, f"{where}.namespace")
        output = _text(entity, "output", where, config, required=False)
        if output is not None and output not in OUTPUTS:
            raise LaunchFileError(
                f"{where}.output",
                output,
                "granchain launch keeps no log files: screen or both (every line on the screen)",
            )
        node = NodeAction(
            package=_text(entity, "pkg", where, config, required=False),
            executable=_text(entity, "exec", where, config),
            name=name,
            namespace=namespace,
            arguments=shlex.split(_text(entity, "args", where, config, required=False) or ""),
            ros_arguments=shlex.split(_text(entity, "ros_args", where, config, required=False) or ""),
            where=where,
        )
        for index, item in enumerate(self.entries(entity, "param", where)):
            at = f"{where}.param[{index}]"
            item = _keys(item, "param", at)
            if ("from" in item) == ("name" in item):
                raise LaunchFileError(f"{at}: needs either name and value, or from (a parameters file)")
            if "from" in item:
                path = _text(item, "from", at, config)
                if not Path(path).is_file():  # relative to the working directory, as for ros2 launch
                    raise LaunchFileError(
                        f"{at}.from", path, "is not a file (relative paths start at the working directory)"
                    )
                node.parameters.append(("--params-file", str(Path(path).resolve())))
                continue
            pname = _text(item, "name", at, config)
            if "value" not in item:
                raise LaunchFileError(f"{at}: parameter {pname} needs a value")
            value = _parameter_value(item["value"], pname, f"{at}.value", config)
            node.parameters.append(("-p", f"{pname}:={render_parameter(value)}"))
        for index, item in enumerate(self.entries(entity, "remap", where)):
            at = f"{where}.remap[{index}]"
            item = _keys(item, "remap", at)
            node.remappings.append((_text(item, "from", at, config), _text(item, "to", at, config)))
        self.nodes.append(node)

    @staticmethod
    def entries(entity: dict, key: str, where: str) -> list:
        items = entity.get(key, [])
        if not isinstance(items, list):
            raise LaunchFileError(f"{where}.{key}", items, f"must be a list of {key} entries")
        return items


def parse_launch_arguments(pairs: Sequence[str]) -> dict[str, str]:
    """`name:=value` command-line pairs as a dict."""
    given: dict[str, str] = {}
    for pair in pairs:
        name, sep, value = pair.partition(":=")
        if not sep or not name or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_\-]*", name):
            raise OptionError("launch argument", pair, "must be name:=value (a name the launch file declares)")
        given[name] = value
    return given


def load_launch_file(path: str | Path, arguments: Mapping[str, str] | None = None) -> LaunchDescription:
    """Read a YAML launch file with its launch arguments set; refuse what is outside the supported subset."""
    from ..base.text_files import read_text
    from ..base.yaml_input import load_yaml

    given = dict(arguments or {})
    text = read_text(path, error=LaunchFileError)
    # The strict reader first (duplicate keys, alias bombs, ambiguous numbers such as 010 are refused);
    # then the values as ros2 launch reads them (PyYAML's YAML 1.1: `6e-4` is a string there).
    load_yaml(text, str(path), LaunchFileError)
    data = yaml.safe_load(text)
    if not isinstance(data, dict) or list(data) != ["launch"]:
        raise LaunchFileError(f"{path}: a launch file is one mapping `launch:` holding the list of actions")
    reader = _Reader()
    # Values given on the command line are set from the start, as ros2 launch sets them.
    reader.actions(reader.children(data["launch"], "launch"), _Scope(dict(given), None), "launch")
    declared = {a.name for a in reader.declared}
    unknown = sorted(set(given) - declared)
    if unknown:
        known = ", ".join(sorted(declared)) or "none"
        raise LaunchFileError("launch argument", unknown[0], f"is not declared in {path} (its arguments: {known})")
    seen: dict[str, str] = {}
    for node in reader.nodes:
        if node.full_name in seen:
            raise LaunchFileError(
                f"{node.where}: node {node.full_name} is also started by {seen[node.full_name]}; "
                "two nodes of one graph cannot share a name"
            )
        seen[node.full_name] = node.where
    return LaunchDescription(str(path), reader.declared, reader.nodes)


# -- executables --------------------------------------------------------------------------------
def package_executables() -> dict[str, str]:
    """granchain_ros's executables (its console scripts) -> entry point `module:function`."""
    from importlib.metadata import PackageNotFoundError, distribution

    try:
        points = distribution(PACKAGE).entry_points
    except PackageNotFoundError:  # not installed: read setup.py's table from the source tree
        return _source_executables()
    return {p.name: p.value for p in points if p.group == "console_scripts"}


def _source_executables() -> dict[str, str]:
    setup = Path(__file__).resolve().parents[2] / "setup.py"
    found = re.findall(r'"([\w-]+) = ([\w.]+:\w+)"', setup.read_text()) if setup.is_file() else []
    return dict(found)


def resolve_executable(node: NodeAction, executables: Mapping[str, str] | None = None) -> list[str]:
    """The command that starts `node`'s executable (its ROS arguments not included).

    `pkg: granchain_ros`: a console script of this package, run by this interpreter (so a launch
    from a virtual environment starts the nodes of that environment, activated or not). Another
    package: `lib/PKG/EXEC` under an ament prefix (AMENT_PREFIX_PATH, then this environment),
    where `ros2 run` looks. No package: EXEC on PATH.
    """
    import shutil

    if node.package == PACKAGE:
        table = package_executables() if executables is None else executables
        if node.executable not in table:
            known = ", ".join(sorted(table))
            raise LaunchFileError(f"{node.where}.exec", node.executable, f"is not an executable of {PACKAGE} ({known})")
        module, _, function = table[node.executable].partition(":")
        return [sys.executable, "-c", f"import sys; from {module} import {function}; sys.exit({function}())"]
    if node.package is None:
        found = shutil.which(node.executable)
        if found is None:
            raise LaunchFileError(f"{node.where}.exec", node.executable, "is not a program on PATH")
        return [found]
    prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p] + [sys.prefix]
    for prefix in prefixes:
        candidate = Path(prefix) / "lib" / node.package / node.executable
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return [str(candidate)]
    raise LaunchFileError(
        f"{node.where}.exec", node.executable, f"not found in lib/{node.package} under {os.pathsep.join(prefixes)}"
    )


def node_command(node: NodeAction, executables: Mapping[str, str] | None = None) -> list[str]:
    """The whole command line of `node`."""
    return resolve_executable(node, executables) + node.ros_args()


# -- running ------------------------------------------------------------------------------------
@dataclass
class _Running:
    node: NodeAction
    process: subprocess.Popen
    reader: threading.Thread


def _exit_code(returncode: int) -> int:
    """A process's exit status as a shell reports it (128 + N for a process killed by signal N)."""
    return 128 - returncode if returncode < 0 else returncode


class Launcher:
    """Start the nodes of a launch description as processes, relay their output, stop them together."""

    def __init__(
        self,
        nodes: Sequence[NodeAction],
        out: TextIO | None = None,
        err: TextIO | None = None,
        sigint_timeout: float = SIGINT_TIMEOUT,
        sigterm_timeout: float = SIGTERM_TIMEOUT,
    ) -> None:
        self.nodes = list(nodes)
        self.out = out or sys.stdout
        self.err = err or sys.stderr
        self.sigint_timeout, self.sigterm_timeout = sigint_timeout, sigterm_timeout
        self.running: list[_Running] = []
        self.stop = threading.Event()
        self.stop_signal: int | None = None
        self._lock = threading.Lock()

    def say(self, message: str) -> None:
        with self._lock:
            self.err.write(f"granchain launch: {message}\n")
            self.err.flush()

    def _relay(self, label: str, stream: TextIO) -> None:
        for line in stream:
            with self._lock:
                self.out.write(f"[{label}] {line.rstrip()}\n")
                self.out.flush()
        stream.close()

    def _on_signal(self, signum: int, frame: object) -> None:
        self.stop_signal = signum
        self.stop.set()

    def start(self, commands: Sequence[list[str]]) -> None:
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        for node, command in zip(self.nodes, commands, strict=True):
            # Each node in a session of its own: a Ctrl-C in the terminal reaches the launcher only,
            # which passes it on once (two SIGINTs would cut short a node's own clean-up).
            process = subprocess.Popen(
                command,
                stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT,
                stdin=subprocess.DEVNULL,
                text=True,
                bufsize=1,
                env=env,
                start_new_session=True,
            )
            reader = threading.Thread(target=self._relay, args=(node.label, process.stdout), daemon=True)
            reader.start()
            self.running.append(_Running(node, process, reader))
            self.say(f"started {node.full_name} [pid {process.pid}]")

    def _signal_all(self, signum: int) -> None:
        for r in self.running:
            if r.process.poll() is None:
                try:
                    os.killpg(r.process.pid, signum)
                except ProcessLookupError:
                    pass

    def _wait_all(self, timeout: float) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if all(r.process.poll() is not None for r in self.running):
                return True
            time.sleep(0.02)
        return all(r.process.poll() is not None for r in self.running)

    def shutdown(self) -> None:
        """SIGINT to every node still running; SIGTERM, then SIGKILL, to those that do not stop in time."""
        for signum, timeout in ((signal.SIGINT, self.sigint_timeout), (signal.SIGTERM, self.sigterm_timeout)):
            self._signal_all(signum)
            if self._wait_all(timeout):
                break
            late = ", ".join(r.node.full_name for r in self.running if r.process.poll() is None)
            self.say(f"{late} still running after {signal.Signals(signum).name}")
        else:
            self._signal_all(signal.SIGKILL)
            self._wait_all(5.0)
        for r in self.running:
            r.reader.join(timeout=2.0)

    def run(self, commands: Sequence[list[str]]) -> int:
        """Start, relay and supervise; the exit code: 0, a failed node's code, or 128 + the signal that stopped it."""
        previous: dict[int, Any] = {}
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                previous[sig] = signal.signal(sig, self._on_signal)
        try:
            self.start(commands)
            return self._supervise()
        finally:
            self.shutdown()
            for sig, handler in previous.items():
                signal.signal(sig, handler)

    def _supervise(self) -> int:
        reported: set[int] = set()
        while not self.stop.wait(0.05):
            for r in self.running:
                code = r.process.poll()
                if code is None or r.process.pid in reported:
                    continue
                reported.add(r.process.pid)
                r.reader.join(timeout=1.0)  # its last lines before the verdict
                if code != 0:
                    self.say(f"{r.node.full_name} exited with code {_exit_code(code)}; stopping the other nodes")
                    return _exit_code(code)
                self.say(f"{r.node.full_name} finished (exit code 0)")
            if len(reported) == len(self.running):
                return 0
        name = signal.Signals(self.stop_signal or signal.SIGINT).name
        self.say(f"{name}: stopping every node")
        return 128 + (self.stop_signal or signal.SIGINT)


# -- the command --------------------------------------------------------------------------------
def cmd_launch(args: argparse.Namespace) -> int:
    from ..base.env import set_environment_defaults

    set_environment_defaults()  # the nodes inherit it: DDS on this machine unless the user says otherwise
    description = load_launch_file(args.file, parse_launch_arguments(args.arguments))
    if args.show_args:
        for a in description.arguments:
            default = f"(default: {a.default!r})" if a.default is not None else "(required)"
            print(f"{a.name} {default}\n    {a.description or 'no description given'}")
        return 0
    commands = [node_command(node) for node in description.nodes]
    if args.print:
        for node, command in zip(description.nodes, commands, strict=True):
            print(f"{node.full_name}: {shlex.join(command)}")
        return 0
    if not commands:
        print(f"{args.file}: no nodes to start")
        return 0
    return Launcher(description.nodes).run(commands)


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add `granchain launch` to the command's subparsers."""
    p = subparsers.add_parser(
        "launch",
        help="start the nodes of a ROS 2 YAML launch file as processes",
        description="Start the nodes of a ROS 2 YAML launch file (the subset in docs/ros.md) as processes.",
    )
    p.add_argument("file", metavar="FILE.launch.yaml")
    p.add_argument("arguments", nargs="*", metavar="name:=value", help="launch arguments the file declares")
    p.add_argument("-s", "--show-args", action="store_true", help="list the file's launch arguments and exit")
    p.add_argument("-p", "--print", action="store_true", help="print each node's command line and exit")
    p.set_defaults(func=cmd_launch)
