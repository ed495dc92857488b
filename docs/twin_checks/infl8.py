import sys, numpy as np
from granchain_ros.cli.twin import replay
from granchain_ros.physics.scene import load_scene
from granchain_ros.analysis.assimilation import AssimilationSettings
d = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
scene = load_scene(sys.argv[2])
for block, infl, mem in [(5, 1.05, 32), (5, 1.02, 32), (5, 1.0, 32), (5, 1.02, 128)]:
    s, tw = replay(scene, 10e6, d[:, 1], d[:, 2], AssimilationSettings(block=block, inflation=infl, members=mem))
    r = s.residual; seg = [np.sqrt(np.nanmean(r[i:i+500]**2)) / tw.output_noise for i in range(0, len(r), 500)]
    print(block, infl, mem, "residual/floor %.3g" % (np.sqrt(np.nanmean(r**2)) / tw.output_noise), np.round(seg, 2), "flag", tw.flagged_at, flush=True)
