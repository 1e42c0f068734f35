#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every bad input must give exit code 2, a message naming the parameter (or file), and no output.
#   bad_inputs.sh <shear_md> <work-dir> <data-dir>
set -u
exe=$1
work=$2
data=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
passed=0
failed=0
# A fast valid configuration that each case breaks in one place.
fast=(--packing.phi 0.5 --prepare.compression-time 1 --prepare.min-relaxation-time 1
      --prepare.max-relaxation-time 5 --shear.strain 0.001 --shear.rate 1000)
base=("${fast[@]}" --contact.friction 0)
n50=(--particles.count 50)

check() {  # check <name> <expected word in message> <args...>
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

printf '[particles]\ncount = 50\nwrong-key = 3\n' > unknown.ini
printf '[particles]\ncount = 50\n' > good.ini
printf 'garbage' > corrupt.h5
head -c 2000 "$data/packings/sheared_f0_phi0.6623.data" > truncated.data
sed '/^Atoms/,$d' "$data/packings/sheared_f0_phi0.6623.data" > noatoms.data

# Positive control: the base configuration itself runs and writes its output, so each failure
# below is caused by the one thing its case changes.
"$exe" "${base[@]}" "${n50[@]}" --out good.h5 > /dev/null 2>&1 && [ -f good.h5 ] \
    || { echo "FAIL: the valid base configuration does not run"; exit 1; }

check unknown-cli-key        "particles.colour"      "${base[@]}" "${n50[@]}" --particles.colour 3 --out out.h5
check unknown-scene-key      "wrong-key"             --scene unknown.ini --out out.h5
check missing-scene          "nosuch.ini"            --scene nosuch.ini --out out.h5
check negative-radius        "particles.large-radius" "${base[@]}" "${n50[@]}" --particles.large-radius -1e-5 --out out.h5
check nan-radius             "particles.large-radius" "${base[@]}" "${n50[@]}" --particles.large-radius nan --out out.h5
check zero-shear-modulus     "material.shear-modulus" "${base[@]}" "${n50[@]}" --material.shear-modulus 0 --out out.h5
check poisson-too-high       "material.poisson-ratio" "${base[@]}" "${n50[@]}" --material.poisson-ratio 0.5 --out out.h5
check poisson-too-low        "material.poisson-ratio" "${base[@]}" "${n50[@]}" --material.poisson-ratio -1 --out out.h5
check negative-friction      "contact.friction"      "${base[@]}" "${n50[@]}" --contact.friction -0.1 --out out.h5
check damping-ratio          "contact.damping-ratio" "${base[@]}" "${n50[@]}" --contact.damping-ratio 1.5 --out out.h5
check tangential-spring      "contact.tangential-spring" "${base[@]}" "${n50[@]}" --contact.tangential-spring hooke --out out.h5
check phi-zero               "packing.phi"           "${base[@]}" "${n50[@]}" --packing.phi 0 --out out.h5
check phi-too-high           "packing.phi"           "${base[@]}" "${n50[@]}" --packing.phi 0.9 --out out.h5
check too-few-particles      "particles.count"       "${base[@]}" --particles.count 1 --out out.h5
check box-too-small          "box too small"         "${base[@]}" --particles.count 4 --out out.h5
check insertion-phi          "packing.insertion-phi" "${base[@]}" "${n50[@]}" --packing.insertion-phi 0.5 --out out.h5
check shear-rate-nan         "shear.rate"            "${base[@]}" "${n50[@]}" --shear.rate nan --out out.h5
check negative-strain        "shear.strain"          "${base[@]}" "${n50[@]}" --shear.strain -1 --out out.h5
check negative-drag          "shear.drag"            "${base[@]}" "${n50[@]}" --shear.drag -1 --out out.h5
check non-numeric            "particles.count"       "${base[@]}" --particles.count many --out out.h5
check missing-out            "--out"                 "${base[@]}" "${n50[@]}"
check unwritable-out         "/proc/out.h5"          "${base[@]}" "${n50[@]}" --out /proc/out.h5
check out-dir-is-a-file      "good.h5"               "${base[@]}" "${n50[@]}" --out good.h5/out.h5
check resume-no-checkpoint   "checkpoint"            "${base[@]}" "${n50[@]}" --out out.h5 --resume
check corrupt-packing-file   "corrupt.h5"            "${base[@]}" "${n50[@]}" --packing.from corrupt.h5 --run.stages shear --out out.h5
check missing-packing-file   "nosuch.h5"             "${base[@]}" "${n50[@]}" --packing.from nosuch.h5 --out out.h5
check truncated-lammps       "truncated.data"        "${base[@]}" --particles.count 1000 --packing.from truncated.data --run.stages shear --out out.h5
check lammps-no-atoms        "Atoms"                 "${base[@]}" --particles.count 1000 --packing.from noatoms.data --run.stages shear --out out.h5
check species-count-mismatch "particles.count"       "${base[@]}" --particles.count 999 --packing.from "$data/packings/sheared_f0_phi0.6623.data" --run.stages shear --out out.h5
check bad-stages             "run.stages"            "${base[@]}" "${n50[@]}" --run.stages anneal --out out.h5
check shear-without-packing  "packing.from"          "${base[@]}" "${n50[@]}" --run.stages shear --out out.h5
check threads-zero           "run.threads"           "${base[@]}" "${n50[@]}" --run.threads 0 --out out.h5
check skin-zero              "neighbor.skin"         "${base[@]}" "${n50[@]}" --neighbor.skin 0 --out out.h5
check switch-on-with-probe  "measure.switch-on-force" "${base[@]}" "${n50[@]}" --measure.switch-on-force 1e-3 --measure.probe-force 1e-3 --out out.h5
check isf-with-probe        "measure.isf-force"     "${base[@]}" "${n50[@]}" --measure.isf-force 1e-3 --measure.probe-force 1e-3 --out out.h5
check few-samples            "output.samples"        "${base[@]}" "${n50[@]}" --output.samples 3 --out out.h5
check negative-inherent      "measure.inherent-every" "${base[@]}" "${n50[@]}" --measure.inherent-every -1 --out out.h5
check inherent-frictional  "contact.friction = 0"  "${fast[@]}" --contact.friction 0.3 "${n50[@]}" --measure.inherent-every 5 --out out.h5
check relax-after-two        "shear.relax-after"     "${base[@]}" "${n50[@]}" --shear.relax-after 2 --out out.h5
check relax-after-not-number "shear.relax-after"     "${base[@]}" "${n50[@]}" --shear.relax-after yes --out out.h5
check relax-after-no-shear   "shear.relax-after"     "${base[@]}" "${n50[@]}" --shear.relax-after 1 --run.stages prepare --out out.h5

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
