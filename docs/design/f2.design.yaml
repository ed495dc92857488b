name: paper-6-design
description: 'Designed by granchain design for f/2, peak >= 0.25 m/s, elastic on paper-6
  (its design: section holds the target, the margin and the verification).'
chain:
  spheres: 2
  radius: 0.0005
  material: chrome_steel
horn:
  material: chrome_steel
  drive:
    frequency: 73000.0
    cycles: 20
    amplitude: 4.84664423064587e-07
  q_factor: 40.0
wall:
  material: acrylic
precompression: 0.022409594814761437
damping: 0.32
effects:
- contact_damping
- precompression
- horn_resonance
solver:
  method: verlet
  dt: 1.0e-09
duration: 0.0006
output:
  every: 10
design:
  target:
    target:
      order: 2
      peak:
        min: 0.25
    constraints:
      elastic: true
      max_tip_amplitude: 3.0e-06
    robustness:
      amplitude: 0.02
      precompression: 0.05
    search:
      spheres:
      - 2
      - 12
      tip_amplitude:
      - 2.0e-07
      - 3.0e-06
      precompression:
      - 0.006
      - 0.03
  target_file: f2.target.yaml
  target_summary: f/2, peak >= 0.25 m/s, elastic
  achieved:
    locking_order: 2
    impulse_period: 2.731e-05
    peak_output_velocity: 0.32477922352476424
    yield_onset_fraction:
      horn: 0.6368
      wall: 0.9471
      sphere: 0.9876
  seed: 2
  study:
    url: sqlite:////tmp/d1/example4.db
    name: design-9d0f07d208dc
    trial: 223
    candidates: 300
  version: 0.1.0
  margin:
    amplitude: 0.02
    precompression: 0.05
    fraction_of_box: 1.0
  verification:
    method: dop853
    rtol: 1.0e-09
    locking_order: 2
    impulse_period: 2.731e-05
    peak_output_velocity: 0.3247949015024572
    yield_onset_fraction:
      horn: 0.6368
      wall: 0.9471
      sphere: 0.9876
    agrees: true
