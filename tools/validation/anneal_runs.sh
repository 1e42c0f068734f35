#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The edwards_anneal runs behind the numbers of docs/edwards_anneal.md: the paper's tree (paper.ini), the same tree
# with a hot auxiliary bath (paper_hot.ini) and the T* ladder (tstar_ladder.ini), each followed
# by its E_final(T*) table. About 5 + 3 + 10 min on one free core (21-23 s per 1e6 steps).
#   tools/validation/anneal_runs.sh [build-dir] [work-dir]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build-ci}" && pwd)
work=${2:-runs/anneal}
mkdir -p "$work" && cd "$work"
for schedule in paper paper_hot tstar_ladder; do
    "$build/edwards_anneal/edwards_anneal" --schedule "$root/data/schedules/$schedule.ini" --out "$schedule.h5" | tee "$schedule.log"
    "$build/edwards_anneal/anneal_ladder" "$schedule.h5"
done
