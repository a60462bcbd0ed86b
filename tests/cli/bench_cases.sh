#!/usr/bin/env bash
# shadelab bench, stress and the grade's render cache (issue 9). Usage: bench_cases.sh SHADELAB PROJECT_ROOT WORKDIR CASE
set -uo pipefail
shadelab=$1 project=$2 work=$3 case=$4
source "$(dirname "${BASH_SOURCE[0]}")/case_helpers.sh"
rm -rf "$work" && mkdir -p "$work"
fixtures=$project/tests/fixtures
case $case in
  bench_front_and_pom)
    # Few frames and a small image: the test asserts errors (deterministic) and that a front
    # exists, never a time.
    run "$shadelab" bench parallax --root "$project" --cache "$work/cache" --bench techniques_45 --repeats 3 \
      --warmup 1 --size 128 128 --json "$work/bench.json" --csv "$work/bench.csv"
    expect_rc 0
    expect_text "techniques_45"
    expect_text "bench_layers=128"
    python3 - "$work/bench.json" "$work/bench.csv" <<'PY' || fail "bench results"
import csv, json, sys
d = json.load(open(sys.argv[1]))
assert d["schema"] == "shadelab.bench/1", d["schema"]
# Timed frames run the code a real frame runs: LLVM's optimisation passes on (grading turns them off).
assert d["run"]["gallivm_perf"] == "", d["run"]
b = d["benches"][0]
pts = b["points"]
front = [pts[i] for i in b["pareto_front"]]
assert front, "empty Pareto front"
# Front points: none is dominated by another point.
for p in front:
    for q in pts:
        if q is p: continue
        assert not (q["frame_ms"]["median"] <= p["frame_ms"]["median"] and q["error"]["flip_mean"] < p["error"]["flip_mean"]), (p, q)
pom = [p for p in pts if p["technique"] == "POM" and p["value"] is not None]
errs = [p["error"]["flip_mean"] for p in sorted(pom, key=lambda p: p["value"])]  # the front's metric (RMSE wobbles by a few % past 64 layers at 128 px)
assert len(errs) == 6, errs
# POM error falls with the layer count: 128 layers well below 4, and no step up by more than 5 %.
assert errs[-1] < 0.5 * errs[0], errs
for a, b2 in zip(errs, errs[1:]):
    assert b2 <= a * 1.05, errs
flat = next(p for p in pts if p["technique"] == "flat")
assert flat["error"]["flip_mean"] > pom[-1]["error"]["flip_mean"], "flat must be further from the truth than POM 128"
for p in pts:
    assert p["frame_ms"]["samples"] == 3 and p["frame_ms"]["median"] > 0, p
    assert p["nan_count"] == 0, p
rows = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == len(pts), (len(rows), len(pts))
assert sum(int(r["pareto"]) for r in rows) == len(front)
PY
    # The report shows the bench: a section with the table (the front in bold) and its plot.
    run "$shadelab" report --grade-json "$project/tests/report/fixture/alice/grade.json" \
      --bench-json "$work/bench.json" -o "$work/report"
    expect_rc 0
    grep -q "Run time against error — parallax" "$work/report/index.html" || fail "no bench section in the report"
    grep -q "font-weight:bold" "$work/report/index.html" || fail "no Pareto row in the report" ;;
  bench_submission)
    # A submission's POM without the final interpolation against the reference's POM series.
    mkdir -p "$work/sub" && cp -r "$project/reference/parallax" "$work/sub/parallax"
    cp "$project/labs/parallax/mistakes/pom_no_interpolation/parallax_occlusion.glsl" "$work/sub/parallax/" || fail "no such mistake"
    run "$shadelab" bench parallax --root "$project" --cache "$work/cache" --bench techniques_45 --repeats 2 \
      --warmup 0 --size 96 96 --submission "$work/sub" --json "$work/bench.json"
    expect_rc 0
    expect_text "submission's POM"
    python3 - "$work/bench.json" <<'PY' || fail "submission bench"
