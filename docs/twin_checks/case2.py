from common import *
kind, noise = sys.argv[1], float(sys.argv[2]); seed = int(sys.argv[3]) if len(sys.argv) > 3 else 0
kw = {"radius": dict(radius=0.45e-3), "wall": dict(wall_modulus=4.9e9), "wall_soft": dict(wall_modulus=1.5e9)}[kind]
rig = Rig(spheres=5, damping=0.38, precompression=0.0085, q_factor=30.0, **kw)
s = write_lab_session(D / f"c2_{kind}_{noise}_{seed}.csv", rig, Artefacts(noise=noise), duration=300e-6, rate=10e6, seed=seed)
res = calibrate(s, 5, D / f"c2_{kind}_{noise}_{seed}.yaml")
report(f"case2 {kind} noise {noise} seed {seed}", {"damping": 0.38, "precompression": 0.0085}, *res[:5])
