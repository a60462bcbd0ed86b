#!/usr/bin/env bash
# Exports that import (JUnit against junit-10.xsd, Gradescope results.json, the class gradebook)
# and compare's exit codes. Usage: export_cases.sh SHADELAB SOURCE_DIR WORKDIR CASE
set -uo pipefail
shadelab=$1 source_dir=$2 work=$3 case=$4
fixtures=$source_dir/tests/fixtures root=$fixtures/root xsd=$source_dir/tests/junit-10.xsd
rm -rf "$work"; mkdir -p "$work"
cache=$work/cache
source "$(dirname "${BASH_SOURCE[0]}")/case_helpers.sh"

# Validates FILE against junit-10.xsd, then checks what the schema leaves optional but CI
# dashboards need: counts and times everywhere, one <error>/<failure> of the right type.
junit_check() { # junit_check FILE STATUS
  xmllint --noout --schema "$xsd" "$1" || fail "$1 does not validate against junit-10.xsd"
  python3 - "$1" "$2" <<'PY' || fail "JUnit content of $1"
import sys, xml.etree.ElementTree as ET
path, status = sys.argv[1], sys.argv[2]
root = ET.parse(path).getroot()
assert root.tag == "testsuites", root.tag
suites = root.findall("testsuite")
assert len(suites) == 1, suites
suite = suites[0]
for key in ("name", "tests", "failures", "errors", "skipped", "time"):
    assert suite.get(key) is not None, f"testsuite lacks {key}"
float(suite.get("time"))
cases = suite.findall("testcase")
assert suite.get("tests") == str(len(cases)) == "1", ET.tostring(suite)
case = cases[0]
assert case.get("name") == "colour" and case.get("classname") == "tiny", case.attrib
t = float(case.get("time"))
assert abs(float(suite.get("time")) - t) < 1e-3, (suite.get("time"), t)
want = {"pass": (None, "0", "0"), "fail": ("failure", "1", "0"), "timeout": ("error", "0", "1"),
        "crash": ("error", "0", "1")}[status]
assert (suite.get("failures"), suite.get("errors")) == want[1:], suite.attrib
assert (root.get("failures"), root.get("errors"), root.get("tests")) == (want[1], want[2], "1"), root.attrib
if want[0] is None:
    assert case.find("failure") is None and case.find("error") is None
    assert t > 0, "a check that rendered took some time"
else:
    el = case.find(want[0])
    assert el is not None, ET.tostring(case)
    assert el.get("type") == status, el.attrib
    message = el.get("message")
    assert message and "\n" not in message, repr(message)
    body = el.text or ""
    # The body is the whole story: points, the message, one line per view.
    assert message in body and "view front:" in body and "view side:" in body, body
    assert f"{status}: 0.00/2.00 points" in body, body
print("ok", status, case.attrib)
PY
}

case $case in
  junit_pass_fail)
    run "$shadelab" grade --root "$root" --submission "$root/reference" --cache "$cache" --junit "$work/pass.xml"
    expect_rc 0; junit_check "$work/pass.xml" pass
    run "$shadelab" grade --root "$root" --submission "$fixtures/submissions/wrong_colour" --cache "$cache" --junit "$work/fail.xml"
    expect_rc 0; junit_check "$work/fail.xml" fail ;;
  junit_timeout)
    run "$shadelab" grade --root "$root" --submission "$fixtures/submissions/endless_loop" --cache "$cache" --timeout 1 \
        --junit "$work/timeout.xml"
    expect_rc 0; junit_check "$work/timeout.xml" timeout ;;
  junit_crash)
    floor=$("$shadelab" grade --root "$root" --memory-mb 1 2>&1 | grep -o 'at least [0-9]*' | grep -o '[0-9]*')
    run "$shadelab" grade --root "$root" --submission "$fixtures/submissions/memory_hog" --cache "$cache" \
        --memory-mb "$floor" --timeout 30 --junit "$work/crash.xml"
    expect_rc 0; junit_check "$work/crash.xml" crash ;;
  gradescope)
    # A copy of the tiny lab with a bonus check: extra credit in Gradescope.
    cp -r "$root" "$work/root"
    cat >> "$work/root/labs/tiny/lab.toml" <<'TOML'

