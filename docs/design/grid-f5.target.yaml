# docs/design.md's exhaustive grid: does an f/5 train of at least 0.3 m/s exist for the paper's chain family
# (1 mm chrome-steel spheres on acrylic, damping 0.32 N s/m, a 20-cycle 73 kHz burst) inside the elastic range?
# granchain design docs/design/grid-f5.target.yaml --grid N evaluates every cell; no robustness is asked here.
scene: paper-6
duration: 600.0e-6
target:
  order: 5
  peak: {min: 0.3}
constraints: {elastic: true, max_tip_amplitude: 3.0e-6}
search:
  spheres: [2, 12]
  radius: 0.5e-3
  material: chrome_steel
  wall: acrylic
  damping: 0.32
  cycles: 20
  frequency: 73.0e3
  tip_amplitude: [0.1e-6, 3.0e-6]
  precompression: [0.002, 0.04]
