#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# edwards_anneal: every bad schedule or input gives exit code 2, a message naming the path and
# segment (or key), and no output file.
#   anneal_bad_schedules.sh <edwards_anneal> <work-dir> <data-dir>
set -u
exe=$1
work=$2
data=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
passed=0
failed=0
base=(--particles.count 40 --packing.phi 0.68 --prepare.compression-time 5 --prepare.min-relaxation-time 1
      --prepare.max-relaxation-time 5)

check() {  # check <name> <expected words in message> <args...>
    local name=$1 word=$2
    shift 2
    rm -f out.h5 out.h5.tmp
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
schedule() {  # schedule <file> <text>: writes a schedule
    printf '%b' "$2" > "$1"
}

schedule cycle.ini '[path a]\nparent = b\nsegment = steps=10 T_star=1 T_aux=1\n[path b]\nparent = a\nsegment = steps=10 T_star=1 T_aux=1\n'
schedule parent.ini '[path a]\nsegment = steps=10 T_star=1 T_aux=1\n[path b]\nparent = nowhere\nsegment = steps=10\n'
schedule tstar0.ini '[path a]\nsegment = steps=10 T_star=1 T_aux=1\nsegment = steps=10 T_star=->0\n'
schedule tstarneg.ini '[path a]\nsegment = steps=10 T_star=-1 T_aux=1\n'
schedule taux0.ini '[path a]\nsegment = steps=10 T_star=1 T_aux=0\n'
schedule empty.ini '[path a]\nsegment = steps=10 T_star=1 T_aux=1\nsegment =\n'
schedule zero.ini '[path a]\nsegment = steps=0 T_star=1 T_aux=1\n'
schedule nosteps.ini '[path a]\nsegment = T_star=1 T_aux=1\n'
schedule nosegment.ini '[path a]\nseed = 3\n[path b]\nsegment = steps=5 T_star=1 T_aux=1\n'
schedule notemp.ini '[path a]\nsegment = steps=10 T_star=1\n'
schedule twice.ini '[path a]\nsegment = steps=10 T_star=1 T_aux=1\n[path a]\nsegment = steps=10 T_star=1 T_aux=1\n'
schedule badkey.ini '[path a]\nsegment = steps=10 T_star=1 T_aux=1 speed=3\n'
schedule badramp.ini '[path a]\nsegment = steps=10 T_star=1 T_aux=1 ramp=cubic\n'
schedule badnum.ini '[path a]\nsegment = steps=10 T_star=1x T_aux=1\n'
schedule nopath.ini '[schedule]\nsample-every = 10\n'
schedule good.ini '[path a]\nsegment = steps=10 T_star=1 T_aux=1\n'

check cycle "cycle" --schedule cycle.ini --out out.h5 "${base[@]}"
check unknown-parent "unknown parent 'nowhere'" --schedule parent.ini --out out.h5 "${base[@]}"
check tstar-zero "path 'a' segment 2: T_star must be > 0" --schedule tstar0.ini --out out.h5 "${base[@]}"
check tstar-negative "path 'a' segment 1: T_star must be > 0" --schedule tstarneg.ini --out out.h5 "${base[@]}"
check taux-zero "path 'a' segment 1: T_aux must be > 0" --schedule taux0.ini --out out.h5 "${base[@]}"
check empty-segment "path 'a' segment 2 is empty" --schedule empty.ini --out out.h5 "${base[@]}"
check zero-steps "path 'a' segment 1 is empty" --schedule zero.ini --out out.h5 "${base[@]}"
check no-steps "segment 1 has no steps" --schedule nosteps.ini --out out.h5 "${base[@]}"
check no-segment "path 'a' has no segment" --schedule nosegment.ini --out out.h5 "${base[@]}"
check no-temperature "needs T_aux" --schedule notemp.ini --out out.h5 "${base[@]}"
check duplicate "defined twice" --schedule twice.ini --out out.h5 "${base[@]}"
check segment-key "unknown segment key 'speed'" --schedule badkey.ini --out out.h5 "${base[@]}"
check ramp "ramp = 'cubic'" --schedule badramp.ini --out out.h5 "${base[@]}"
check number "T_star = '1x'" --schedule badnum.ini --out out.h5 "${base[@]}"
check no-path "defines no [path" --schedule nopath.ini --out out.h5 "${base[@]}"
check missing-schedule "cannot be read" --schedule missing.ini --out out.h5 "${base[@]}"
check no-schedule "--schedule is missing" --out out.h5 "${base[@]}"
check bad-key "unrecognised" --schedule good.ini --out out.h5 --sampler.wrong 1
check bad-cj "sampler.c-J" --schedule good.ini --out out.h5 --sampler.c-J -1
check bad-friction "sampler.friction-ratio" --schedule good.ini --out out.h5 --sampler.friction-ratio 0
check unjammed "no contacts" --schedule good.ini --out out.h5 --particles.count 40 --packing.phi 0.3 \
    --prepare.compression-time 5 --prepare.min-relaxation-time 1 --prepare.max-relaxation-time 5
check resume-without-checkpoint "no checkpoint" --schedule good.ini --out out.h5 --resume
check paper-schedule-parses-bad-dir "does not exist" --schedule "$data/schedules/paper.ini" --out nodir/out.h5
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
