#!/usr/bin/env bash
# The main job: set up, build, print the solver comparison, then run the quick experiment (both
# static planar worlds, RMPflow / HiPBI / HiPBOT, 10 seeds) and print its table.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
hipbot="${HIPBOT_BUILD_DIR:-$root/build}/experiments/hipbot"
"$hipbot" compare
# One folder per commit of the binary: a results folder refuses rows of another commit, and an
# earlier commit's results stay where they are.
commit="$("$hipbot" --version | sed -E 's/.*\(commit (.*)\)$/\1/')"
out="${HIPBOT_RESULTS_DIR:-$root/results}/quick/$commit"
echo
echo "Quick experiment (experiments/configs/quick.yaml) -> $out"
"$hipbot" experiment "$root/experiments/configs/quick.yaml" --out "$out" --jobs "$(nproc)"
"$hipbot" report "$out"