import json, sys
b = json.load(open(sys.argv[1]))["benches"][0]
sub = [p for p in b["points"] if p["source"] == "submission"]
assert {p["technique"] for p in sub} >= {"POM, 8..32 layers by angle", "offset limiting"}, sub
pom = next(p for p in sub if p["technique"] == "POM, 8..32 layers by angle")
ref = next(p for p in b["points"] if p["technique"] == "POM, 8..32 layers by angle" and p["source"] == "reference")
# Without the interpolation, the submission's POM is further from the truth than the reference's.
assert pom["error"]["rmse"] > 1.5 * ref["error"]["rmse"], (pom["error"], ref["error"])
c = next(c for c in b["comparisons"] if c["technique"].startswith("POM, 8..32"))
assert "against POM" in c["technique"] and c["submission_error"] > 0, c
PY
    ;;
  bench_bad_input)
    run "$shadelab" bench tiny --root "$fixtures/root"
    expect_rc 2
    expect_text "declares no [[bench]]"
    mkdir -p "$work/root" && cp -r "$project/labs" "$project/reference" "$work/root/"
    sed -i 's/^repeats = 9$/repeat = 9/' "$work/root/labs/parallax/lab.toml"
    run "$shadelab" bench parallax --root "$work/root"
    expect_rc 2
    expect_text "unknown key 'repeat' in [[bench]]"
    expect_text "lab.toml:"
    run "$shadelab" bench parallax --root "$project" --bench nosuch
    expect_rc 2
    expect_text "has no such [[bench]]" ;;
  stress_parallax)
    run "$shadelab" stress parallax --root "$project" --cache "$work/cache" --json "$work/stress.json"
    expect_rc 0
    python3 - "$work/stress.json" <<'PY' || fail "stress findings"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["schema"] == "shadelab.stress/1"
s = {x["name"]: x for x in d["stresses"]}
div = s["parallax_divide_by_z"]["inputs"][0]
lim = s["parallax_limited"]["inputs"][0]
assert div["label"].startswith("view angle"), div["label"]
# ÷ view_dir.z: breaks down before 90 degrees (huge offset or float error); limited never does.
assert div["first_breakdown"] is not None and 80 <= div["first_breakdown"] <= 89.99, div
grazing = div["points"][-1]
assert grazing["value"] == 89.99 and grazing["breakdown"], grazing
assert (grazing["max_abs"] or 0) > 100 or grazing["nan_count"] + grazing["inf_count"] > 0, grazing
assert lim["first_breakdown"] is None, lim
for p in lim["points"]:
    assert p["nan_count"] == 0 and p["inf_count"] == 0 and p["max_abs"] <= 0.05 * 0.75 + 1e-6, p
assert "tan(angle)" in s["parallax_divide_by_z"]["explain"], s["parallax_divide_by_z"]
PY
    # The report shows it: what breaks where, a plot per swept input, the table.
    run "$shadelab" report --grade-json "$project/tests/report/fixture/alice/grade.json" \
      --stress-json "$work/stress.json" -o "$work/report"
    expect_rc 0
    grep -q "Numerical stability — parallax" "$work/report/index.html" || fail "no stress section in the report"
    grep -q "view angle (deg): breaks down from 88" "$work/report/index.html" || fail "the report does not say where ÷ z breaks"
    grep -q "stress: view angle (deg)" "$work/report/index.html" || fail "no stress plot in the report" ;;
  stress_caustic_time)
    run "$shadelab" stress caillou --root "$project" --cache "$work/cache" --stress caustic_time --json "$work/stress.json"
    expect_rc 0
    expect_text "first breakdown at"
    python3 - "$work/stress.json" <<'PY' || fail "caustic time findings"
import json, sys
inp = json.load(open(sys.argv[1]))["stresses"][0]["inputs"][0]
pts = {p["value"]: p for p in inp["points"]}
assert pts[0.0]["breakdown"] is None and pts[100.0]["breakdown"] is None, pts
# Float time far from 0 loses the 1/61 s steps: the frame position breaks down.
assert inp["first_breakdown"] is not None and 1e3 <= inp["first_breakdown"] <= 1e6, inp["first_breakdown"]
assert pts[1e7]["max_error"] > 0.5, pts[1e7]
PY
    ;;
  cached_regrade_renders_nothing)
    mkdir -p "$work/sub" && cp -r "$fixtures/submissions/wrong_colour/." "$work/sub/"
    grade() { "$shadelab" grade --root "$fixtures/root" --submission "$work/sub" --cache "$work/cache" --stats --json "$1" > "$work/log.txt" 2>&1 || { cat "$work/log.txt"; fail "grade"; }; }
    grade "$work/first.json"
    grade "$work/second.json"
    grep -q "submission renders cached" "$work/log.txt" || fail "--stats prints no stats line"
    python3 - "$work/first.json" "$work/second.json" <<'PY' || fail "the cached re-grade rendered"
