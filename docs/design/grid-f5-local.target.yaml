# docs/design.md's exhaustive grid, refined where the f/5 grid's cells with their lowest spectral line at f/5 and a
# peak of 0.3 m/s came closest to the elastic range (8-9 spheres, 6-20 mN, 1.4-2.0 um).
scene: paper-6
duration: 600.0e-6
target:
  order: 5
  peak: {min: 0.3}
constraints: {elastic: true, max_tip_amplitude: 3.0e-6}
search:
  spheres: [8, 9]
  radius: 0.5e-3
  material: chrome_steel
  wall: acrylic
  damping: 0.32
  cycles: 20
  frequency: 73.0e3
  tip_amplitude: [1.4e-6, 2.0e-6]
  precompression: [0.006, 0.02]
