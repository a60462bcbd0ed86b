#!/usr/bin/env bash
# viewer_cases.sh SHADELAB ROOT WORKDIR CASE: the viewer under an Xvfb of its own.
set -u
shadelab=$1 root=$2 work=$3 case=$4
source "$root/tests/cli/case_helpers.sh"
rm -rf "$work" && mkdir -p "$work"

if [ "$case" != bad_config ]; then
  if ! command -v Xvfb >/dev/null; then
    [ "${CI:-}" = true ] && fail "Xvfb is missing on a CI machine: .ci/packages.txt lists xvfb"
    echo "SKIP: Xvfb is not installed (apt-get install xvfb): the viewer needs a display"
    exit 77
  fi
  # -displayfd: Xvfb picks a free display and writes its number (no clash with parallel tests).
  Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
  xvfb=$!
  trap 'kill $xvfb 2>/dev/null' EXIT
  for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
  [ -s "$work/display" ] || fail "Xvfb did not start: $(cat "$work/xvfb.log")"
  export DISPLAY=:$(cat "$work/display")
fi

# A submission whose every exercise is written: the reference's files, copied.
sub=$work/sub
mkdir -p "$sub" && cp -r "$root/reference/parallax" "$sub/parallax"
common=(--root "$root" --cache "$work/cache")

similar() { # similar A B: SSIM >= 0.99, printed
  "$shadelab" compare "$1" "$2" --fail ssim_min=0.99 >"$work/cmp.txt" 2>&1; local r=$?
  grep -E "^ *ssim" "$work/cmp.txt"
  [ $r -eq 0 ] || fail "$1 and $2 differ: $(cat "$work/cmp.txt")"
}

case $case in
  caillou_water)
    # caillou's full program (TECHNIQUE 4): the water grid displaced in the vertex shader. W takes
    # the water away (as render's WATER_OFF), F shows the displaced grid's facets (WATER_FACETS),
    # and T plays the time: the waves move.
    cp -r "$root/reference/caillou" "$sub/caillou"
    cat >"$work/script" <<SCRIPT
frames 2
screenshot $work/water.png
key W
frames 1
screenshot $work/no_water.png
key W
key F
frames 1
screenshot $work/facets.png
key F
key T
frames 40
screenshot $work/later.png
SCRIPT
    run "$shadelab" view caillou --submission "$sub" "${common[@]}" --script "$work/script"
    expect_rc 0
    r() { "$shadelab" render caillou "${common[@]}" --submission "$sub" --program scene --view above --size 512 512 \
            --define TECHNIQUE=4 "$@" >/dev/null || fail "render $*"; }
    r -o "$work/r_water.png"
    r --define WATER_OFF=1 -o "$work/r_no_water.png"
    r --define WATER_FACETS=1 -o "$work/r_facets.png"
    for s in water no_water facets; do similar "$work/$s.png" "$work/r_$s.png"; done
    "$shadelab" compare "$work/water.png" "$work/later.png" --fail ssim_min=0.995 >/dev/null &&
      fail "T played nothing: the picture did not change in 40 frames"
    ;;
  screenshots_match_render)
    cat >"$work/script" <<SCRIPT
frames 2
screenshot $work/pom.png
key 3
key UP
key UP
frames 2
screenshot $work/divided.png
key SPACE
frames 1
screenshot $work/space.png
key TAB
frames 1
screenshot $work/space_reference.png
key C
frames 1
screenshot $work/cone_reference.png
SCRIPT
    run "$shadelab" view parallax --submission "$sub" "${common[@]}" --script "$work/script"
    expect_rc 0
    r() { "$shadelab" render parallax "${common[@]}" --program surface --view head_on --size 512 512 "$@" >/dev/null ||
          fail "render $*"; }
    r --submission "$sub" --define TECHNIQUE=6 -o "$work/r_pom.png"
    r --submission "$sub" --define TECHNIQUE=2 --set height_scale=0.06 -o "$work/r_divided.png"
    r --submission "$sub" --define TECHNIQUE=1 --set height_scale=0.06 -o "$work/r_space.png"
    r --reference --define TECHNIQUE=1 --set height_scale=0.06 -o "$work/r_space_reference.png"
    r --reference --define TECHNIQUE=9 --set height_scale=0.06 -o "$work/r_cone_reference.png"
    for s in pom divided space space_reference cone_reference; do similar "$work/$s.png" "$work/r_$s.png"; done
    # The keys did change the picture: POM and the divided parallax at 0.06 are not alike.
    "$shadelab" compare "$work/pom.png" "$work/divided.png" --fail ssim_min=0.99 >/dev/null &&
      fail "keys 3 and UP changed nothing"
    ;;
  reload|compile_error)
    cat >"$work/script" <<SCRIPT
key 3
frames 2
screenshot $work/before.png
wait_for $work/go
frames 3
screenshot $work/after.png
SCRIPT
    "$shadelab" view parallax --submission "$sub" "${common[@]}" --script "$work/script" --lang en >"$work/out.txt" 2>&1 &   # the English wording is asserted
    viewer=$!
    for _ in $(seq 600); do [ -s "$work/before.png" ] && break; sleep 0.1; done
    [ -s "$work/before.png" ] || { kill $viewer; fail "no first screenshot: $(cat "$work/out.txt")"; }
    if [ "$case" = reload ]; then
      # Twice the parallax (a file that is neither the reference's nor the template).
      printf 'vec2 parallax_uv(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map) {\n  return uv + 2.0 * view_dir.xy * height_scale * texture(height_map, uv).r / view_dir.z;\n}\n' \
        >"$sub/parallax/parallax.glsl"
    else
      printf 'vec2 parallax_uv(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map) {\n  return uv +;\n}\n' \
        >"$sub/parallax/parallax.glsl"
    fi
    touch "$work/go"
    wait $viewer; rc=$?
    cat "$work/out.txt"
    [ $rc -eq 0 ] || fail "the viewer exited $rc"
    if [ "$case" = reload ]; then
      "$shadelab" render parallax "${common[@]}" --submission "$sub" --program surface --view head_on --size 512 512 \
        --define TECHNIQUE=2 -o "$work/r_after.png" >/dev/null || fail "render"
      similar "$work/after.png" "$work/r_after.png"
      "$shadelab" compare "$work/before.png" "$work/after.png" --fail ssim_min=0.99 >/dev/null &&
        fail "the edit did not show"
    else
      out=$(cat "$work/out.txt")
      expect_text "compile error (the last good program stays on screen)"
      expect_text "parallax/parallax.glsl:2:"
      similar "$work/after.png" "$work/before.png"
    fi
    ;;
  panel_cache)
    # SHADELAB is tests/viewer/test_panel_cache here: it prints a line per assertion.
    "$shadelab" >"$work/out.txt" 2>&1 || fail "the panel cache: $(cat "$work/out.txt")"
    cat "$work/out.txt"
    ;;
  bad_config)
    # A misspelt uniform in [viewer] is an error at its line, before any window opens.
    mkdir -p "$work/root" && cp -r "$root/labs" "$root/reference" "$root/student" "$work/root/"
    sed -i 's/^add = { height_scale = 0.005 }/add = { heightscale = 0.005 }/' "$work/root/labs/parallax/lab.toml"
    line=$(grep -n "heightscale" "$work/root/labs/parallax/lab.toml" | cut -d: -f1)
    DISPLAY= run "$shadelab" view parallax --root "$work/root" --reference
    expect_rc 2
    expect_text "lab.toml:$line"
    expect_text "heightscale"
    ;;
  *) fail "unknown case $case" ;;
esac
echo "ok: $case"
