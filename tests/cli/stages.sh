#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Stages and interoperability: a packing prepared by one run (run.stages = prepare) is sheared by
# another (packing.from), giving the same prepared state; the output layout is readable by h5dump
# alone with a unit on every dataset; the final state round-trips through a LAMMPS data file
# (positions, velocities and cell compared with the extended-XYZ record of the same state), and a
# shear stage of zero length is refused; a measurement asked for that cannot be made is NaN with its
# reason on stderr and in the file.
#   stages.sh <shear_md> <work-dir>
set -u
exe=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; echo "0 passed, 1 failed"; exit 1; }
base=(--particles.count 200 --packing.phi 0.66 --contact.friction 0 --output.samples 20)
common=("${base[@]}" --shear.strain 0.004)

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
# ... and it holds that state: the LAMMPS writer and the extended-XYZ writer, two codes, record the
# same positions, radii, lab-frame velocities and Lees-Edwards cell (the tilt is the offset) once the
# LAMMPS units from the file's header are applied. Both print 17 digits; the SI <-> d_L conversions
# cost a few ulp, so 1e-12 of the box length (positions, radii, cell) and of the largest speed
# component is far above rounding and far below any real error.
worst=$(awk '
    function abs(x) { return x < 0 ? -x : x }
    FNR == 1 && NR == 1 { for (k = 1; k <= NF; ++k) { if ($k == "length") L = $(k + 2); if ($k == "time") T = $(k + 2) } }
    NR == FNR && /xlo xhi/ { lx = $2 } NR == FNR && /ylo yhi/ { ly = $2 } NR == FNR && /zlo zhi/ { lz = $2 }
    NR == FNR && /xy xz yz/ { tilt = $1 }
    NR == FNR && /^Atoms/ { sec = "a"; next } NR == FNR && /^Velocities/ { sec = "v"; next }
    NR == FNR && NF >= 7 && sec == "a" { rad[$1] = $3 / 2; x[$1] = $5; y[$1] = $6; z[$1] = $7; n = n > $1 ? n : $1; next }
    NR == FNR && NF >= 4 && sec == "v" { vx[$1] = $2; vy[$1] = $3; vz[$1] = $4; next }
    NR == FNR { next }
    FNR == 2 { match($0, /Lattice="[^"]*"/); split(substr($0, RSTART + 9, RLENGTH - 10), c, " ")
               box = c[1]; dx = abs(c[1] - lx * L); if (abs(c[5] - ly * L) > dx) dx = abs(c[5] - ly * L)
               if (abs(c[9] - lz * L) > dx) dx = abs(c[9] - lz * L); if (abs(c[4] - tilt * L) > dx) dx = abs(c[4] - tilt * L) }
    FNR > 2 { i = FNR - 2; seen++
              d[1] = $2 - x[i] * L; d[2] = $3 - y[i] * L; d[3] = $4 - z[i] * L; d[4] = $5 - rad[i] * L
              for (k = 1; k <= 4; ++k) if (abs(d[k]) > dx) dx = abs(d[k])
              e[1] = $6 - vx[i] * L / T; e[2] = $7 - vy[i] * L / T; e[3] = $8 - vz[i] * L / T
              for (k = 1; k <= 3; ++k) { if (abs(e[k]) > dv) dv = abs(e[k]); if (abs($(5 + k)) > vmax) vmax = abs($(5 + k)) } }
    END { if (seen != n || n == 0 || vmax == 0) { print "particles " seen " of " n ", largest speed " vmax; exit 1 }
          w = dx / box; if (dv / vmax > w) w = dv / vmax; printf "%.3g\n", w }' final.data final.xyz) \
    || fail "LAMMPS and XYZ records of the final state disagree: $worst"
awk -v w="$worst" 'BEGIN { exit !(w <= 1e-12) }' || fail "LAMMPS and XYZ records of the final state differ by $worst (relative)"
echo "LAMMPS data file against the extended XYZ of the same state: largest relative difference $worst"
# A shear stage of zero length would measure nothing: refused, not written as NaN.
"$exe" "${base[@]}" --run.stages shear --packing.from prep.h5 --shear.strain 0 --out zero.h5 > zero.log 2>&1
[ $? -eq 2 ] && grep -q "shear.strain" zero.log && [ ! -e zero.h5 ] || fail "a zero-length shear stage was not refused with exit 2"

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
# Asked for and not measured: a longest lag of 39/40 of the run (4e-6 s at shear.rate 1000) leaves
# room for one realisation where two are needed. The run still ends (exit 0) with the other results,
# and each missing T_eff is NaN with its reason on stderr and in a not_measured_because attribute.
"$exe" "${common[@]}" --run.stages shear --packing.from prep.h5 --shear.rate 1000 --measure.max-lag 3.9e-6 \
    --measure.switch-on-force 1e-3 --measure.switch-on-realisations 3 --measure.isf-force 1e-5 \
    --measure.isf-realisations 3 --out unmeasured.h5 > unmeasured.log 2> unmeasured.err || fail "the run with a failed measurement did not end"
for what in "switch-on" "ISF"; do
    grep -q "warning: no $what estimate of T_eff" unmeasured.err || fail "no warning on stderr for the missing $what T_eff"
done
for species in all large small; do
    for d in T_eff_switch_on T_eff_isf; do
        h5dump -a "/results/$species/$d/not_measured_because" unmeasured.h5 2> /dev/null | grep -q "realisation" \
            || fail "/results/$species/$d carries no not_measured_because reason"
        h5dump -d "/results/$species/$d" unmeasured.h5 | grep -qi nan || fail "/results/$species/$d is not NaN"
    done
done
h5dump -a /results/all/D_z/not_measured_because unmeasured.h5 > /dev/null 2>&1 && fail "a measured D_z carries a not-measured reason"
# measure.discard-strain: the start-up is sheared, recorded in the series and not measured: the
# error-against-time prefixes begin after it, and the series and the run's last state are those
# of the same shear without the discard (the measurements only watch).
"$exe" "${common[@]}" --run.stages shear --packing.from prep.h5 --shear.rate 1000 \
    --measure.msd 1 --measure.probe-force 1e-3 --out whole.h5 > whole.log 2>&1 || fail "the run without a discard failed"
"$exe" "${common[@]}" --run.stages shear --packing.from prep.h5 --shear.rate 1000 \
    --measure.msd 1 --measure.probe-force 1e-3 --measure.discard-strain 2e-3 --out discarded.h5 > discarded.log 2>&1 \
    || fail "the run with measure.discard-strain failed: $(tail -2 discarded.log)"
first=$(h5dump -d /results/error_vs_time/strain discarded.h5 | grep -m1 '(0):' | sed 's/.*(0): *//; s/,.*//')
awk -v s="$first" 'BEGIN { exit !(s >= 2e-3) }' || fail "the first prefix after the discard lies at strain $first, below 2e-3"
h5diff -q whole.h5 discarded.h5 /observables/elastic_energy/value /observables/elastic_energy/value \
    || fail "the discard changed the recorded series"
h5diff -q -d 0 whole.h5 discarded.h5 /results/sigma_xy /results/sigma_xy > /dev/null 2>&1 \
    && fail "the discard did not change the averages (they must start after it)"
"$exe" "${common[@]}" --run.stages shear --packing.from prep.h5 --measure.discard-strain 4e-3 --out bad.h5 \
    > bad.log 2>&1 && fail "a discard of the whole strain was accepted"
grep -q "measure.discard-strain" bad.log || fail "the rejection does not name measure.discard-strain"
[ -e bad.h5 ] && fail "a rejected run left its output"
echo "stages test: prepare -> file -> shear identical to one run; layout and units checked ($datasets datasets); discard-strain checked"
echo "1 passed, 0 failed"
