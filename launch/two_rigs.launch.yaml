# Two paper-6 rigs side by side on one machine, in /rig1 and /rig2, at different drive amplitudes:
# each rig is the group of launch/rig.launch.yaml under its own push-ros-namespace, and each rig's
# nodes remap /clock to their namespace's clock (/rig1/clock, /rig2/clock), so neither rig's
# simulated time drives the other. `granchain launch launch/two_rigs.launch.yaml [amplitude_rig1:=...]`
# Only keys of the ROS 2 YAML launch format that granchain launch runs (docs/ros.md).
# Written by `python -m granchain_ros.nodes.rig_launch --folder launch`: edit nodes/rig_launch.py, not this file.
# The nodes' topics are relative, so each rig's streams stay in its namespace (/rig1/chain/state, ...).
launch:
  - arg:
      name: amplitude_rig1
      default: "2.0e-6"
      description: "tip displacement amplitude of rig 1 [m]"
  - arg:
      name: amplitude_rig2
      default: "1.0e-6"
      description: "tip displacement amplitude of rig 2 [m]"
  - group:
      - push-ros-namespace:
          namespace: rig1
      # the tone burst; fire_at 0.0: fires at t = 0 as soon as it starts
      - node:
          pkg: granchain_ros
          exec: granchain-function-generator
          name: function_generator
          output: screen
          param:
            - {name: frequency, value: 73000.0}
            - {name: cycles, value: 20}
            - {name: amplitude, value: "$(var amplitude_rig1)"}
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
  - group:
      - push-ros-namespace:
          namespace: rig2
      # the tone burst; fire_at 0.0: fires at t = 0 as soon as it starts
      - node:
          pkg: granchain_ros
          exec: granchain-function-generator
          name: function_generator
          output: screen
          param:
            - {name: frequency, value: 73000.0}
            - {name: cycles, value: 20}
            - {name: amplitude, value: "$(var amplitude_rig2)"}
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
