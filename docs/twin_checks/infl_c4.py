import sys
from pathlib import Path
import numpy as np
REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tests"))
from independent_rig import Rig, write_session
from granchain_ros.cli.twin import replay
from granchain_ros.physics.scene import load_scene
from granchain_ros.analysis.assimilation import AssimilationSettings
D = str(REPO / "build" / "twin_checks") + "/"  # where case4.py wrote its sessions
write_session(D + "s5_1.csv", Rig(spheres=5, damping=0.38, precompression=0.0085, q_factor=30.0), seed=1)
cases = [("s5_1.csv", {"chain.spheres": 5, "damping": 0.38, "precompression": 0.0085})] + [(f, {}) for f in ("c4_change_0.csv", "c4_change_1.csv", "c4_none_0.csv", "c4_none_1.csv", "c4_none_2.csv")]
for f, ov in cases:
    d = np.loadtxt(D + f, delimiter=",", skiprows=1)
    scene = load_scene("paper-6", ov)
    for infl in (1.05, 1.02):
        s, tw = replay(scene, 10e6, d[:, 1], d[:, 2], AssimilationSettings(inflation=infl))
        r = s.residual
        print(f, infl, "residual/floor %.3g" % (np.sqrt(np.nanmean(r**2)) / tw.output_noise), "flag us", None if tw.flagged_at is None else tw.flagged_at / 10, flush=True)
