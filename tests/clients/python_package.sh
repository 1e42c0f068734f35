#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The python package reads a sheared frictional run (tilted cell, MSD curves, error against run
# time) as h5dump does, and refuses files of the wrong kind (python_package.py).
# A small replica_exchange ladder is read as an Ensemble; MDAnalysis reads the run through the
# recipe of docs/python.md (mdanalysis_recipe.py).
#   python_package.sh <shear_md> <replica_exchange> <python3 with numpy and h5py> <source-dir> <work-dir>
set -u
exe=$1
exchange=$2
python=$3
src=$4
work=$5
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$python" -c "import numpy, h5py, MDAnalysis" 2> /dev/null || { echo "FAIL: $python lacks numpy, h5py or MDAnalysis (scripts/install-deps installs python3-h5py, python3-mdanalysis)"; exit 1; }
"$exe" --particles.count 64 --packing.phi 0.66 --contact.friction 0.3 --shear.inertial-number 0.01 --shear.strain 0.2 \
    --output.samples 40 --measure.msd 1 --out run.h5 > run.log 2>&1 || { echo "FAIL: shear_md failed (run.log)"; exit 1; }
"$exe" --particles.count 64 --packing.phi 0.68 --contact.friction 0 --run.stages prepare --out prep.h5 > prep.log 2>&1 \
    || { echo "FAIL: the frictionless preparation failed (prep.log)"; exit 1; }
"$exchange" --packing.from prep.h5 --ladder.temperatures "1 1.05 1.1" --ladder.swap-every 20 --measure.sample-every 20 \
    --run.steps 1000 --measure.quench-every 100 --sampler.seed 1 --out ladder.h5 > ladder.log 2>&1 \
    || { echo "FAIL: replica_exchange failed (ladder.log)"; exit 1; }
PYTHONPATH=$src/python "$python" "$src/tests/clients/python_package.py" "$work/run.h5" "$work/ladder.h5" "$work"
rc=$?
# MDAnalysis reads the same run through docs/python.md's recipe (its H5MD reader refuses SI lengths)
PYTHONPATH=$src/python "$python" "$src/tests/clients/mdanalysis_recipe.py" "$work/run.h5" 2> mdanalysis.err || rc=1
exit $rc