[[checks]]
name = "colour_extra"
exercise = "surface_colour"
views = ["front"]
points = 1.0
bonus = true
require = { ssim_min = 0.99, psnr_min = 40.0 }
TOML
    run "$shadelab" grade --root "$work/root" --submission "$work/root/reference" --cache "$cache" \
        --gradescope "$work/results.json" --gradescope-visibility after_due_date
    expect_rc 0
    python3 - "$work/results.json" <<'PY' || fail "Gradescope results.json"
import json, sys
gs = json.load(open(sys.argv[1]))
for key in ("score", "execution_time", "output", "visibility", "stdout_visibility", "tests"):
    assert key in gs, f"results.json lacks {key}"
assert gs["visibility"] == gs["stdout_visibility"] == "after_due_date", gs
assert isinstance(gs["execution_time"], (int, float)) and gs["execution_time"] > 0, gs["execution_time"]
assert gs["score"] == 3.0 and "score 3.00 / 2.00" in gs["output"], gs
main, bonus = gs["tests"]
for t in (main, bonus):
    for key in ("name", "number", "score", "max_score", "tags", "visibility", "status", "output"):
        assert key in t, f"test lacks {key}: {t}"
    assert t["visibility"] == "after_due_date" and t["status"] == "passed", t
assert (main["name"], main["number"], main["score"], main["max_score"]) == ("tiny/colour", "1.1", 2.0, 2.0), main
assert main["tags"] == ["tiny", "surface_colour"], main["tags"]
# Extra credit: max_score 0, the score on top, tagged.
assert (bonus["name"], bonus["number"], bonus["score"], bonus["max_score"]) == ("tiny/colour_extra", "1.2", 1.0, 0.0), bonus
assert "bonus" in bonus["tags"], bonus["tags"]
assert sum(t["score"] for t in gs["tests"]) == gs["score"]
print("ok", gs["output"])
PY
    run "$shadelab" grade --root "$root" --submission "$fixtures/submissions/wrong_colour" --cache "$cache" \
        --gradescope "$work/wrong.json"
    expect_rc 0
    python3 - "$work/wrong.json" <<'PY' || fail "Gradescope failed test"
import json, sys
gs = json.load(open(sys.argv[1]))
t, = gs["tests"]
assert gs["visibility"] == t["visibility"] == "visible", gs
assert t["status"] == "failed" and t["score"] == 0.0 and "view front:" in t["output"], t
PY
    run "$shadelab" grade --root "$root" --gradescope "$work/x.json" --gradescope-visibility sometimes
    expect_rc 2; expect_text "--gradescope-visibility"; [ ! -e "$work/x.json" ] || fail "wrote on bad input" ;;
  gradebook)
    # A class of three: full marks, the tint forgotten, and the template; one name accented.
    mkdir -p "$work/class" "$work/class-bom"
    cp -r "$root/reference" "$work/class/alice"
    cp -r "$fixtures/submissions/wrong_colour" "$work/class/bob"
    cp -r "$root/student" "$work/class/élodie"
    run "$shadelab" report --root "$root" --class "$work/class" --cache "$cache" --no-plots -o "$work/out" --csv-bom
    expect_rc 0; expect_text "gradebook.csv (3 students)"
    python3 - "$work/out/gradebook.csv" <<'PY' || fail "gradebook"
