#!/usr/bin/env bash
# Installs what is needed, builds (release, then with address + undefined sanitizers) and runs every test.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build"
ctest --test-dir "$root/build" --output-on-failure -j 2
"$root/scripts/build.sh" "$root/build-sanitize" -DRAVES_SANITIZE=ON -DRAVES_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir "$root/build-sanitize" --output-on-failure -j 2 -LE slow
