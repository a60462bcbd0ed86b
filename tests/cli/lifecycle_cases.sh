#!/usr/bin/env bash
# What a grader leaves when it ends badly: no render worker outlives it, a dead reference worker
# is retried, and a later run sweeps the temp files and partial folders a killed run left.
# Usage: lifecycle_cases.sh SHADELAB FIXTURES WORKDIR CASE
set -uo pipefail
shadelab=$1 fixtures=$2 work=$3 case=$4
root=$fixtures/root
rm -rf "$work"
mkdir -p "$work"
cache=$work/cache
source "$(dirname "${BASH_SOURCE[0]}")/case_helpers.sh"

# A worker that outlives a failed test must not spin on: kill whatever we recorded.
workers=""
trap 'for p in $workers; do kill -9 "$p" 2>/dev/null; done' EXIT

alive() { # a pid that is neither gone nor a zombie
  local state
  state=$(ps -o stat= -p "$1" 2>/dev/null) || return 1
  [ -n "$state" ] && [ "${state:0:1}" != Z ]
}
cpu_ticks() { # user + system clock ticks of a process, all threads
  local f
  read -r -a f < <(sed 's/.*) //' "/proc/$1/stat" 2>/dev/null) || { echo 0; return; }
  echo $((f[11] + f[12]))
}
dead_pid() { # the pid of a process that has exited
  sh -c 'exit 0' & local p=$!
  wait "$p"
  echo "$p"
}

# Starts `grade` on an endless loop with a long time limit, waits until its two workers exist
# and one of them spins in the render, and leaves the grader's pid in $grader, theirs in $workers.
start_endless_grade() {
  "$shadelab" grade --root "$root" --submission "$fixtures/submissions/endless_loop" --cache "$cache" \
    --timeout 120 --json "$work/out/grade.json" --images "$work/out/img" >"$work/grade.log" 2>&1 &
  grader=$!
  local spinning="" tck
  tck=$(getconf CLK_TCK)
  for _ in $(seq 300); do  # up to 30 s
    workers=$(pgrep -P "$grader" -f '__worker' | tr '\n' ' ')
    for p in $workers; do
      # 1.5 s of CPU: far more than a worker's start-up, so this one is inside the endless render.
      [ "$(cpu_ticks "$p")" -ge $((tck * 3 / 2)) ] && spinning=$p
    done
    [ -n "$spinning" ] && [ "$(wc -w <<<"$workers")" -eq 2 ] && break
    kill -0 "$grader" 2>/dev/null || { cat "$work/grade.log"; fail "the grader ended early"; }
    sleep 0.1
  done
  [ -n "$spinning" ] || { cat "$work/grade.log"; fail "no worker started the endless render within 30 s"; }
  echo "grader $grader, workers $workers, spinning $spinning"
}

# Asserts every recorded worker is gone within `bound` seconds (generous; prints the time taken).
expect_workers_gone() {
  local bound=$1 t0 left
  t0=$(date +%s.%N)
  for _ in $(seq $((bound * 20))); do
    left=""
    for p in $workers; do alive "$p" && left="$left $p"; done
    [ -z "$left" ] && break
    sleep 0.05
  done
  [ -z "$left" ] || { ps -o pid,ppid,stat,etime,args -p "${left# }" | cat; fail "workers still alive after ${bound} s:$left"; }
  echo "workers gone $(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.2f}')" "$t0" "$(date +%s.%N)") s after the grader died"
}

