"""One of the hard test's goal sessions (tests/analysis/test_calibration.py GOAL_SESSIONS) over a range of seeds:
each seed's session written by independent_rig.write_lab_session, calibrated with the hard test's command line, and
the rms of error / sigma, the count within 2.5 sigma and the misfit flags. Usage:
python docs/twin_checks/goal_seeds.py "6 spheres, 5 MHz" 0 30"""
from common import *  # noqa: F403

sys.path.insert(0, str(REPO))
from tests.analysis.test_calibration import GOAL_SESSIONS  # noqa: E402

name, first, stop = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
spheres, duration, rate, art = GOAL_SESSIONS[name]
rig = Rig(spheres=spheres, damping=0.38, precompression=0.0085, q_factor=30.0)
true = {"damping": 0.38, "precompression": 0.0085}
z = {key: [] for key in true}
flags = 0
D.mkdir(parents=True, exist_ok=True)
for seed in range(first, stop):
    tag = name.replace(" ", "_").replace(",", "")
    s = write_lab_session(D / f"goal_{tag}_{seed}.csv", rig, art, duration=duration, rate=rate, seed=seed)
    code, so, se, dt, cal, path = calibrate(s, spheres, D / f"goal_{tag}_{seed}.yaml")
    c = cal["calibration"]
    row = [f"seed {seed}: exit {code}, window {c['window'] * 1e6:.1f} us"]
    for key, tv in true.items():
        f = c["fitted"][key]
        z[key].append((f["value"] - tv) / f["sigma"])
        row.append(f"{key} {100 * (f['value'] / tv - 1):+.2f}% ({z[key][-1]:+.2f} sigma)")
    flagged = bool(c.get("misfit_test", {}).get("flagged"))
    flags += flagged
    print("; ".join(row) + ("; misfit flagged" if flagged else ""), flush=True)
for key, values in z.items():
    v = np.array(values)
    print(f"{key}: rms error / sigma {math.sqrt(float(np.mean(v**2))):.2f}, within 2.5 sigma {int((abs(v) <= 2.5).sum())} "
          f"of {len(v)}")
print(f"misfit flags: {flags} of {stop - first}")
