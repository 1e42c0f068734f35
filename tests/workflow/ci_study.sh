#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The CI study end to end through Snakemake (workflow/Snakefile, data/studies/ci.yaml, the local
# profile, -j 2): every figure (PNG and SVG) and the table exist, every fitted number and error
# is finite and equals the HDF5 dataset (or summary.json entry) it names; a second run does
# nothing, a deleted run is redone alone; a run killed with -9 resumes from its checkpoint
# through workflow/scripts/run-point and ends bit-identical to an uninterrupted one.
# The python package (python/grantherm) reads the study as the C++ tools wrote it.
#   ci_study.sh <source-dir> <build-dir> <work-dir> [python3]   (run from anywhere; cds to the source)
set -u
src=$1
build=$2
work=$3
python=${4:-/usr/bin/python3}
cd "$src" || exit 1
. tests/workflow/assertions.sh
requireSnakemake
rm -rf "$work" && mkdir -p "$work" || exit 1
smk=(snakemake --profile workflow/profiles/local -j 2 --configfile data/studies/ci.yaml --config "results=$work/results" "build=$build")
report=$work/results/report

start=$(date +%s)
"${smk[@]}" > "$work/run.log" 2>&1
rc=$?
check "the CI study runs (exit code 0; log $work/run.log)" [ "$rc" -eq 0 ]
[ "$rc" -eq 0 ] || { tail -n 40 "$work/run.log"; finish; }
echo "# CI study: $(( $(date +%s) - start )) s"

# Figures: the expected ones are on the page, and each has a non-empty PNG and SVG.
expected="msd_vs_ad linear_response_1 isf_parametric_1 error_vs_time_1"
for friction in frictional frictionless; do
    for q in D_z chi_z T_eff T_K sigma_xy eta; do expected="$expected ${q}_$friction"; done
done
missing=""
for f in $expected; do
    grep -q "src=\"$f.png\"" "$report/index.html" 2> /dev/null || missing="$missing $f(page)"
    [ -s "$report/$f.png" ] || missing="$missing $f.png"
    [ -s "$report/$f.svg" ] || missing="$missing $f.svg"
done
check "16 figures on index.html, PNG and SVG (missing:${missing:- none})" [ -z "$missing" ]
link=$(grep -o 'href="[^"]*compare_[^"]*/index.html"' "$report/index.html" | head -1 | sed 's/href="//; s/"$//')
check "the page links the ergodicity report ($link)" '[ -n "$link" ] && [ -f "$report/$link" ]'

# The table: finite numbers, each equal to its source.
rows=$(($(wc -l < "$report/table.tsv") - 1))
check "table.tsv holds >= 80 fitted numbers ($rows)" [ "$rows" -ge 80 ]
# A NaN is allowed only where its source says why (flow_curves' not_measured_because on the fit:
# a Herschel-Bulkley fit that cannot separate sigma_0 from A rate^n).
nonfinite=""
while IFS=$'\t' read -r quantity friction phi rate species value error unit source; do
    object=${source#*:}
    h5dump -A -g "${object%/*}" "${source%%:*}" 2> /dev/null | grep -q not_measured_because && continue   # the fit's group says why
    nonfinite="$nonfinite [$quantity $friction $rate = $value +- $error]"
done < <(awk -F'\t' 'NR > 1 && ($6 !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ || $7 !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/)' "$report/table.tsv")
check "every value and error in table.tsv is finite or says why not${nonfinite:+ (not:$nonfinite)}" [ -z "$nonfinite" ]
mismatch=""
checked=0
derived=0
unsourced=""
while IFS=$'\t' read -r quantity friction phi rate species value error unit source; do
    file=${source%%:*}
    object=${source#*:}
    case "$source" in
    "inverse-variance mean of "*|"ratio of "*) derived=$((derived + 1)); continue ;;   # a mean over runs or a ratio of two, no single file
    esac
    case "$file" in
    *.h5) truth=$(h5dump -m %.17g -d "$object" "$file" 2> /dev/null | awk '/\(0\):/ { print $2; exit }') ;;
    *.json) truth=$(grep -oE "\"$object\": [-+0-9.eE]+" "$file" | head -1 | awk '{ print $2 }') ;;   # the number, not the unit entry
    *) unsourced="$unsourced [$quantity: $source]"; continue ;;
    esac
    checked=$((checked + 1))
    awk -v a="$value" -v b="$truth" 'BEGIN { if (tolower(a) == "nan" && tolower(b) ~ /nan/) exit 0; d = a - b; if (d < 0) d = -d; s = (b < 0 ? -b : b); exit !(b != "" && d <= 1e-8 * s + 1e-300) }' \
        || mismatch="$mismatch [$quantity $friction $rate: $value vs $truth in $source]"
