#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# flow_curves over four short shear_md runs at different inertial numbers: the fits are written
# with units and finite values; too few or foreign files are rejected with exit code 2; synthetic
# files with a known Herschel-Bulkley law and T_K power law are fitted back to their parameters.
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

# A known answer: synthetic result files on sigma_xy = sigma_0 + A rate^n (sigma_0 = 2e6 Pa,
# A = 5e3 Pa s^n, n = 0.6) and T_K = 1e-12 J (rate/1 s^-1)^1.5, at 8 rates from 10 to 1e4 1/s,
# with seeded Gaussian noise of 1% (sigma_xy) and 2% (T_K) and those errors written beside them.
# The fits must recover every parameter within 4 of their own standard errors.
dataset() { # dataset <file> <path> <value>
    printf '%.17g\n' "$3" > value.txt
    printf 'PATH %s\nINPUT-CLASS TEXTFP\nRANK 1\nDIMENSION-SIZES 1\nOUTPUT-CLASS FP\nOUTPUT-SIZE 64\nOUTPUT-ARCHITECTURE NATIVE\n' "$2" > value.cfg
    h5import value.txt -c value.cfg -o "$1" > /dev/null || fail "h5import of $2"
}
awk 'BEGIN { srand(20261217); for (k = 0; k < 8; ++k) {
        rate = 10 * 10^(3 * k / 7); sigma = 2e6 + 5e3 * rate^0.6; tk = 1e-12 * rate^1.5
        u1 = rand(); u2 = rand(); g1 = sqrt(-2 * log(u1)) * cos(6.283185307179586 * u2); g2 = sqrt(-2 * log(u1)) * sin(6.283185307179586 * u2)
        printf "%.17g %.17g %.17g %.17g %.17g\n", rate, sigma * (1 + 0.01 * g1), 0.01 * sigma, tk * (1 + 0.02 * g2), 0.02 * tk } }' > synthetic.txt
k=0
while read -r rate sigma sigmaErr tk tkErr; do
    file=synthetic_$k.h5; rm -f "$file"
    dataset "$file" results/shear_rate "$rate"
    dataset "$file" results/sigma_xy "$sigma"
    dataset "$file" results/sigma_xy_err "$sigmaErr"
    dataset "$file" results/all/T_K "$tk"
    dataset "$file" results/all/T_K_err "$tkErr"
    k=$((k + 1))
done < synthetic.txt
"$fits" --out synthetic_fits.h5 synthetic_*.h5 > synthetic.log || fail "flow_curves on the synthetic files failed: $(cat synthetic.log)"
fit() { h5dump -m %.17g -d "/fits/$1" synthetic_fits.h5 | awk '/\(0\):/ { print $2; exit }'; }
recovers() { # recovers <name> <path> <true value>
    awk -v w="$1" -v m="$(fit "$2")" -v e="$(fit "$2_err")" -v x="$3" 'BEGIN {
        z = (m - x) / e; printf "  %-8s %.5g +- %.2g, true %.5g (z = %+.2f)\n", w, m, e, x, z
        exit !(e > 0 && z <= 4 && z >= -4) }' || fail "flow_curves does not recover $1 = $3"
}
echo "synthetic Herschel-Bulkley data:"
recovers sigma_0 herschel_bulkley/sigma_0 2e6
recovers A herschel_bulkley/A 5e3
recovers n herschel_bulkley/n 0.6
recovers "T_K exp" T_K/exponent 1.5
echo "1 passed, 0 failed"
