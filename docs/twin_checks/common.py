import json, math, subprocess, sys, time, os
from pathlib import Path
import numpy as np, yaml
REPO = Path(__file__).resolve().parents[2]  # these scripts run from any folder of a checkout
sys.path.insert(0, str(REPO / "tests"))
from independent_rig import Artefacts, Rig, integrate, write_lab_session, write_changed_session, write_session  # noqa
PY = sys.executable
ENV = dict(os.environ, PYTHONPATH=str(REPO), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", MPLBACKEND="Agg",
           NUMBA_CACHE_DIR=str(REPO / "build/numba-cache"), GRANCHAIN_CACHE=str(REPO / "build/reference-cache"),
           ROS_DOMAIN_ID="46")
D = REPO / "build" / "twin_checks"

def run(args):
    t0 = time.time()
    p = subprocess.run(["nice", "-n", "10", PY, "-m", "granchain_ros.cli", *args], env=ENV, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr, time.time() - t0

def calibrate(session, spheres, out, extra=()):
    args = ["calibrate", str(session), "--scene", "paper-6", "--set", f"chain.spheres={spheres}", *extra,
            "--fit", "damping", "precompression", "--out", str(out)]
    code, so, se, dt = run(args)
    path = out if out.exists() else out.with_name(out.stem + ".undetermined.yaml")
    cal = yaml.safe_load(path.read_text()) if path.exists() else None
    return code, so, se, dt, cal, path

def report(name, true, code, so, se, dt, cal):
    print(f"=== {name}: exit {code}, {dt:.0f} s")
    print("STDOUT:", so[-2500:]); print("STDERR:", se[-1500:])
    if cal is None:
        print("no scene"); return
    c = cal.get("calibration", cal)
    for key, tv in true.items():
        f = c["fitted"][key]
        print(f"  {key}: true {tv} fit {f['value']:.5g} +- {f['sigma']:.3g}  err {100*(f['value']/tv-1):+.2f}%  {(f['value']-tv)/f['sigma']:+.2f} sigma")
    print("  warnings:", c.get("warnings"), " misfit:", c.get("misfit_test"))
