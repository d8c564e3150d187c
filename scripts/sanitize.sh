#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the test suite (docs/reliability.md).
# Configures build-asan (-O1 -g, no -march=native, the three scalar types the operations need:
# ROTORAD_FEW_SCALARS), builds and runs the tests. Leaks are reported except those inside OpenMPI
# (scripts/lsan.supp). Usage: scripts/sanitize.sh [ctest -R regex]
# Builds and ctest go through the machine-wide lock one target at a time, so that a long
# sanitizer build never holds it for long stretches; run it under `nice -n 19`.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build-asan
lock=/tmp/rotorad-build.lock
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DROTORAD_NATIVE=OFF \
  -DROTORAD_SANITIZE=ON -DROTORAD_FEW_SCALARS=ON -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
targets=$(cmake --build "$dir" --target help | sed -n 's/^\.\.\. \(test_[a-z_0-9]*\|rotorad\|fuzz_replay\|flat_wake_profile\)$/\1/p')
for t in rotorad flat_wake_profile $targets; do
  flock "$lock" cmake --build "$dir" -j 2 --target "$t"
done
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
flock "$lock" ctest --test-dir "$dir" --output-on-failure -j 2 ${1:+-R "$1"}
