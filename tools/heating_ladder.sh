#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Writes a heating-ladder schedule for edwards_anneal to stdout: the hysteresis twin of
# tools/cooling_ladder.sh (compare --anneal-heating). Per seed: a trunk held at the coldest T* with
# T_aux = T_AUX, started from the prepared packing, then heated geometrically from rung to rung; at
# every rung a leaf branches off and anneals T_aux geometrically to T_AUX_END at fixed T*, exactly
# as the cooling ladder's leaves do. Same arguments and segment lengths as cooling_ladder.sh, the
# T* listed coldest first; path names (cold*, heat*, H*) differ from the cooling ladder's, so every
# path draws its own noise even with the same seeds.
#   tools/heating_ladder.sh SEEDS HOLD HEAT LEAF "T*1 T*2 ..." [T_AUX [T_AUX_END]] > schedule.ini
# T* values coldest first, in units of E/N of the prepared packing (temperature-unit = particle-energy).
set -euo pipefail
[ $# -ge 5 ] || { sed -n '2,12p' "$0" >&2; exit 2; }
seeds=$1 hold=$2 heat=$3 leaf=$4 tstars=$5 taux=${6:-1} tauxEnd=${7:-1e-12}
for n in "$seeds" "$hold" "$heat" "$leaf"; do
    [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "heating_ladder.sh: '$n' is not a positive integer (SEEDS HOLD HEAT LEAF)" >&2; exit 2; }
done
awk -v list="$tstars" 'BEGIN { n = split(list, t, " "); for (i = 2; i <= n; i++) if (!(t[i] + 0 > t[i - 1] + 0)) exit 1 }' \
    || { echo "heating_ladder.sh: the T* '$tstars' are not increasing (coldest first)" >&2; exit 2; }
echo "# written by: tools/heating_ladder.sh $(printf "%q " "$@")"
printf '[schedule]\ntemperature-unit = particle-energy\nsample-every = 500\n'
for ((s = 1; s <= seeds; s++)); do
    parent=""
    for t in $tstars; do
        if [ -z "$parent" ]; then
            printf '\n[path cold%s_s%d]\nseed = %d\nsegment = steps=%s T_star=%s T_aux=%s\n' "$t" "$s" "$s" "$hold" "$t" "$taux"
            parent="cold${t}_s$s"
        else
            printf '\n[path heat%s_s%d]\nparent = %s\nsegment = steps=%s T_star=->%s\n' "$t" "$s" "$parent" "$heat" "$t"
            parent="heat${t}_s$s"
        fi
        printf '\n[path H%s_s%d]\nparent = %s\nsegment = steps=%s T_aux=->%s\n' "$t" "$s" "$parent" "$leaf" "$tauxEnd"
    done
done
