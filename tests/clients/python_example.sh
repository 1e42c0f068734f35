#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# docs/python.md's example draws the claims study's flow curves from docs/claims/runs.tsv with the
# python package: a PNG is written, and every point it draws is the sigma_xy that study_report put
# in docs/claims/table.tsv for the same friction, phi and rate (to the table's 10 digits).
#   python_example.sh <python3 with numpy, h5py, matplotlib> <source-dir> <work-dir>
set -u
python=$1
src=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
for friction in frictional frictionless; do
    PYTHONPATH=$src/python "$python" "$src/docs/examples/flow_curve.py" "$src/docs/claims/runs.tsv" "$friction" "flow_$friction.png" \
        > "points_$friction.tsv" 2> "example_$friction.err" || { echo "FAIL - the example ($friction): $(tail -3 "example_$friction.err")"; fail=1; continue; }
    [ -s "flow_$friction.png" ] && echo "ok - flow_$friction.png written" || { echo "FAIL - no flow_$friction.png"; fail=1; }
    # phi rate rate[1/s] sigma error, against the table's "sigma_xy (seed 1)" rows
    result=$(awk -F'\t' -v friction="$friction" '
        NR == FNR { if ($1 == "sigma_xy (seed 1)" && $2 == friction) { value[$3 " " $4] = $6; error[$3 " " $4] = $7 }; next }
        { key = $1 " " $2; n++
          if (!(key in value)) { bad = bad " " key "(not in the table)"; next }
          d = $4 - value[key]; if (d < 0) d = -d; e = $5 - error[key]; if (e < 0) e = -e
          if (d > 1e-9 * (value[key] < 0 ? -value[key] : value[key]) || e > 1e-9 * error[key]) bad = bad " " key }
        END { printf "%d %s", n, bad }' "$src/docs/claims/table.tsv" "points_$friction.tsv")
    points=${result%% *}
    bad=${result#* }
    if [ "$points" -ge 16 ] && [ -z "${bad// /}" ]; then
        echo "ok - the $points $friction points drawn equal table.tsv's sigma_xy"
    else
        echo "FAIL - $friction points ($points) against table.tsv:$bad"; fail=1
    fi
done
exit $fail
