"""Node parameters declared once: descriptors, checks at start and at run time, the docs tables."""

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rcl_interfaces.msg import ParameterType
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter

from granchain_ros.instruments.agilent33120a import Agilent33120A
from granchain_ros.instruments.function_generator import SimulatedFunctionGenerator
from granchain_ros.nodes.chain import ChainNode
from granchain_ros.nodes.function_generator import FunctionGeneratorNode
from granchain_ros.nodes.horn import HornNode
from granchain_ros.nodes.parameter_docs import node_tables, update_markdown
from granchain_ros.nodes.parameters import Changes, ParameterSpec
from granchain_ros.nodes.spectrum import SpectrumNode
from granchain_ros.nodes.vibrometer import VibrometerNode, VirtualVibrometer

DOCS = Path(__file__).parents[2] / "docs" / "nodes.md"
GRAPH_NODES = {
    "function_generator": FunctionGeneratorNode,
    "horn": HornNode,
    "chain": ChainNode,
    "vibrometer": VibrometerNode,
    "spectrum": SpectrumNode,
}


def node_entry(module: str, *ros_args: str) -> list[str]:
    """The command line of a node's entry point (as its console script runs it) with --ros-args."""
    program = f"granchain-{module.replace('_', '-')}"
    return [sys.executable, "-c", f"import sys; sys.argv[0] = {program!r}; from granchain_ros.nodes.{module} import "
            "main; sys.exit(main())", "--ros-args", *ros_args]  # fmt: skip


def test_docs_tables_are_the_declarations() -> None:
    text = DOCS.read_text()
    assert update_markdown(text) == text, "run: python -m granchain_ros.nodes.parameter_docs --markdown docs/nodes.md"
    for node, (entry_point, table) in node_tables().items():
        assert f"## {node} (`{entry_point}`)" in text
        for spec in table:
            assert f"| `{spec.name}` |" in text


def test_a_changed_declaration_shows_in_the_docs_check(monkeypatch: pytest.MonkeyPatch) -> None:
    from granchain_ros.nodes import horn

    text = DOCS.read_text()
    changed = [*horn.PARAMETERS[:-1], ParameterSpec("duration", float, 0.0, "stop later", "s", 0.0, 20.0)]
    monkeypatch.setattr(horn, "PARAMETERS", tuple(changed))
    updated = update_markdown(text)
    assert updated != text and "| `duration` | float | s | [0, 20] | `0.0` | no | stop later |" in updated


def test_descriptors_carry_unit_range_and_read_only(context) -> None:  # noqa: ANN001
    generator = FunctionGeneratorNode(context=context)
    try:
        d = generator.describe_parameter("frequency")
        assert d.type == ParameterType.PARAMETER_DOUBLE and "[Hz]" in d.description and not d.read_only
        # The open end of (0, 1e9] cannot be a descriptor's: the descriptor holds [0, 1e9], the check the rest.
        r = d.floating_point_range[0]
        assert (r.from_value, r.to_value) == (0.0, 1.0e9) and d.additional_constraints == "(0, 1e+09] Hz"
        cycles = generator.describe_parameter("cycles").integer_range[0]
        assert (cycles.from_value, cycles.to_value, cycles.step) == (1, 10_000_000, 1)
        backend = generator.describe_parameter("backend")
        assert backend.read_only and backend.additional_constraints == "sim, visa"
    finally:
        generator.destroy_node()
    for name, factory in GRAPH_NODES.items():
        node = factory(context=context)
        try:
            for spec in node_tables()[name][1]:
                d = node.describe_parameter(spec.name)
                assert d.type == spec.ros_type.value and d.read_only == (spec.changes is Changes.NEVER), spec.name
                assert (spec.unit == "") or f"[{spec.unit}]" in d.description, spec.name
                if spec.type is float:
                    r = d.floating_point_range[0]
                    assert (r.from_value, r.to_value) == (spec.low, spec.high), spec.name
                elif spec.type is int:
                    r = d.integer_range[0]
                    assert (r.from_value, r.to_value) == (spec.low, spec.high), spec.name
                else:
                    assert not d.floating_point_range and not d.integer_range, spec.name
        finally:
            node.destroy_node()


