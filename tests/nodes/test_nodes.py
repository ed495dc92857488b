"""The node graph with in-process rclpy: nothing lost, nothing invented; parameters refused with reasons."""

import subprocess
import sys
import time

import numpy as np
import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from runs import start_run, wait_for_progress

from granchain_ros.analysis.spectrum import amplitude_spectrum, impulse_period, spectral_lines
from granchain_ros.nodes.chain import ChainNode
from granchain_ros.nodes.convert import from_field
from granchain_ros.nodes.function_generator import FunctionGeneratorNode
from granchain_ros.nodes.graph import run_graph
from granchain_ros.nodes.horn import HornNode
from granchain_ros.nodes.spectrum import SpectrumNode
from granchain_ros.nodes.vibrometer import VibrometerNode
from granchain_ros.physics import load_scene, simulate


@pytest.fixture(scope="module")
def paper6():
    scene = load_scene("paper-6")
    return scene, run_graph(scene), simulate(scene)


def test_graph_reproduces_simulate_on_paper6(paper6):
    scene, run, sim = paper6
    assert not run.errors and not run.interrupted
    assert run.gaps == {"input": 0, "output": 0}
    assert len(run.output) == len(sim.t) == scene.time_grid().samples
    assert np.abs(run.output - sim.output).max() <= 1e-12 * np.abs(sim.output).max()
    assert np.abs(run.input - sim.horn_v).max() <= 1e-12 * np.abs(sim.horn_v).max()
    assert np.allclose(run.t, sim.t, rtol=0, atol=1e-15)


def test_spectrum_node_lines_equal_the_analysis_functions(paper6):
    scene, run, _ = paper6
    s = run.spectrum
    rate = scene.output_rate
    assert s.samples == len(run.output) and s.sample_rate == pytest.approx(rate)
    lines = spectral_lines(amplitude_spectrum(run.output, rate))
    np.testing.assert_array_equal(from_field(s.line_frequencies), lines.frequencies)
    np.testing.assert_array_equal(from_field(s.line_amplitudes), lines.amplitudes)
    assert s.lowest_line == lines.lowest
    assert s.impulse_period == impulse_period(run.output, rate)
    assert s.locking_order == 3  # paper-6 locks at f/3
    assert s.target == "sphere_6" and s.source == "simulated" and s.unit == "m/s"


def test_vibrometer_effects_sample_quantise_and_add_noise():
    base = {"duration": 100e-6}
    clean = run_graph(load_scene("paper-3", base))
    effects = ["contact_damping", "precompression", "horn_resonance"]
    sampled = run_graph(
        load_scene("paper-3", {**base, "effects": [*effects, "vibrometer_sampling"], "vibrometer.sample_rate": 10e6})
    )
    # Sampling alone picks every 10th sample of the chain's 100 MHz output, unchanged.
    np.testing.assert_array_equal(sampled.output, clean.output[::10])
    quantised = run_graph(
        load_scene(
            "paper-3",
            {
                **base,
                "effects": [*effects, "vibrometer_quantisation", "vibrometer_noise"],
                "vibrometer.bits": 12,
                "vibrometer.range": 2.0,
                "vibrometer.noise_floor": 1e-3,
            },
        )
    )
    step = 4.0 / 2**12
    assert np.allclose(quantised.output / step, np.round(quantised.output / step), atol=1e-9)
    residual = quantised.output - clean.output
    # Noise (1e-3 m/s rms) plus quantisation (step / sqrt(12) rms), within 10%.
    expected = np.sqrt(1e-3**2 + step**2 / 12)
    assert residual.std() == pytest.approx(expected, rel=0.1)


@pytest.mark.parametrize(
    "factory, name, bad, key",
    [
        (FunctionGeneratorNode, "frequency", -73e3, "frequency"),
        (FunctionGeneratorNode, "cycles", 0, "cycles"),
        (HornNode, "q_factor", 0.1, "q_factor"),
        (HornNode, "time_step", 0.0, "time_step"),
        (ChainNode, "scene", "paper-99", "scene"),
        (
            ChainNode,
            "scene_yaml",
            load_scene("paper-6").to_yaml().replace("spheres: 6", "spheres: -1"),
            "chain.spheres",
        ),
        (ChainNode, "scene_yaml", "chain: {spheres: 3}", "horn"),
        (VibrometerNode, "noise_floor", -1.0, "noise_floor"),
        (VibrometerNode, "bits", 64, "bits"),
        (SpectrumNode, "window", float("nan"), "window"),
        (SpectrumNode, "relative_height", 2.0, "relative_height"),
    ],
)
def test_each_node_refuses_bad_parameters_and_keeps_running(context, factory, name, bad, key):
    node = factory(context=context)
    before = node.get_parameter(name).value
    result = node.set_parameters([Parameter(name, value=bad)])[0]
    assert not result.successful
    assert key in result.reason
    assert node.get_parameter(name).value == before
    level, message, _ = node.health
    assert level == DiagnosticStatus.WARN and key in message
    node.destroy_node()


