from common import *
seed = int(sys.argv[1]); change = sys.argv[2] == "change"
rig = Rig(spheres=6, damping=0.32, precompression=0.012, q_factor=40.0)
changed = Rig(spheres=6, damping=0.32, precompression=0.012 * 1.3, q_factor=40.0) if change else rig
s = write_changed_session(D / f"c4_{sys.argv[2]}_{seed}.csv", rig, changed, at=120e-6, duration=300e-6, seed=seed)
code, so, se, dt = run(["twin", str(s), "--scene", "paper-6",
                        "--assimilate"])
print(f"=== case4 {sys.argv[2]} seed {seed}: exit {code}, {dt:.1f} s\n", so[-3000:], se[-1500:])
