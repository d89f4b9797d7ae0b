#!/usr/bin/env bash
# The results folder and the tool's inputs and outputs from the command line: nothing on a
# missing, empty or wrong input; every write failure an error (exit 1, the file named) and never
# a truncated file with exit 0. Write failures come from `prlimit --fsize` (no privileges needed)
# and /dev/full.
#   cli_store_test.sh HIPBOT SOURCE_DIR
set -uo pipefail
hipbot="$1"; source_dir="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0

# expect CODE PATTERN -- command...: exit code CODE and stderr matching PATTERN (grep -E).
expect() {
  local code="$1" pattern="$2"; shift 3
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" != "$code" ] || ! grep -Eq -- "$pattern" "$work/err"; then
    echo "FAIL: $* -> exit $got (want $code), stderr: $(head -c 400 "$work/err")"
    failures=$((failures + 1))
  fi
}
same() {  # same FILE_A FILE_B WHAT
  if ! cmp -s "$1" "$2"; then echo "FAIL: $3 changed"; failures=$((failures + 1)); fi
}

cat >"$work/tiny.yaml" <<'EOF'
name: tiny
base: {box: {world: {max_steps: 60}}}
variants: [{method: rmpflow}, {method: hipbot}]
seeds: {first: 0, count: 3}
EOF
"$hipbot" experiment "$work/tiny.yaml" --out "$work/done" --jobs 2 2>/dev/null || { echo "FAIL: the tiny sweep"; exit 1; }

# --- inputs that are missing, empty or wrong -------------------------------------------------
expect 2 "^dir: '$work/nodir' is not a folder" -- "$hipbot" report "$work/nodir"
expect 2 "is not an experiment folder" -- "$hipbot" report "$source_dir/experiments"
[ -e "$source_dir/experiments/report.md" ] && { echo "FAIL: report wrote into a folder that is no experiment's"; failures=$((failures + 1)); }
mkdir -p "$work/empty" && cp "$work/tiny.yaml" "$work/empty/config.yaml" && : >"$work/empty/results.jsonl"
expect 2 "holds no rows yet" -- "$hipbot" report "$work/empty"
[ -e "$work/empty/report.md" ] && { echo "FAIL: report of nothing wrote report.md"; failures=$((failures + 1)); }
expect 2 "^file: '.' is a folder" -- "$hipbot" solve .
expect 2 "^file: the input exceeds 1000000 bytes" -- "$hipbot" solve /dev/zero --max-input-bytes 1000000
: >"$work/none.jsonl"
expect 2 "^file: no problems in the input" -- "$hipbot" agree "$work/none.jsonl"
expect 2 "^file: cannot open" -- "$hipbot" agree "$work/absent.jsonl"
expect 2 "^merge: no shard folders given|dirs is required" -- "$hipbot" merge --out "$work/m"
expect 2 "^merge: --out '$work/done' is one of the shard folders" -- "$hipbot" merge --out "$work/done" "$work/done"
: >"$work/a_file"
expect 2 "^out: '$work/a_file' is a file, not a folder" -- "$hipbot" experiment "$work/tiny.yaml" --out "$work/a_file"
expect 2 "^out: --out DIR is required" -- "$hipbot" experiment "$work/tiny.yaml"
# A million seeds over a 2 x 2 grid validate without --out (time and memory: BENCHMARKS.md).
printf 'name: big\ngrid: {method: [rmpflow, hipbot], env: [box, maze]}\nseeds: {first: 0, count: 1000000}\n' >"$work/big.yaml"
"$hipbot" experiment "$work/big.yaml" --validate-only >"$work/out" 2>"$work/err"
grep -q "valid, 4000000 episodes" "$work/out" || { echo "FAIL: validate-only of four million: $(cat "$work/err")"; failures=$((failures + 1)); }
# An alias bomb: 10^9 values in a few hundred bytes.
{ echo 'a0: &a0 [x, x, x, x, x, x, x, x, x, x]'
  for l in 1 2 3 4 5 6 7 8 9; do p="*a$((l - 1))"; echo "a$l: &a$l [$p, $p, $p, $p, $p, $p, $p, $p, $p, $p]"; done
} >"$work/bomb.yaml"
expect 2 "expands to more than 1000000 values" -- "$hipbot" experiment "$work/bomb.yaml" --validate-only

# A line that is not a row is listed by the report and left in place.
cp -r "$work/done" "$work/odd" && rm -f "$work/odd/lock" && printf '{}\r\n\n' >>"$work/odd/results.jsonl"
cp "$work/odd/results.jsonl" "$work/odd.before"
"$hipbot" report "$work/odd" >"$work/out" 2>&1 && grep -q "results.jsonl line 7: not a row" "$work/out" \
  || { echo "FAIL: report of a folder with a line that is not a row: $(head -c 300 "$work/out")"; failures=$((failures + 1)); }
same "$work/odd.before" "$work/odd/results.jsonl" "a results file that report read"

# --- reports for pandas ----------------------------------------------------------------------
"$hipbot" report "$work/done" --json >"$work/report.json" 2>/dev/null
/usr/bin/python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); assert r["held"]==6 and r["expected"]==6 and r["complete"], r' "$work/report.json" \
  || { echo "FAIL: report --json"; failures=$((failures + 1)); }
"$hipbot" report "$work/done" --csv >"$work/report.csv" 2>/dev/null
[ "$(wc -l <"$work/report.csv")" = 3 ] && head -1 "$work/report.csv" | grep -q "^label,episodes,failed,suc_percent" \
  || { echo "FAIL: report --csv"; failures=$((failures + 1)); }
