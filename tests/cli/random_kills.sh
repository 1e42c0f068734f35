#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SIGKILL from outside at seeded random moments: shear_md (preparation, shear, checkpoint writes
# and the final write are all in the window) is killed KILLS times, each killed run continued the
# way a study does (workflow/scripts/run-point: --resume when a checkpoint exists, afresh
# otherwise), and every continued run must end bit-identical to an uninterrupted one (h5diff of
# /observables, /particles and /results, wall times aside).
#   random_kills.sh <shear_md> <work-dir> <kills> <seed>
set -u
exe=$1
work=$2
kills=$3
seed=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
args=(--particles.count 200 --packing.phi 0.66 --contact.friction 0.3 --shear.strain 0.01
      --output.samples 40 --output.snapshot-strain 0.003 --run.checkpoint-interval 0.2)
start=$(date +%s.%N)
"$exe" "${args[@]}" --out straight.h5 > straight.log 2>&1 || fail "uninterrupted run failed"
wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
# continue OUT: as run-point does, until the run completes (a kill may also hit a resumed run)
continue_run() {
    local out=$1
    if [ -f "$out.checkpoint.h5" ]; then "$exe" "${args[@]}" --out "$out" --resume >> "$out.log" 2>&1
    else "$exe" "${args[@]}" --out "$out" >> "$out.log" 2>&1; fi
}
passed=0
for k in $(seq "$kills"); do
    # the kill moment: uniform in [0, 1.1 wall) from (seed, k), reproducible
    at=$(awk -v s="$seed" -v k="$k" -v w="$wall" 'BEGIN { srand(1000 * s + k); print 1.1 * w * rand() }')
    out=killed_$k.h5
    "$exe" "${args[@]}" --out "$out" > "$out.log" 2>&1 &
    pid=$!
    sleep "$at"
    kill -9 "$pid" 2> /dev/null && state="killed" || state="finished first"
    wait "$pid" 2> /dev/null
    if [ ! -f "$out" ]; then
        continue_run "$out" || fail "kill $k at ${at} s: continuing failed (log $work/$out.log)"
    fi
    [ -f "$out" ] || fail "kill $k: no output after continuing"
    [ -f "$out.checkpoint.h5" ] && fail "kill $k: the checkpoint was not removed after completion"
    for group in /observables /particles /results; do
        h5diff --exclude-path /error_vs_time straight.h5 "$out" "$group" > /dev/null \
            || fail "kill $k at ${at} s ($state): $group differs from the uninterrupted run"
    done
    echo "kill $k at ${at} s of ${wall} s ($state): continued, bit-identical"
    passed=$((passed + 1))
done
echo "$passed passed, 0 failed"
