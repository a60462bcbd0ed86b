#!/usr/bin/env bash
# What a re-grade costs once the submission's renders are cached (issue 9): the whole submission
# (three labs, a copy of reference/ as the student's work) graded cold, then again unchanged,
# then after editing one exercise (a comment appended; then a code edit: a function appended,
# never called), and with --no-render-cache for comparison. Prints medians of wall and CPU (the
# process and its workers) and the load average; asserts nothing. Run it as `nice -n -20 ...` on
# a shared machine to stand ahead of other jobs.
# Usage: bench/regrade_cost.sh [SHADELAB] [RUNS] [WORKERS]   (from the repository root; WORKERS:
# grade --workers, 0 = auto, the default)
set -uo pipefail
shadelab=${1:-build/harness/shadelab} runs=${2:-5} workers=${3:-0}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r reference "$work/sub"

cpu=()
tag=$(date +%s%N)
seconds() { # seconds [GRADE OPTIONS...]: wall time of one grade of the whole submission, in s (CPU in $work/cpu)
  local start end
  start=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$work/cpu" "$shadelab" grade --submission "$work/sub" --cache "$work/cache" --json "$work/out.json" --quiet --workers "$workers" "$@" >/dev/null 2>&1 </dev/null
  end=$(date +%s.%N)
  python3 -c "print(f'{$end - $start:.3f}')"
}
cpu_s() { python3 -c "u, s = open('$work/cpu').read().split()[-2:]; print(f'{float(u) + float(s):.3f}')"; }
renders() { python3 -c "import json; d = json.load(open('$work/out.json')); print(sum(l['stats']['renders'] for l in d['labs']), sum(l['stats'].get('submission_cache_hits', 0) for l in d['labs']))"; }
median() { python3 -c "import statistics,sys; print(f'{statistics.median(map(float, sys.argv[1:])):.3f}')" "$@"; }

load_start=$(cut -d' ' -f1 /proc/loadavg)
cold=$(seconds)
read -r cold_renders _ <<<"$(renders)"
unchanged=() unchanged_cpu=() edited=() edited_cpu=() coded=() coded_cpu=() uncached=()
for ((i = 0; i < runs; ++i)); do unchanged+=("$(seconds)"); unchanged_cpu+=("$(cpu_s)"); done
read -r unchanged_renders unchanged_hits <<<"$(renders)"
for ((i = 0; i < runs; ++i)); do
  echo "// edit $i" >> "$work/sub/parallax/parallax_limited.glsl"
  edited+=("$(seconds)"); edited_cpu+=("$(cpu_s)")
done
read -r edited_renders edited_hits <<<"$(renders)"
for ((i = 0; i < runs; ++i)); do
  # A name never used before: the same edit made again would be served by Mesa's on-disk shader
  # cache (keyed by the source), which is not what a student's new edit gets.
  echo "float edit_${tag}_$i() { return $i.0; }" >> "$work/sub/parallax/parallax_limited.glsl"
  coded+=("$(seconds)"); coded_cpu+=("$(cpu_s)")
done
read -r coded_renders coded_hits <<<"$(renders)"
for ((i = 0; i < 2; ++i)); do uncached+=("$(seconds --no-render-cache)"); done
echo "workers: $workers (0 = auto: two when a core is idle)"
echo "machine: $(nproc) cores, $(python3 -c "import json; print(json.load(open('$work/out.json'))['run']['gl_renderer'])"); load average $load_start at the start, $(cut -d' ' -f1 /proc/loadavg) at the end"
echo "cold grade (reference renders cached after the first):  ${cold} s, ${cold_renders} renders"
echo "unchanged re-grade, median of $runs:                     $(median "${unchanged[@]}") s wall, $(median "${unchanged_cpu[@]}") s CPU, ${unchanged_renders} renders, ${unchanged_hits} from the cache"
echo "after a comment in parallax_limited.glsl, median of $runs: $(median "${edited[@]}") s wall, $(median "${edited_cpu[@]}") s CPU, ${edited_renders} renders, ${edited_hits} from the cache"
echo "after a code edit there, median of $runs:                $(median "${coded[@]}") s wall, $(median "${coded_cpu[@]}") s CPU, ${coded_renders} renders, ${coded_hits} from the cache"
echo "--no-render-cache, median of 2:                          $(median "${uncached[@]}") s"
