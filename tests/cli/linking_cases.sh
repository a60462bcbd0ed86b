#!/usr/bin/env bash
# Exercise files are separate shader objects linked per draw: one file's mistake costs only the
# checks whose programs call it, and linker messages land in the student's file.
# Usage: linking_cases.sh SHADELAB PROJECT_ROOT WORKDIR CASE
set -uo pipefail
shadelab=$1 project=$2 work=$3 case=$4
source "$(dirname "${BASH_SOURCE[0]}")/case_helpers.sh"
check_points() { # JSON CHECK -> "points/max"
  json_get "$1" "[f\"{c['points']}/{c['max_points']}\" for l in d['labs'] for c in l['checks'] if c['name'] == '$2'][0]"
}
rm -rf "$work" && mkdir -p "$work"
sub=$work/sub
case $case in
  unused_file_costs_nothing)
    # parallax_limited is right; steep_parallax also defines parallax_uv_limited (a clash at
    # link time) and parallax_occlusion does not compile. Neither is called by the offset
    # limiting checks, so those keep full points; the checks that call them lose theirs.
    mkdir -p "$sub/parallax" && cp "$project"/student/parallax/*.glsl "$sub/parallax/"
    cp "$project/reference/parallax/parallax_limited.glsl" "$sub/parallax/"
    cat "$project/reference/parallax/parallax_limited.glsl" >> "$sub/parallax/steep_parallax.glsl"
    echo "vec2 broken( {" >> "$sub/parallax/parallax_occlusion.glsl"
    "$shadelab" grade --root "$project" --submission "$sub" --lab parallax --cache "$work/cache" --json "$work/g.json" > "$work/out.txt" 2>&1 \
      || { cat "$work/out.txt"; fail "grade failed"; }
    for c in parallax_limited parallax_limited_probe; do
      [ "$(check_points "$work/g.json" $c)" = "2.0/2.0" ] || [ "$(check_points "$work/g.json" $c)" = "1.0/1.0" ] \
        || { cat "$work/out.txt"; fail "$c lost points for files it does not call"; }
    done
    [ "$(check_points "$work/g.json" parallax_occlusion)" = "0.0/1.0" ] || fail "the broken file's own check must fail"
    grep -qE "^ +parallax/parallax_occlusion.glsl:" "$work/out.txt" || { cat "$work/out.txt"; fail "compile error not located"; } ;;
  wrong_signature_located)
    # A parameter of the wrong type: the glue's call finds no such function at link time. The
    # message is in the student's file and says which signature is expected.
    mkdir -p "$sub/bidon" && cp "$project"/reference/bidon/*.glsl "$sub/bidon/"
    sed -i 's/vec3 light_color, vec3 weights,/vec3 light_color, vec4 weights,/' "$sub/bidon/phong_per_material.glsl"
    grep -q "vec4 weights" "$sub/bidon/phong_per_material.glsl" || fail "the signature was not changed"
    "$shadelab" grade --root "$project" --submission "$sub" --lab bidon --cache "$work/cache" --json "$work/g.json" > "$work/out.txt" 2>&1 \
      || { cat "$work/out.txt"; fail "grade failed"; }
    [ "$(json_get "$work/g.json" "[c for l in d['labs'] for c in l['checks'] if c['name'] == 'phong_per_material'][0]['diagnostics'][0]['file'].endswith('sub/bidon/phong_per_material.glsl')")" = True ] \
      || { cat "$work/out.txt"; fail "the link error is not located in the student's file"; }
    grep -qF "must define \`vec3 phong_per_material(vec3 normal" "$work/out.txt" || { cat "$work/out.txt"; fail "no expected signature"; }
    [ "$(check_points "$work/g.json" blend_albedo)" = "2.0/2.0" ] || fail "blend_albedo must keep its points" ;;
  hung_file_costs_one_timeout)
    # parallax_uv never returns (llvmpipe cuts loops after 65535 iterations: 64 dependent reads
    # per iteration). Its own check times out once; every later check whose program calls it is
    # `timeout` without rendering; a whole-program check that does not call it is graded.
    mkdir -p "$sub/parallax" && cp "$project"/student/parallax/*.glsl "$sub/parallax/"
    cp "$project/tests/fixtures/parallax_endless_loop.glsl" "$sub/parallax/parallax.glsl"
    # With one worker and with a second rendering ahead (whose prefetch stops at the timeout).
    for w in 1 2; do
    "$shadelab" grade --root "$project" --submission "$sub" --lab parallax --cache "$work/cache" --timeout 2 --lang en \
      --workers $w --no-render-cache --json "$work/g.json" > "$work/out.txt" 2>&1 || { cat "$work/out.txt"; fail "grade failed"; }
    python3 - "$work/g.json" <<'PY' || { cat "$work/out.txt"; fail "a hung file must cost one timeout, and only where it is called ($w workers)"; }
import json, sys
d = json.load(open(sys.argv[1]))
checks = {c["name"]: c for l in d["labs"] for c in l["checks"]}
views = [v for c in checks.values() for v in c["views"]]
rendered = [v for v in views if v["status"] == "timeout" and "did not finish" in v.get("message", "")]
assert len(rendered) == 1, f"{len(rendered)} timeouts were rendered"
for name in ("parallax_probe", "whole_program_original"):
    assert all(v["status"] == "timeout" for v in checks[name]["views"]), name
    assert "parallax.glsl timed out" in checks[name]["message"], checks[name]["message"]
assert all(v["status"] != "timeout" for v in checks["whole_program"]["views"]), "whole_program does not call parallax_uv"
assert all(v["status"] != "timeout" for v in checks["normal_map"]["views"])
PY
    done
    ;;
  second_worker_same_verdicts)
    # A second worker renders a lab's checks ahead (grade/prefetch.hpp): the grade must be the same
    # as with one worker, check by check and view by view, with a known mistake, a compile error
    # and correct files in the submission.
    mkdir -p "$sub/parallax" && cp "$project"/reference/parallax/*.glsl "$sub/parallax/"
    cp "$project/labs/parallax/mistakes/green_flipped/normal_map.glsl" "$sub/parallax/normal_map.glsl"
    cp "$project/labs/parallax/mistakes/steep_fixed_layers/steep_parallax.glsl" "$sub/parallax/steep_parallax.glsl"
    echo "vec2 broken( {" >> "$sub/parallax/parallax_occlusion.glsl"
    for w in 0 1 2; do  # 0: the reference's renders are cached first, so both count only the submission's
      "$shadelab" grade --root "$project" --submission "$sub" --lab parallax --cache "$work/cache" --no-render-cache \
        --workers $((w > 0 ? w : 1)) --json "$work/g$w.json" > "$work/out$w.txt" 2>&1 || { cat "$work/out$w.txt"; fail "grade with $w workers failed"; }
    done
    python3 - "$work/g1.json" "$work/g2.json" <<'PY' || fail "two workers must grade as one does"
import json, sys
one, two = (json.load(open(f)) for f in sys.argv[1:])
assert one["stats"]["second_submission_worker_starts"] == 0, one["stats"]
assert two["stats"]["second_submission_worker_starts"] == 1, two["stats"]
def verdicts(d):
    return [(c["name"], c["status"], c["points"], c["message"], c.get("diagnosis"), c.get("diagnostics"),
             [(v["name"], v["status"], v.get("message"), v.get("metrics")) for v in c["views"]])
            for l in d["labs"] for c in l["checks"]]
a, b = verdicts(one), verdicts(two)
for x, y in zip(a, b):
    assert x == y, f"{x}\n!=\n{y}"
assert len(a) == len(b) and one["score"] == two["score"]
# The same renders per check; not where a compile error stops the check (the reference renders
# ahead of it in its own thread, and how many it has begun when the error comes is a race).
renders = lambda d: [(c["name"], c["stats"]["renders"]) for l in d["labs"] for c in l["checks"] if not c.get("diagnostics")]
assert renders(one) == renders(two), (renders(one), renders(two))
statuses = {c[0]: c[1] for c in a}
assert statuses["normal_map"] == "fail" and statuses["steep_parallax"] == "fail" and statuses["parallax_occlusion"] == "fail", statuses
assert statuses["parallax_limited"] == "pass", statuses
PY
    ;;
  vertex_stage_exercise)
    # caillou's water_displacement.glsl is compiled into the vertex shader (water.vert) and, for
    # the normal, the fragment shader. A fragment-only built-in in it is an error located in the
    # file that says which stage; the other checks keep their points (the reference's file there).
    mkdir -p "$sub/caillou" && cp "$project"/reference/caillou/*.glsl "$sub/caillou/"
    sed -i 's|    return amplitude \* h;|    return amplitude * h + 0.0 * dFdx(h);|' "$sub/caillou/water_displacement.glsl"
    grep -q "dFdx" "$sub/caillou/water_displacement.glsl" || fail "the file was not changed"
    "$shadelab" grade --root "$project" --submission "$sub" --lab caillou --cache "$work/cache" --json "$work/g.json" \
      --check water_displacement --check water_normal > "$work/out.txt" 2>&1 || { cat "$work/out.txt"; fail "grade failed"; }
    grep -qE "caillou/water_displacement.glsl:[0-9]+: error: .*compiled into the vertex shader, labs/caillou/water.vert: .dFdx. exists only in a fragment shader" "$work/out.txt" \
      || { cat "$work/out.txt"; fail "the error does not say the file is compiled into the vertex shader"; }
    [ "$(check_points "$work/g.json" water_displacement)" = "0.0/2.0" ] || fail "the broken file's check must fail"
    [ "$(check_points "$work/g.json" water_normal)" = "2.0/2.0" ] || { cat "$work/out.txt"; fail "water_normal must keep its points"; } ;;
  *) fail "unknown case $case" ;;
esac
echo "PASS: $case"
