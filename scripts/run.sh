#!/usr/bin/env bash
# The main job: set up, build, and print the solver comparison table.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
"${HIPBOT_BUILD_DIR:-$root/build}/experiments/hipbot" compare "$@"
