# docs/design.md's worked example: an f/2 train of at least 0.25 m/s from the paper's 1 mm chrome-steel spheres
# on acrylic, inside the elastic range, holding for +-2% drive amplitude and +-5% precompression.
scene: paper-6
duration: 600.0e-6
target:
  order: 2
  peak: {min: 0.25}
constraints: {elastic: true, max_tip_amplitude: 3.0e-6}
search:
  spheres: [2, 12]
  tip_amplitude: [0.2e-6, 3.0e-6]
  precompression: [0.006, 0.03]
robustness: {amplitude: 0.02, precompression: 0.05}
