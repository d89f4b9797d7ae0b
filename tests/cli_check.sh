# Sourced by the command-line tests: `check` runs a command and compares its exit code and output.
#   source tests/cli_check.sh; cli_check_start        # a temporary folder $work, removed on exit
#   check DESCRIPTION EXPECTED_CODE PATTERN -- COMMAND...   # PATTERN: an extended regex of the output
#   cli_check_finish                                   # prints the failure count; fails if any
cli_check_start() {
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
  failures=0
}

check() {
  local what="$1" want="$2" pattern="$3"
  shift 4
  local code=0
  "$@" >"$work/out" 2>&1 || code=$?
  if [ "$code" != "$want" ] || ! grep -qE -- "$pattern" "$work/out"; then
    echo "FAILED: $what (exit $code, wanted $want; pattern $pattern)"
    sed 's/^/  | /' "$work/out" | tail -20
    failures=$((failures + 1))
  else
    echo "ok: $what"
  fi
}

cli_check_finish() {
  echo "$failures failures"
  [ "$failures" -eq 0 ]
}
