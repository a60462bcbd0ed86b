#!/usr/bin/env python3
"""The thresholds table of a lab README, from the summaries check_lab.py wrote: per check, its
`require` threshold, the correct writing (the reference or one of its equivalent rewrites) that
uses the most of the pass allowance (tests/lab/allowance.py: 100% = on the threshold) and how
much, the closest known mistake that loses points there, and the margins on both sides. Also the
diagnosis rate.

usage: thresholds_table.py REPO_ROOT LAB WORK_DIR...   (the lab.<lab>.* test folders, e.g.
       build/tests/lab/work/parallax/*)
"""
import json, sys, tomllib
from pathlib import Path
from allowance import allowance_used

root, lab, dirs = Path(sys.argv[1]), sys.argv[2], [Path(d) for d in sys.argv[3:]]
spec = tomllib.loads((root / "labs" / lab / "lab.toml").read_text())
merged = {}
for d in dirs:
    f = d / "summary.json"
    if f.exists():
        for kind, checks in json.loads(f.read_text()).items():
            for check, rows in checks.items():
                merged.setdefault(kind, {}).setdefault(check, {}).update(rows)

print("| check | pass needs | worst correct rewrite | allowance it uses | closest known mistake | margins (correct / mistake) |")
print("|---|---|---|---|---|---|")
named = total = 0
for c in spec["checks"]:
    if c.get("compare") == "stress":
        # Graded by the share of the stress's inputs that stay finite and within its bound (against
        # double precision): the points are the metric, and a stress check never diagnoses.
        name = c["name"]
        goods = {**merged.get("equivalents", {}).get(name, {}), **merged.get("reference", {}).get(name, {})}
        bads = {n: r for n, r in merged.get("mistakes", {}).get(name, {}).items() if r["points"] < r["max_points"] - 1e-9}
        good = min(goods.items(), key=lambda kv: kv[1]["points"], default=None)
        bad = max(bads.items(), key=lambda kv: kv[1]["points"], default=None)
        share = lambda r: r["points"] / r["max_points"]
        gtxt = f"{good[0]}: {share(good[1]):.0%} of inputs" if good else "—"
        btxt = f"{bad[0]}: {share(bad[1]):.0%} of inputs" if bad else "—"
        print(f"| `{name}` | stress `{c['stress']}`: every input finite and within its bound | {gtxt} | — | {btxt} | — |")
        continue
    name, req = c["name"], c["require"]
    values = c.get("compare") == "values"
    # A values check bounds either the largest difference or the share of texels over a tolerance.
    share = values and "over_tolerance_max" in req
    key = ("over_tolerance" if share else "max_abs") if values else "ssim"
    if share:
        need = f"≤ {req['over_tolerance_max']:g} of texels off by > {req.get('tolerance', 0.01):g}"
    else:
        need = f"max abs ≤ {req['max_abs_max']:g}" if values else f"SSIM ≥ {req['ssim_min']:g}, PSNR ≥ {req['psnr_min']:g}"
    goods = {**merged.get("equivalents", {}).get(name, {}), **merged.get("reference", {}).get(name, {})}
    bads = {n: r for n, r in merged.get("mistakes", {}).get(name, {}).items() if r["points"] < r["max_points"] - 1e-9}
    for n, r in merged.get("mistakes", {}).get(name, {}).items():
        if r["points"] < r["max_points"] - 1e-9:
            total += 1
            named += r["diagnosis"] == n
    def metric(r):
        return r["worst"].get(key)
    def psnr_text(r):  # infinite (equal images) comes back from summary.json as Infinity
        p = r["worst"]["psnr"]
        return "∞" if p == float("inf") else f"{p:.1f}"
    goods = {n: r for n, r in goods.items() if metric(r) is not None}
    bads = {n: r for n, r in bads.items() if metric(r) is not None}
    # The worst correct writing is the one that uses the most of the allowance (an image's PSNR
    # may be closer to its bound than its SSIM), ties broken by the metric.
    def use(r):
        return allowance_used(c, r["worst"]) or 0.0
    if values:
        good = max(goods.items(), key=lambda kv: (use(kv[1]), metric(kv[1]), kv[1]["worst"].get("max_abs", 0)), default=None)
        bad = min(bads.items(), key=lambda kv: metric(kv[1]), default=None)
        thr = req["over_tolerance_max" if share else "max_abs_max"]
        gm = ("exact" if metric(good[1]) == 0 else f"{thr / metric(good[1]):.3g}× below") if good else "—"
        bm = f"{metric(bad[1]) / thr:.3g}× above" if bad else "—"
        gtxt = f"{good[0]}: {metric(good[1]):.3g}" if good else "—"
        if good and share:   # the share of texels over the tolerance: say how far the worst texel is
            gtxt += f" (max abs {good[1]['worst']['max_abs']:.2g})"
        btxt = f"{bad[0]}: {metric(bad[1]):.3g}" if bad else "—"
    else:
        good = max(goods.items(), key=lambda kv: (use(kv[1]), -metric(kv[1])), default=None)
        bad = max(bads.items(), key=lambda kv: metric(kv[1]), default=None)
        thr = req["ssim_min"]
        gm = f"+{metric(good[1]) - thr:.4f}" if good else "—"
        # A mistake whose SSIM stays above the threshold loses its points on PSNR: say by how much.
        if not bad:
            bm = "—"
        elif metric(bad[1]) < thr:
            bm = f"−{thr - metric(bad[1]):.4f}"
        else:
            bm = f"PSNR −{req['psnr_min'] - bad[1]['worst']['psnr']:.1f} dB"
        gtxt = f"{good[0]}: SSIM {metric(good[1]):.5f}, PSNR {psnr_text(good[1])}" if good else "—"
        btxt = f"{bad[0]}: SSIM {metric(bad[1]):.4f}, PSNR {psnr_text(bad[1])}" if bad else "—"
    utxt = f"{use(good[1]):.1%}" if good else "—"
    print(f"| `{name}` | {need} | {gtxt} | {utxt} | {btxt} | {gm} / {bm} |")
print()
print(f"diagnosis: {named}/{total} failing (mistake, check) pairs name their own mistake")
