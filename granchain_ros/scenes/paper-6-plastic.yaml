name: paper-6-plastic
description: "The paper's 6-sphere chain with elastic-plastic contacts (Thornton 1997; plasticity) at the paper's own drive: the tip amplitude (to 7 digits) at which sphere 1 peaks at the speed the paper's Eq. 8 gives, found by docs/report (granchain report paper, + plasticity). It gives f/3 there (lowest line 23.6 kHz), but fragile: the paper's half-step damping velocity, or a drive 5% lower, lose it (docs/report/report.md, How robust). Plasticity's part: the elastic model reaches the same sphere-1 peak at 1.682 um (plasticity needs 14% more tip) and gives no f/3 there (spectrum f/4); at this tip amplitude it gives no order either (line 23.1 kHz, 5.2% under f/3). The contacts yield: 1.96x the yield overlap between spheres, 1.36x at the wall, dents 112 and 81 nm, 6 of 7 contacts."
chain: {spheres: 6, radius: 0.5e-3, material: chrome_steel}
# drive amplitude: the paper's drive for this effect set, to 7 digits (the sphere-1 peak comes late in the
# burst, in the chaotic stretch: rounded to 4 digits it moves by more than the report's 0.1%)
horn: {material: chrome_steel, drive: {frequency: 73.0e3, cycles: 20, amplitude: 1.921446e-6}, q_factor: 40}
wall: {material: acrylic}
precompression: 0.012        # N
damping: 0.32                # N s/m
effects: [contact_damping, precompression, horn_resonance, plasticity]
solver: {method: verlet, dt: 1.0e-9}
duration: 600.0e-6
output: {every: 10}
