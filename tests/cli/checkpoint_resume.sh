#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A frictional preparation and a frictional shear run, each killed with SIGKILL half-way through
# writing its 3rd checkpoint, then resumed, must produce bit-identical packings, observables,
# snapshots and results to uninterrupted runs (h5diff compares every value exactly); so must a
# measuring run (correlators and replicas in the checkpoint).
#   checkpoint_resume.sh <shear_md> <work-dir>
set -u
exe=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
# The preparation, checkpointed at every point it offers (interval 1e-9 s), killed half-way through
# writing its 3rd checkpoint and resumed, must prepare the same packing bit for bit. The shear runs
# below start from that packing, so that their checkpoints are the shear's.
prepare=(--particles.count 200 --packing.phi 0.66 --contact.friction 0.3 --run.stages prepare)
"$exe" "${prepare[@]}" --out prep.h5 > prep.log || fail "uninterrupted preparation failed"
GRANTHERM_KILL_DURING_CHECKPOINT=3 "$exe" "${prepare[@]}" --run.checkpoint-interval 1e-9 --out pkilled.h5 > pkilled.log 2>&1
code=$?
[ $code -eq 137 ] || fail "the fault-injected preparation was not killed (exit $code)"
"$exe" "${prepare[@]}" --run.checkpoint-interval 1e-9 --out pkilled.h5 --resume > presumed.log || fail "resume of the preparation failed"
grep -q "of the preparation" presumed.log || fail "the preparation did not resume from its checkpoint"
for group in /prepared /packing; do
    h5diff prep.h5 pkilled.h5 "$group" > /dev/null || fail "$group differs after kill -9 and resume of the preparation"
done
args=(--particles.count 200 --packing.phi 0.66 --contact.friction 0.3 --shear.strain 0.01 --run.stages shear
      --packing.from prep.h5 --output.samples 40 --output.snapshot-strain 0.003 --run.checkpoint-interval 1e-9)

"$exe" "${args[@]}" --out straight.h5 > straight.log || fail "uninterrupted run failed"

GRANTHERM_KILL_DURING_CHECKPOINT=3 "$exe" "${args[@]}" --out killed.h5 > killed.log 2>&1
code=$?
[ $code -eq 137 ] || fail "the fault-injected run was not killed (exit $code)"
[ -f killed.h5 ] && fail "a killed run left a final output file"
[ -f killed.h5.tmp ] || fail "a killed run left no readable partial file"
[ -f killed.h5.checkpoint.h5 ] || fail "the previous checkpoint did not survive the kill"
h5dump -H killed.h5.tmp > /dev/null 2>&1 || fail "the partial file of the killed run is not readable"
"$exe" "${args[@]}" --out killed.h5 --resume > resumed.log || fail "resume failed"
grep -q "resumed from" resumed.log || fail "resume did not start from the checkpoint"
for group in /observables /particles /results; do
    # /results/error_vs_time holds wall-clock times and, after a resume, only the prefixes run
    # since it (the exclusion path is relative to the group compared).
    h5diff --exclude-path /error_vs_time straight.h5 killed.h5 "$group" > /dev/null || fail "$group differs after kill -9 and resume"
done
[ -f killed.h5.checkpoint.h5 ] && fail "the checkpoint was not removed after completion"

# A measuring run: MSD correlators, switch-on and ISF replicas (each a whole simulation) are in
# the checkpoint; killed in the middle, resumed, its results and curves must be bit-identical.
"$exe" --particles.count 200 --packing.phi 0.66 --contact.friction 0 --run.stages prepare --out prep0.h5 > prep0.log \
    || fail "frictionless preparation failed"
measure=(--particles.count 200 --packing.phi 0.66 --contact.friction 0 --shear.strain 0.01 --output.samples 64
         --run.stages shear --packing.from prep0.h5 --run.checkpoint-interval 1e-9 --measure.switch-on-force 0.01 --measure.switch-on-realisations 6
         --measure.isf-force 0.01 --measure.isf-realisations 6)
"$exe" "${measure[@]}" --out mstraight.h5 > mstraight.log || fail "uninterrupted measuring run failed"
grep -q "switch-on protocol (6 realisations" mstraight.log || fail "the measuring run completed no realisations"
GRANTHERM_KILL_DURING_CHECKPOINT=30 "$exe" "${measure[@]}" --out mkilled.h5 > mkilled.log 2>&1
code=$?
[ $code -eq 137 ] || fail "the fault-injected measuring run was not killed (exit $code)"
# Resuming with another configuration is refused (exit 2, the key named) and leaves the partial
# output and the checkpoint as they were.
"$exe" "${measure[@]}" --measure.fit-from 0.6 --out mkilled.h5 --resume > mchanged.log 2>&1
code=$?
[ $code -eq 2 ] || fail "resume with a changed key exited $code, not 2"
grep -q "resume: measure.fit-from" mchanged.log || fail "the refused resume does not name the changed key"
[ -f mkilled.h5.checkpoint.h5 ] || fail "the refused resume removed the checkpoint"
"$exe" "${measure[@]}" --out mkilled.h5 --resume > mresumed.log || fail "resume of the measuring run failed"
for group in /observables /results /curves; do
    h5diff --exclude-path /error_vs_time mstraight.h5 mkilled.h5 "$group" > /dev/null || fail "$group differs after kill -9 and resume of a measuring run"
done
# The error-against-run-time table keeps its rows from before the kill (wall times aside).
for name in fraction time strain T_eff T_eff_err D_z; do
    h5diff mstraight.h5 mkilled.h5 "/results/error_vs_time/$name" > /dev/null || fail "error_vs_time/$name differs after resume"
done
echo "checkpoint test: a preparation and a shear run killed mid-write at checkpoint 3 (a measuring run at 30), resumed, bit-identical"
echo "2 passed, 0 failed"
