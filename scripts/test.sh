#!/usr/bin/env bash
# The whole test suite: set up, build, run ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
ctest --test-dir "${HIPBOT_BUILD_DIR:-$root/build}" --output-on-failure -j"$(nproc)"