case $case in
  kill9_leaves_no_worker)
    # kill -9 runs no handler: the workers must notice on their own that the grader is gone.
    start_endless_grade
    kill -9 "$grader"
    wait "$grader" 2>/dev/null
    expect_workers_gone 5 ;;
  sigterm_cleans_up)
    start_endless_grade
    kill -TERM "$grader"
    wait "$grader"; rc=$?
    expect_rc 143
    expect_workers_gone 5
    leftovers=$(find "$work/out" -name '*.tmp*' 2>/dev/null)
    [ -z "$leftovers" ] || fail "temp files left: $leftovers"
    [ ! -e "$work/out/grade.json" ] || fail "an interrupted grade must write no result" ;;
  reference_worker_restarted)
    # The hook makes the reference worker die in the middle of its first render (once): the
    # render is retried on a fresh worker and the grade ends normally, with full marks.
    marker=$work/reference-killed
    SHADELAB_TEST_KILL_REFERENCE_WORKER_ONCE=$marker run "$shadelab" grade --root "$root" \
      --submission "$root/reference" --cache "$cache" --json "$work/r.json"
    expect_rc 0
    [ -e "$marker" ] || fail "the reference worker was never killed (test hook not honoured)"
    [ "$(json_get "$work/r.json" "d['score'] == d['max_score'] == 2.0")" = True ] || fail "the reference must still score 2/2"
    [ "$(json_get "$work/r.json" "d['stats']['reference_worker_starts']")" = 2 ] || fail "the reference worker must be restarted once"
    [ "$(json_get "$work/r.json" "d['labs'][0]['stats']['reference_retries']")" = 1 ] || fail "one reference render retried" ;;
  stale_temps_swept)
    # Temp files of a killed writer (its pid is dead) go; one of a live writer (this shell) stays.
    dead=$(dead_pid)
    img=$work/out/img/tiny/colour
    mkdir -p "$img" "$cache/renders"
    touch "$work/out/x.json.tmp$dead.1" "$work/out/x.json.tmp$dead" "$work/out/x.json.tmp$$.1" \
          "$img/front_submission.png.tmp$dead.3" "$img/.front_submission.png.tmp-$dead-0" \
          "$cache/renders/0123456789abcdef.bin.tmp$dead.0"
    run "$shadelab" grade --root "$root" --submission "$root/reference" --cache "$cache" \
      --json "$work/out/x.json" --images "$work/out/img"
    expect_rc 0
    for f in "$work/out/x.json.tmp$dead.1" "$work/out/x.json.tmp$dead" "$img/front_submission.png.tmp$dead.3" \
             "$img/.front_submission.png.tmp-$dead-0" "$cache/renders/0123456789abcdef.bin.tmp$dead.0"; do
      [ ! -e "$f" ] || fail "stale temp file left: $f"
    done
    [ -e "$work/out/x.json.tmp$$.1" ] || fail "the temp file of a live process was removed"
    [ "$(json_get "$work/out/x.json" "d['score']")" = 2.0 ] || fail "x.json must be the finished result"
    [ -s "$img/front_submission.png" ] || fail "the image must be written" ;;
  report_partials_swept)
    # A report killed while grading leaves data/<name>.partial<pid>.<tid>/; a later report removes
    # it, but not the partial folder of a report still running (this shell's pid stands for it).
    dead=$(dead_pid)
    rep=$work/rep
    mkdir -p "$rep/data/student.partial$dead.42/tiny" "$rep/data/other.partial$$.7"
    touch "$rep/data/student.partial$dead.42/tiny/half.png" "$rep/index.html.tmp$dead.0" "$rep/index.html.tmp$dead"
    run "$shadelab" report --root "$root" --submission "$root/student" --cache "$cache" -o "$rep" --no-plots
    expect_rc 0
    [ ! -e "$rep/data/student.partial$dead.42" ] || fail "the dead run's partial folder was left"
    [ -d "$rep/data/other.partial$$.7" ] || fail "a live run's partial folder was removed"
    [ ! -e "$rep/index.html.tmp$dead.0" ] && [ ! -e "$rep/index.html.tmp$dead" ] || fail "stale page temp files left"
    [ -s "$rep/index.html" ] || fail "the report page must be written"
    [ -s "$rep/data/student/grade.json" ] || fail "the grade must be cached in data/student" ;;
  *) fail "unknown case $case" ;;
esac
echo "PASS $case"
