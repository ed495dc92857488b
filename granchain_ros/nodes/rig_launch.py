"""The shipped launch files, written from the run's own description of the rig (nodes/rig.py).

python -m granchain_ros.nodes.rig_launch --folder launch           # rewrite launch/*.launch.yaml
python -m granchain_ros.nodes.rig_launch --folder launch --check   # exit 1 when they differ

launch/rig.launch.yaml is the simulated rig of the paper-6 scene, one process per node, with the
nodes and parameters `granchain run paper-6` starts (`source_rig`, `spectrum_node`), but for what a
rig of separate processes needs: the function generator fires at t = 0 by itself (fire_at 0.0),
the chain is given the scene by name, the drive amplitude is a launch argument, and a node whose
parameters are all at their declared defaults is given none. launch/two_rigs.launch.yaml is two
such rigs in their own namespaces. Only keys of the ROS 2 YAML launch format that `granchain
launch` runs are written (cli/launch.py SUPPORTED_KEYS; a test holds them to it).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from ..base.outputs import write_atomic
from ..physics.scene import Scene, load_scene
from .parameter_docs import node_tables
from .rig import RigNode, source_rig, spectrum_node, vibrometer_samples

SCENE = "paper-6"
#: What each file's rigs are: (namespace, the launch argument of its amplitude, its default [m]; None: the scene's).
RIGS: dict[str, list[tuple[str, str, float | None]]] = {
    "rig.launch.yaml": [("$(var namespace)", "amplitude", None)],
    "two_rigs.launch.yaml": [("rig1", "amplitude_rig1", None), ("rig2", "amplitude_rig2", 1.0e-6)],
}

_HEADERS = {
    "rig.launch.yaml": """\
# The multi-process rig of the paper-6 scene: function generator -> horn -> chain -> vibrometer -> spectrum,
# one process per node, with the parameters `granchain run paper-6` gives them (granchain_ros/nodes/rig.py).
# Run it with `granchain launch launch/rig.launch.yaml [namespace:=/rig1] [amplitude:=1.0e-6]`
# or, on a full ROS 2 install after a colcon build, `ros2 launch granchain_ros rig.launch.yaml`.
# Only keys of the ROS 2 YAML launch format that granchain launch runs (docs/ros.md).
# Written by `python -m granchain_ros.nodes.rig_launch --folder launch`: edit nodes/rig_launch.py, not this file.
#
# Every topic of the nodes is relative to their namespace (chain/state, vibrometer/output/velocity, ...).
# /clock: the chain publishes it after each block and the other nodes follow it (simulated time, flow
# control), so each rig needs its own: every node remaps /clock to the relative name clock, which is
# NS/clock in a namespace and /clock in the root namespace. /diagnostics stays global.
""",
    "two_rigs.launch.yaml": """\
# Two paper-6 rigs side by side on one machine, in /rig1 and /rig2, at different drive amplitudes:
# each rig is the group of launch/rig.launch.yaml under its own push-ros-namespace, and each rig's
# nodes remap /clock to their namespace's clock (/rig1/clock, /rig2/clock), so neither rig's
# simulated time drives the other. `granchain launch launch/two_rigs.launch.yaml [amplitude_rig1:=...]`
# Only keys of the ROS 2 YAML launch format that granchain launch runs (docs/ros.md).
# Written by `python -m granchain_ros.nodes.rig_launch --folder launch`: edit nodes/rig_launch.py, not this file.
# The nodes' topics are relative, so each rig's streams stay in its namespace (/rig1/chain/state, ...).
""",
}


def _number(value: float) -> str:
    """A float as ros2 launch reads a float: with a dot, and a signed exponent for the small ones (6.0e-4)."""
    if value == 0 or 1e-2 <= abs(value) < 1e7:
        return repr(value)
    digits = next(n for n in range(17) if float(f"{value:.{n}e}") == value)
    mantissa, exponent = f"{value:.{digits}e}".split("e")
    return f"{mantissa if '.' in mantissa else mantissa + '.0'}e{int(exponent)}"


def _value(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return _number(value)
    return str(value)


def _notes(scene: Scene) -> dict[str, str]:
    """The comment above each node."""
    samples, rate = vibrometer_samples(scene)
    return {
        "function_generator": "the tone burst; fire_at 0.0: fires at t = 0 as soon as it starts",
        "horn": f"tip motion for the scene's {scene.duration * 1e6:.0f} us, then stops",
        "chain": "integrates the chain; publishes (NS)/clock",
        "vibrometer": "horn tip and last sphere; the scene's vibrometer is the ideal one",
        "spectrum": f"one spectrum of the whole record ({samples} samples at {rate / 1e6:g} MHz)",
    }


def _launch_parameters(node: RigNode, scene: Scene, amplitude: str) -> list[tuple[str, str]]:
    """(name, YAML value) of what a node of its own process is given: the run's, less what it needs no more."""
    out = []
    for p in node.parameters:
        if node.name == "chain" and p.name == "scene_yaml":
            out.append(("scene", scene.name))
        elif node.name == "function_generator" and p.name == "amplitude":
            out.append(("amplitude", f'"$(var {amplitude})"'))
        elif node.name == "function_generator" and p.name == "fire_at":
            out.append(("fire_at", _value(0.0)))
        else:
            out.append((p.name, _value(p.value)))
    return out


