# docs/design.md's exhaustive grid, past the stated space: f/3 from 4 spheres below 2 mN of precompression
# (0.5-2.5 mN, 1.2-1.6 um), where the f/3 grids' closest cells pointed.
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
  tip_amplitude: [1.2e-6, 1.6e-6]
  precompression: [0.0005, 0.0025]
