#!/usr/bin/env bash
# The whole suite built with clang's AddressSanitizer and UndefinedBehaviorSanitizer, in
# build-asan/. Leak reports from third-party libraries are suppressed in
# scripts/lsan_suppressions.txt, each with its reason.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install_deps.sh"
build_dir="${HIPBOT_ASAN_BUILD_DIR:-$root/build-asan}"
CC=clang CXX=clang++ cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHIPBOT_SANITIZE=ON -DHIPBOT_BUILD_BENCHMARKS=OFF
cmake --build "$build_dir" -j"$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan_suppressions.txt:print_suppressions=0"
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
