# Shared by the CLI test scripts (sourced): a scratch folder removed on exit, and check(), which
# counts a check as passed when its command succeeds and otherwise prints its output.
#   source "$(dirname "$0")/check_lib.sh"; check "what" command args...; finish_checks "name"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0 fail=0
check() {  # check NAME COMMAND...: the command must succeed
  local name=$1; shift
  if "$@" >"$work/out" 2>"$work/err"; then pass=$((pass + 1)); else
    fail=$((fail + 1)); echo "FAIL: $name"; sed 's/^/  /' "$work/out" "$work/err" | head -30; fi
}
finish_checks() {  # finish_checks NAME: the summary line and the exit status
  echo "$1: $pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
