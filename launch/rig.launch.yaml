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
launch:
  - arg:
      name: namespace
      default: "/"
      description: "namespace of the rig's nodes (and of its clock), e.g. /rig1"
  - arg:
      name: amplitude
      default: "2.0e-6"
      description: "tip displacement amplitude of the burst [m] (written with a dot and a signed exponent)"
  - group:
      - push-ros-namespace:
          namespace: "$(var namespace)"
      # the tone burst; fire_at 0.0: fires at t = 0 as soon as it starts
      - node:
          pkg: granchain_ros
          exec: granchain-function-generator
          name: function_generator
          output: screen
          param:
            - {name: frequency, value: 73000.0}
            - {name: cycles, value: 20}
            - {name: amplitude, value: "$(var amplitude)"}
            - {name: fire_at, value: 0.0}
          remap:
            - {from: /clock, to: clock}
      # tip motion for the scene's 600 us, then stops
      - node:
          pkg: granchain_ros
          exec: granchain-horn
          name: horn
          output: screen
          param:
            - {name: resonance, value: true}
            - {name: q_factor, value: 40.0}
            - {name: resonance_frequency, value: 73000.0}
            - {name: time_step, value: 1.0e-9}
            - {name: block_steps, value: 65536}
            - {name: duration, value: 6.0e-4}
          remap:
            - {from: /clock, to: clock}
      # integrates the chain; publishes (NS)/clock
      - node:
          pkg: granchain_ros
          exec: granchain-chain
          name: chain
          output: screen
          param:
            - {name: scene, value: paper-6}
          remap:
            - {from: /clock, to: clock}
      # horn tip and last sphere; the scene's vibrometer is the ideal one
      - node:
          pkg: granchain_ros
          exec: granchain-vibrometer
          name: vibrometer
          output: screen
          remap:
            - {from: /clock, to: clock}
      # one spectrum of the whole record (60001 samples at 100 MHz)
      - node:
          pkg: granchain_ros
          exec: granchain-spectrum
          name: spectrum
          output: screen
          param:
            - {name: window, value: 6.0001e-4}
            - {name: drive_frequency, value: 73000.0}
          remap:
            - {from: /clock, to: clock}
