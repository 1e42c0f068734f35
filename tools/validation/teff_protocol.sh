#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# T_eff at the ergodicity state (data/scenes/emulsion_N200_phi0.66.ini): ageing, the lag window
# and the rate (docs/ergodicity-test.md, "T_eff: the window, the start-up, the rate"). Runs one
# after the other on one core (~1.7 core-hours in all), then the analysis in
# tools/validation/teff_protocol/ (python3-numpy, python3-h5py from Debian).
#   tools/validation/teff_protocol.sh <build-dir> <work-dir>
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
work=$2
mkdir -p "$work/runs" "$work/logs" && cd "$work"
B=$build/shear_md/shear_md
S=$src/data/scenes/emulsion_N200_phi0.66.ini
A=$src/tools/validation/teff_protocol
run() { local name=$1; shift; /usr/bin/time -f "%e s wall %U s user" "$B" --scene "$S" "$@" --out "runs/$name.h5" > "logs/$name.log" 2> "logs/$name.err"; }
# 1. the packing
run prep --run.stages prepare
# 2. I = 1e-3 to strain 30 from the packing at rest: switch-on f = 0.01 N, 480 realisations of
#    the old lag window (6.3e-5 s = strain 0.063); the same 4x longer (strain 0.25, 160); the
#    permanent probe with the old window. Snapshots every strain 0.005: the MSD at any lag.
run shear_I1e-3_strain30 --run.stages shear --packing.from runs/prep.h5 --shear.strain 30 --output.samples 120000 --measure.msd 1 \
    --measure.switch-on-force 0.01 --measure.switch-on-realisations 480 --measure.max-lag 6.3e-5 --measure.inherent-every 400 --output.snapshot-strain 0.005
run shear_I1e-3_strain30_lag4x --run.stages shear --packing.from runs/prep.h5 --shear.strain 30 --output.samples 120000 --measure.msd 1 \
    --measure.switch-on-force 0.01 --measure.switch-on-realisations 160 --measure.max-lag 2.52e-4
run shear_I1e-3_strain30_probe --run.stages shear --packing.from runs/prep.h5 --shear.strain 30 --output.samples 120000 --measure.msd 1 \
    --measure.probe-force 0.01 --measure.max-lag 6.3e-5
# 3. the rates: pre-shear to strain 2 at I = 1e-3, then switch-on runs with the lag window fixed
#    in strain (max-lag = strain 1/rate, fit on [1/2, 1]), 2.5 realisations per unit strain; rates
#    from the prepared P = 2.4772e7 Pa: I / (d_L sqrt(rho/P)) = 995.423, 298.627, 99.5423 1/s.
run preshear_I1e-3_strain2 --run.stages shear --packing.from runs/prep.h5 --shear.rate 995.423 --shear.strain 2 --output.lammps runs/presheared_I1e-3_strain2.data
run shear_I1e-3_lag1strain --run.stages shear --packing.from runs/presheared_I1e-3_strain2.data --shear.rate 995.423 --shear.strain 20 --output.samples 80000 \
    --measure.msd 1 --measure.switch-on-force 0.01 --measure.switch-on-realisations 50 --measure.max-lag 1.0046e-3 --measure.inherent-every 200 --output.snapshot-strain 0.01
run shear_I3e-4 --run.stages shear --packing.from runs/presheared_I1e-3_strain2.data --shear.rate 298.627 --shear.strain 20 --output.samples 80000 \
    --measure.msd 1 --measure.switch-on-force 0.01 --measure.switch-on-realisations 50 --measure.max-lag 3.34866e-3 --measure.inherent-every 200 --output.snapshot-strain 0.01
run shear_I1e-4 --run.stages shear --packing.from runs/presheared_I1e-3_strain2.data --shear.rate 99.5423 --shear.strain 10 --output.samples 40000 \
    --measure.msd 1 --measure.switch-on-force 0.01 --measure.switch-on-realisations 25 --measure.max-lag 1.0046e-2 --measure.inherent-every 100 --output.snapshot-strain 0.01
# 4. the analysis: ageing trends, blocking, start-up, chi_z on windows, MSD against lag, T_eff(t), the rate table
python3 "$A/trends.py" runs/shear_I1e-3_strain30.h5 2 1
python3 "$A/blocking.py" runs/shear_I1e-3_strain30.h5 2
python3 "$A/startup.py" runs/shear_I1e-3_strain30.h5 0.5
python3 "$A/prefix_windows.py" runs/shear_I1e-3_strain30.h5 480
python3 "$A/probe_windows.py" runs/shear_I1e-3_strain30_probe.h5
python3 "$A/msd_snapshots.py" runs/shear_I1e-3_strain30.h5 1
python3 "$A/teff_of_lag.py" runs/shear_I1e-3_lag1strain.h5 0.25,0.5,1
python3 "$A/final.py"