import json, sys
first, second = (json.load(open(p)) for p in sys.argv[1:3])
f, s = first["labs"][0]["stats"], second["labs"][0]["stats"]
assert f["renders"] > 0, f
assert s["renders"] == 0, s
assert s["submission_cache_hits"] == f["renders"] - f["reference_cache_hits"] or s["submission_cache_hits"] > 0, s
assert second["stats"]["submission_worker_starts"] == 0 and second["stats"]["reference_worker_starts"] == 0, second["stats"]
assert second["score"] == first["score"]
assert [c["status"] for c in second["labs"][0]["checks"]] == [c["status"] for c in first["labs"][0]["checks"]]
PY
    # A comment changes no code: nothing renders. An edit of the code renders again.
    printf '// a note\n/* and a block */\n' >> "$work/sub/tiny/colour.glsl"
    sed -i 's|// Forgets the tint.|// Forgets the tint (still).|' "$work/sub/tiny/colour.glsl"
    grade "$work/third.json"
    [ "$(json_get "$work/third.json" "d['labs'][0]['stats']['renders']")" = 0 ] || fail "a comment edit rendered"
    echo "vec3 unused_helper() { return vec3(1.0); }" >> "$work/sub/tiny/colour.glsl"
    grade "$work/fourth.json"
    [ "$(json_get "$work/fourth.json" "d['labs'][0]['stats']['renders'] > 0")" = True ] || fail "an edited file was not rendered" ;;
  template_not_attempted)
    mkdir -p "$work/sub" && cp -r "$fixtures/root/student/tiny" "$work/sub/"
    run "$shadelab" grade --root "$fixtures/root" --submission "$work/sub" --cache "$work/cache" --json "$work/g.json"
    expect_rc 0
    expect_text "not attempted"
    python3 - "$work/g.json" <<'PY' || fail "an untouched template"
import json, sys
lab = json.load(open(sys.argv[1]))["labs"][0]
c = lab["checks"][0]
assert c["status"] == "skip" and "not attempted" in c["message"] and c["points"] == 0, c
assert lab["stats"]["renders"] == 0 and lab["stats"]["not_attempted"] == 1, lab["stats"]
PY
    ;;
  regrade_one_exercise)
    mkdir -p "$work/sub" && cp -r "$project/reference/parallax" "$work/sub/parallax"
    grade() { "$shadelab" grade --root "$project" --lab parallax --submission "$work/sub" --cache "$work/cache" --json "$1" > "$work/log.txt" 2>&1 || { cat "$work/log.txt"; fail "grade"; }; }
    grade "$work/first.json"
    echo "float unused_helper() { return 1.0; }" >> "$work/sub/parallax/parallax_limited.glsl"
    grade "$work/second.json"
    python3 - "$work/second.json" <<'PY' || fail "re-grade after one edit"
import json, sys
checks = json.load(open(sys.argv[1]))["labs"][0]["checks"]
for c in checks:
    r = c["stats"]["renders"]
    if c["exercise"] in ("parallax_uv_limited", "all"):
        assert r > 0, (c["name"], r)      # its file (or every file) changed
    else:
        assert r == 0, (c["name"], r)     # another exercise's check: served from the cache
PY
    ;;
  grading_bench_counts)
    # The grading benched at the lab's default (128 px, every view) and with one view per check,
    # on offset limiting's four known mistakes: the default catches every one on every check it
    # lists (as lab.parallax.mistakes.parallax_uv_limited proves), the reference keeps full marks.
    run "$shadelab" bench parallax --grading --root "$project" --cache "$work/cache" --resolutions 128 \
      --view-counts 0,1 --repeats 1 --mistake 'limited_*' --json "$work/g.json" -q
    expect_rc 0
    expect_text "grading bench parallax"
    python3 - "$work/g.json" "$project/labs/parallax/lab.toml" <<'PY' || fail "grading bench counts"
import json, sys, tomllib
d = json.load(open(sys.argv[1]))
# Full marks from lab.toml: every check's points, the bonus ones on top of the maximum.
checks = tomllib.load(open(sys.argv[2], "rb"))["checks"]
total = sum(c["points"] for c in checks)
required = sum(c["points"] for c in checks if not c.get("bonus", False))
assert d["schema"] == "shadelab.grading-bench/1", d["schema"]
assert d["lab_resolution"] == [128, 128]
s = {(x["resolution"], x["view_count"]): x for x in d["settings"]}
assert set(s) == {(128, None), (128, 1)}, sorted(s, key=str)
default, one = s[(128, None)], s[(128, 1)]
assert default["default"] and not one["default"]
for x in (default, one):
    assert x["reference"]["full_marks"] and x["reference"]["lost"] == [], x["reference"]
    assert (x["reference"]["score"], x["reference"]["max_score"]) == (total, required), x["reference"]  # bonus on top
    assert x["grade_ms"]["samples"] == 1 and x["grade_ms"]["median"] > 0, x["grade_ms"]
    assert x["mistakes"]["graded"] == 4, x["mistakes"]
