"""What a launch file says: the keys of the ROS 2 YAML launch format, the subset run here, and the actions read."""

from __future__ import annotations

from dataclasses import dataclass, field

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
    values: dict[str, str] = field(default_factory=dict)  # the launch arguments of the file's top level, set
