"""function_generator node: the tone-burst generator, a managed (lifecycle) node. Publishes the drive, fires on a
service call.

`backend: sim` (default) is the model: the horn node turns the published burst into tip
motion. `backend: visa` also drives a real generator (`resource`, `instrument_yaml`: the
function_generator section of a lab.yaml). Lifecycle (docs/ros.md lists what each transition
sends to a 33120A):

- configure: open the generator (or the simulated one), check its identity (*IDN?), put the
  output in its safe state (0 V dc); /diagnostics names it (`hardware_id`: address and identity);
- activate: armed: from now on each fire configures the burst, checked against the configured
  limits before anything is sent, and triggers it (`fire_at` >= 0: fires once at that time);
- deactivate: the safe state; fire requests are refused;
- cleanup, shutdown, an error: the safe state, then the generator is closed.

On a fault while active the output goes to its safe state, the node stays up and reports the
fault on /diagnostics. With `autostart` (default) the node configures and activates itself.
"""

from __future__ import annotations

from typing import Any

from granchain_msgs.msg import ToneBurst
from granchain_msgs.srv import FireBurst

from ..instruments.function_generator import MAX_SCHEDULED_BURSTS, FunctionGenerator, SimulatedFunctionGenerator
from ..instruments.visa import InstrumentError
from ..physics.drive import ToneBurst as Burst
from .common import ERROR, OK, WARN, ManagedNode, ManagedParameters, latched_qos, spin_node
from .convert import stamp
from .parameters import Changes, param

BURST_TOPIC = "function_generator/burst"
FIRE_SERVICE = "~/fire"
#: header.frame_id of a burst: the point whose motion it asks for.
BURST_FRAME = "horn_tip"


class FunctionGeneratorParameters(ManagedParameters):
    """The function generator node's parameters (docs/nodes.md shows them)."""

    frequency: float = param(73.0e3, "carrier frequency of the burst", "Hz", 0.0, 1.0e9, low_open=True)
    cycles: int = param(20, "cycles per burst", "", 1, 10_000_000)
    amplitude: float = param(1.0e-6, "tip displacement amplitude the burst asks of the horn", "m", 0.0, 1.0e-3)
    repetition_period: float = param(0.0, "time between the bursts of one trigger; 0: one burst", "s", 0.0, 10.0)
    bursts: int = param(1, "bursts per trigger (a real generator fires one per trigger)", "", 1, MAX_SCHEDULED_BURSTS)
    fire_at: float = param(
        0.0,
        "simulated time of the first trigger, fired once active; < 0: wait for the fire service",
        "s",
        -1.0,
        10.0,
        changes=Changes.NEVER,
    )
    backend: str = param(
        "sim", "sim: the model; visa: also drive a real generator", choices=("sim", "visa"), changes=Changes.NEVER
    )
    resource: str = param("", "VISA address of the real generator (wins over instrument_yaml's)", changes=Changes.NEVER)
    instrument_yaml: str = param(
        "", "the function_generator section of a lab.yaml, as YAML text", changes=Changes.NEVER
    )


PARAMETERS = FunctionGeneratorParameters.table