m = default["mistakes"]
# limited_clamped_z and limited_still_divides list 4 checks each, the other two 3 each.
assert (m["caught"], m["caught_any"], m["pairs"], m["pairs_lost"]) == (4, 4, 14, 14), m
assert m["missed"] == [], m["missed"]
# One view per check (head_on for the image checks) renders fewer views, and at normal incidence
# ÷ view_dir.z (clamped or not) is offset limiting: those two keep their points on the image
# checks; the probes (their own views) still catch them.
assert one["renders"] < default["renders"], (one["renders"], default["renders"])
o = one["mistakes"]
assert (o["caught"], o["caught_any"], o["pairs"], o["pairs_lost"]) == (2, 4, 14, 10), o
assert {m["name"]: sorted(m["kept"]) for m in o["missed"]} == {
    "limited_clamped_z": ["parallax_limited", "whole_program"],
    "limited_still_divides": ["parallax_limited", "whole_program"]}, o["missed"]
PY
    run "$shadelab" bench parallax --grading --root "$project" --size 64 64
    expect_rc 2
    expect_text "--size does not apply to bench --grading"
    run "$shadelab" bench parallax --grading --root "$project" --mistake 'nosuch*'
    expect_rc 2
    expect_text "matches no [[mistakes]] entry"
    run "$shadelab" bench parallax --root "$project" --resolutions 64
    expect_rc 2
    expect_text "go with --grading" ;;
  stress_check_graded)
    # A stress result graded: offset limiting must stay finite and within height_scale * h up to
    # 89.9°. The reference passes; offset limiting that still divides by view_dir.z fails from
    # 60° (0.0375 * sin 60° / cos 60° = 0.065 > 0.05), with no diagnosis.
    run "$shadelab" grade --root "$project" --lab parallax --submission "$project/reference" --cache "$work/cache" \
      --check parallax_limited_stress --json "$work/ref.json"
    expect_rc 0
    mkdir -p "$work/sub" && cp -r "$project/reference/parallax" "$work/sub/parallax"
    cp "$project/labs/parallax/mistakes/limited_still_divides/parallax_limited.glsl" "$work/sub/parallax/"
    run "$shadelab" grade --root "$project" --lab parallax --submission "$work/sub" --cache "$work/cache" \
      --check parallax_limited_stress --json "$work/bad.json" --lang en   # the English wording is asserted
    expect_rc 0
    expect_text "breaks down at view angle (deg) = 60"
    python3 - "$work/ref.json" "$work/bad.json" <<'PY' || fail "graded stress"
import json, sys
ref, bad = (json.load(open(p))["labs"][0]["checks"][0] for p in sys.argv[1:3])
assert ref["name"] == "parallax_limited_stress" and ref["status"] == "pass", ref
assert ref["points"] == ref["max_points"] == 0.5, ref
assert [v["name"] for v in ref["views"]][-1] == "view angle (deg) = 89.9", [v["name"] for v in ref["views"]]
assert len(ref["views"]) == 9 and all(v["metrics"]["stress_value"] <= 0.05 * 0.75 + 1e-6 for v in ref["views"]), ref
assert all(v["metrics"]["nan"] == 0 and v["metrics"]["max_abs"] == 0 for v in ref["views"]), ref
assert bad["status"] == "fail" and "diagnosis" not in bad, bad
# 0° and 30° hold (0.0375 * tan 30° = 0.022), 60° ... 89.9° break down: 2 of 9 values pass.
assert abs(bad["points"] - 0.5 * 2 / 9) < 1e-9, bad["points"]
assert bad["message"].startswith("breaks down at view angle (deg) = 60: the result reaches |0.06487|"), bad["message"]
assert "(7/9 input values break down)" in bad["message"], bad["message"]
grazing = bad["views"][-1]
assert grazing["status"] == "fail" and grazing["metrics"]["stress_value"] > 20, grazing  # 0.0375 * tan 89.9° = 21.5
PY
    ;;
  *) fail "unknown case $case" ;;
esac
echo "PASS: $case"
