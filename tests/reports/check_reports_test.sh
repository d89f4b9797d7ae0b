#!/usr/bin/env bash
# scripts/check_reports.sh: a sidecar whose episodes come from the root commit is stale (later
# commits touch the code), one from HEAD is current, one from a commit not in the history is of
# unknown origin, a PNG without a sidecar is unrecorded; it always exits 0.
set -uo pipefail
# Usage: check_reports_test.sh SOURCE_DIR (ctest passes the project's folder).
cd "${1:?usage: check_reports_test.sh SOURCE_DIR}"
if ! git rev-parse --git-dir >/dev/null 2>&1 || [ "$(git rev-parse --is-shallow-repository)" = true ]; then
  echo "SKIP: needs the full git history"; exit 0
fi
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
sidecar() { printf '{"file": "%s", "command": "test", "data_commits": ["%s"]}\n' "$2" "$3" > "$work/$1.json"; }
sidecar old old.png "$(git rev-list --max-parents=0 HEAD | tail -1)"
sidecar new new.md "$(git rev-parse --short=12 HEAD)-dirty"
sidecar lost lost.png 0123456789ab
touch "$work/bare.png"
out="$(bash scripts/check_reports.sh "$work")"; status=$?
echo "$out"
failures=0
for expected in "stale     $work/old.png" "current   $work/new.md" "unknown   $work/lost.png" \
                "unrecorded $work/bare.png" "3 generated files, 1 stale, 2 of unknown origin"; do
  grep -qF "$expected" <<<"$out" || { echo "FAIL: no line with '$expected'"; failures=$((failures + 1)); }
done
[ "$status" = 0 ] || { echo "FAIL: exit $status"; failures=$((failures + 1)); }
[ "$failures" = 0 ] && echo "PASS"
exit "$failures"
