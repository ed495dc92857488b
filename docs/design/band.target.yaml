# An f/2 train of at least 0.25 m/s whose largest impulse's spectrum peaks at 40-46 kHz and is at most 49 kHz
# wide at -6 dB, from the paper's 1 mm chrome-steel spheres on acrylic, inside the elastic range.
scene: paper-6
duration: 600.0e-6
target:
  order: 2
  peak: {min: 0.25}
  band: {centre: {min: 40.0e3, max: 46.0e3}, width: {max: 49.0e3}}
constraints: {elastic: true, max_tip_amplitude: 3.0e-6}
search:
  spheres: [2, 4]
  tip_amplitude: [0.2e-6, 3.0e-6]
  precompression: [0.006, 0.03]
robustness: {amplitude: 0.02, precompression: 0.05}
