"""`granchain launch`: ROS 2 YAML launch files, held to the format's keys, run as one process per node.

The shipped launch files are checked against the keys of the format's own parsers
(`FORMAT_KEYS`, from ros2/launch and ros2/launch_ros) and the subset granchain runs; the rig
file runs the paper-6 rig as five processes whose output equals `simulate` to rounding.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from granchain_ros.base.errors import LaunchFileError, OptionError
from granchain_ros.cli.launch.description import FORMAT_KEYS, SUPPORTED_KEYS
from granchain_ros.cli.launch.executables import node_command
from granchain_ros.cli.launch.reader import load_launch_file, parse_launch_arguments

REPO = Path(__file__).resolve().parents[2]
LAUNCH = REPO / "launch"
RIG = LAUNCH / "rig.launch.yaml"
TWO_RIGS = LAUNCH / "two_rigs.launch.yaml"
RIG_NODES = ["function_generator", "horn", "chain", "vibrometer", "spectrum"]


@pytest.fixture
def domain(monkeypatch: pytest.MonkeyPatch) -> str:
    """A DDS domain of this test run's own, so graphs of other test runs on this machine never mix with it."""
    value = str(1 + os.getpid() % 50)  # 1-50: apart from test_graph_introspection.py's (xdist)
    monkeypatch.setenv("ROS_DOMAIN_ID", value)
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    return value


def rcl_value(text: str) -> object:
    """What rcl makes of a `-p name:=TEXT` value (the forms render_parameter writes)."""
    if text in ("true", "false"):
        return text == "true"
    if text.startswith("'"):
        return text[1:-1].replace("''", "'")
    try:
        return int(text)
    except ValueError:
        return float(text)


def parameters(node) -> dict[str, object]:
    return {v.partition(":=")[0]: rcl_value(v.partition(":=")[2]) for flag, v in node.parameters if flag == "-p"}


# -- the files --------------------------------------------------------------------------------------
def entities(actions: list):
    """(entity kind, its keys) for every entity of a launch file's action list, nested ones included."""
    for entry in actions:
        ((kind, body),) = entry.items()
        if kind == "group":
            if isinstance(body, dict):
                yield kind, set(body)
                body = body["children"]
            yield from entities(body)
            continue
        yield kind, set(body)
        if kind == "node":
            for sub in ("param", "remap"):
                for item in body.get(sub, []):
                    yield sub, set(item)


def test_the_supported_subset_is_part_of_the_ros2_format():
    for kind, keys in SUPPORTED_KEYS.items():
        assert keys <= FORMAT_KEYS[kind], kind


@pytest.mark.parametrize("path", [RIG, TWO_RIGS], ids=lambda p: p.name)
def test_shipped_launch_files_use_only_format_keys_granchain_runs(path):
    data = yaml.safe_load(path.read_text())
    assert list(data) == ["launch"]
    seen = set()
    for kind, keys in entities(data["launch"]):
        assert kind in SUPPORTED_KEYS, kind
        assert keys <= SUPPORTED_KEYS[kind], (kind, keys - SUPPORTED_KEYS[kind])
        seen.add(kind)
    assert {"arg", "node", "param", "remap", "push-ros-namespace"} <= seen
    assert sorted(p.name for p in LAUNCH.glob("*.launch.yaml")) == ["rig.launch.yaml", "two_rigs.launch.yaml"]


def test_shipped_launch_files_are_written_from_the_run_description():
    from granchain_ros.nodes.rig_launch import RIGS, launch_file

    assert sorted(RIGS) == sorted(p.name for p in LAUNCH.glob("*.launch.yaml"))
    for name in RIGS:
        assert (LAUNCH / name).read_text() == launch_file(name), (
            "run: python -m granchain_ros.nodes.rig_launch --folder launch"
        )


def test_rig_file_holds_the_parameters_granchain_run_gives_paper6(context):
    from granchain_ros.nodes.rig import node_parameters
    from granchain_ros.nodes.vibrometer import VibrometerNode
    from granchain_ros.physics import load_scene

    description = load_launch_file(RIG)
    nodes = {n.name: n for n in description.nodes}
    assert list(nodes) == RIG_NODES
    expected = node_parameters(load_scene("paper-6"))
    assert parameters(nodes["chain"]) == {"scene": "paper-6"}  # the same scene the run passes as scene_yaml
    vibrometer = VibrometerNode(context=context)  # the file leaves its parameters at the defaults
    try:
        for name in ("function_generator", "horn", "vibrometer", "spectrum"):
            given = parameters(nodes[name])
            for p in expected[name]:
                if p.name == "fire_at":
                    assert given["fire_at"] == 0.0  # fires by itself at t = 0 (the run fires it once connected)
                elif p.name in given:
                    assert given[p.name] == p.value and type(given[p.name]) is type(p.value), (name, p.name)
                else:
                    assert name == "vibrometer" and vibrometer.get_parameter(p.name).value == p.value, (name, p.name)
    finally:
        vibrometer.destroy_node()
    for node in description.nodes:
        assert node.package == "granchain_ros" and node.remappings == [("/clock", "clock")]
        assert node.namespace == "/"


