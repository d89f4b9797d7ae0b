#!/usr/bin/env bash
# cmake/HipbotVersion.cmake, as the build runs it: in a scratch git repository, the header names
# the commit, follows a new commit and an uncommitted change (-dirty) without a reconfigure, and
# is not rewritten (so nothing recompiles) when nothing changed.
#   version_stamp_test.sh PATH/TO/HipbotVersion.cmake
set -euo pipefail
script="$1"
repo="$(mktemp -d)"
trap 'rm -rf "$repo"' EXIT
git -C "$repo" init -q
git -C "$repo" -c user.name=t -c user.email=t@t commit -q --allow-empty -m one
stamp() { cmake -DSOURCE_DIR="$repo" -DVERSION=9.9.9 -DOUT="$repo/version.h" -P "$script"; }
expect() {
  grep -q "HIPBOT_COMMIT \"$1\"" "$repo/version.h" || { echo "expected commit $1, got:"; cat "$repo/version.h"; exit 1; }
}
stamp
first="$(git -C "$repo" describe --always --abbrev=12)"
expect "$first"
grep -q 'HIPBOT_VERSION "9.9.9"' "$repo/version.h"
before="$(stat -c %Y "$repo/version.h")"
sleep 1
stamp
[ "$(stat -c %Y "$repo/version.h")" = "$before" ] || { echo "rewritten although unchanged"; exit 1; }
git -C "$repo" -c user.name=t -c user.email=t@t commit -q --allow-empty -m two
stamp
second="$(git -C "$repo" describe --always --abbrev=12)"
[ "$first" != "$second" ]
expect "$second"
echo tracked > "$repo/file" && git -C "$repo" add file && git -C "$repo" -c user.name=t -c user.email=t@t commit -q -m three
echo changed > "$repo/file"
stamp
expect "$(git -C "$repo" describe --always --abbrev=12)-dirty"
echo "version stamp follows commits: ok"
