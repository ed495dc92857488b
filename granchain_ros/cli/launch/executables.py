"""The command line that starts each node of a launch description."""

from __future__ import annotations

import os
import re
import sys
from collections.abc import Mapping
from pathlib import Path

from ...base.errors import LaunchFileError
from .description import NodeAction

PACKAGE = "granchain_ros"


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
