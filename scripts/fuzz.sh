#!/usr/bin/env bash
# Fuzzing campaigns with libFuzzer (Debian's clang), AddressSanitizer and UBSan:
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     (default 600 s; both targets)
# Builds build-fuzz/ with HIPBOT_FUZZ=ON, then runs each target from a working copy of its seed
# corpus (tests/fuzz/corpus/<target>/) for the given time. Crashes, hangs (> 10 s per input),
# leaks and sanitizer reports land in build-fuzz/findings/<target>/; fix them, then add each
# finding to tests/fuzz/corpus/<target>/ so that ctest replays it from then on. New coverage can
# be folded into the seed corpus with:  bash scripts/fuzz.sh merge
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${HIPBOT_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${1:-600}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(solve_json experiment_config)

bash "$root/scripts/install_deps.sh"
CC=clang CXX=clang++ cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHIPBOT_SANITIZE=ON -DHIPBOT_FUZZ=ON -DHIPBOT_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build_dir" -j"$(nproc)" --target solve_json_fuzz experiment_config_fuzz
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan_suppressions.txt:print_suppressions=0"

if [ "$seconds" = "merge" ]; then
  for target in solve_json experiment_config; do
    mkdir -p "$build_dir/corpus/$target"
    "$build_dir/tests/fuzz/${target}_fuzz" -merge=1 "$root/tests/fuzz/corpus/$target" \
      "$build_dir/corpus/$target"
  done
  exit 0
fi

for target in "${targets[@]}"; do
  corpus="$build_dir/corpus/$target"
  findings="$build_dir/findings/$target"
  mkdir -p "$corpus" "$findings"
  cp -n "$root/tests/fuzz/corpus/$target/"* "$corpus/" 2>/dev/null || true
  # solve_json's matrices need room; configs are short, and a campaign over 64 KB configs runs
  # at a tenth of the speed (ASan reads every byte of YAML) without reaching more code.
  max_len=65536
  [ "$target" = experiment_config ] && max_len=4096
  echo "== $target: ${seconds} s, inputs up to $max_len bytes"
  "$build_dir/tests/fuzz/${target}_fuzz" "$corpus" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=1024 -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$findings/" \
    2>&1 | tee "$build_dir/$target.log" | grep -E "^(#[0-9]+.*(NEW|REDUCE|DONE|pulse)|==|stat::|INFO: Done)" || true
  echo "   findings: $(ls "$findings" | wc -l) in $findings"
done