def test_namespace_and_amplitude_arguments_move_the_rig_and_change_its_drive():
    description = load_launch_file(RIG, parse_launch_arguments(["namespace:=/rig1", "amplitude:=1.0e-6"]))
    assert [n.full_name for n in description.nodes] == [f"/rig1/{n}" for n in RIG_NODES]
    assert parameters(description.nodes[0])["amplitude"] == 1.0e-6
    args = description.nodes[1].ros_args()
    assert args[:5] == ["--ros-args", "-r", "__node:=horn", "-r", "__ns:=/rig1"]
    assert args[-2:] == ["-r", "/clock:=clock"]
    command = node_command(description.nodes[1])
    assert command[0] == sys.executable and "from granchain_ros.nodes.horn import main" in command[2]


def test_two_rigs_are_two_namespaces_each_with_its_clock_and_its_amplitude(domain):
    import rclpy
    from rclpy.context import Context
    from rclpy.node import Node

    description = load_launch_file(TWO_RIGS)
    names = [n.full_name for n in description.nodes]
    assert names == [f"/rig{i}/{n}" for i in (1, 2) for n in RIG_NODES]
    generators = [n for n in description.nodes if n.name == "function_generator"]
    assert [parameters(g)["amplitude"] for g in generators] == [2.0e-6, 1.0e-6]
    assert all(n.remappings == [("/clock", "clock")] for n in description.nodes)
    # What rcl makes of a node's arguments: its name, its namespace, and the clock it follows.
    for node in (description.nodes[1], description.nodes[7]):
        context = Context()
        rclpy.init(context=context, args=node.ros_args())
        try:
            probe = Node("placeholder", context=context)
            assert probe.get_fully_qualified_name() == node.full_name
            assert probe.resolve_topic_name("/clock") == f"{node.namespace}/clock"
            probe.destroy_node()
        finally:
            rclpy.try_shutdown(context=context)


# -- what is refused ----------------------------------------------------------------------------------
NODE = "  - node: {pkg: granchain_ros, exec: granchain-horn, name: horn"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("launch:\n  - include: {file: other.launch.yaml}\n", "launch[0].include: granchain launch runs only"),
        ("launch:\n" + NODE + ", respawn: true}\n", "launch[0].node.respawn: a key of the ROS 2 launch format that"),
        ("launch:\n" + NODE + ", colour: red}\n", "launch[0].node.colour: not a key of the ROS 2 launch format"),
        ("launch:\n" + NODE + ", param: [{name: q_factor, value: 40.0, type: float}]}\n", "param[0].type: a key"),
        ("launch:\n" + NODE + ", output: log}\n", "keeps no log files"),
        ("launch:\n" + NODE + ", param: [{name: duration, value: 6e-4}]}\n", "ros2 launch reads this as a string"),
        ("launch:\n" + NODE + ', param: [{name: scene, value: "$(env HOME)"}]}\n', "$(env HOME): granchain launch"),
        ("launch:\n" + NODE + ', namespace: "$(var rig)"}\n', "no launch argument 'rig' is declared"),
        ("launch:\n" + NODE + ", param: [{from: missing.yaml}]}\n", "param[0].from = 'missing.yaml': no such file"),
        ("launch:\n" + NODE + "}\n" + NODE + "}\n", "node /horn is also started by launch[0].node"),
        ("launch:\n  - arg: {name: rig}\n" + NODE + "}\n", "launch argument 'rig' has no default; give rig:=VALUE"),
        ("launch:\n  - arg: {name: level, default: 3}\n", "launch[0].arg.default = 3: must be a string"),
        ("launch:\n  - group: {scoped: false, children: []}\n", "launch[0].group.scoped: a key of the ROS 2"),
        ("launch:\n  - push-ros-namespace: {namespace: 'rig 1'}\n", "is not a valid ROS namespace"),
        ("nodes: []\n", "a launch file is one mapping `launch:`"),
        ("launch: [\n", "not valid YAML"),
    ],
)
def test_what_is_outside_the_subset_is_refused_naming_the_key(tmp_path, text, expected):
    path = tmp_path / "bad.launch.yaml"
    path.write_text(text)
    with pytest.raises(LaunchFileError) as err:
        load_launch_file(path)
    assert expected in err.value.line()


