# docs/design.md's exhaustive grid, refined a second time around the f/3 grid's closest cells (4 spheres, 2-3 mN,
# 1.35-1.55 um): an f/3 train of at least 0.3 m/s inside the elastic range.
scene: paper-6
duration: 600.0e-6
target:
  order: 3
  peak: {min: 0.3}
constraints: {elastic: true, max_tip_amplitude: 3.0e-6}
search:
  spheres: 4
  radius: 0.5e-3
  material: chrome_steel
  wall: acrylic
  damping: 0.32
  cycles: 20
  frequency: 73.0e3
  tip_amplitude: [1.35e-6, 1.55e-6]
  precompression: [0.002, 0.003]
