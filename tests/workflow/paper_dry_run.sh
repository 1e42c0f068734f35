#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The paper study's dry run (snakemake -n, data/studies/paper.yaml): the job count of every rule,
# and a runtime and memory request on every job that goes to a scheduler (slowest runs: hours).
# Bad study files (a misspelt key, a missing section or key, a strain not above the discard, a
# damping ratio out of range, a relaxation point off the grid, a per-friction strain missing one)
# exit 2 with a message naming the key, before any job is planned.
#   paper_dry_run.sh <source-dir> <work-dir>
set -u
src=$1
work=$2
cd "$src" || exit 1
. tests/workflow/assertions.sh
requireSnakemake
rm -rf "$work" && mkdir -p "$work" || exit 1
# results elsewhere, so that nothing of an existing study counts as done
snakemake --configfile data/studies/paper.yaml --config "results=$work/results" -n > "$work/dry.log" 2>&1
check "the dry run succeeds" [ $? -eq 0 ]

# 6 phi x 9 rates x 2 frictions x (1 + 5 forces) shear runs; a scan per grid point; 12 ISF runs;
# 12 packings and flow-curve fits; the emulsion at 9 rates, each compared; tree and ladder.
expected="shear=648 scan=108 isf=12 prepare=12 flow_curves=12 emulsion_prepare=1 emulsion_shear=9 anneal=3 compare=9 report=1 all=1 total=816"
got=$(awk '/^Job stats:/ { on = 1; next } on && NF == 4 && $2 ~ /^[0-9]+$/ { printf "%s=%s ", $1, $2 } on && $1 == "total" { exit }' "$work/dry.log")
for pair in $expected; do
    check "job count $pair" bash -c "echo ' $got' | grep -q ' $pair '"
done

# Each scheduled (non-local) job states runtime [min] and mem_mb.
awk '
    /^rule / { rule = $2; sub(":", "", rule); jobs++; if (res) {}; res = 0; pending = 1; next }
    pending && /^ *resources:/ {
        pending = 0
        if ($0 ~ /runtime=[0-9]+/ && $0 ~ /mem_mb=[0-9]+/) ok++
        else bad = bad " " rule
        if (match($0, /runtime=[0-9]+/)) { m = substr($0, RSTART + 8, RLENGTH - 8) + 0; total += m; if (m > longest) longest = m }
    }
    END { printf "%d %d %d %d %s\n", jobs, ok, total, longest, bad }' "$work/dry.log" > "$work/requests"
read -r jobs ok total longest bad < "$work/requests"
check "every one of the $jobs scheduled jobs requests runtime and mem_mb ($ok do${bad:+; missing:$bad})" '[ "$jobs" -eq 793 ] && [ "$ok" -eq "$jobs" ]'
check "the longest request is hours ($((longest / 60)) h)" [ "$longest" -ge 120 ]
echo "# paper study: 816 jobs, $((total / 60)) core-hours requested (cost.safety included)"

bad() {  # bad <name> <expected words> <sed expression on claims.yaml>
    bad_file=$work/bad_${#1}.yaml bad_log=$work/bad_${#1}.log bad_words=$2
    sed "$3" data/studies/claims.yaml > "$bad_file"
    snakemake --configfile "$bad_file" --config "results=$work/bad" -n > "$bad_log" 2>&1
    bad_rc=$?
    check "a study file with $1 exits 2 naming '$2' (exit code $bad_rc)" \
        '[ "$bad_rc" -eq 2 ] && grep -q "study config: .*$bad_words" "$bad_log" && [ ! -e "$work/bad" ]'
}
bad "a misspelt grid key" "grid.discard_strian" 's/^  discard_strain:/  discard_strian:/'
bad "an unknown section" "reprot" 's/^report:/reprot:/'
bad "no probe forces" "lacks force" '/^  force: \[/d'
bad "a strain not above the discard" "not above grid.discard_strain" 's/^  discard_strain: 1 /  discard_strain: 6 /'
bad "a damping ratio out of range" "damping.damping_ratio = 1.5" 's/^  damping_ratio: "0.05"/  damping_ratio: "1.5"/'
bad "a relaxation point off the grid" "relax.points holds friction=frictionless, phi=0.6428, rate=3e-5" 's/phi: "0.6428", rate: "1e-4"}/phi: "0.6428", rate: "3e-5"}/'
bad "a strain map without a friction" "gives no value for frictional" 's/^  strain: {frictional: 9, frictionless: 5}/  strain: {frictionless: 5}/'
finish
