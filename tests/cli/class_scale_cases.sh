#!/usr/bin/env bash
# Grading at class scale (issue 14): a hung program costs one timeout, a time budget, progress on
# stderr, --check/--exercise globs, a compile error shown once, --fail-under, run metadata.
# Usage: class_scale_cases.sh SHADELAB FIXTURES WORKDIR CASE
set -uo pipefail
shadelab=$1 fixtures=$2 work=$3 case=$4
rm -rf "$work"
mkdir -p "$work"
cache=$work/cache
source "$(dirname "${BASH_SOURCE[0]}")/case_helpers.sh"

# The tiny lab with a second check on the same exercise: another define, so another program.
root=$work/root
cp -r "$fixtures/root" "$root"
rm -rf "$root/.shadelab-cache"
cat >>"$root/labs/tiny/lab.toml" <<'EOF'

[[checks]]
name = "colour_defined"
exercise = "surface_colour"
views = ["front", "side"]
points = 2.0
defines = { EXTRA_DEFINE = 1 }
require = { ssim_min = 0.99, psnr_min = 40.0 }

[[checks]]
name = "colour_again"
exercise = "surface_colour"
views = ["side", "front"]
points = 1.0
require = { ssim_min = 0.99, psnr_min = 40.0 }
EOF
grade() { "$shadelab" grade --root "$root" --cache "$cache" "$@"; }

case $case in
  timeout_stops_check)
    # The first view times out; the second is not rendered, and neither is colour_again (same
    # program, same files) nor colour_defined (another define, but the same student file hung in
    # its own isolated check: it hangs wherever it is called).
    start=$(date +%s.%N)
    run grade --submission "$fixtures/submissions/endless_loop" --timeout 2 --quiet --json "$work/t.json"
    end=$(date +%s.%N)
    expect_rc 0
    python3 - "$work/t.json" <<'EOF' || fail "timeout verdicts"
import json, sys
d = json.load(open(sys.argv[1]))
checks = {c["name"]: c for c in d["labs"][0]["checks"]}
c = checks["colour"]
assert [v["status"] for v in c["views"]] == ["timeout", "timeout"], c["views"]
assert "did not finish" in c["views"][0]["message"], c["views"][0]
assert c["views"][1]["message"].startswith("not rendered"), c["views"][1]
assert "view front timed out" in c["views"][1]["message"], c["views"][1]
again = checks["colour_again"]
assert again["status"] == "timeout" and all(v["message"].startswith("not rendered") for v in again["views"]), again
assert "check colour, view front" in again["message"], again["message"]
assert again["stats"]["renders"] == 0, again["stats"]
defined = checks["colour_defined"]
assert defined["status"] == "timeout" and all(v["message"].startswith("not rendered") for v in defined["views"]), defined
assert "colour.glsl timed out in check colour" in defined["message"], defined["message"]
assert defined["stats"]["renders"] == 0, defined["stats"]
EOF
    # A sanity bound only (figures: bench/endless_loop_cost.sh): two timeouts of 2 s and worker
    # restarts, on a loaded machine; the verdicts above say what was rendered.
    python3 -c "import sys; sys.exit(0 if $end - $start < 40 else 1)" || fail "took too long" ;;
  budget_exhausted)
    # The first check's first view runs past the 1 s budget (it times out at 2 s): the checks
    # after it are `timeout` "budget exhausted" without a render.
    run grade --submission "$fixtures/submissions/endless_loop" --timeout 2 --budget 1 --quiet --json "$work/b.json"
    expect_rc 0
    python3 - "$work/b.json" <<'EOF' || fail "budget verdicts"
