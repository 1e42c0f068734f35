#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Threads: run.threads = 2 is bit-identical from run to run and when the runtime grants fewer
# threads than asked (OMP_THREAD_LIMIT=1), and agrees with one thread on P, sigma_xy and E after
# ~1e4 steps to 1e-6 relative (summation order only: measured <= 1e-8 at N = 200, frictional; a
# lost chunk of pairs, the old failure under OMP_THREAD_LIMIT, changes P by tens of %). A build
# without OpenMP refuses run.threads > 1 with exit code 2.
#   threads.sh <shear_md> <step_timing> <data-dir> <work-dir> <openmp|serial>
set -u
exe=$1
timing=$2
data=$3
work=$4
mode=$5
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
passed=0

if [ "$mode" = serial ]; then
    "$exe" --particles.count 50 --shear.strain 0.001 --run.threads 2 --out refused.h5 > refused.log 2>&1
    code=$?
    [ $code -eq 2 ] || fail "a build without OpenMP accepted run.threads = 2 (exit $code)"
    grep -q "run.threads = 2; this build has no OpenMP" refused.log || fail "the refusal does not name run.threads: $(cat refused.log)"
    if [ -e refused.h5 ] || [ -e refused.h5.tmp ]; then fail "the refused run left an output file"; fi
    "$timing" "$data/packings/sheared_f0_phi0.6623.data" 0 10 0 2 > timing.log 2>&1
    [ $? -eq 2 ] || fail "step_timing of a build without OpenMP accepted 2 threads"
    echo "serial build: run.threads = 2 refused with exit code 2"
    echo "1 passed, 0 failed"
    exit 0
fi

# ~1e4 steps of shear (dt = 1.05e-9 s at rate 3.1e3 1/s: strain 0.032), after the preparation.
for friction in 0.3 0; do
    args=(--particles.count 200 --packing.phi 0.66 --contact.friction $friction --shear.strain 0.032
          --output.samples 100)
    "$exe" "${args[@]}" --run.threads 1 --out one.h5 > one.log 2>&1 || fail "mu = $friction: one thread failed"
    "$exe" "${args[@]}" --run.threads 2 --out two.h5 > two.log 2>&1 || fail "mu = $friction: two threads failed"
    "$exe" "${args[@]}" --run.threads 2 --out again.h5 > again.log 2>&1 || fail "mu = $friction: two threads (again) failed"
    OMP_THREAD_LIMIT=1 "$exe" "${args[@]}" --run.threads 2 --out limited.h5 > limited.log 2>&1
    code=$?
    [ $code -eq 0 ] || fail "mu = $friction: run.threads = 2 with OMP_THREAD_LIMIT=1 exited $code"
    for group in /observables /particles /results; do
        # error_vs_time holds wall-clock times.
        h5diff --exclude-path /error_vs_time two.h5 again.h5 "$group" > /dev/null || fail "mu = $friction: $group differs between two 2-thread runs"
        h5diff --exclude-path /error_vs_time two.h5 limited.h5 "$group" > /dev/null || fail "mu = $friction: $group differs when the runtime grants 1 of 2 threads"
    done
    for name in pressure shear_stress elastic_energy; do
        h5diff -p 1e-6 one.h5 two.h5 /observables/$name/value > diff.log 2>&1 || fail "mu = $friction: $name differs between 1 and 2 threads beyond 1e-6: $(tail -3 diff.log)"
    done
    echo "mu = $friction: 2 threads bit-identical run to run and under OMP_THREAD_LIMIT=1; within 1e-6 of 1 thread"
    passed=$((passed + 1))
done

# The benchmark driver under the same limit (it crashed with exit 139 before the pair split was
# made independent of the granted threads).
OMP_THREAD_LIMIT=1 "$timing" "$data/packings/sheared_f1_phi0.6623.data" 1 200 0 2 > timing.log 2>&1
code=$?
[ $code -eq 0 ] || fail "step_timing with 2 threads under OMP_THREAD_LIMIT=1 exited $code"
passed=$((passed + 1))
echo "$passed passed, 0 failed"
