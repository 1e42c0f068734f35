#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A known answer through the whole program: shear_md on a dilute gas at rest in a Langevin bath
# (phi = 0.01, no shear, nothing touches: the thermal and drift displacements over the run are
# below 0.1% of the 3.7 d spacing) must give, per species s, D_z = T/(m_s gamma) and
# chi_z = 1/(m_s gamma) (Langevin, Einstein 1905), and T_eff = D_z/chi_z = T for all particles.
# Each within 4 of its own standard errors, each error at most 10% (else the test means nothing).
#   dilute_fdr.sh <shear_md> <work-dir>
set -u
exe=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; echo "0 passed, 1 failed"; exit 1; }

temperature=1e-14 # T [J]
friction=1e6      # gamma [1/s]: 1/gamma = 280 steps; the fit window starts at 5/gamma
radius=5e-5       # R_L [m]
ratio=0.818       # R_S/R_L
density=2500      # [kg/m^3]
# f = 1e-6 N drifts the spheres by f/(m gamma) ~ 1e-3 m/s: 4e-7 m over the run, no contact.
"$exe" --particles.count 200 --particles.large-radius "$radius" --particles.size-ratio "$ratio" \
    --material.density "$density" --contact.friction 0 \
    --packing.insertion-phi 0.01 --packing.phi 0.0101 --packing.expand-from 0.0101 \
    --shear.inertial-number 0 --shear.duration 4e-4 \
    --thermostat.temperature "$temperature" --thermostat.friction "$friction" \
    --measure.msd 1 --measure.probe-force 1e-6 --measure.max-lag 1e-5 --out gas.h5 > gas.log 2>&1 \
    || { cat gas.log; fail "shear_md on the dilute gas failed"; }

value() { h5dump -m %.17g -d "$1" gas.h5 | awk '/\(0\):/ { print $2; exit }'; }
# within <what> <measured> <error> <expected>: |measured - expected| <= 4 error, error <= 10%
within() {
    awk -v w="$1" -v m="$2" -v e="$3" -v x="$4" 'BEGIN {
        z = (m - x) / e
        printf "  %-18s %.4g +- %.2g, expected %.4g (z = %+.2f)\n", w, m, e, x, z
        if (!(e > 0 && e <= 0.1 * (x < 0 ? -x : x))) { print "  error out of range"; exit 1 }
        exit !(z <= 4 && z >= -4) }' || fail "$1 = $2 +- $3, expected $4"
}
echo "dilute Langevin gas through shear_md (T = $temperature J, gamma = $friction 1/s):"
for species in large small; do
    r=$radius
    [ "$species" = small ] && r=$(awk -v a="$radius" -v b="$ratio" 'BEGIN { print a * b }')
    mobility=$(awk -v r="$r" -v rho="$density" -v g="$friction" 'BEGIN { printf "%.17g", 1 / (rho * 4 / 3 * 3.141592653589793 * r^3 * g) }')
    diffusion=$(awk -v t="$temperature" -v c="$mobility" 'BEGIN { printf "%.17g", t * c }')
    within "D_z ($species)" "$(value /results/$species/D_z)" "$(value /results/$species/D_z_err)" "$diffusion"
    within "chi_z ($species)" "$(value /results/$species/chi_z)" "$(value /results/$species/chi_z_err)" "$mobility"
done
within "T_eff (all)" "$(value /results/all/T_eff)" "$(value /results/all/T_eff_err)" "$temperature"
echo "1 passed, 0 failed"
