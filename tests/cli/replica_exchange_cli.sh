#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# replica_exchange as a program: every bad input gives exit code 2, a message naming the key (or
# the pair of rungs without overlap) and no output file; a run killed with SIGKILL while writing a
# checkpoint (hot start, then production) and resumed is bit-identical to an uninterrupted one.
#   replica_exchange_cli.sh <replica_exchange> <edwards_anneal> <work-dir>
set -u
exe=$1
anneal=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
passed=0
failed=0
fail() { echo "FAIL: $*"; exit 1; }

# A small prepared packing (edwards_anneal writes /prepared; 10 annealing steps are enough).
printf '[path a]\nsegment = steps=10 T_star=1 T_aux=1\n' > tiny.ini
"$anneal" --schedule tiny.ini --out prep.h5 --particles.count 64 --packing.phi 0.68 --prepare.compression-time 30 \
    > prep.log 2>&1 || fail "could not prepare the packing: $(tail -3 prep.log)"
h5copy -i prep.h5 -o tiny_not_prepared.h5 -s /parameters -d /parameters || fail "h5copy failed"

check() {  # check <name> <expected words in message> <args...>
    local name=$1 word=$2
    shift 2
    rm -f out.h5 out.h5.tmp out.h5.checkpoint.h5
    "$exe" "$@" > stdout.txt 2> stderr.txt
    local code=$?
    local why=""
    [ $code -eq 2 ] || why="exit code $code, expected 2"
    grep -qiF -- "$word" stderr.txt || why="$why; message lacks '$word': $(head -c 300 stderr.txt)"
    ls out.h5* > /dev/null 2>&1 && why="$why; left an output file"
    if [ -z "$why" ]; then
        passed=$((passed + 1))
    else
        failed=$((failed + 1))
        echo "FAIL $name: $why"
    fi
}
base=(--packing.from prep.h5 --out out.h5 --run.steps 2000 --ladder.swap-every 10 --measure.sample-every 50)
check one-temperature "has 1 temperature" "${base[@]}" --ladder.temperatures "1"
check no-temperature "has 0 temperature" "${base[@]}" --ladder.temperatures ""
check unsorted "not sorted" "${base[@]}" --ladder.temperatures "1 3 2"
check equal "not sorted" "${base[@]}" --ladder.temperatures "1 1"
# An --out that cannot be written fails before the ladder runs, not at its final rename.
mkdir -p isdir.h5 tmpdir.h5.tmp
unwritten=(--packing.from prep.h5 --run.steps 2000 --ladder.swap-every 10 --measure.sample-every 50 --ladder.temperatures "1 2")
check out-directory "is a directory" "${unwritten[@]}" --out isdir.h5
check tmp-directory "is a directory" "${unwritten[@]}" --out tmpdir.h5
check zero "temperature 1 is 0" "${base[@]}" --ladder.temperatures "0 1"
check negative "temperature 2 is -1" "${base[@]}" --ladder.temperatures "0.5,-1"
check not-a-number "'x' is not a number" "${base[@]}" --ladder.temperatures "1 x"
check quench-before-sample "measure.quench-every = 20 with measure.sample-every = 50" "${base[@]}" --measure.quench-every 20
check quench-not-multiple "measure.quench-every = 120" "${base[@]}" --measure.quench-every 120
check mode "ladder.mode = 'hot'" "${base[@]}" --ladder.mode hot
check tstar "ladder.T-star" "${base[@]}" --ladder.mode makse-kurchan --ladder.T-star 0
check start "ladder.start = 'warm'" "${base[@]}" --ladder.start warm
check unit "ladder.temperature-unit = 'kelvin'" "${base[@]}" --ladder.temperature-unit kelvin
check swap-every "ladder.swap-every" "${base[@]}" --ladder.swap-every 0
check short-run "run.steps" "${base[@]}" --run.steps 100
check discard "measure.discard" "${base[@]}" --measure.discard 1
check cj "sampler.c-J" "${base[@]}" --sampler.c-J -1
check no-packing "packing.from is missing" --out out.h5
check missing-packing "does not exist" --packing.from nowhere.h5 --out out.h5
check no-prepared "holds no prepared packing" --packing.from tiny_not_prepared.h5 --out out.h5
check bad-key "unrecognised" "${base[@]}" --ladder.wrong 1
check resume-without-checkpoint "no checkpoint" "${base[@]}" --resume
check bad-dir "does not exist" --packing.from prep.h5 --out nodir/out.h5
# No overlap: T = 1 and 1000 E/N never swap; once the pair has 20 attempts (from the first tenth on) the run stops naming it.
check no-overlap "no overlap between rungs 2 and 3" "${base[@]}" --ladder.temperatures "1 1.02 1000" --measure.quench-every 1000
[ -f out.h5.checkpoint.h5 ] && { failed=$((failed + 1)); echo "FAIL no-overlap: left a checkpoint"; }
echo "bad inputs: $passed passed, $failed failed"
[ $failed -eq 0 ] || exit 1

# kill -9 while writing a checkpoint, resume: bit-identical to the uninterrupted run.
args=(--packing.from prep.h5 --run.steps 2000 --ladder.temperatures "1e-3 1.1e-3 1.21e-3" --ladder.swap-every 10
      --ladder.start hot --ladder.hot-steps 500 --measure.sample-every 50 --measure.quench-every 500
      --run.checkpoint-interval 1e-9)
"$exe" "${args[@]}" --out straight.h5 > straight.log 2>&1 || fail "uninterrupted run failed: $(tail -3 straight.log)"
# Checkpoints at every sample: 9 in the hot start (steps 50 … 450), so the 20th is at production step 550.
GRANTHERM_KILL_DURING_CHECKPOINT=20 "$exe" "${args[@]}" --out killed.h5 > killed.log 2>&1
code=$?
[ $code -eq 137 ] || fail "the fault-injected run was not killed (exit $code)"
[ -f killed.h5 ] && fail "a killed run left a final output file"
[ -f killed.h5.checkpoint.h5 ] || fail "the previous checkpoint did not survive the kill"
"$exe" "${args[@]}" --sampler.friction-ratio 0.02 --out killed.h5 --resume > changed.log 2>&1
code=$?
[ $code -eq 2 ] || fail "resume with a changed key exited $code, not 2"
grep -q "resume: sampler.friction-ratio" changed.log || fail "the refused resume does not name the changed key"
"$exe" "${args[@]}" --out killed.h5 --resume > resumed.log 2>&1 || fail "resume failed: $(tail -3 resumed.log)"
grep -q "resuming from" resumed.log || fail "resume did not start from the checkpoint"
for group in /ladder /results /replicas /prepared; do
    h5diff straight.h5 killed.h5 "$group" > diff.txt 2>&1 ||
        fail "$group differs after kill -9 and resume: $(head -5 diff.txt)"
done
[ -f killed.h5.checkpoint.h5 ] && fail "the checkpoint was not removed after completion"
echo "replica exchange resume: killed mid-write in production, resumed, bit-identical"
echo "all passed"