import json, sys
d = json.load(open(sys.argv[1]))
checks = {c["name"]: c for c in d["labs"][0]["checks"]}
defined = checks["colour_defined"]
assert defined["status"] == "timeout", defined
assert all("budget exhausted" in v["message"] for v in defined["views"]), defined["views"]
assert defined["stats"]["renders"] == 0, defined["stats"]
assert d["run"]["options"]["budget_s"] == 1.0, d["run"]
EOF
    run grade --submission "$root/reference" --budget 0 --quiet
    expect_rc 2; expect_text "--budget" ;;
  progress_lines)
    # Piped: one flushed line per check on stderr, none on stdout; --quiet: nothing on stderr.
    grade --submission "$root/reference" --json "$work/p.json" >"$work/stdout.txt" 2>"$work/stderr.txt"
    rc=$?; expect_rc 0
    cat "$work/stderr.txt"
    [ "$(grep -c '^grade: \[[0-9]/3\] tiny/' "$work/stderr.txt")" = 3 ] || fail "one progress line per check expected"
    grep -qF 'grade: [3/3] tiny/colour_again pass' "$work/stderr.txt" || fail "last line names the check and its verdict"
    ! grep -q 'grade: \[' "$work/stdout.txt" || fail "progress belongs on stderr"
    grade --submission "$root/reference" --quiet >/dev/null 2>"$work/quiet.txt"
    rc=$?; expect_rc 0
    [ ! -s "$work/quiet.txt" ] || fail "--quiet must print nothing on stderr: $(cat "$work/quiet.txt")"
    # report: one line per submission as it finishes; --quiet leaves only what was written.
    mkdir -p "$work/class/ann" "$work/class/bob"
    cp -r "$root/reference/tiny" "$work/class/ann/" && cp -r "$root/student/tiny" "$work/class/bob/"
    "$shadelab" report --root "$root" --cache "$cache" --class "$work/class" --no-plots -o "$work/r1" >"$work/r1.txt" 2>&1
    rc=$?; expect_rc 0
    [ "$(grep -c '^report: graded ' "$work/r1.txt")" = 2 ] || fail "one report line per submission: $(cat "$work/r1.txt")"
    "$shadelab" report --root "$root" --cache "$cache" --class "$work/class" --no-plots -o "$work/r2" --quiet >"$work/r2.txt" 2>&1
    rc=$?; expect_rc 0
    ! grep -q '^report: graded ' "$work/r2.txt" || fail "report --quiet printed progress: $(cat "$work/r2.txt")" ;;
  no_color)
    if ! script -qc true /dev/null >/dev/null 2>&1; then echo "SKIP: script(1) cannot fake a terminal here"; exit 0; fi
    cmd="'$shadelab' grade --root '$root' --cache '$cache' --submission '$root/reference' --check colour"
    script -qc "$cmd" /dev/null >"$work/colour.txt" 2>&1
    grep -qF $'\e[32m' "$work/colour.txt" || fail "a terminal gets colours"
    NO_COLOR=1 script -qc "$cmd" /dev/null >"$work/plain.txt" 2>&1
    grep -qF 'colour' "$work/plain.txt" || fail "no table"
    ! grep -qF $'\e[3' "$work/plain.txt" || fail "NO_COLOR must turn colours off"
    # On a terminal the progress line is rewritten in place with \r.
    grep -qF $'\r' "$work/plain.txt" || fail "the live progress line is rewritten with CR" ;;
  check_glob)
    run grade --submission "$root/reference" --quiet --check 'colour_*' --json "$work/g.json"
    expect_rc 0
    [ "$(json_get "$work/g.json" "[c['name'] for c in d['labs'][0]['checks']]")" = "['colour_defined', 'colour_again']" ] \
      || fail "--check 'colour_*' must select exactly colour_defined and colour_again"
    [ "$(json_get "$work/g.json" "d['max_score']")" = 3.0 ] || fail "max_score of the selected checks only"
    run grade --submission "$root/reference" --quiet --check colour --check colour_again --json "$work/g2.json"
    expect_rc 0
    [ "$(json_get "$work/g2.json" "[c['name'] for c in d['labs'][0]['checks']]")" = "['colour', 'colour_again']" ] \
      || fail "repeated --check"
    run grade --submission "$root/reference" --quiet --exercise 'surface_*' --check colour --json "$work/g3.json"
    expect_rc 0
    [ "$(json_get "$work/g3.json" "len(d['labs'][0]['checks'])")" = 1 ] || fail "--exercise and --check together"
    run grade --submission "$root/reference" --check 'nosuch*'
    expect_rc 2; expect_text "--check 'nosuch*' matches no check"; expect_text "colour_defined"
    run grade --submission "$root/reference" --exercise nosuch
    expect_rc 2; expect_text "--exercise 'nosuch'"; expect_text "surface_colour" ;;
  compile_error_once)
    # Graded from another folder: the path is the one inside the submission, shown once.
    cp -r "$fixtures/submissions/syntax_error" "$work/sub"
    out=$(cd / && "$shadelab" grade --root "$root" --cache "$cache" --submission "$work/sub" --quiet \
                    --json "$work/c.json" 2>&1); rc=$?
    printf '%s\n' "$out"
    expect_rc 0
    expect_text "      tiny/colour.glsl:4: error"
    [ "$(grep -c 'colour.glsl:4' <<<"$out")" = 1 ] || fail "the compile error must be printed once"
    [ "$(grep -c '(same compile error as above)' <<<"$out")" = 2 ] || fail "the other two checks refer to it"
    ! grep -qF "$work" <<<"$out" || fail "no absolute path in the table"
    [ "$(json_get "$work/c.json" "d['labs'][0]['checks'][0]['diagnostics'][0]['submission_path']")" = tiny/colour.glsl ] \
      || fail "submission_path in the JSON" ;;
  fail_under)
    run grade --submission "$root/reference" --quiet --fail-under 5
    expect_rc 0
    run grade --submission "$root/reference" --quiet --fail-under 5.01
    expect_rc 1; expect_text "below --fail-under 5.01"
    run grade --submission "$root/student" --quiet --fail-under 0
    expect_rc 0
    run grade --submission "$root/reference" --quiet --fail-under abc
    expect_rc 2; expect_text "abc" ;;
  run_metadata)
    run grade --submission "$root/reference" --quiet --seed 7 --timeout 3 --check 'colour*' --json "$work/m.json"
    expect_rc 0
    python3 - "$work/m.json" <<'EOF' || fail "run metadata"
import json, re, sys
d = json.load(open(sys.argv[1]))
r = d["run"]
assert re.fullmatch(r"\d+\.\d+(\.\d+)?", r["shadelab_version"]), r
assert r["gl_renderer"].strip(), r
assert "Mesa" in r["gl_version"], r
assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", r["date"]), r
assert r["seed"] == 7 and r["options"]["seed"] == 7, r
o = r["options"]
assert o["labs"] == ["tiny"] and o["timeout_s"] == 3.0 and o["checks"] == ["colour*"] and o["exercises"] == [], o
assert o["budget_s"] is None and o["memory_mb"] >= 1024, o
EOF
    ;;
  *) fail "unknown case $case" ;;
esac
echo "PASS $case"
