#!/usr/bin/env python3
"""Markdown table of a `shadelab bench --grading LAB --json F` result (shadelab.grading-bench/1),
as the labs' READMEs show it. Usage: bench/grading_table.py F.json"""
import json, sys

d = json.load(open(sys.argv[1]))
assert d["schema"] == "shadelab.grading-bench/1", d["schema"]
run = d["run"]
n = d["settings"][0]["mistakes"]["graded"] if d["settings"] else 0
print(f"| resolution | views per check | grade ms (median of {run['repeats']}) | p25–p75 | renders | reference | "
      f"mistakes caught (of {n}) | caught on some check | (mistake, check) pairs lost |")
print("|---|---|---:|---:|---:|---|---:|---:|---:|")
for s in d["settings"]:
    r, m, t = s["reference"], s["mistakes"], s["grade_ms"]
    res = f"{s['resolution']}×{s['resolution']}"
    views = "all" if s["view_count"] is None else str(s["view_count"])
    ref = "full marks" if r["full_marks"] else f"{r['score']:g} / {r['max_score']:g}"
    row = [res, views, f"{t['median']:.0f}", f"{t['p25']:.0f}–{t['p75']:.0f}", str(s["renders"]), ref,
           f"{m['caught']}", f"{m['caught_any']}", f"{m['pairs_lost']} / {m['pairs']}"]
    if s["default"]:
        row = [f"**{c}**" for c in row]
    print("| " + " | ".join(row) + " |")
missed = [(s, x) for s in d["settings"] for x in s["mistakes"]["missed"]]
if missed:
    print()
    print("Missed (a mistake that keeps its points on a check it lists):")
    for s, x in missed:
        views = "all views" if s["view_count"] is None else f"{s['view_count']} view{'s' if s['view_count'] > 1 else ''}"
        print(f"- {s['resolution']}×{s['resolution']}, {views}: `{x['name']}` keeps its points on "
              + ", ".join(f"`{c}`" for c in x["kept"]))
print()
load = f"{run['load_average_1min_start']:.1f} at the start, " if "load_average_1min_start" in run else ""
print(f"*{run['gl_renderer']}, {run['cores']} cores, {run['date']}, load average {load}{run['load_average_1min']:.1f} "
      f"at the end; the whole run {run['wall_s']:.0f} s.*")