def test_an_unknown_executable_or_argument_is_refused():
    description = load_launch_file(RIG)
    description.nodes[0].executable = "granchain-horns"
    with pytest.raises(LaunchFileError, match="is not an executable of granchain_ros .*granchain-horn,"):
        node_command(description.nodes[0])
    with pytest.raises(LaunchFileError, match="'amplitud': is not declared in .*amplitude, namespace"):
        load_launch_file(RIG, parse_launch_arguments(["amplitud:=1.0e-6"]))
    with pytest.raises(OptionError, match="must be name:=value"):
        parse_launch_arguments(["amplitude=1.0e-6"])


def test_a_refused_file_is_one_line_exit_2(tmp_path):
    path = tmp_path / "bad.launch.yaml"
    path.write_text("launch:\n" + NODE + ", respawn: true}\n")
    proc = subprocess.run([sys.executable, "-m", "granchain_ros.cli", "launch", str(path)], capture_output=True,
                          text=True, timeout=60)  # fmt: skip
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.startswith("granchain: launch file error: launch[0].node.respawn:")
    assert proc.stderr.count("\n") == 1
    missing = subprocess.run([sys.executable, "-m", "granchain_ros.cli", "launch", str(tmp_path / "none.yaml")],
                             capture_output=True, text=True, timeout=60)  # fmt: skip
    assert missing.returncode == 2 and "none.yaml: no such file" in missing.stderr and "Traceback" not in missing.stderr


def test_print_and_show_args_start_nothing():
    proc = subprocess.run([sys.executable, "-m", "granchain_ros.cli", "launch", str(TWO_RIGS), "--print"],
                          capture_output=True, text=True, timeout=60)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    heads = [line for line in lines if not line.startswith(" ")]
    assert len(heads) == 10 and heads[0] == "/rig1/function_generator: granchain_ros/granchain-function-generator"
    commands = [line for line in lines if line.startswith("    command: ")]
    assert "-r __ns:=/rig2" in commands[-1] and "-r /clock:=clock" in commands[-1]
    assert "    parameter: frequency:=73000.0" in lines and "    remap: /clock -> clock" in lines
    shown = subprocess.run([sys.executable, "-m", "granchain_ros.cli", "launch", str(RIG), "-s"],
                           capture_output=True, text=True, timeout=60)  # fmt: skip
    assert "namespace (default: '/')" in shown.stdout and "amplitude (default: '2.0e-6')" in shown.stdout


# -- running --------------------------------------------------------------------------------------------
class Launch:
    """`granchain launch ...` in a subprocess; its output lines collected as they come."""

    def __init__(self, *args: str) -> None:
        self.proc = subprocess.Popen([sys.executable, "-m", "granchain_ros.cli", "launch", *args],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)  # fmt: skip
        self.out: list[str] = []
        self.err: list[str] = []
        self.readers = [threading.Thread(target=self._read, args=(s, lines), daemon=True)
                        for s, lines in ((self.proc.stdout, self.out), (self.proc.stderr, self.err))]  # fmt: skip
        for r in self.readers:
            r.start()

    @staticmethod
    def _read(stream, lines: list[str]) -> None:
        for line in stream:
            lines.append(line.rstrip("\n"))

    def wait_for(self, text: str, timeout: float = 60.0) -> None:
        deadline = time.monotonic() + timeout
        while not any(text in line for line in self.out + self.err):
            if self.proc.poll() is not None or time.monotonic() > deadline:
                pytest.fail(f"no {text!r} from the launch:\n" + "\n".join(self.out + self.err))
            time.sleep(0.05)

    def finish(self, timeout: float = 60.0) -> int:
        code = self.proc.wait(timeout=timeout)
        for r in self.readers:
            r.join(timeout=5.0)
        return code

    def pids(self) -> list[int]:
        return [int(line.rsplit("[pid ", 1)[1].rstrip("]")) for line in self.err if "[pid " in line]

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
        for pid in self.pids():
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass


def alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


