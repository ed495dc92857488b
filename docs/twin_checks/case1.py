from common import *
from scipy.signal import butter, lfilter
rate = float(sys.argv[1]); seed = int(sys.argv[2]) if len(sys.argv) > 2 else 0
rig = Rig(spheres=7, damping=0.25, precompression=0.015, q_factor=50.0)
k = max(1, math.ceil(20e6 / rate)); fine = rate * k
_, tip, out = integrate(rig, 300e-6, fine)
rng = np.random.default_rng(seed)
b, a = butter(4, 2e6, fs=fine)
chans = []
for i, x in enumerate((tip, out)):
    x = lfilter(b, a, x + 3e-3 * math.sqrt(k) * rng.standard_normal(len(x)))[::k]
    chans.append(x + (0.0, 2.5e-3)[i])
t = np.arange(len(chans[0])) / rate
s = D / f"c1_{rate/1e6:g}_{seed}.csv"
with open(s, "w") as f:
    f.write("time [s],input [m/s],output [m/s]\n")
    for row in zip(t, *chans):
        f.write(f"{row[0]:.10e},{row[1]:.10e},{row[2]:.10e}\n")
res = calibrate(s, 7, D / f"c1_{rate/1e6:g}_{seed}.yaml")
report(f"case1 {rate/1e6:g} MHz seed {seed}", {"damping": 0.25, "precompression": 0.015}, *res[:5])