head -3 "$work/done/report.md" | grep -q "^6 of 6 episodes; commits: " || { echo "FAIL: report.md header"; failures=$((failures + 1)); }
"$hipbot" compare --json 2>/dev/null | /usr/bin/python3 -c 'import json,sys; rows=json.load(sys.stdin); assert rows and "solver" in rows[0]' \
  || { echo "FAIL: compare --json"; failures=$((failures + 1)); }

# --- write failures: exit 1, the file named, nothing truncated --------------------------------
expect 1 "^stdout: write failed" -- sh -c "\"$hipbot\" solvers >/dev/full"
# results.jsonl: a limit that stops the sweep part way leaves only whole rows. Forty short
# episodes make about 16 kB of rows (the size varies with the build); 6 kB stops it part way and
# leaves room for meta.json.
sed -e 's/count: 3/count: 20/' "$work/tiny.yaml" >"$work/forty.yaml"
mkdir -p "$work/limited"
expect 1 "^results: cannot write '$work/limited/results.jsonl': .*the row was not kept" -- \
  prlimit --fsize=6000 "$hipbot" experiment "$work/forty.yaml" --out "$work/limited"
/usr/bin/python3 - "$work/limited/results.jsonl" <<'EOF' || { echo "FAIL: a torn row after the size limit"; failures=$((failures + 1)); }
import json, sys
text = open(sys.argv[1]).read()
assert text.endswith("\n") and text.count("\n") >= 1, repr(text[-80:])
for line in text.splitlines():
    json.loads(line)
EOF
# ... and a resume without the limit completes it.
"$hipbot" experiment "$work/forty.yaml" --out "$work/limited" 2>/dev/null
[ "$("$hipbot" report "$work/limited" --json 2>/dev/null | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["held"])')" = 40 ] \
  || { echo "FAIL: resume after the size limit"; failures=$((failures + 1)); }
# meta.json: the old one stays when the new cannot be written.
cp "$work/limited/meta.json" "$work/meta.before"
expect 1 "^out: cannot write '$work/limited/meta.json'" -- prlimit --fsize=300 "$hipbot" experiment "$work/forty.yaml" --out "$work/limited"
same "$work/meta.before" "$work/limited/meta.json" "meta.json after a failed write"
# --trajectory and --record-costs: no file rather than a cut one.
expect 1 "trajectory: cannot write '$work/t.csv'" -- prlimit --fsize=4000 "$hipbot" run --trajectory "$work/t.csv"
[ -e "$work/t.csv" ] && { echo "FAIL: a truncated trajectory was left"; failures=$((failures + 1)); }
expect 1 "record_costs: cannot write '$work/c.jsonl'" -- prlimit --fsize=4000 "$hipbot" run --record-costs "$work/c.jsonl"
[ -e "$work/c.jsonl" ] && { echo "FAIL: truncated recorded costs were left"; failures=$((failures + 1)); }
# merge --out: the earlier merge stays whole.
"$hipbot" merge --out "$work/merged" "$work/done" 2>/dev/null
cp "$work/merged/results.jsonl" "$work/merged.before"
expect 1 "^merge: cannot write '$work/merged/results.jsonl'" -- prlimit --fsize=1000 "$hipbot" merge --out "$work/merged" "$work/done"
same "$work/merged.before" "$work/merged/results.jsonl" "merged results after a failed write"
# report.md likewise.
expect 1 "^report: cannot write '$work/done/report.md'" -- prlimit --fsize=100 "$hipbot" report "$work/done"
# Nothing anywhere left a temporary file behind.
leftovers="$(find "$work" -name '.*.tmp.*')"
[ -n "$leftovers" ] && { echo "FAIL: temporary files left: $leftovers"; failures=$((failures + 1)); }

# A full disk, where this machine lets us mount a small tmpfs (root with CAP_SYS_ADMIN).
mkdir -p "$work/small"
if mount -t tmpfs -o size=8k tmpfs "$work/small" 2>/dev/null; then
  expect 1 "cannot write .*No space left on device" -- "$hipbot" experiment "$work/tiny.yaml" --out "$work/small/sweep"
  if [ -e "$work/small/sweep/results.jsonl" ]; then
    /usr/bin/python3 -c 'import json,sys; [json.loads(l) for l in open(sys.argv[1]).read().splitlines()]' "$work/small/sweep/results.jsonl" \
      || { echo "FAIL: a torn row on a full disk"; failures=$((failures + 1)); }
  fi
  umount "$work/small"
  echo "tmpfs full-disk test: ran"
else
  echo "tmpfs full-disk test: not allowed on this machine (the prlimit tests above cover the same paths)"
fi

# --- a second writer, a reader beside it, a dead writer's lock -----------------------------------
printf 'name: slow\nbase: {box: {world: {max_steps: 300}}}\nvariants: [{method: hipbi}]\nseeds: {first: 0, count: 40}\n' >"$work/slow.yaml"
"$hipbot" experiment "$work/slow.yaml" --out "$work/busy" 2>/dev/null &
holder=$!
for _ in $(seq 400); do [ -s "$work/busy/results.jsonl" ] && break; sleep 0.05; done
expect 2 "^out: '$work/busy' is being written by pid $holder on host " -- "$hipbot" experiment "$work/slow.yaml" --out "$work/busy"
"$hipbot" report "$work/busy" >/dev/null 2>&1 || { echo "FAIL: report beside a running sweep"; failures=$((failures + 1)); }
kill -9 "$holder"; wait "$holder" 2>/dev/null
expect 124 "took over the lock of pid $holder on host .*: its process no longer runs" -- \
  timeout 3 "$hipbot" experiment "$work/slow.yaml" --out "$work/busy"

if [ "$failures" = 0 ]; then echo "cli store: ok"; else echo "cli store: $failures failures"; exit 1; fi
