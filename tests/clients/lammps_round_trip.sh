#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A real LAMMPS round trip (issue 27, item 4): shear_md shears a frictional packing and writes its
# final state with output.lammps; Debian's LAMMPS (lmp) reads that file and shears it with
# gran/hertz/history and fix deform (in.lammps_round_trip), and shear_md shears the same file for
# the same steps. lammps_round_trip.py compares, in the file's reduced units:
#   step 0: LAMMPS's contact P and sigma_xy of the positions against grantherm's reader
#           (lammps_state), and LAMMPS's peculiar and rotational kinetic energy of the file's
#           velocities and spins against the writer's own final snapshot;
#   the end (300 steps): P and sigma_xy of both runs, within bench/run's frictional tolerance.
# Both runs start as shear_md starts from a data file: peculiar velocities and spins at rest, no
# tangential history (a data file cannot hold it), no damping (see in.lammps_round_trip).
#   lammps_round_trip.sh <shear_md> <lammps_state> <lmp> <python3 with h5py> <work-dir>
# Fails if lmp is missing, exits non-zero, or prints ERROR or (in its log) WARNING, or if any comparison fails.
set -u
exe=$1
state=$2
lmp=$3
python=$4
work=$5
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
command -v "$lmp" > /dev/null || { echo "FAIL: no LAMMPS executable '$lmp' (scripts/install-deps installs Debian's lammps)"; exit 1; }
"$python" -c "import h5py, numpy" 2> /dev/null || { echo "FAIL: $python has no h5py or numpy (scripts/install-deps)"; exit 1; }

# The material and the units of the data file: d_L = 2 R_L, rho, E* = G/(1 - nu) (hertzReducedUnits).
radius=1e-4 shear_modulus=29e9 nu=0.2 density=2500 mu=0.3
rate=2000          # [1/s], about 9e-3 per time unit tau of the file (tau = 4.55e-6 s)
material=(--particles.count 200 --particles.large-radius $radius --material.shear-modulus $shear_modulus
          --material.poisson-ratio $nu --material.density $density --contact.friction $mu --shear.rate $rate)
units=$(awk -v r=$radius -v g=$shear_modulus -v nu=$nu -v rho=$density 'BEGIN {
    d = 2 * r; es = g / (1 - nu); tau = d * sqrt(1e4 * rho / (4 / 3 * es))
    printf "%.17g %.17g %.17g %.17g", d, rho, es, tau }')
read -r length rho estar tau <<< "$units"

# 1. Our writer: a sheared frictional packing (default damping and spring), final state as LAMMPS data.
"$exe" "${material[@]}" --packing.phi 0.66 --shear.strain 0.05 --output.samples 20 \
    --output.lammps sheared.data --out writer.h5 > writer.log 2>&1 || { echo "FAIL: shear_md (writer) failed (writer.log)"; exit 1; }
[ -s sheared.data ] || { echo "FAIL: shear_md wrote no sheared.data"; exit 1; }

# 2. Our reader: the stress of the file's positions alone, and the kinetic energies of its velocities.
"$state" sheared.data "$length" "$rho" "$estar" "$(awk -v g=$rate -v t="$tau" 'BEGIN {printf "%.17g", g * t}')" \
    > state.txt 2> state.err || { echo "FAIL: lammps_state could not read sheared.data: $(cat state.err)"; exit 1; }

# 3. shear_md from the file: about 300 steps of the undamped total-displacement law (gran/hertz/history's).
"$exe" "${material[@]}" --packing.from sheared.data --run.stages shear --contact.damping-ratio 0 \
    --contact.tangential-spring total-displacement --shear.duration 6e-7 --output.samples 100000 \
    --out ours.h5 > ours.log 2>&1 || { echo "FAIL: shear_md (from sheared.data) failed (ours.log)"; exit 1; }
deck=$("$python" "$here/lammps_round_trip.py" deck ours.h5 "$tau" "$rate" "$nu") || { echo "FAIL: $deck"; exit 1; }

# 4. LAMMPS from the same file for the same steps.
# shellcheck disable=SC2086 # $deck is a list of -var arguments
OMP_NUM_THREADS=1 "$lmp" -in "$here/in.lammps_round_trip" -log lammps.log -screen none \
    -var data sheared.data -var mu $mu $deck > lammps.out 2>&1
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: lmp exited with $rc on our data file:"; tail -n 20 lammps.log lammps.out; exit 1; }
# (LAMMPS's own WARNING lines are in its log; stderr may carry an MPI library's, which are not ours.)
if grep -E "ERROR|WARNING" lammps.log || grep "^ERROR" lammps.out; then echo "FAIL: lmp printed the lines above on our data file"; exit 1; fi
"$lmp" -h | sed -n 2p | sed 's/^ *//'

# 5. The comparison.
"$python" "$here/lammps_round_trip.py" compare state.txt lammps.log ours.h5 writer.h5 "$length" "$rho" "$estar" "$tau" "$rate"
