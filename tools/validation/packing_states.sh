#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Prepares the paper's six volume fractions, frictionless and frictional (N = 1000), and prints
# phi, P, Z and the largest overlap of each prepared state as a Markdown table.
#   tools/validation/packing_states.sh [build-dir]     (about 10 minutes on 2 cores)
set -euo pipefail
build=${1:-build}
exe="$build/shear_md/shear_md"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| phi | mu | P [Pa] | P/E* | Z (no rattlers) | rattlers | max overlap/(R_i+R_j) | converged | wall s |"
echo "|---|---|---|---|---|---|---|---|---|"
for mu in 0 0.3; do
  for phi in 0.5999 0.6104 0.6318 0.6428 0.6623 0.7251; do
    start=$(date +%s.%N)
    line=$("$exe" --packing.phi "$phi" --contact.friction "$mu" --run.stages prepare --out "$work/state.h5" | grep '^prepared')
    wall=$(echo "$(date +%s.%N) - $start" | bc)
    echo "$line" | awk -v mu="$mu" -v wall="$wall" '{
      for (i = 1; i <= NF; ++i) {
        if ($i == "phi") phi = $(i+2); if ($i == "P") P = $(i+2); if ($i == "(P/E*") pe = $(i+2);
        if ($i == "Z") Z = $(i+2); if ($i == "rattlers)") r = substr($(i-1), 2);
        if ($i == "overlap") ov = $(i+2);
      }
      conv = ($0 ~ /not converged/) ? "no" : "yes"; sub(/\)/, "", pe);
      printf "| %s | %s | %s | %s | %s | %s | %s | %s | %.0f |\n", phi, mu, P, pe, Z, r, ov, conv, wall }'
  done
done
