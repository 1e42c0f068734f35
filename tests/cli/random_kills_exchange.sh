#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# random_kills.sh for replica_exchange, which needs a prepared packing: a 64-sphere frictionless
# one is made first (beside the work directory, which random_kills.sh empties), then the ladder
# from it is killed KILLS times at seeded moments, each resumed, and must end bit-identical.
#   random_kills_exchange.sh <shear_md> <work-dir> <kills> <seed> -- <replica_exchange> <args...>
set -u
shear=$1
work=$2
kills=$3
seed=$4
[ "$5" = "--" ] || { echo "usage: random_kills_exchange.sh <shear_md> <work-dir> <kills> <seed> -- <replica_exchange> <args...>"; exit 2; }
shift 5
prep=$work.prep.h5
"$shear" --particles.count 64 --packing.phi 0.68 --contact.friction 0 --run.stages prepare --out "$prep" > "$work.prep.log" 2>&1 \
    || { echo "FAIL: the preparation failed ($work.prep.log)"; exit 1; }
exec "$(dirname "$0")/random_kills.sh" "$work" "$kills" "$seed" /ladder,/results,/replicas -- "$@" --packing.from "$prep"
