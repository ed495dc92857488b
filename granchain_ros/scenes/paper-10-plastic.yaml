name: paper-10-plastic
description: "The paper's 10-sphere chain with elastic-plastic contacts (Thornton 1997; plasticity) at the paper's own drive: the tip amplitude at which sphere 1 peaks at the speed the paper's Eq. 8 gives, found by docs/report (granchain report paper). This effect set reproduces the paper's f/4 there."
chain: {spheres: 10, radius: 0.5e-3, material: chrome_steel}
# drive amplitude: the paper's drive for this effect set (docs/report/report.md, the effect-set table, + plasticity)
horn: {material: chrome_steel, drive: {frequency: 73.0e3, cycles: 20, amplitude: 2.556e-6}, q_factor: 40}
wall: {material: acrylic}
precompression: 0.012        # N
damping: 0.32                # N s/m
effects: [contact_damping, precompression, horn_resonance, plasticity]
solver: {method: verlet, dt: 1.0e-9}
duration: 600.0e-6
output: {every: 10}