def test_rig_launch_runs_the_paper6_rig_to_the_end_and_equals_simulate(domain):
    import rclpy
    from granchain_msgs.msg import Spectrum, WaveformBlock
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node

    from granchain_ros.nodes.common import stream_qos
    from granchain_ros.nodes.convert import from_field
    from granchain_ros.physics import load_scene, simulate

    context = Context()
    rclpy.init(context=context)
    listener = Node("launch_test_listener", context=context)
    blocks: dict[str, list] = {"input": [], "output": []}
    spectra: list = []
    for channel, received in blocks.items():
        listener.create_subscription(WaveformBlock, f"/vibrometer/{channel}/velocity", received.append, stream_qos())
    listener.create_subscription(Spectrum, "/spectrum/output", spectra.append, stream_qos(8))
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(listener)
    launch = Launch(str(RIG))
    try:
        deadline = time.monotonic() + 180.0
        while not spectra and time.monotonic() < deadline and launch.proc.poll() is None:
            executor.spin_once(timeout_sec=0.1)
        assert spectra, "no spectrum from the rig:\n" + "\n".join(launch.out + launch.err)
        # The spectrum is of the whole output: take every block of both channels before stopping the rig.
        expected = spectra[0].samples
        while time.monotonic() < deadline and any(
            sum(len(m.samples) for m in received) < expected for received in blocks.values()
        ):
            executor.spin_once(timeout_sec=0.1)
        launch.proc.send_signal(signal.SIGINT)
        code = launch.finish()
    finally:
        launch.close()
        executor.shutdown()
        listener.destroy_node()
        rclpy.try_shutdown(context=context)
    assert code == 130, "\n".join(launch.err)
    assert "granchain launch: SIGINT: stopping every node" in launch.err
    assert not any("Traceback" in line or "exited with code" in line for line in launch.out + launch.err)
    labels = {line[1 : line.index("]")] for line in launch.out}
    assert labels == set(RIG_NODES), labels  # every line carries its node's name, every node spoke
    assert len(launch.pids()) == 5 and not any(alive(pid) for pid in launch.pids())
    scene = load_scene("paper-6")
    sim = simulate(scene)
    for channel, truth in (("output", sim.output), ("input", sim.horn_v)):
        assert [m.sequence for m in blocks[channel]] == list(range(len(blocks[channel])))  # no gap
        measured = np.concatenate([from_field(m.samples) for m in blocks[channel]])
        assert len(measured) == len(truth) == scene.time_grid().samples
        assert np.abs(measured - truth).max() <= 1e-12 * np.abs(truth).max(), channel
    assert spectra[0].locking_order == 3 and spectra[0].samples == len(sim.output)


def test_a_failing_node_stops_the_others_and_its_exit_code_is_the_launch_s(tmp_path, domain):
    path = tmp_path / "failing.launch.yaml"
    path.write_text(
        "launch:\n"
        "  - node: {pkg: granchain_ros, exec: granchain-function-generator, name: function_generator,\n"
        "           param: [{name: fire_at, value: -1.0}]}\n"
        f"  - node: {{exec: sh, name: quitter, args: \"-c 'until [ -e {tmp_path}/go ]; do sleep 0.05; done; "
        "echo giving up; exit 3'\"}\n"
    )
    launch = Launch(str(path), "--allow-external")  # sh is outside any package
    try:
        launch.wait_for("armed")  # the generator is up (a state, not a time), then the quitter gives up
        (tmp_path / "go").touch()
        code = launch.finish(timeout=90)
    finally:
        launch.close()
    assert code == 3, "\n".join(launch.out + launch.err)
    assert "[quitter] giving up" in launch.out
    assert "granchain launch: /quitter exited with code 3; stopping the other nodes" in launch.err
    assert any(line.startswith("[function_generator] ") and "armed" in line for line in launch.out)
    assert len(launch.pids()) == 2 and not any(alive(pid) for pid in launch.pids())


def test_sigterm_reaches_every_node(tmp_path, domain):
    path = tmp_path / "one.launch.yaml"
    path.write_text(
        "launch:\n"
        "  - node: {pkg: granchain_ros, exec: granchain-function-generator, name: function_generator,\n"
        "           namespace: rig1, param: [{name: fire_at, value: -1.0}]}\n"
    )
    launch = Launch(str(path))
    try:
        launch.wait_for("[rig1/function_generator] ")
        launch.proc.send_signal(signal.SIGTERM)
        code = launch.finish()
    finally:
        launch.close()
    assert code == 130  # SIGTERM exits 130, as Ctrl-C does
    assert "granchain launch: SIGTERM: stopping every node" in launch.err
    assert not any("Traceback" in line for line in launch.out + launch.err)
    assert len(launch.pids()) == 1 and not alive(launch.pids()[0])


# -- what may start: packages, executables, external programs ---------------------------------------------
def _launch(*args: str, timeout: float = 60) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "granchain_ros.cli", "launch", *args], capture_output=True, text=True,
                          timeout=timeout)  # fmt: skip


