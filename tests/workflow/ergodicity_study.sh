#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The ergodicity study through its orchestrator: scripts/run-study on the seconds-long
# data/studies/ergodicity_ci.yaml (Snakemake, workflow/rules/ergodicity.smk) prints every stage
# with its time, the verdicts and the report's path, and writes the report on the ensemble and
# the paper's method beside it; both lead with the flat measure and give the same X_IS verdict; a
# second run does nothing;
# a study killed with -9 in the middle resumes when run again, redoes none of the finished runs and
# ends with the same numbers as the uninterrupted study; --skip-paper-method leaves the ladder out;
# bad use gives exit code 2.
#   ergodicity_study.sh <source-dir> <build-dir> <work-dir>      (run from anywhere; cds to the source)
set -u
src=$1
build=$2
work=$3
cd "$src" || exit 1
. tests/workflow/assertions.sh
requireSnakemake
rm -rf "$work" && mkdir -p "$work" || exit 1
study=(scripts/run-study --study data/studies/ergodicity_ci.yaml --no-build)
results=$work/results
report=$results/report

"${study[@]}" --config "results=$results" "build=$build" > "$work/run.out" 2>&1
rc=$?
check "run-study runs the CI ergodicity study (exit code 0; output $work/run.out)" [ "$rc" -eq 0 ]
[ "$rc" -eq 0 ] || { tail -n 30 "$work/run.out"; finish; }
for s in "prepared the packing" "sheared, sampled" "compared"; do
    check "it prints the stage '$s' with its wall time" "grep -qE 'run-study: $s.*\\([0-9]+ s\\)\$' '$work/run.out'"
done
check "it prints where the report is" "grep -q 'report: $report/index.html' '$work/run.out'"
for f in index.html report.md summary.json energy_distribution.png paper-method/index.html paper-method/summary.json; do
    check "the report holds $f" [ -s "$report/$f" ]
done
check "the report is on the inherent-structure ensemble" "grep -q 'inherent-structure ensemble' '$report/report.md'"
# The terminal and the report lead with the flat measure (the paper's), then the verdict on X_IS,
# the same on both, caveat included.
check "the terminal leads with the flat measure" "grep -A1 '^run-study: compared' '$work/run.out' | grep -q '^flat measure (Edwards, the paper.s): '"
check "report.md leads with the flat measure" "head -n 3 '$report/report.md' | grep -q 'flat measure over jammed states'"
verdict=$(grep -m1 '^verdict:' "$work/run.out" | awk '{ print $2 }')
first=$(grep -m1 '(X_IS): verdict' "$report/report.md")
check "the terminal's X_IS verdict ($verdict) is the report's" \
    '[ -n "$verdict" ] && [ "$(head -n 12 "$report/report.md" | grep -c "(X_IS): verdict \*\*$verdict\*\*")" -eq 1 ]'
check "both carry the same convergence caveat" \
    '[ "$(grep -m1 "^verdict:" "$work/run.out" | grep -c "NOT converged")" = "$(echo "$first" | grep -c "is not converged")" ]'
check "the Makse-Kurchan protocol stands beside the flat measure in the report" "grep -q '^| Makse–Kurchan protocol' '$report/report.md'"
check "the paper's method has its verdict on the terminal" "grep -A3 \"the paper's Makse-Kurchan method\" '$work/run.out' | grep -q '^verdict:'"

# A second run does nothing: no run is redone.
stamp=$(stat -c %Y "$results/prep.h5" "$results/shear.h5" "$results/ensemble_hot_s1.h5")
"${study[@]}" --config "results=$results" "build=$build" > "$work/rerun.out" 2>&1
rc=$?
check "a second run succeeds and redoes no run" \
    '[ "$rc" -eq 0 ] && [ "$(stat -c %Y "$results/prep.h5" "$results/shear.h5" "$results/ensemble_hot_s1.h5")" = "$stamp" ]'

# Killed in the middle, the study resumes: the runs after the packing are deleted and the study
# is started anew, killed with -9 once a run is under way, and run again.
cp "$results/ensemble_hot_s1.h5" "$work/hot_first.h5"
cp "$results/shear.h5" "$work/shear_first.h5"
same() {  # same FIRST RESUMED: every dataset under /results equal but the wall times
    h5diff -q --exclude-path /error_vs_time/wall_time "$1" "$2" /results /results   # paths below /results
}
prepstamp=$(stat -c %Y "$results/prep.h5")
rm -rf "$results/shear.h5" "$results"/ensemble_* "$report"
setsid "${study[@]}" --config "results=$results" "build=$build" > "$work/killed.out" 2>&1 &
leader=$!
for _ in $(seq 1 300); do
    ls "$results"/ensemble_*.tmp "$results"/*.h5.tmp > /dev/null 2>&1 && break
    sleep 0.1
done
sleep 1
kill -9 -- "-$leader" 2> /dev/null
wait "$leader" 2> /dev/null
check "the killed study left no report" [ ! -e "$report/index.html" ]
check "the kill left Snakemake's lock on the study's files" "grep -qlF '$results/' .snakemake/locks/*.lock"
# Another study's lock (a file outside this study) must survive the resume.
other=.snakemake/locks/ergodicity-study-test-$$.output.lock
echo "$work/another-study/run.h5" > "$other"
"${study[@]}" --config "results=$results" "build=$build" > "$work/resumed.out" 2>&1
rc=$?
check "the resume left another study's lock alone" [ -f "$other" ]
rm -f "$other"
check "run again, the killed study ends (exit code 0; output $work/resumed.out)" [ "$rc" -eq 0 ]
check "it did not redo the packing" '[ "$(stat -c %Y "$results/prep.h5")" = "$prepstamp" ]'
check "the resumed ensemble run has the uninterrupted one's numbers" \
    'same "$work/hot_first.h5" "$results/ensemble_hot_s1.h5"'
check "the resumed shear run has the uninterrupted one's numbers" 'same "$work/shear_first.h5" "$results/shear.h5"'
check "the resumed study has its report" [ -s "$report/index.html" ]

# Without the paper's method: no ladder, no paper-method report.
"${study[@]}" --skip-paper-method --config "results=$work/skip" "build=$build" > "$work/skip.out" 2>&1
rc=$?
check "--skip-paper-method runs the study without the ladder" \
    '[ "$rc" -eq 0 ] && [ -s "$work/skip/report/index.html" ] && [ ! -e "$work/skip/anneal.h5" ] && [ ! -e "$work/skip/report/paper-method" ]'

# Bad use: exit code 2 and a message naming what is wrong.
scripts/run-study --study "$work/none.yaml" --no-build > "$work/bad.out" 2>&1
rc=$?
check "a missing study file: exit code 2 and a message" '[ "$rc" -eq 2 ] && grep -q "no study file" "$work/bad.out"'
scripts/run-study --study data/studies/ci.yaml --no-build > "$work/bad.out" 2>&1
rc=$?
check "a study without an ergodicity section: exit code 2 and a message" '[ "$rc" -eq 2 ] && grep -q "no .ergodicity. section" "$work/bad.out"'
finish
