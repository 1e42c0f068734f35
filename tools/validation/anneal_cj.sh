#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# E_final at T_aux -> 0 must not depend on c_J (physics.md section 6.3: only the jammed states and
# their weights e^(-E/T*)/|det' H| survive). Runs the T* ladder's rung T* = 1e-2 (three seeds) with
# the default c_J = 1/<k_n> and with 10x and 0.1x that, and prints E_final with its error over
# the seeds for each. About 3 x 4 min on one core.
#   tools/validation/anneal_cj.sh [build-dir] [work-dir] [seeds (3)]
set -eu
build=${1:-build-ci}
work=${2:-runs/anneal_cj}
seeds=${3:-3}
exe=$(cd "$build" && pwd)/edwards_anneal/edwards_anneal
ladder=$(cd "$build" && pwd)/edwards_anneal/anneal_ladder
mkdir -p "$work" && cd "$work"
{
    printf '[schedule]\ntemperature-unit = particle-energy\nsample-every = 500\n\n'
    for s in $(seq 1 "$seeds"); do
        printf '[path s%s]\nseed = %s\nsegment = steps=100000 T_star=1e-2 T_aux=1\nsegment = steps=1500000 T_aux=->1e-14\n\n' "$s" "$s"
    done
} > rung.ini
"$exe" --schedule rung.ini --out default.h5 > default.log
cj=$(sed -n 's/.*c_J = \([0-9.e+-]*\) m\/N.*/\1/p' default.log)
for factor in 10 0.1; do
    value=$(awk -v c="$cj" -v f="$factor" 'BEGIN { printf "%.6g", c * f }')
    "$exe" --schedule rung.ini --out "cj_x$factor.h5" --sampler.c-J "$value" > "cj_x$factor.log"
done
echo "c_J = $cj m/N (default), T* = 1e-2 (units of E/N of the packing), $seeds seeds each:"
for f in default cj_x10 cj_x0.1; do
    printf '%-9s ' "$f"
    "$ladder" "$f.h5" | tail -1
    sed -n 's/^\(s[0-9]*\) .*yes   0.01 *\([0-9.]*\) .*/    \1 \2/p' "$f.log" | tr '\n' ' '
    echo
done
