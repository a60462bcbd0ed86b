#!/usr/bin/env bash
# Renders of the bundled labs that must agree with each other. Usage: render_cases.sh SHADELAB PROJECT_ROOT WORKDIR CASE
set -uo pipefail
shadelab=$1 project=$2 work=$3 case=$4
source "$(dirname "${BASH_SOURCE[0]}")/case_helpers.sh"
rm -rf "$work" && mkdir -p "$work"
render() { "$shadelab" render caillou --root "$project" --reference --cache "$work/cache" --view below \
             --define TECHNIQUE=3 --define PLAIN_ALBEDO=1 "$@" > "$work/log.txt" 2>&1 || { cat "$work/log.txt"; fail "render $*"; }; }
case $case in
  caustic_frames_follow_fps)
    # The caustic frame the shader reads is floor(u_time * caustic_fps): the frames the harness
    # uploads must follow the same uniform, so (t, fps) = (0.5, 8) and (0.25, 16) are one image,
    # and it has caustics (it differs from frame 0's).
    render --set u_time=0.5 --set caustic_fps=8 -o "$work/slow.png"
    render --set u_time=0.25 --set caustic_fps=16 -o "$work/fast.png"
    render --set u_time=0.0 --set caustic_fps=16 -o "$work/frame0.png"
    "$shadelab" compare "$work/slow.png" "$work/fast.png" --json > "$work/same.json" || fail "compare"
    "$shadelab" compare "$work/fast.png" "$work/frame0.png" --json > "$work/other.json" || fail "compare"
    python3 - "$work/same.json" "$work/other.json" <<'PY' || fail "frames do not follow caustic_fps"
import json, sys
same, other = (json.load(open(p)) for p in sys.argv[1:3])
def rmse(d): return d["rmse"] if "rmse" in d else d["metrics"]["rmse"]
assert rmse(same) < 1e-6, f"(0.5 s, 8 fps) vs (0.25 s, 16 fps): rmse {rmse(same)}"
assert rmse(other) > 1e-3, f"frame 4 vs frame 0 look alike: rmse {rmse(other)} (no caustics drawn?)"
PY
    ;;
  unoptimised_jit_same_pixels)
    # Render workers compile without LLVM's optimisation passes (GALLIVM_PERF=nopt, worker.cpp):
    # every render of the three labs' reference, and of the reference as a submission, must be
    # bit-identical to what the optimised code renders, since the cache keys leave the flag out.
    cp -r "$project/reference" "$work/sub"
    for mode in nopt opt; do
      if [ $mode = opt ]; then export GALLIVM_PERF=; else unset GALLIVM_PERF; fi  # set, even empty: respected
      "$shadelab" grade --root "$project" --submission "$work/sub" --cache "$work/$mode" --workers 1 --quiet \
        --json "$work/$mode.json" > "$work/log.txt" 2>&1 || { cat "$work/log.txt"; fail "grade ($mode)"; }
    done
    unset GALLIVM_PERF
    python3 - "$work" <<'PY' || fail "optimised and unoptimised renders differ"
import glob, json, os, sys
w = sys.argv[1]
for mode, flag in (("nopt", "nopt"), ("opt", "")):
    rec = [json.load(open(f)) for f in glob.glob(f"{w}/{mode}/gl/*.json")]
    assert rec and all(r.get("gallivm_perf") == flag for r in rec), (mode, rec)
def renders(mode):
    files = {}
    for kind in ("renders", "submission-renders"):
        for f in glob.glob(f"{w}/{mode}/{kind}/**/*", recursive=True):
            if os.path.isfile(f): files[os.path.relpath(f, f"{w}/{mode}")] = open(f, "rb").read()
    return files
a, b = renders("nopt"), renders("opt")
assert len(a) > 600 and a.keys() == b.keys(), (len(a), len(b), sorted(a.keys() ^ b.keys())[:5])
differ = [k for k in a if a[k] != b[k]]
assert not differ, f"{len(differ)} of {len(a)} renders differ, e.g. {differ[:3]}"
print(f"{len(a)} renders bit-identical")
PY
    ;;
  *) fail "unknown case $case" ;;
esac
echo "PASS: $case"
