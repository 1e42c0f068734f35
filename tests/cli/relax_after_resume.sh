#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# shear.relax-after = 1 and resume: a frictional run killed with SIGKILL half-way through writing a
# checkpoint of the relaxation after the shear (stage 2), then resumed, must skip the shear (its
# results are in the partial output) and end in bit-identical /results, /results/relaxed included,
# /observables and /particles to an uninterrupted run; the shear's results must not depend on the key.
#   relax_after_resume.sh <shear_md> <work-dir>
set -u
exe=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; echo "0 passed, 1 failed"; exit 1; }
common=(--particles.count 200 --packing.phi 0.66 --contact.friction 0.3)
"$exe" "${common[@]}" --run.stages prepare --out prep.h5 > prep.log || fail "preparation failed"
# Checkpoints at every point offered (interval 1e-9 s): one per observation of the shear (fewer
# than output.samples = 40), then one per 200 steps of the relaxation (~10^4 steps per 5 tau
# window), so the 80th falls in the relaxation. The relaxation is cut at 30 tau (converged or not:
# the resume is the same either way), which keeps the test short.
args=("${common[@]}" --run.stages shear --packing.from prep.h5 --shear.strain 0.005 --output.samples 40
      --run.checkpoint-interval 1e-9 --prepare.min-relaxation-time 10 --prepare.max-relaxation-time 30 --shear.relax-after 1)
"$exe" "${args[@]}" --out straight.h5 > straight.log || fail "uninterrupted run failed"
grep -q "relaxed after the shear" straight.log || fail "the run printed no relaxation line"
GRANTHERM_KILL_DURING_CHECKPOINT=80 "$exe" "${args[@]}" --out killed.h5 > killed.log 2>&1
code=$?
[ $code -eq 137 ] || fail "the fault-injected run was not killed (exit $code)"
# (The killed run's stdout is lost with its buffer: the checkpoint that survived tells the stage.)
h5dump -a /checkpoint/counter.stage killed.h5.checkpoint.h5 | grep -q '(0): 2$' \
    || fail "the checkpoint that survived the kill is not one of the relaxation (stage 2)"
[ -f killed.h5 ] && fail "a killed run left a final output file"
[ -f killed.h5.checkpoint.h5 ] || fail "the previous checkpoint did not survive the kill"
"$exe" "${args[@]}" --out killed.h5 --resume > resumed.log || fail "resume failed"
grep -q "of the relaxation after the shear" resumed.log || fail "resume did not start from a relaxation checkpoint"
grep -q "^sheared" resumed.log && fail "the resumed run sheared again"
for group in /observables /particles /results; do
    h5diff --exclude-path /error_vs_time straight.h5 killed.h5 "$group" > /dev/null || fail "$group differs after kill -9 and resume"
done
h5diff straight.h5 killed.h5 /results/relaxed > /dev/null || fail "/results/relaxed differs after kill -9 and resume"
[ -f killed.h5.checkpoint.h5 ] && fail "the checkpoint was not removed after completion"
# The relaxation comes after the shear's results: without it they are the same.
noRelax=("${args[@]}")
noRelax[${#noRelax[@]}-1]=0
"$exe" "${noRelax[@]}" --out plain.h5 > plain.log || fail "run without the relaxation failed"
h5ls plain.h5/results/relaxed > /dev/null 2>&1 && fail "a run without shear.relax-after wrote /results/relaxed"
for name in pressure sigma_xy energy coordination all/T_K sigma_xy_block_lag1 sigma_xy_blocks; do
    h5diff straight.h5 plain.h5 "/results/$name" > /dev/null || fail "/results/$name depends on shear.relax-after"
done
echo "relax-after resume test: killed mid-write in the relaxation, resumed from it, bit-identical"
echo "1 passed, 0 failed"
