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

What may start: `pkg` is a package name resolved through the ament index and `exec` an
executable of it; a node without `pkg` (a program on PATH, an absolute path) starts only with
`--allow-external` or the file's launch argument `allow_external` set to true
(`executables.py`). `--print` (or `--dry-run`) shows the plan before anything starts.

Running: each node's output lines are printed prefixed with its name (`[horn] ...`,
`[rig1/horn] ...` in a namespace); Ctrl-C and SIGTERM are passed to every node (SIGINT, then
SIGTERM and SIGKILL for one that does not stop); when a node exits with a non-zero code the
others are stopped and the launch exits with that code.
"""

from __future__ import annotations

import argparse

from .executables import make_plan
from .launcher import Launcher
from .reader import load_launch_file, parse_launch_arguments


def cmd_launch(args: argparse.Namespace) -> int:
    from ...base.env import set_environment_defaults

    set_environment_defaults()  # the nodes inherit it: DDS on this machine unless the user says otherwise
    description = load_launch_file(args.file, parse_launch_arguments(args.arguments))
    if args.show_args:
        for a in description.arguments:
            default = f"(default: {a.default!r})" if a.default is not None else "(required)"
            print(f"{a.name} {default}\n    {a.description or 'no description given'}")
        return 0
    plan = make_plan(description.nodes, description.values, args.allow_external)  # every executable resolved
    if args.print:
        for line in plan.lines():
            print(line)
        return 0
    plan.check()  # an external program the launch does not allow: refused before anything starts
    if not plan.commands:
        print(f"{args.file}: no nodes to start")
        return 0
    return Launcher(description.nodes).run(plan.commands)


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
    p.add_argument(
        "-p",
        "--print",
        "--dry-run",
        dest="print",
        action="store_true",
        help="print the plan (each process, its command line, arguments and parameters) and exit",
    )
    p.add_argument(
        "--allow-external",
        action="store_true",
        help="let the file start programs outside any package (a name on PATH, an absolute path)",
    )
    p.set_defaults(func=cmd_launch)
