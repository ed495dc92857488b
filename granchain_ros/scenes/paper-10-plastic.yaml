name: paper-10-plastic
description: "The paper's 10-sphere chain with elastic-plastic contacts (Thornton 1997; plasticity) at the paper's own drive: the tip amplitude (to 7 digits) at which sphere 1 peaks at the speed the paper's Eq. 8 gives, found by docs/report (granchain report paper, + plasticity). It gives f/4 there, as the elastic model does at the same sphere-1 peak (2.548 um, 0.3% less tip) and at this tip amplitude: plasticity does not decide the order. It dents the contacts: 2.17x the yield overlap between spheres, 1.31x at the wall, dents 155 and 61 nm, 10 of 11 contacts yield. The order holds under every check but a drive 5% lower (docs/report/report.md, How robust)."
chain: {spheres: 10, radius: 0.5e-3, material: chrome_steel}
# drive amplitude: the paper's drive for this effect set, to 7 digits (the sphere-1 peak comes late in the
# burst, in the chaotic stretch: rounded to 4 digits it moves by more than the report's 0.1%)
horn: {material: chrome_steel, drive: {frequency: 73.0e3, cycles: 20, amplitude: 2.555619e-6}, q_factor: 40}
wall: {material: acrylic}
precompression: 0.012        # N
damping: 0.32                # N s/m
effects: [contact_damping, precompression, horn_resonance, plasticity]
solver: {method: verlet, dt: 1.0e-9}
duration: 600.0e-6
output: {every: 10}
