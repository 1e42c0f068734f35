#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SIGKILL from outside at seeded random moments: a run (preparation, production, checkpoint
# writes and the final write all in the window) is killed KILLS times, each killed run continued
# the way a study does (workflow/scripts/run-point: --resume when a checkpoint exists, afresh
# otherwise), and every continued run must end bit-identical to an uninterrupted one (h5diff of
# GROUPS, wall times aside). With --run.checkpoint-interval I in the command, a kill that finds a
# checkpoint must lose at most I + 0.15 s of wall time since it was written (the program checks the
# clock at each sample: one sample period, about 0.05 s here, plus a checkpoint write, with 2x
# margin for a loaded machine). The preparation is checkpointed too; a kill before the first
# checkpoint (within the first interval) is reported with what it lost.
#   random_kills.sh <work-dir> <kills> <seed> <groups,comma,separated> -- <program> <args...>
# The program gets --out <file> appended.
set -u
work=$1
kills=$2
seed=$3
groups=${4//,/ }
[ "$5" = "--" ] || { echo "usage: random_kills.sh <work-dir> <kills> <seed> <groups> -- <program> <args...>"; exit 2; }
shift 5
command=("$@")
interval=""
for ((a = 0; a < ${#command[@]} - 1; ++a)); do
    [ "${command[a]}" = "--run.checkpoint-interval" ] && interval=${command[a + 1]}
done
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
start=$(date +%s.%N)
"${command[@]}" --out straight.h5 > straight.log 2>&1 || fail "uninterrupted run failed: $(tail -3 straight.log)"
wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
# continue OUT: as run-point does (a kill may also hit a resumed run: the loop of a study)
continue_run() {
    local out=$1
    if [ -f "$out.checkpoint.h5" ]; then "${command[@]}" --out "$out" --resume >> "$out.log" 2>&1
    else "${command[@]}" --out "$out" >> "$out.log" 2>&1; fi
}
passed=0
for k in $(seq "$kills"); do
    # the kill moment: uniform in [0, 1.1 wall) from (seed, k), reproducible
    at=$(awk -v s="$seed" -v k="$k" -v w="$wall" 'BEGIN { srand(1000 * s + k); print 1.1 * w * rand() }')
    out=killed_$k.h5
    "${command[@]}" --out "$out" > "$out.log" 2>&1 &
    pid=$!
    begun=$(date +%s.%N)
    sleep "$at"
    kill -9 "$pid" 2> /dev/null && state="killed" || state="finished first"
    killedAt=$(date +%s.%N)
    wait "$pid" 2> /dev/null
    lost=""
    if [ "$state" = killed ] && [ -n "$interval" ]; then
        if [ -f "$out.checkpoint.h5" ]; then
            lost=$(awk -v a="$(stat -c %.9Y "$out.checkpoint.h5")" -v b="$killedAt" 'BEGIN { printf "%.3f", b - a }')
            awk -v l="$lost" -v i="$interval" 'BEGIN { exit !(l <= i + 0.15) }' \
                || fail "kill $k at ${at} s: lost $lost s since the last checkpoint, more than one interval ($interval s)"
            lost="lost $lost s since the last checkpoint"
        else
            lost="no checkpoint yet: lost $(awk -v a="$begun" -v b="$killedAt" 'BEGIN { printf "%.3f", b - a }') s"
        fi
    fi
    if [ ! -f "$out" ]; then
        continue_run "$out" || fail "kill $k at ${at} s: continuing failed (log $work/$out.log)"
        [ -f "$out.checkpoint.h5" ] && fail "kill $k: the continued run left its checkpoint"
    fi
    # (A kill between the final rename and the checkpoint's removal, a window of microseconds,
    # leaves a complete output and a stale checkpoint: the output is still compared.)
    [ -f "$out" ] || fail "kill $k: no output after continuing"
    for group in $groups; do
        h5diff --exclude-path /error_vs_time straight.h5 "$out" "$group" > /dev/null \
            || fail "kill $k at ${at} s ($state): $group differs from the uninterrupted run"
    done
    echo "kill $k at ${at} s of ${wall} s ($state${lost:+, $lost}): continued, bit-identical"
    passed=$((passed + 1))
done
echo "$passed passed, 0 failed"
