#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The replica-exchange measurements on the default 200-sphere system (outside CTest; ~15-30 min
# on 2 shared cores): the packing as data/studies/ergodicity.yaml prepares it, the inherent-structure
# ensemble <E_IS>(T), <E>(T) on a 17-rung ladder T = 60 ... 240 E_prep/N from the packing (cold,
# seeds 1 and 2) and from the top rung (hot, seed 3), and today's sampler (edwards_anneal) on one
# held segment (T* = 10, T_aux = 1) for the autocorrelation times of E and E_J.
#   replica_exchange_runs.sh <build-dir> <work-dir>
set -eu
build=$(cd "$1" && pwd)
work=$2
data=$(cd "$(dirname "$0")/../../data" && pwd)
mkdir -p "$work" && cd "$work"
"$build/shear_md/shear_md" --scene "$data/scenes/emulsion_N200_phi0.66.ini" --run.stages prepare --out prep.h5
ladder=$(awk 'BEGIN{for(k=0;k<17;k++) printf "%.4g ", 60*4^(k/16)}')
common=(--packing.from prep.h5 --ladder.temperatures "$ladder" --run.steps 30000 --ladder.swap-every 50
        --measure.sample-every 50 --measure.quench-every 1500)
for seed in 1 2; do
    "$build/edwards_anneal/replica_exchange" "${common[@]}" --sampler.seed $seed --out is_cold_s$seed.h5 > is_cold_s$seed.log &
done
wait
"$build/edwards_anneal/replica_exchange" "${common[@]}" --sampler.seed 3 --ladder.start hot --ladder.hot-steps 5000 \
    --out is_hot_s3.h5 > is_hot_s3.log
# The longer run on the crossing region: 9 rungs T = 60 ... 120, 10^5 steps, seed 4.
ladder9=$(awk 'BEGIN{for(k=0;k<9;k++) printf "%.4g ", 60*2^(k/8)}')
"$build/edwards_anneal/replica_exchange" --packing.from prep.h5 --ladder.temperatures "$ladder9" --run.steps 100000 \
    --ladder.swap-every 50 --measure.sample-every 50 --measure.quench-every 2000 --sampler.seed 4 --out is_long_s4.h5 > is_long_s4.log
# Today's sampler annealed T_aux 1 -> 1e-12 at T* = 10 (2.2e5 steps): the residual force it reaches.
printf '[schedule]\nsample-every = 100\n[path anneal]\nsegment = steps=20000 T_star=10 T_aux=1\nsegment = steps=200000 T_aux=->1e-12\n' > anneal_to_zero.ini
"$build/edwards_anneal/edwards_anneal" --schedule anneal_to_zero.ini --packing.from prep.h5 --out anneal0.h5 > anneal0.log
printf '[schedule]\nsample-every = 50\n[path held]\nsegment = steps=100000 T_star=10 T_aux=1\n' > held.ini
"$build/edwards_anneal/edwards_anneal" --schedule held.ini --packing.from prep.h5 --out held.h5 > held.log
for q in E E_J; do "$build/edwards_anneal/series_statistics" held.h5 /paths/held/$q 0.2; done
for f in is_cold_s1 is_cold_s2 is_hot_s3 is_long_s4; do tail -22 $f.log; done
cat anneal0.log
