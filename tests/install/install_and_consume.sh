#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then configures, builds and runs a project
# outside hipbot against it with find_package(hipbot).
#   install_and_consume.sh BUILD_DIR PROJECT_DIR EXECUTABLE
set -euo pipefail
build_dir="$1"
project_dir="$2"
executable="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$project_dir" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/$executable"
