#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The dense-state validation runs (docs/validation.md): T_eff of large and small particles, by the Einstein route (switch-on
# mobility after a linear-response scan) and by the ISF route, in the paper's dense frictionless
# packing (phi = 0.7251) and its frictional one (phi = 0.6623), N = 1000, at I = 1e-3.
#   tools/validation/teff_dense_states.sh [build-dir] [out-dir]      (about 15 minutes on 2 cores)
# Each run's full output is kept in <out-dir>/<name>.log and <name>.h5. Environment: STRAIN (3),
# SCANLAG (0.05: strain of each scan realisation), REALISATIONS (10), SCENES, TAG (name suffix).
set -euo pipefail
TAG=${TAG:-}                        # suffix of the output names
build=${1:-build}
out=${2:-runs/validation}
exe="$build/shear_md/shear_md"
mkdir -p "$out"
strain=${STRAIN:-3}
scanlag=${SCANLAG:-0.05}            # strain of each scan realisation
realisations=${REALISATIONS:-10}    # switch-on and ISF realisations of the long run
for scene in ${SCENES:-paper_frictionless_phi0.7251 paper_frictional_phi0.6623}; do
  prep="$out/$scene.prep.h5"
  [ -f "$prep" ] || "$exe" --scene "data/scenes/$scene.ini" --run.stages prepare --out "$prep" > "$out/$scene.prep.log"
  # The forces in units of P d_L^2 (d_L = 1e-4 m), and the lags as strains: from the prepared pressure.
  pressure=$(h5dump -d /packing/pressure "$prep" | awk '/\(0\)/ { print $2; exit }')
  rate=$(awk -v p="$pressure" 'BEGIN { printf "%.6g", 1e-3 / (1e-4 * sqrt(2500 / p)) }')
  force=$(awk -v p="$pressure" 'BEGIN { printf "%.6g", p * 1e-8 }')
  scan=$(awk -v f="$force" 'BEGIN { printf "%.4g,%.4g,%.4g,%.4g,%.4g", 0.003*f, 0.01*f, 0.03*f, 0.1*f, 0.3*f }')
  start=$(date +%s)
  "$exe" --scene "data/scenes/$scene.ini" --run.stages shear --packing.from "$prep" --out "$out/$scene$TAG.h5" \
    --shear.rate "$rate" --shear.strain "$strain" --output.samples 4000 \
    --measure.max-lag "$(awk -v r="$rate" -v s="$strain" 'BEGIN { print s / 16 / r }')" \
    --measure.scan-forces "$scan" --measure.scan-realisations 5 \
    --measure.scan-lag "$(awk -v r="$rate" -v s="$scanlag" 'BEGIN { print s / r }')" \
    --measure.switch-on-realisations "$realisations" \
    --measure.isf-force "$(awk -v f="$force" 'BEGIN { print 0.03 * f }')" --measure.isf-realisations "$realisations" \
    > "$out/$scene$TAG.log"
  echo "== $scene: P = $pressure Pa, rate = $rate 1/s, P d^2 = $force N, wall $(( $(date +%s) - start )) s"
  cat "$out/$scene$TAG.log"
done
