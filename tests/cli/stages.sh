#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Stages and interoperability: a packing prepared by one run (run.stages = prepare) is sheared by
# another (packing.from), giving the same prepared state; the output layout is readable by h5dump
# alone with a unit on every dataset; the final state round-trips through a LAMMPS data file.
#   stages.sh <shear_md> <work-dir>
set -u
exe=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; echo "0 passed, 1 failed"; exit 1; }
common=(--particles.count 200 --packing.phi 0.66 --contact.friction 0 --shear.strain 0.004 --output.samples 20)

"$exe" "${common[@]}" --run.stages prepare --out prep.h5 > prep.log || fail "prepare stage failed"
h5dump -d /prepared/position prep.h5 > /dev/null 2>&1 || fail "prepared file holds no /prepared state"
"$exe" "${common[@]}" --run.stages shear --packing.from prep.h5 --out shear.h5 --output.lammps final.data \
    --output.xyz final.xyz > shear.log || fail "shear stage from the prepared file failed"
"$exe" "${common[@]}" --out both.h5 > both.log || fail "both stages in one run failed"
# Preparing and shearing in one run or in two gives identical results.
h5diff --exclude-path /error_vs_time both.h5 shear.h5 /results > /dev/null || fail "two-stage run differs from the one-stage run"

# Layout, read with h5dump only: H5MD root, observables, results with units.
h5dump -A -g /h5md shear.h5 | grep -q 'ATTRIBUTE "version"' || fail "no /h5md version"
for d in /observables/pressure/value /observables/shear_stress/value /particles/all/position/value \
         /particles/all/box/edges/value /results/pressure /results/sigma_xy_err; do
    h5dump -H -d "$d" shear.h5 > /dev/null 2>&1 || fail "missing $d"
done
# Every dataset block has a unit attribute (hard links to step/time print as HARDLINK only).
missing=$(h5dump -H shear.h5 | awk '
    /^ *DATASET / { if (name != "" && !unit && !link) print name; name = $2; unit = 0; link = 0 }
    /HARDLINK/ { link = 1 }
    /ATTRIBUTE "unit"/ { unit = 1 }
    END { if (name != "" && !unit && !link) print name }')
datasets=$(h5dump -H shear.h5 | grep -c '^ *DATASET ')
[ -z "$missing" ] || fail "datasets without a unit attribute: $missing"

# The final state written as a LAMMPS data file can be read back as a starting packing.
grep -q "xy xz yz" final.data || fail "LAMMPS file lacks the tilt line"
"$exe" "${common[@]}" --run.stages shear --packing.from final.data --out again.h5 > again.log \
    || fail "LAMMPS data file written by shear_md cannot be read back"
head -2 final.xyz | grep -q 'Lattice=' || fail "extended XYZ lacks the lattice"

# The Einstein measurement writes D_z, chi_z, T_eff per species with errors and the curves, and
# a run that asks for none writes none (no charges, no correlator).
"$exe" "${common[@]}" --run.stages shear --packing.from prep.h5 --measure.probe-force 1e-3 \
    --out einstein.h5 > einstein.log || fail "run with the probe force failed"
for d in /results/all/D_z /results/large/chi_z /results/small/T_eff_err /curves/all/msd_z /curves/large/ad_z; do
    h5dump -d "$d" einstein.h5 > /dev/null 2>&1 || fail "missing $d"
done
h5dump -d /results/all/T_eff einstein.h5 | grep -qiE 'nan|inf' && fail "T_eff is not finite"
grep -q "T_eff" einstein.log || fail "no T_eff in the summary"
h5dump -H -d /results/all/T_eff shear.h5 > /dev/null 2>&1 && fail "a run without the probe wrote T_eff"
"$exe" "${common[@]}" --run.stages shear --packing.from prep.h5 --measure.switch-on-force 1e-3 \
    --measure.switch-on-realisations 3 --out switchon.h5 > switchon.log || fail "switch-on run failed"
for d in /results/all/T_eff_switch_on /results/large/chi_z_switch_on /curves/small/ad_z_switch_on_err; do
    h5dump -d "$d" switchon.h5 > /dev/null 2>&1 || fail "missing $d"
done
"$exe" "${common[@]}" --run.stages shear --packing.from prep.h5 --measure.isf-force 1e-5 \
    --measure.isf-realisations 3 --out isf.h5 > isf.log || fail "ISF run failed"
for d in /results/all/T_eff_isf /curves/all/fs_k /curves/all/chi_k_err; do
    h5dump -d "$d" isf.h5 > /dev/null 2>&1 || fail "missing $d"
done
h5dump -a /curves/all/fs_k/n isf.h5 > /dev/null 2>&1 || fail "the ISF wavenumber index is not recorded"
echo "stages test: prepare -> file -> shear identical to one run; layout and units checked ($datasets datasets)"
echo "1 passed, 0 failed"
