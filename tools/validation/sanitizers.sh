#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The unit and cli labels under AddressSanitizer + UBSan (preset `sanitize`: -O1 -g, a UBSan
# finding stops the process, so the test fails). Not in CI (CI runs only the unit label under clang's
# sanitizers, preset ci-sanitize): the build and the run of both labels together take
# longer than CI's budget on 2 cores (measured times in docs/validation.md).
#   tools/validation/sanitizers.sh [jobs]
set -euo pipefail
cd "$(dirname "$0")/../.."
jobs=${1:-$(nproc)}
cmake --preset sanitize > /dev/null
start=$(date +%s)
cmake --build --preset sanitize -j "$jobs" > /dev/null
built=$(date +%s)
# Leaks are reported too (LeakSanitizer); OpenMP's thread pool is left alive at exit by design.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
(cd build-sanitize && ctest -L 'unit|cli' -j "$jobs" --output-on-failure --timeout 900)
done=$(date +%s)
echo "sanitizers: build $((built - start)) s, unit + cli labels $((done - built)) s"
