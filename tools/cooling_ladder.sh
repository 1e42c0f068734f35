#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Writes a cooling-ladder schedule for edwards_anneal to stdout (physics.md section 6.5,
# 'recommended extraction', done as the paper's path 1 does it: cool T* from a hot state, branch).
# Per seed: a trunk held at the hottest T* with T_aux = T_AUX, then cooled geometrically from rung
# to rung; at every rung a leaf branches off (from the trunk's checkpoint, computed once) and
# anneals T_aux geometrically to T_AUX_END at fixed T*. The seeds are independent trunks, so
# E_final(T*) gets its error from them.
#   tools/cooling_ladder.sh SEEDS HOLD COOL LEAF "T*1 T*2 ..." [T_AUX [T_AUX_END]] > schedule.ini
# T* values hottest first, in units of E/N of the prepared packing (temperature-unit = particle-energy).
set -euo pipefail
[ $# -ge 5 ] || { sed -n '2,12p' "$0" >&2; exit 2; }
seeds=$1 hold=$2 cool=$3 leaf=$4 tstars=$5 taux=${6:-1} tauxEnd=${7:-1e-12}
for n in "$seeds" "$hold" "$cool" "$leaf"; do
    [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "cooling_ladder.sh: '$n' is not a positive integer (SEEDS HOLD COOL LEAF)" >&2; exit 2; }
done
echo "# written by: tools/cooling_ladder.sh $(printf "%q " "$@")"
printf '[schedule]\ntemperature-unit = particle-energy\nsample-every = 500\n'
for ((s = 1; s <= seeds; s++)); do
    parent=""
    for t in $tstars; do
        if [ -z "$parent" ]; then
            printf '\n[path hot%s_s%d]\nseed = %d\nsegment = steps=%s T_star=%s T_aux=%s\n' "$t" "$s" "$s" "$hold" "$t" "$taux"
            parent="hot${t}_s$s"
        else
            printf '\n[path cool%s_s%d]\nparent = %s\nsegment = steps=%s T_star=->%s\n' "$t" "$s" "$parent" "$cool" "$t"
            parent="cool${t}_s$s"
        fi
        printf '\n[path T%s_s%d]\nparent = %s\nsegment = steps=%s T_aux=->%s\n' "$t" "$s" "$parent" "$leaf" "$tauxEnd"
    done
done
