from common import *
n = int(sys.argv[1]); seed = int(sys.argv[2]) if len(sys.argv) > 2 else 0
rig = Rig(spheres=n, damping=0.30, precompression=0.010, q_factor=35.0)
s = write_lab_session(D / f"c3_{n}_{seed}.csv", rig, Artefacts(noise=1e-3), duration=300e-6, rate=10e6, seed=seed)
c = D / f"c3_{n}_{seed}.yaml"
res = calibrate(s, n, c)
report(f"case3 calib {n} spheres seed {seed}", {"damping": 0.30, "precompression": 0.010}, *res[:5])
for extra in (["--assimilate"], []):
    code, so, se, dt = run(["twin", str(s), "--scene", str(res[5]), *extra])
    print(f"=== twin {extra}: exit {code}, {dt:.1f} s wall (incl. start-up)\n", so[-3000:], se[-1500:])
