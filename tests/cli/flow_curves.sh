#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# flow_curves over four short shear_md runs at different inertial numbers: the fits are written
# with units and finite values; too few or foreign files are rejected with exit code 2.
#   flow_curves.sh <shear_md> <flow_curves> <work-dir>
set -u
exe=$1
fits=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; echo "0 passed, 1 failed"; exit 1; }
common=(--particles.count 200 --packing.phi 0.66 --contact.friction 0 --shear.strain 0.01 --output.samples 40)
"$exe" "${common[@]}" --run.stages prepare --out prep.h5 > /dev/null || fail "prepare failed"
for i in 1e-3 3e-3 1e-2 3e-2; do
    "$exe" "${common[@]}" --run.stages shear --packing.from prep.h5 --shear.inertial-number "$i" \
        --out "run_$i.h5" > /dev/null || fail "shear at I = $i failed"
done
"$fits" --out fits.h5 run_*.h5 > fits.log || fail "flow_curves failed: $(cat fits.log)"
for d in /fits/herschel_bulkley/n /fits/herschel_bulkley/sigma_0_err /fits/eta_over_sqrt_TK/exponent /fits/T_K/exponent_err; do
    h5dump -d "$d" fits.h5 > /dev/null 2>&1 || fail "missing $d"
    h5dump -d "$d" fits.h5 | grep -qiE '\(0\): (nan|-?inf)' && fail "$d is not finite"
done
grep -q "Herschel-Bulkley" fits.log || fail "no summary"
"$fits" --out bad.h5 run_1e-3.h5 run_3e-3.h5 > /dev/null 2>&1; [ $? -eq 2 ] || fail "too few files not rejected"
[ -f bad.h5 ] && fail "a rejected fit left an output"
"$fits" --out bad.h5 fits.h5 run_1e-3.h5 run_3e-3.h5 run_1e-2.h5 > /dev/null 2>&1; [ $? -eq 2 ] || fail "a foreign file not rejected"
echo "flow curves: $(grep -m1 'n =' fits.log | sed 's/^ *//')"
echo "1 passed, 0 failed"