@pytest.mark.parametrize(
    "module, argument, line",
    [
        ("function_generator", "frequency:=-73000.0",
         "function_generator: frequency = -73000.0: must be a finite number in (0, 1e+09] Hz"),
        ("function_generator", "frequency:=abc", "function_generator: frequency = 'abc': must be a number in Hz"),
        ("horn", "time_step:=0.0", "horn: time_step = 0.0: must be a finite number in (0, 0.001] s"),
        ("vibrometer", "bits:=64", "vibrometer: bits = 64: must be a whole number from 0 to 32"),
        # Relative topic names are taken (issue 15: a rig in a namespace); a name rcl refuses is not.
        ("spectrum", "topic:=vibrometer/1st", "spectrum: topic = 'vibrometer/1st': must be a ROS topic name, "
         "relative (vibrometer/output/velocity) or absolute (/rig1/vibrometer/output/velocity): topic name token "
         "must not start with a number"),
    ],
)  # fmt: skip
def test_a_bad_value_on_the_command_line_exits_2_with_one_line(module: str, argument: str, line: str) -> None:
    proc = subprocess.run(node_entry(module, "-p", argument), capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert proc.stdout == "" and proc.stderr == f"granchain: parameter error: {line}\n"


@pytest.mark.parametrize(
    "module, argument, up",
    [("horn", "duration:=1", "waiting for the function generator"), ("spectrum", "window:=1", "listening to")],
)
def test_an_integer_for_a_float_parameter_runs(module: str, argument: str, up: str) -> None:
    env = {**os.environ, "RCUTILS_LOGGING_BUFFERED_STREAM": "0"}
    proc = subprocess.Popen(node_entry(module, "-p", argument), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env)  # fmt: skip
    try:
        first = proc.stderr.readline()  # the node's first report: it is up
        assert up in first and "parameter error" not in first, first + proc.stderr.read()
    finally:
        proc.send_signal(signal.SIGINT)
        _, rest = proc.communicate(timeout=30)
    # The signal contract: a running node stopped by SIGINT exits 130 with one line (its clean-up done).
    assert proc.returncode == 130 and "Traceback" not in rest, f"exit {proc.returncode}: {rest}"
    assert rest.splitlines()[-1] == f"granchain: interrupted; granchain-{module} stopped cleanly", rest


def test_integers_for_floats_from_overrides_arguments_and_params_files(context, tmp_path: Path) -> None:  # noqa: ANN001
    params = tmp_path / "horn.yaml"
    params.write_text("horn:\n  ros__parameters:\n    q_factor: 40\n    lookahead_blocks: 3.0\n")
    horn = HornNode(context=context, cli_args=["--ros-args", "-p", "duration:=1", "--params-file", str(params)])
    generator = FunctionGeneratorNode(context=context, parameter_overrides=[Parameter("frequency", value=73000)])
    try:
        assert horn.get_parameter("duration").value == 1.0 and horn.get_parameter("q_factor").value == 40.0
        assert horn.get_parameter("lookahead_blocks").value == 3  # a whole float for an integer
        assert horn.get_parameter("duration").type_ == Parameter.Type.DOUBLE
        assert generator.get_parameter("frequency").value == 73000.0 and generator.health[0] == DiagnosticStatus.OK
        assert horn.set_parameters([Parameter("duration", value=2)])[0].successful  # at run time too
        assert horn.get_parameter("duration").value == 2.0
    finally:
        horn.destroy_node()
        generator.destroy_node()


def test_a_value_outside_the_descriptor_range_is_refused_by_rclpy_and_reported(context) -> None:  # noqa: ANN001
    """Through the parameter service, as `ros2 param set` does it: rclpy's reason, WARN on /diagnostics."""
    from rclpy.parameter_client import AsyncParameterClient

    generator = FunctionGeneratorNode(context=context, parameter_overrides=[Parameter("fire_at", value=-1.0)])
    tool = rclpy.create_node("param_tool", context=context)
    reports: list[DiagnosticStatus] = []
    tool.create_subscription(DiagnosticArray, "/diagnostics", lambda m: reports.extend(m.status), 50)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(generator)
    executor.add_node(tool)
    try:
        client = AsyncParameterClient(tool, "function_generator")
        assert client.wait_for_services(timeout_sec=60.0)
        for _ in range(20):  # the /diagnostics subscription matches
            executor.spin_once(timeout_sec=0.05)
        future = client.set_parameters([Parameter("frequency", value=-73.0e3)])
        executor.spin_until_future_complete(future, timeout_sec=10.0)
        result = future.result().results[0]
        assert not result.successful
        assert result.reason == "Parameter frequency out of range Min: 0.0, Max: 1000000000.0, value: -73000.0"
        assert generator.get_parameter("frequency").value == 73.0e3
        level, message, _ = generator.health
        assert level == DiagnosticStatus.WARN and message == f"refused frequency: {result.reason}"
        for _ in range(50):
            if any(s.level == DiagnosticStatus.WARN for s in reports):
                break
            executor.spin_once(timeout_sec=0.05)
        warned = [s for s in reports if s.level == DiagnosticStatus.WARN]
        assert warned and warned[-1].name == "/function_generator" and "frequency" in warned[-1].message
        # Read-only and wrong type: rclpy's refusals too, reported the same way.
        future = client.set_parameters([Parameter("backend", value="visa"), Parameter("cycles", value="many")])
        executor.spin_until_future_complete(future, timeout_sec=10.0)
        read_only, wrong_type = future.result().results
        assert not read_only.successful and read_only.reason == "Trying to set a read-only parameter: backend."
        assert not wrong_type.successful and wrong_type.reason.startswith("Wrong parameter type")
        assert generator.health[0] == DiagnosticStatus.WARN and "cycles" in generator.health[1]
    finally:
        executor.shutdown()
        tool.destroy_node()
        generator.destroy_node()


def test_open_end_refused_by_the_check_at_run_time(context) -> None:  # noqa: ANN001
    generator = FunctionGeneratorNode(context=context, parameter_overrides=[Parameter("fire_at", value=-1.0)])
    try:
        result = generator.set_parameters([Parameter("frequency", value=0.0)])[0]  # inside [0, 1e9], outside (0, 1e9]
        assert not result.successful and result.reason == "frequency = 0.0: must be a finite number in (0, 1e+09] Hz"
        assert generator.health[:2] == (DiagnosticStatus.WARN, f"refused frequency: {result.reason}")
    finally:
        generator.destroy_node()


def test_the_chain_rebuilds_its_scene_on_a_change_before_the_run(context) -> None:  # noqa: ANN001
    chain = ChainNode(context=context)
    try:
        assert chain.scene.spheres == 6
        assert chain.set_parameters([Parameter("scene", value="paper-3")])[0].successful
        assert chain.scene.name == "paper-3" and chain.stepper.scene is chain.scene  # rebuilt at once
        assert chain.set_parameters([Parameter("set", value=["chain.spheres=4"])])[0].successful
        assert chain.scene.spheres == 4 and chain.health[1].startswith("ready: paper-3, 4 spheres")
        bad = chain.set_parameters([Parameter("set", value=["chain.spheres=0"])])[0]
        assert not bad.successful and "chain.spheres" in bad.reason and chain.scene.spheres == 4
        chain.begin_run()
        late = chain.set_parameters([Parameter("scene", value="paper-6")])[0]
        assert not late.successful and late.reason == "scene cannot change while the node runs"
        assert chain.scene.name == "paper-3"
    finally:
        chain.destroy_node()


def test_the_vibrometer_backend_and_the_generator_capability(context) -> None:  # noqa: ANN001
    vibrometer = VibrometerNode(context=context)
    try:
        assert isinstance(vibrometer.backend, VirtualVibrometer) and vibrometer.fault is None
    finally:
        vibrometer.destroy_node()
    assert SimulatedFunctionGenerator.max_bursts_per_trigger > 1 and Agilent33120A.max_bursts_per_trigger == 1
    schedule = [
        Parameter("fire_at", value=-1.0),
        Parameter("bursts", value=3),
        Parameter("repetition_period", value=1e-3),
    ]
    generator = FunctionGeneratorNode(context=context, parameter_overrides=schedule)
    try:
        accepted, message = generator.fire(0.0)  # the simulated generator fires the whole schedule
        assert accepted, message
    finally:
        generator.destroy_node()


def test_granchain_run_warns_of_a_parameter_no_node_of_the_graph_has_and_strict_refuses_it(
    tmp_path: Path, capfd: pytest.CaptureFixture
) -> None:
    """In `granchain run` every node gets every -p: `bitz` (no node has it) is one WARN naming vibrometer's bits,
    `frequency` (the function generator's) is taken and not reported, a params file's typo for one node is named
    too; strict_parameters:=true makes it a parameter error (exit 2, one line) before the drive is fired."""
    from granchain_ros.cli import main

    params = tmp_path / "p.yaml"
    params.write_text("vibrometer:\n  ros__parameters:\n    nois_floor: 0.001\n")
    base = ["run", "paper-3", "--duration", "10e-6", "--"]
    assert main([*base, "--ros-args", "-p", "bitz:=12", "-p", "frequency:=73000.0", "--params-file", str(params)]) == 0
    err = capfd.readouterr().err
    warned = [line for line in err.splitlines() if "[WARN]" in line]
    assert len(warned) == 2, err
    assert (
        "unknown parameter bitz is ignored: no node of the graph has it (the nearest is vibrometer's bits)"
        in (warned[0])
    )
    assert "unknown parameter nois_floor is ignored" in warned[1] and "vibrometer's noise_floor" in warned[1]
    assert "strict_parameters:=true" in warned[0]
    assert main([*base, "--ros-args", "-p", "bitz:=12", "-p", "strict_parameters:=true"]) == 2
    err = capfd.readouterr().err.strip()
    assert err == ("granchain: parameter error: bitz = 12: is not a parameter of any node of the graph (the nearest "
                   "is vibrometer's bits); strict_parameters is true"), err  # fmt: skip
