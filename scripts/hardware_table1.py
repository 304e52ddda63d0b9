#!/usr/bin/env python3
"""Table I rows 1-3 on the hardware-like BMArm (docs/reproduction.md): each row's experiment with
the robot section of experiments/hardware/bmarm_helix.yaml, over 20 seeds (the experiment's seed
drives the sensor noise, the mismatch seed the attachment offsets), run online against the
simulated robot. Usage: scripts/hardware_table1.py TRISPACE_BINARY OUTDIR [ROBOT_EXPERIMENT]
ROBOT_EXPERIMENT: the file whose robot section is used (default experiments/hardware/bmarm_helix.yaml;
experiments/hardware/bmarm_helix_drives.yaml for the winches as drives)."""
import json, os, subprocess, sys

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
cli, out = sys.argv[1], sys.argv[2]
robot_file = sys.argv[3] if len(sys.argv) > 3 else os.path.join(root, "experiments/hardware/bmarm_helix.yaml")
helix = open(robot_file).read()
robot = helix[helix.index("robot:\n"):helix.index("learning:")]
os.makedirs(out, exist_ok=True)
for row in (1, 2, 3):
    src = open(os.path.join(root, f"experiments/bmarm_star_row{row}.yaml")).read()
    src = src.replace("../models/", os.path.join(root, "models") + "/")
    if "learning:" in src:
        src = src[:src.index("learning:")]
    path = os.path.join(out, f"row{row}.yaml")
    open(path, "w").write(src + robot)
    ok, fails, mink = 0, [], []
    for seed in range(1, 21):
        d = os.path.join(out, f"row{row}_seed{seed}")
        subprocess.run([cli, "run", path, "--robot", "sim", "-q", "-o", d, "--set", f"seed={seed}",
                        "--set", f"robot.mismatch.seed={seed}"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        s = json.load(open(os.path.join(d, "summary.json")))
        ok += 1 if s["success"] else 0
        fails.append("" if s["success"] else f"seed {seed}: {s['failure_reason']} at {s['failure_time']} s")
        mink.append(s["min_manipulability"])
    print(f"row {row}: {ok}/20 succeed; min K(q) over the seeds {min(mink):.3g}..{max(mink):.3g}")
    for f in fails:
        if f: print("   ", f)
