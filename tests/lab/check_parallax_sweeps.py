#!/usr/bin/env python3
"""The stress property the report's first parallax plot shows: toward grazing the original
parallax (offset divided by view_dir.z) grows without bound while offset limiting stays below
height_scale. usage: check_parallax_sweeps.py SHADELAB REPO_ROOT WORKDIR"""
import json, subprocess, sys
from pathlib import Path

shadelab, root, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
work.mkdir(parents=True, exist_ok=True)
out = work / "sweeps.json"
subprocess.run([shadelab, "grade", "--root", str(root), "--lab", "parallax", "--submission", str(root / "reference"),
                "--cache", str(work / "cache"), "--sweeps", "--json", str(out), "--lang", "en"], check=True, capture_output=True)  # series by their English labels
sweeps = {s["name"]: s for s in json.loads(out.read_text())["labs"][0]["sweeps"]}
series = {s["name"]: s for s in sweeps["offset_vs_view_angle"]["series"]}
classic, limited = series["parallax (÷ z)"], series["offset limiting"]
print("angle  ÷z  limited")
for x, a, b in zip(classic["x"], classic["y"], limited["y"]):
    print(f"{x:5.1f} {a:7.3f} {b:7.3f}")
failures = []
if not max(limited["y"]) <= 1.0:
    failures.append(f"offset limiting must stay below height_scale: {max(limited['y'])}")
if not classic["y"][-1] > 5 * max(limited["y"]):
    failures.append(f"the ÷ z offset must blow up toward grazing: {classic['y'][-1]} vs {max(limited['y'])}")
if not all(b >= a for a, b in zip(classic["y"], classic["y"][1:])):
    failures.append(f"the ÷ z offset must grow with the angle: {classic['y']}")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
