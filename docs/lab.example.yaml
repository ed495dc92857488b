# lab.yaml: the real instruments behind `granchain run SCENE --instruments lab.yaml`.
# Check the wiring first: `granchain run paper-6 --instruments lab.yaml --dry-run` (sends only *IDN?).
visa_library: ""            # "" : pyvisa's default VISA (NI-VISA, Keysight IO Libraries); FILE.yaml@sim: pyvisa-sim

function_generator:          # drives the power amplifier and horn; SYNC out -> scope EXT TRIG
  driver: agilent_33120a     # or: simulated (rehearse without hardware)
  address: GPIB0::10::INSTR
  timeout: 2.0               # s, every VISA read
  load: 50                   # output termination the generator assumes: 50 (ohm) or INF
  horn_gain: 2.0e-6          # m of tip amplitude per V of generator amplitude (calibrate: amplifier + horn)
  limits:                    # refused before anything is sent
    max_amplitude: 1.5       # Vpp at the generator output
    min_frequency: 60.0e3    # Hz
    max_frequency: 90.0e3    # Hz
    max_cycles: 200

digitizer:                   # captures the vibrometer's analogue velocity output
  driver: keysight_infiniivision   # DSO-X / MSO-X 2000-4000; or: simulated
  address: USB0::0x2A8D::0x1766::MY00000000::INSTR
  timeout: 5.0               # s, every VISA read
  acquisition_timeout: 10.0  # s from arming to a finished record (no trigger -> fault)
  sample_rate: 2.0e6         # Hz
  points: 1200               # per channel and record (600 us here)
  trigger_level: 1.0         # V on EXT TRIG
  channels:
    output: {channel: 1, sensitivity: 1.0, volts_per_division: 0.2}    # last sphere; (m/s)/V of the vibrometer range
    # input: {channel: 2, sensitivity: 1.0, volts_per_division: 0.5}  # horn tip, when a second head measures it
