name: paper-3-plastic
description: "The paper's 3-sphere chain with elastic-plastic contacts (Thornton 1997; plasticity) at the paper's own drive: the tip amplitude (to 7 digits) at which sphere 1 peaks at the speed the paper's Eq. 8 gives, found by docs/report (granchain report paper, + plasticity). It gives f/2 there, but no contact yields (the largest overlap is 0.86x the yield overlap): this is the elastic run, and its f/2 is the elastic model's, at the same tip amplitude. The order holds under the integration's checks (half the step, dop853, the half-step damping velocity) but not under the drive's: -1% and -5% or +5% lose it (docs/report/report.md, How robust)."
chain: {spheres: 3, radius: 0.5e-3, material: chrome_steel}
# drive amplitude: the paper's drive for this effect set, to 7 digits (the sphere-1 peak comes late in the
# burst, in the chaotic stretch: rounded to 4 digits it moves by more than the report's 0.1%)
horn: {material: chrome_steel, drive: {frequency: 73.0e3, cycles: 20, amplitude: 1.038924e-6}, q_factor: 40}
wall: {material: acrylic}
precompression: 0.012        # N
damping: 0.32                # N s/m
effects: [contact_damping, precompression, horn_resonance, plasticity]
solver: {method: verlet, dt: 1.0e-9}
duration: 600.0e-6
output: {every: 10}
