#!/usr/bin/env python3
"""The stress property the report's first parallax plot shows: toward grazing the original
parallax (offset divided by view_dir.z) grows without bound while offset limiting stays below
height_scale. Also: the sweeps' default axis labels are in the grade's language (the report's plots
show them). usage: check_parallax_sweeps.py SHADELAB REPO_ROOT WORKDIR"""
import json, subprocess, sys
from pathlib import Path

shadelab, root, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
work.mkdir(parents=True, exist_ok=True)

def graded_sweeps(lang):
    out = work / f"sweeps_{lang}.json"
    subprocess.run([shadelab, "grade", "--root", str(root), "--lab", "parallax", "--submission", str(root / "reference"),
                    "--cache", str(work / "cache"), "--sweeps", "--json", str(out), "--lang", lang], check=True, capture_output=True)
    return {s["name"]: s for s in json.loads(out.read_text())["labs"][0]["sweeps"]}


sweeps = graded_sweeps("en")  # series by their English labels
sweeps_fr = graded_sweeps("fr")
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
for name, sweep in sweeps.items():
    fr = sweeps_fr[name]
    if sweep["x_label"] == "view angle from the normal (degrees)" and fr["x_label"] != "angle de vue depuis la normale (degrés)":
        failures.append(f"{name}: the French grade's x axis reads {fr['x_label']!r}")
    if sweep["y_label"].endswith(" against the ground truth") and not fr["y_label"].endswith(" par rapport à la vérité terrain"):
        failures.append(f"{name}: the French grade's y axis reads {fr['y_label']!r}")
if not any(s["y_label"].endswith(" against the ground truth") for s in sweeps.values()):
    failures.append("no sweep uses the default y label: the language check above tested nothing")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