def test_function_generator_fires_on_its_service(context):
    from granchain_msgs.msg import ToneBurst
    from granchain_msgs.srv import FireBurst

    generator = FunctionGeneratorNode(context=context, parameter_overrides=[Parameter("fire_at", value=-1.0)])
    listener = rclpy.create_node("listener", context=context)
    got = []
    from granchain_ros.nodes.common import latched_qos

    listener.create_subscription(ToneBurst, "/function_generator/burst", got.append, latched_qos())
    client = listener.create_client(FireBurst, "/function_generator/fire")
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(generator)
    executor.add_node(listener)
    assert client.wait_for_service(timeout_sec=60.0)  # each wait ends as soon as its state is reached
    future = client.call_async(FireBurst.Request(delay=2e-6))
    executor.spin_until_future_complete(future, timeout_sec=60.0)
    response = future.result()
    assert response.accepted
    deadline = time.monotonic() + 60.0
    while not got and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    assert len(got) == 1 and got[0].frequency == 73e3 and got[0].cycles == 20
    assert got[0].header.stamp.nanosec == response.trigger_time.nanosec == 2000
    refused = client.call_async(FireBurst.Request(delay=-1.0))
    executor.spin_until_future_complete(refused, timeout_sec=60.0)
    assert not refused.result().accepted and "delay" in refused.result().message
    executor.shutdown()
    generator.destroy_node()
    listener.destroy_node()


def test_node_entry_point_with_a_bad_parameter_exits_2_without_traceback():
    proc = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys; from granchain_ros.nodes.chain import main; sys.exit(main())",
            "--ros-args",
            "-p",
            "scene:=paper-99",
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 2
    assert "scene" in proc.stderr and "paper-99" in proc.stderr and "Traceback" not in proc.stderr


def test_run_command_writes_the_channels(tmp_path):
    out = tmp_path / "run.npz"
    proc = subprocess.run(
        [sys.executable, "-m", "granchain_ros.cli", "run", "paper-3", "--duration", "50e-6", "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    assert "sequence gaps                    input 0, output 0" in proc.stdout
    data = np.load(out)
    assert data["t"][-1] == pytest.approx(50e-6) and data["input"].shape == data["output"].shape == data["t"].shape
    bad = subprocess.run(
        [sys.executable, "-m", "granchain_ros.cli", "run", "paper-3", "--set", "chain.spheres=0"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert bad.returncode == 2 and "chain.spheres" in bad.stderr and "Traceback" not in bad.stderr


def test_interrupted_run_stops_cleanly_and_keeps_what_arrived(tmp_path):
    import signal

    out = tmp_path / "partial.npz"
    proc = start_run("paper-3", "--duration", "0.2", "--out", str(out))
    # Wait for a state, not a time: samples have arrived once a line of the progress bar shows more than 0%. Its
    # first line can show 0%, before any sample, on a loaded machine.
    wait_for_progress(proc, 1.0)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    assert "(interrupted)" in stdout and "input 0, output 0" in stdout and "Traceback" not in stderr
    data = np.load(out)
    assert 0 < data["t"][-1] < 0.2 and len(data["output"]) == len(data["t"])


def test_a_generator_node_cut_short_in_its_constructor_still_closes_and_keeps_the_safe_state_quietly():
    """A signal during the constructor leaves the node without its generator attribute; the clean-up that follows
    (close, safe state) must not raise (a loaded CI run printed an AttributeError from it at shutdown)."""
    from granchain_ros.nodes.function_generator import FunctionGeneratorNode

    node = FunctionGeneratorNode.__new__(FunctionGeneratorNode)  # nothing of __init__ ran
    node.safe_state()
    node.close_instrument()
    assert node.active is False and node.hardware_id == FunctionGeneratorNode.hardware_id
