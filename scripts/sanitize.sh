#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the test suite (docs/reliability.md).
# Configures build-asan (-O1 -g, no -march=native, the three scalar types the operations need:
# ROTORAD_FEW_SCALARS), then builds and runs the tests one at a time, so that a partial run still
# gives results and a long sanitizer build never holds the machine-wide build lock for long.
# Leaks are reported except those inside OpenMPI (scripts/lsan.supp); undefined behaviour aborts.
# Usage: nice -n 19 scripts/sanitize.sh [REGEX]   (only the tests whose name matches REGEX)
# The summary (one line per test, then the totals) is in build-asan/sanitize-summary.txt.
set -uo pipefail
cd "$(dirname "$0")/.."
dir=build-asan
lock=/tmp/rotorad-build.lock
filter=${1:-.}
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DROTORAD_NATIVE=OFF \
  -DROTORAD_SANITIZE=ON -DROTORAD_FEW_SCALARS=ON -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null || exit 1
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in rotorad flat_wake_profile fuzz_replay; do
  flock "$lock" cmake --build "$dir" -j 2 --target "$t" || exit 1
done
summary=$dir/sanitize-summary.txt
: >"$summary"
tests=$(cmake --build "$dir" --target help | sed -n 's/^\.\.\. \(test_[a-z_0-9]*\)$/\1/p')
for t in fuzz_replay $tests validation_report_smoke; do
  [[ $t =~ $filter ]] || continue
  if [[ $t == test_* ]] && ! flock "$lock" cmake --build "$dir" -j 2 --target "$t" >"$dir/build-$t.log" 2>&1; then
    echo "$t: BUILD FAILED ($dir/build-$t.log)" | tee -a "$summary"
    continue
  fi
  start=$(date +%s)
  if flock "$lock" ctest --test-dir "$dir" -R "^$t\$" --output-on-failure >"$dir/test-$t.log" 2>&1; then
    echo "$t: passed ($(($(date +%s) - start)) s)" | tee -a "$summary"
  else
    echo "$t: FAILED ($dir/test-$t.log)" | tee -a "$summary"
  fi
done
echo "$(grep -c ': passed' "$summary") passed, $(grep -c ': FAILED\|BUILD FAILED' "$summary") failed" | tee -a "$summary"
