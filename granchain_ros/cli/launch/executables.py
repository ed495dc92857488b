"""The command line that starts each node of a launch description, and the policy that decides what may start.

`pkg` is a package name (letters, digits and underscores; never a path), found through the ament
index; `exec` is an executable of that package (a plain name). A node without `pkg` is an external
program (a name on PATH or an absolute path): it starts only when the launch allows external
programs (`--allow-external`, or the file's own launch argument `allow_external` set to true),
so a launch file is never a way to run an arbitrary command unseen.
"""

from __future__ import annotations

import os
import re
import sys
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from ...base.errors import LaunchFileError
from .description import NodeAction

PACKAGE = "granchain_ros"
#: A ROS package name (REP 144, with capitals allowed as ament allows them): never a path.
PACKAGE_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")
#: An executable of a package: a file name in lib/PKG, never a path.
EXECUTABLE_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.+\-]*")
#: The launch argument a file declares (default "true") to allow external programs; shown in the plan.
ALLOW_EXTERNAL = "allow_external"


def package_executables() -> dict[str, str]:
    """granchain_ros's executables (its console scripts) -> entry point `module:function`."""
    from importlib.metadata import PackageNotFoundError, distribution

    try:
        points = distribution(PACKAGE).entry_points
    except PackageNotFoundError:  # not installed: read setup.py's table from the source tree
        return _source_executables()
    return {p.name: p.value for p in points if p.group == "console_scripts"}


def _source_executables() -> dict[str, str]:
    setup = Path(__file__).resolve().parents[3] / "setup.py"
    found = re.findall(r'"([\w-]+) = ([\w.]+:\w+)"', setup.read_text()) if setup.is_file() else []
    return dict(found)


def ament_prefixes() -> list[str]:
    """Where packages are looked up: AMENT_PREFIX_PATH, then this environment (as `ros2 run` does)."""
    return [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p] + [sys.prefix]


def package_prefix(package: str) -> Path | None:
    """The install prefix of `package` in the ament index (share/ament_index/resource_index/packages/PKG)."""
    for prefix in ament_prefixes():
        if (Path(prefix) / "share" / "ament_index" / "resource_index" / "packages" / package).is_file():
            return Path(prefix)
    return None


def is_external(node: NodeAction) -> bool:
    """A node that names no package: a program on PATH or at an absolute path."""
    return node.package is None


def check_names(node: NodeAction) -> None:
    """`pkg` a package name and, with it, `exec` a plain executable name; refused with one line otherwise."""
    if node.package is not None and not PACKAGE_NAME.fullmatch(node.package):
        raise LaunchFileError(
            f"{node.where}.pkg", node.package, "must be a package name (letters, digits, _), not a path"
        )
    if node.package is not None and not EXECUTABLE_NAME.fullmatch(node.executable):
        raise LaunchFileError(
            f"{node.where}.exec", node.executable, f"must be the name of an executable of {node.package}, not a path"
        )


def resolve_executable(node: NodeAction, executables: Mapping[str, str] | None = None) -> list[str]:
    """The command that starts `node`'s executable (its ROS arguments not included).

    `pkg: granchain_ros`: a console script of this package, run by this interpreter (so a launch
    from a virtual environment starts the nodes of that environment, activated or not). Another
    package: found in the ament index, its `lib/PKG/EXEC` (which must stay inside lib/PKG), where
    `ros2 run` looks. No package: EXEC on PATH or an absolute path (an external program).
    """
    import shutil

    check_names(node)
    if node.package == PACKAGE:
        table = package_executables() if executables is None else executables
        if node.executable not in table:
            known = ", ".join(sorted(table))
            raise LaunchFileError(f"{node.where}.exec", node.executable, f"is not an executable of {PACKAGE} ({known})")
        module, _, function = table[node.executable].partition(":")
        # argv[0] names the executable, so the package's start-up (its signal handler) knows it is one.
        code = f"import sys; sys.argv[0] = {node.executable!r}; from {module} import {function}; sys.exit({function}())"
        return [sys.executable, "-c", code]
    if node.package is None:
        if os.path.isabs(node.executable):
            found = node.executable if os.path.isfile(node.executable) and os.access(node.executable, os.X_OK) else None
        else:
            found = shutil.which(node.executable) if "/" not in node.executable else None
        if found is None:
            raise LaunchFileError(
                f"{node.where}.exec", node.executable, "is not a program on PATH nor an absolute path to one"
            )
        return [found]
    prefix = package_prefix(node.package)
    if prefix is None:
        raise LaunchFileError(
            f"{node.where}.pkg",
            node.package,
            "is not a package in the ament index under " + os.pathsep.join(ament_prefixes()),
        )
    folder = (prefix / "lib" / node.package).resolve()
    candidate = (folder / node.executable).resolve()
    if candidate.parent != folder or not candidate.is_file() or not os.access(candidate, os.X_OK):
        raise LaunchFileError(f"{node.where}.exec", node.executable, f"is not an executable in {folder}")
    return [str(candidate)]


def node_command(node: NodeAction, executables: Mapping[str, str] | None = None) -> list[str]:
    """The whole command line of `node`."""
    return resolve_executable(node, executables) + node.ros_args()


@dataclass
class Plan:
    """What a launch would start: each node, its command line and whether it is an external program."""

    nodes: list[NodeAction]
    commands: list[list[str]]
    allow_external: str | None  # why external programs may run ("--allow-external", the file's argument); None: not

    @property
    def external(self) -> list[NodeAction]:
        return [n for n in self.nodes if is_external(n)]

    def check(self) -> None:
        """Refuse an external program the launch does not allow (before anything starts)."""
        for node in self.external:
            if self.allow_external is None:
                raise LaunchFileError(
                    f"{node.where}.exec",
                    node.executable,
                    "is a program outside any package; it runs only with --allow-external "
                    f"(or the file's launch argument {ALLOW_EXTERNAL} set to true); see the plan with --print",
                )

    def lines(self) -> list[str]:
        """The plan as text: one block per process, its executable, arguments, parameters and remappings."""
        import shlex

        out = []
        for node, command in zip(self.nodes, self.commands, strict=True):
            where = f"external program {node.executable}" if is_external(node) else f"{node.package}/{node.executable}"
            out.append(f"{node.full_name}: {where}")
            out.append(f"    command: {shlex.join(command)}")
            if node.arguments:
                out.append(f"    arguments: {shlex.join(node.arguments)}")
            for flag, value in node.parameters:
                out.append(f"    parameter: {value}" if flag == "-p" else f"    parameters file: {value}")
            for source, target in node.remappings:
                out.append(f"    remap: {source} -> {target}")
        external = self.external
        if external:
            said = f"allowed by {self.allow_external}" if self.allow_external else "refused without --allow-external"
            out.append(f"external programs: {', '.join(n.full_name for n in external)} ({said})")
        return out


def make_plan(nodes: list[NodeAction], config: Mapping[str, str], allow_flag: bool) -> Plan:
    """The plan of `nodes`; every executable resolved (an unknown one is refused here, before anything starts)."""
    value = config.get(ALLOW_EXTERNAL, "").strip().lower()
    if value not in ("", "true", "false"):
        raise LaunchFileError(f"launch argument {ALLOW_EXTERNAL}", value, "must be true or false")
    why = "--allow-external" if allow_flag else (f"the launch argument {ALLOW_EXTERNAL}" if value == "true" else None)
    return Plan(list(nodes), [node_command(n) for n in nodes], why)