done < <(tail -n +2 "$report/table.tsv")
# Every row is checked against its file or is a mean over runs (68 + 16 of 84 in the CI study).
check "$checked table entries equal their HDF5 dataset or summary.json entry, $derived are means over runs${mismatch:+:$mismatch}${unsourced:+; no source:$unsourced}" \
    '[ -z "$mismatch" ] && [ -z "$unsourced" ] && [ "$((checked + derived))" -eq "$rows" ] && [ "$checked" -ge 60 ]'

# The python package reads the same numbers: table.tsv's sources and runs.tsv's lines.
out=$(PYTHONPATH=$src/python "$python" tests/clients/python_reads_study.py "$report" "$work/results" 2>&1)
check "the python package reads every source of table.tsv and every line of runs.tsv as they were written ($(echo "$out" | grep -c '^ok') of 2: $(echo "$out" | tr '\n' ' ' | cut -c1-400))" \
    '[ "$(echo "$out" | grep -c "^ok")" -eq 2 ]'

# The claims table: one row per claim of the paper, each with a verdict, in claims.md and first on
# the page (before the figures).
claimRows() { awk '/^## The probe runs/ { exit } /^\| [^-c]/' "$report/claims.md" 2> /dev/null; }
claims=$(claimRows | wc -l)
badverdict=$(claimRows | grep -vcE '\*\*(reproduced|refuted|inconclusive)')
probes=$(awk '/^## The probe runs/ { on = 1; next } /^## / { on = 0 } on && /^\| fric/ && !/^\| friction \|/' "$report/claims.md" | wc -l)
check "claims.md lists every probe run of the grid with its linear-response check ($probes rows, 8 probe runs)" '[ "$probes" -eq 8 ]'
check "claims.md holds >= 12 claims, each with a verdict ($claims rows, $badverdict without)" \
    '[ "${claims:-0}" -ge 12 ] && [ "$badverdict" -eq 0 ]'
check "the page shows the claims before the figures" \
    '[ "$(grep -n "What the paper claims" "$report/index.html" | head -1 | cut -d: -f1)" -lt "$(grep -n "<h2>Figures" "$report/index.html" | head -1 | cut -d: -f1)" ]'

# The per-run summary rebuilds the same claims table without any result file.
mkdir -p "$work/no_results" && cp "$report/runs.tsv" "$report/manifest.tsv" "$work/no_results/"
(cd "$work/no_results" && "$build/workflow/study_report/study_report" --study ci --manifest manifest.tsv --summary runs.tsv --out rebuilt > rebuilt.log 2>&1)
check "claims.md rebuilt from runs.tsv alone equals the report's" diff -q "$report/claims.md" "$work/no_results/rebuilt/claims.md"

# Only missing or outdated outputs rerun.
"${smk[@]}" -n > "$work/dry.log" 2>&1
check "a second run has nothing to do" grep -q "Nothing to be done" "$work/dry.log"
victim=$work/results/shear/frictional/phi0.6623/r1e-3/F0.03_s1.h5
rm -f "$victim"
"${smk[@]}" -n -q > "$work/dry2.log" 2>&1
planned=$(awk '$1 == "shear" { print $2 }' "$work/dry2.log")
check "a deleted run is redone alone (shear jobs planned: ${planned:-0})" [ "${planned:-0}" = 1 ]
"${smk[@]}" -q > "$work/rerun.log" 2>&1
check "the rerun restores it" [ -s "$victim" ]

# Resume: kill -9 a run once it has checkpointed; run-point resumes it; bit-identical results.
prep=$work/results/prep/frictional_phi0.6623_s1.h5
point=(--scene data/scenes/paper_frictional_phi0.6623.ini --particles.count 64 --run.stages shear --packing.from "$prep"
       rate:1e-3 --shear.strain 0.3 --measure.msd 1 --measure.probe-force Pd2:0.03 --run.checkpoint-interval 0.1)
workflow/scripts/run-point "$work/killed.h5" "$prep" 1e7 -- "$build/shear_md/shear_md" "${point[@]}" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 200); do [ -f "$work/killed.h5.checkpoint.h5" ] && break; sleep 0.05; done
sleep 0.3
kill -9 "$pid" 2> /dev/null
wait "$pid" 2> /dev/null
check "the killed run left a checkpoint and no output" '[ -f "$work/killed.h5.checkpoint.h5" ] && [ ! -f "$work/killed.h5" ]'
workflow/scripts/run-point "$work/killed.h5" "$prep" 1e7 -- "$build/shear_md/shear_md" "${point[@]}" > /dev/null 2> "$work/resume.err"
check "run-point resumes it from the checkpoint" grep -q "resuming from" "$work/resume.err"
workflow/scripts/run-point "$work/whole.h5" "$prep" 1e7 -- "$build/shear_md/shear_md" "${point[@]}" > /dev/null 2>&1
check "the resumed run equals an uninterrupted one (h5diff /results and /curves, wall times aside)" \
    bash -c "h5diff --exclude-path /error_vs_time '$work/killed.h5' '$work/whole.h5' /results && h5diff '$work/killed.h5' '$work/whole.h5' /curves"
finish
