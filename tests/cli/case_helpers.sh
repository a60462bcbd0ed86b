# Helpers every CLI case script sources: stop with a message, run a command capturing its
# output and exit code, and assert on them.
fail() { echo "FAIL: $*"; exit 1; }
run() { # run CMD..., capture stdout+stderr in $out and exit code in $rc
  out=$("$@" 2>&1); rc=$?
  printf '%s\n' "$out"
}
expect_rc() { [ "$rc" -eq "$1" ] || fail "exit code $rc, expected $1"; }
expect_text() { grep -qF -- "$1" <<<"$out" || fail "output lacks: $1"; }
json_get() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