def _at_defaults(node: RigNode) -> bool:
    defaults = {spec.name: spec.default for spec in node_tables()[node.name][1]}
    return all(p.value == defaults[p.name] for p in node.parameters)


def _group(scene: Scene, namespace: str, amplitude: str) -> list[str]:
    rig = source_rig(scene)
    nodes = [*rig.nodes, spectrum_node(scene, rig.expected({}))]
    notes = _notes(scene)
    lines = ["  - group:", "      - push-ros-namespace:", f"          namespace: {_quoted(namespace)}"]
    for node in nodes:
        lines += [f"      # {notes[node.name]}", "      - node:", "          pkg: granchain_ros",
                  f"          exec: {node_tables()[node.name][0]}", f"          name: {node.name}",
                  "          output: screen"]  # fmt: skip
        if not _at_defaults(node):
            lines.append("          param:")
            lines += [f"            - {{name: {n}, value: {v}}}" for n, v in _launch_parameters(node, scene, amplitude)]
        lines += ["          remap:", "            - {from: /clock, to: clock}"]
    return lines


def _quoted(text: str) -> str:
    return f'"{text}"' if text.startswith("$") else text


def launch_file(name: str, scene: Scene | None = None) -> str:
    """The text of the shipped launch file `name` (a key of RIGS) for `scene` (paper-6)."""
    scene = scene or load_scene(SCENE)
    lines = ["launch:"]
    rigs = RIGS[name]
    if len(rigs) == 1:
        lines += ["  - arg:", "      name: namespace", '      default: "/"',
                  '      description: "namespace of the rig\'s nodes (and of its clock), e.g. /rig1"']  # fmt: skip
    for i, (_, argument, default) in enumerate(rigs, 1):
        about = ("tip displacement amplitude of the burst [m] (written with a dot and a signed exponent)"
                 if len(rigs) == 1 else f"tip displacement amplitude of rig {i} [m]")  # fmt: skip
        default = scene.drive.amplitude if default is None else default
        lines += ["  - arg:", f"      name: {argument}", f'      default: "{_number(default)}"',
                  f'      description: "{about}"']  # fmt: skip
    for namespace, argument, _ in rigs:
        lines += _group(scene, namespace, argument)
    return _HEADERS[name] + "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m granchain_ros.nodes.rig_launch", description=__doc__.split("\n")[0]
    )
    parser.add_argument("--folder", metavar="DIR", required=True, help="the folder of the launch files (launch)")
    parser.add_argument(
        "--check", action="store_true", help="only say whether the files are up to date (exit 1 if not)"
    )
    args = parser.parse_args(argv)
    stale = []
    for name in RIGS:
        path = Path(args.folder) / name
        text = launch_file(name)
        if path.is_file() and path.read_text() == text:
            continue
        stale.append(path)
        if not args.check:
            write_atomic(path, text)
            print(f"wrote {path}")
    if args.check and stale:
        print(f"granchain: {', '.join(map(str, stale))}: differ from the run's description; run without --check")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