import csv, sys
raw = open(sys.argv[1], "rb").read()
assert raw.startswith(b"\xef\xbb\xbf"), raw[:8]
rows = list(csv.DictReader(open(sys.argv[1], encoding="utf-8-sig", newline="")))
assert list(rows[0].keys()) == ["student", "tiny/colour", "tiny_total", "total", "max_total", "note"], rows[0].keys()
got = {r["student"]: (float(r["tiny/colour"]), float(r["tiny_total"]), float(r["total"]), float(r["max_total"])) for r in rows}
assert got == {"alice": (2, 2, 2, 2), "bob": (0, 0, 0, 2), "élodie": (0, 0, 0, 2)}, got
assert [r["student"] for r in rows] == ["alice", "bob", "élodie"], "rows in folder order"
print("ok", got)
PY
    # Without --csv-bom: plain UTF-8; graded results are reused from the report's data folder.
    run "$shadelab" report --root "$root" --class "$work/class" --cache "$cache" --no-plots -o "$work/out"
    expect_rc 0
    head -c 3 "$work/out/gradebook.csv" | grep -q '^stu' || fail "no BOM unless asked" ;;
  compare_exit_codes)
    # Two 16x16 grey PNGs; b differs from a by 10/255 on one pixel (max_abs 0.0392).
    python3 - "$work" <<'PY'
import struct, sys, zlib
def png(path, w, h, pixel):
    rows = b"".join(b"\0" + bytes(pixel(x, y) for x in range(w)) for y in range(h))
    chunk = lambda k, d: struct.pack(">I", len(d)) + k + d + struct.pack(">I", zlib.crc32(k + d))
    open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
                           + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
png(sys.argv[1] + "/a.png", 16, 16, lambda x, y: 100 + 4 * x)
png(sys.argv[1] + "/b.png", 16, 16, lambda x, y: 100 + 4 * x + (10 if (x, y) == (3, 5) else 0))
png(sys.argv[1] + "/small.png", 8, 8, lambda x, y: 100)
PY
    a=$work/a.png b=$work/b.png
    run "$shadelab" compare "$a" "$b"; expect_rc 0                                    # no threshold: measure only
    run "$shadelab" compare "$a" "$a" --fail 0 --fail ssim_min=1; expect_rc 0         # identical pass everything
    run "$shadelab" compare "$a" "$b" --fail 0.05; expect_rc 0                        # idiff -fail: 0.039 <= 0.05
    run "$shadelab" compare "$a" "$b" --fail 0.004; expect_rc 2; expect_text "verdict    fail (exit 2)"
    expect_text "max_abs 0.0392157 > 0.004 (--fail 0.004)"
    run "$shadelab" compare "$a" "$b" --fail max_abs_max=0.1 --warn rmse_max=0.0001; expect_rc 1
    expect_text "verdict    warn (exit 1)"
    run "$shadelab" compare "$a" "$b" --warn 0.01 --fail psnr_min=60; expect_rc 2     # fail wins over warn
    run "$shadelab" compare "$a" "$b" --warn ssim_min=0.9 --fail flip_mean_max=0.5; expect_rc 0
    run "$shadelab" compare "$a" "$b" --json --warn ssim_min=0.99999 --fail neighbourhood_max=1; expect_rc 1
    python3 -c "import json,sys; d=json.loads(sys.argv[1]); assert d['verdict']=='warn' and d['violations'][0]['metric']=='ssim', d" "$out" \
        || fail "JSON verdict"
    # Bad input is 4 (2 means fail here): the message names the flag or the file.
    run "$shadelab" compare "$a" "$work/missing.png" --fail 0; expect_rc 4; expect_text "missing.png"
    run "$shadelab" compare "$a" "$work/small.png"; expect_rc 4; expect_text "small.png"
    run "$shadelab" compare "$a" "$b" --fail colour_max=1; expect_rc 4; expect_text "--fail colour_max=1"; expect_text "rmse"
    run "$shadelab" compare "$a" "$b" --warn rmse_max=abc; expect_rc 4; expect_text "'abc' is not a number"
    run "$shadelab" compare "$a" "$b" --fail rmse_between=1; expect_rc 4
    run "$shadelab" compare "$work/small.png" "$work/small.png" --fail ssim_min=0.9; expect_rc 4; expect_text "11x11"
    run "$shadelab" compare "$a" "$b" --no-such-flag; expect_rc 4
    run "$shadelab" compare "$a"; expect_rc 4
    run "$shadelab" grade --no-such-flag; expect_rc 2 ;;                              # other verbs keep 2
  *) fail "unknown case $case" ;;
esac
echo "PASS: $case"
