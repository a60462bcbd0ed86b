#!/usr/bin/env bash
# What an endless loop in one exercise costs a grade: wall time of the same submission with and
# without the loop, on the tiny test lab and on the parallax lab. Prints figures; asserts nothing.
# Usage: bench/endless_loop_cost.sh [SHADELAB] [RUNS] [TIMEOUT_S]   (from the repository root)
set -uo pipefail
shadelab=${1:-build/harness/shadelab} runs=${2:-3} timeout=${3:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cache=$work/cache
fixtures=tests/fixtures

# The parallax template with parallax_uv hanging. llvmpipe cuts a loop after 65535 iterations,
# so each iteration makes 64 dependent texture reads (as tests/fixtures/submissions/endless_loop).
cp -r student "$work/student"
cp -r student "$work/student_loop"
cp tests/fixtures/parallax_endless_loop.glsl "$work/student_loop/parallax/parallax.glsl"

seconds() { # seconds ROOT SUBMISSION LAB: wall time of one grade, in s
  local start end
  start=$(date +%s.%N)
  "$shadelab" grade --root "$1" --submission "$2" --lab "$3" --cache "$cache" --timeout "$timeout" \
    --json "$work/out.json" >/dev/null 2>&1 </dev/null
  end=$(date +%s.%N)
  python3 -c "print(f'{$end - $start:.2f}')"
}
median() { python3 -c "import statistics,sys; print(f'{statistics.median(map(float, sys.argv[1:])):.2f}')" "$@"; }
timeouts() { python3 -c "
import json; d = json.load(open('$work/out.json'))
v = [v for l in d['labs'] for c in l['checks'] for v in c['views'] if v['status'] == 'timeout']
print(len(v), sum('did not finish' in x['message'] for x in v))"; }

measure() { # measure NAME ROOT CLEAN LOOPING LAB
  local clean=() looping=() t
  seconds "$2" "$3" "$5" >/dev/null  # warms the reference cache
  for ((i = 0; i < runs; ++i)); do
    clean+=("$(seconds "$2" "$3" "$5")")
    looping+=("$(seconds "$2" "$4" "$5")")
  done
  read -r n_timeout n_rendered <<<"$(timeouts)"
  local c l
  c=$(median "${clean[@]}") l=$(median "${looping[@]}")
  printf '%-9s clean %6.2f s  with loop %6.2f s  extra %6.2f s  (timeout %s s; %s views timeout, %s of them rendered)\n' \
    "$1" "$c" "$l" "$(python3 -c "print($l - $c)")" "$timeout" "$n_timeout" "$n_rendered"
}

echo "shadelab endless-loop cost: median of $runs runs, --timeout $timeout, $(nproc) cores"
measure tiny "$fixtures/root" "$fixtures/root/reference" "$fixtures/submissions/endless_loop" tiny
measure parallax . "$work/student" "$work/student_loop" parallax