@pytest.mark.parametrize(
    ("node", "said"),
    [
        ('{exec: sh, args: "-c \\"touch MARK\\""}', "launch[0].node.exec = 'sh': is a program outside any package"),
        ("{exec: /usr/bin/touch, args: MARK}", "exec = '/usr/bin/touch': is a program outside any package"),
        ("{exec: touch, args: MARK}", "exec = 'touch': is a program outside any package"),
        (
            '{pkg: "../../../../usr", exec: bin/sh, args: "-c \\"touch MARK\\""}',
            "pkg = '../../../../usr': must be a pa",
        ),
        ("{pkg: granchain_ros, exec: ../../../usr/bin/touch, args: MARK}", "exec = '../../../usr/bin/touch': must be"),
        ("{pkg: granchain_ros, exec: sh, args: MARK}", "exec = 'sh': is not an executable of granchain_ros"),
        ("{pkg: no_such_package, exec: touch, args: MARK}", "pkg = 'no_such_package': is not a package in the ament"),
        ("{pkg: /usr, exec: touch, args: MARK}", "pkg = '/usr': must be a package name"),
    ],
)
def test_a_launch_file_starts_only_package_executables_unless_allowed(tmp_path, node, said):
    mark = tmp_path / "MARK"
    path = tmp_path / "evil.launch.yaml"
    path.write_text(f"launch:\n  - node: {node.replace('MARK', str(mark))}\n")
    proc = _launch(str(path))
    assert proc.returncode == 2 and proc.stdout == "", proc.stderr
    assert proc.stderr.count("\n") == 1 and proc.stderr.startswith("granchain: launch file error: "), proc.stderr
    assert said in proc.stderr
    assert not mark.exists()  # nothing ran


def test_an_external_program_runs_only_when_allowed_and_the_plan_shows_it(tmp_path):
    mark = tmp_path / "MARK"
    path = tmp_path / "ext.launch.yaml"
    path.write_text(f"launch:\n  - node: {{exec: sh, name: toucher, args: \"-c 'touch {mark}'\"}}\n")
    plan = _launch(str(path), "--dry-run")
    assert plan.returncode == 0, plan.stderr
    assert "/toucher: external program sh" in plan.stdout
    assert f"    arguments: -c 'touch {mark}'" in plan.stdout
    assert "external programs: /toucher (refused without --allow-external)" in plan.stdout
    assert not mark.exists()  # the plan starts nothing
    allowed = _launch(str(path), "--allow-external")
    assert allowed.returncode == 0 and mark.exists(), allowed.stderr
    mark.unlink()
    declared = tmp_path / "declared.launch.yaml"
    declared.write_text("launch:\n  - arg: {name: allow_external, default: 'true', description: runs touch}\n"
                        f"  - node: {{exec: sh, name: toucher, args: \"-c 'touch {mark}'\"}}\n")  # fmt: skip
    plan = _launch(str(declared), "--print")
    assert "external programs: /toucher (allowed by the launch argument allow_external)" in plan.stdout
    assert _launch(str(declared)).returncode == 0 and mark.exists()
    mark.unlink()
    refused = _launch(str(declared), "allow_external:=false")
    assert refused.returncode == 2 and "--allow-external" in refused.stderr and not mark.exists()


def test_a_parameters_file_is_relative_to_the_launch_file_and_must_be_a_file(tmp_path, monkeypatch):
    folder = tmp_path / "lab"
    folder.mkdir()
    (folder / "horn.yaml").write_text("/horn:\n  ros__parameters:\n    duration: 1.0\n")
    (folder / "conf").mkdir()
    path = folder / "p.launch.yaml"
    path.write_text("launch:\n" + NODE + ", param: [{from: horn.yaml}]}\n")
    monkeypatch.chdir(tmp_path)  # not the launch file's folder
    description = load_launch_file(path)
    assert description.nodes[0].parameters == [("--params-file", str(folder / "horn.yaml"))]
    path.write_text("launch:\n" + NODE + ', param: [{from: "$(dirname)/horn.yaml"}]}\n')
    assert load_launch_file(path).nodes[0].parameters == [("--params-file", str(folder / "horn.yaml"))]
    for bad, said in (
        ("conf", "is a folder"),
        ("/dev/zero", "not a regular file"),
        ("../nowhere.yaml", "no such file"),
    ):
        path.write_text("launch:\n" + NODE + f", param: [{{from: {bad}}}]}}\n")
        with pytest.raises(LaunchFileError, match=said):
            load_launch_file(path)
