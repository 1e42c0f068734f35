#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# edwards_anneal: a run killed with SIGKILL while writing a checkpoint in the middle of a child
# path, then resumed, gives bit-identical paths and results to an uninterrupted run (h5diff
# compares every value exactly); branch states are read from the file, not recomputed. A run
# killed during its preparation resumes the preparation and ends bit-identical too.
#   anneal_resume.sh <edwards_anneal> <work-dir>
set -u
exe=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
cat > tree.ini <<'INI'
[schedule]
sample-every = 100
[path A]
segment = steps=2000 T_star=1e-2 T_aux=1e-6
[path B]
parent = A
segment = steps=1500 T_star=->1e-4
segment = steps=1500 T_aux=->1e-20
[path C]
parent = A
segment = steps=2000 T_aux=->1e-20
INI
args=(--schedule tree.ini --particles.count 64 --packing.phi 0.68 --prepare.compression-time 30
      --run.checkpoint-interval 1e-9)

"$exe" "${args[@]}" --out straight.h5 > straight.log || fail "uninterrupted run failed"

# A kill in the 3rd checkpoint of the preparation (they come every 200 steps of the compression).
GRANTHERM_KILL_DURING_CHECKPOINT=3 "$exe" "${args[@]}" --out pkilled.h5 > pkilled.log 2>&1
[ $? -eq 137 ] || fail "the run killed in its preparation was not killed"
"$exe" "${args[@]}" --out pkilled.h5 --resume > presumed.log || fail "resuming the preparation failed: $(tail -3 presumed.log)"
grep -q "of the preparation" presumed.log || fail "the resume did not continue the preparation"
for group in /paths /results /prepared /packing; do
    h5diff straight.h5 pkilled.h5 "$group" > diff.txt 2>&1 || fail "$group differs after a kill in the preparation: $(head -5 diff.txt)"
done

# The path kills start from the prepared packing (packing.from), so that only paths checkpoint.
args+=(--packing.from straight.h5)
"$exe" "${args[@]}" --out fromfile.h5 > fromfile.log || fail "uninterrupted run from the packing failed"
# Checkpoints come at every sample of a path: the 28th falls in the first segment of path B.
GRANTHERM_KILL_DURING_CHECKPOINT=28 "$exe" "${args[@]}" --out killed.h5 > killed.log 2>&1
code=$?
[ $code -eq 137 ] || fail "the fault-injected run was not killed (exit $code)"
[ -f killed.h5 ] && fail "a killed run left a final output file"
[ -f killed.h5.checkpoint.h5 ] || fail "the previous checkpoint did not survive the kill"
# Resuming with another configuration is refused (exit 2, the key named), the checkpoint kept.
"$exe" "${args[@]}" --sampler.omega-dt 0.1 --out killed.h5 --resume > changed.log 2>&1
code=$?
[ $code -eq 2 ] || fail "resume with a changed key exited $code, not 2"
grep -q "resume: sampler.omega-dt" changed.log || fail "the refused resume does not name the changed key"
[ -f killed.h5.checkpoint.h5 ] || fail "the refused resume removed the checkpoint"
"$exe" "${args[@]}" --out killed.h5 --resume > resumed.log || fail "resume failed: $(tail -3 resumed.log)"
grep -q "resuming from" resumed.log || fail "resume did not start from the checkpoint"
for group in /paths /results /prepared; do
    h5diff fromfile.h5 killed.h5 "$group" > diff.txt 2>&1 || fail "$group differs after kill -9 and resume: $(head -5 diff.txt)"
done
[ -f killed.h5.checkpoint.h5 ] && fail "the checkpoint was not removed after completion"
# Only paths B and C ran after the resume (A's end state was taken from the file).
grep -q "^A " resumed.log && fail "path A was recomputed after the resume"
grep -q "^B " resumed.log || fail "path B missing from the summary after the resume"
echo "anneal resume: killed mid-write in the preparation and in path B, resumed, bit-identical"
echo "1 passed, 0 failed"