class FunctionGeneratorNode(ManagedNode):
    """The tone-burst generator; its parameters are `PARAMETERS` (the table in docs/nodes.md)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("function_generator", **kwargs)
        self.params = self.declare_params(FunctionGeneratorParameters)
        self._burst_pub = self.create_publisher(ToneBurst, BURST_TOPIC, latched_qos())
        self.create_service(FireBurst, FIRE_SERVICE, self._on_fire)
        self._fired = 0
        self._fired_at_start = False
        self.active = False
        self.fault: str | None = None
        self.generator: FunctionGenerator | None = None
        self.lab_config = None  # the lab's generator section (backend visa): how volts follow from metres
        self.sent: list[dict] = []  # the settings of every burst fired (`_settings_sent`)
        self.report(OK, "unconfigured")
        self.autostart()

    # -- lifecycle -----------------------------------------------------------------------
    def configure_instrument(self) -> None:
        """Open the generator the parameters name (or the simulated one), check its identity, output at 0 V."""
        self.fault = None
        if self.params.backend == "sim":
            generator: FunctionGenerator = SimulatedFunctionGenerator()
            self.hardware_id = f"simulated {generator.identify()}"
        else:
            from ..instruments.lab import generator_from_yaml
            from ..instruments.rig import open_generator

            config = generator_from_yaml(self.params.instrument_yaml, self.params.resource)
            self.lab_config = config
            try:
                generator = open_generator(config)  # *IDN?, checked
            except InstrumentError as exc:
                self.fault = str(exc)
                raise
            self.hardware_id = f"{config.address} {getattr(generator, 'identity', '')}".strip()
        self.generator = generator
        if not generator.output_off():
            self.fault = f"{generator.label}: could not set the safe state (0 V dc)"
            raise InstrumentError(generator.label, "safe state", "the instrument did not take it")
        self.report(OK, f"{generator.label}: connected, output at 0 V")

    def activate_instrument(self) -> None:
        self.active = True
        fire_at = self.params.fire_at
        if fire_at >= 0.0 and not self._fired_at_start:
            self._fired_at_start = True
            self.fire(fire_at)
        else:
            self.report(OK, f"armed; waiting for {self.resolve_service_name(FIRE_SERVICE)}")

    def deactivate_instrument(self) -> None:
        self.active = False
        self.safe_state()
        if self.fault is None:
            self.report(OK, "inactive, output at 0 V")

    def safe_state(self) -> None:
        generator = getattr(self, "generator", None)  # absent when a signal cut the constructor short
        if generator is not None:
            generator.output_off()

    def close_instrument(self) -> None:
        self.active = False
        generator = getattr(self, "generator", None)  # absent when a signal cut the constructor short
        if generator is not None:
            generator.close()  # the real one goes to its safe state first
            self.generator = None
        self.hardware_id = type(self).hardware_id

    # -- firing --------------------------------------------------------------------------
    def _fail(self, message: str) -> None:
        self.fault = message
        if self.generator is not None:
            self.generator.output_off()
        self.report(ERROR, message)

    def fire(self, trigger_time: float) -> tuple[bool, str]:
        """Publish a burst schedule whose first trigger is at `trigger_time` [s] (simulated)."""
        frequency, cycles = self.params.frequency, self.params.cycles
        period, count = self.params.repetition_period, self.params.bursts
        if count > 1 and period < cycles / frequency:
            message = (
                f"repetition_period = {period!r}: must be at least the burst length {cycles / frequency:g} s "
                f"when bursts = {count}"
            )
            self.report(WARN, f"refused to fire: {message}")
            return False, message
        # Without a generator (a real one that did not connect), a real one's limit: one burst.
        most = self.generator.max_bursts_per_trigger if self.generator is not None else 1
        if count > most:
            who = self.generator.label if self.generator is not None else "the real generator"
            per_trigger = "one burst" if most == 1 else f"at most {most} bursts"
            message = f"bursts = {count}: {who} fires {per_trigger} per trigger; call fire again"
            self.report(WARN, f"refused to fire: {message}")
            return False, message
        if self.generator is None:
            message = f"no generator: {self.fault or f'not configured (lifecycle state {self.lifecycle_state})'}"
            self.report(ERROR, message)
            return False, message
        if not self.active:
            message = f"not active (lifecycle state {self.lifecycle_state}): activate the node to fire"
            self.report(WARN, f"refused to fire: {message}")
            return False, message
        try:
            self.generator.configure(Burst(float(frequency), int(cycles), float(self.params.amplitude)))
            self.generator.trigger()
        except InstrumentError as exc:
            self._fail(str(exc))
            return False, str(exc)
        msg = ToneBurst(
            burst_index=self._fired,
            frequency=float(frequency),
            cycles=int(cycles),
            amplitude=float(self.params.amplitude),
            repetition_period=float(period),
            bursts=int(count),
        )
        msg.header.stamp = stamp(trigger_time)
        msg.header.frame_id = BURST_FRAME
        self._burst_pub.publish(msg)
        self.sent.append(self._settings_sent(trigger_time, msg))
        self._fired += 1
        self.fault = None
        self.report(OK, f"fired burst {msg.burst_index} at t = {trigger_time:.9g} s", bursts_fired=self._fired)
        return True, "fired"

    def _settings_sent(self, trigger_time: float, msg: ToneBurst) -> dict:
        """What a fire sent: trigger time [s], frequency [Hz], cycles, tip amplitude [m] and, with a lab's
        generator, its amplitude [Vpp] (2 A / horn_gain, as the driver sends it)."""
        settings = {
            "trigger_time": trigger_time,
            "frequency": msg.frequency,
            "cycles": msg.cycles,
            "amplitude": msg.amplitude,
            "bursts": msg.bursts,
            "repetition_period": msg.repetition_period,
        }
        if self.lab_config is not None:
            from ..instruments.lab import drive_amplitude

            settings["vpp"] = drive_amplitude(msg.amplitude, self.lab_config)
        return settings

    def _on_fire(self, request: FireBurst.Request, response: FireBurst.Response) -> FireBurst.Response:
        if not request.delay >= 0.0:
            response.accepted, response.message = False, f"delay = {request.delay!r}: must be >= 0 s"
            return response
        trigger = self.get_clock().now().nanoseconds * 1e-9 + request.delay
        response.accepted, response.message = self.fire(trigger)
        response.trigger_time = stamp(trigger)
        return response


def main(args: list[str] | None = None) -> int:
    return spin_node(FunctionGeneratorNode, args)
