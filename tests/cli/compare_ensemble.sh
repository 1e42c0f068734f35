#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# compare on the inherent-structure ensemble: a tiny shear run with inherent structures and canonical
# replica_exchange runs from the same packing (a hot start, its 4x shorter twin, a cold start) give a
# report that names the measure, has trunks from blocks of the runs (4 blocks x 1 run), the cost
# ratio 4 and a convergence verdict; bad inputs (the ensemble compared on E as sampled, too many
# blocks, a Makse-Kurchan-mode file, a broken paper-method summary) give exit code 2, a message,
# and no output. The report and the terminal lead with the flat measure (a number only when its
# diagnostics pass), with X_IS beside it and the stress of both sides compared.
#   compare_ensemble.sh <shear_md> <replica_exchange> <compare> <work-dir>
set -u
shear=$1
exchange=$2
compare=$3
work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
passed=0
failed=0

system=(--particles.count 64 --packing.phi 0.68 --contact.friction 0)
"$shear" "${system[@]}" --run.stages prepare --out prep.h5 > prep.log || fail "prepare failed"
"$shear" "${system[@]}" --run.stages shear --packing.from prep.h5 --shear.strain 0.004 --output.samples 40 \
    --measure.probe-force 1e-3 --measure.inherent-every 2 --out shear.h5 > shear.log || fail "shear run failed"
ladder=(--packing.from prep.h5 --ladder.temperatures "1 1.05 1.1" --ladder.swap-every 20 --measure.sample-every 20)
"$exchange" "${ladder[@]}" --run.steps 2000 --measure.quench-every 100 --ladder.start hot --ladder.hot-steps 200 \
    --sampler.seed 1 --out hot.h5 > hot.log || fail "hot-start run failed: $(tail -3 hot.log)"
"$exchange" "${ladder[@]}" --run.steps 500 --measure.quench-every 20 --ladder.start hot --ladder.hot-steps 200 \
    --sampler.seed 2 --out shorter.h5 > shorter.log || fail "shorter run failed: $(tail -3 shorter.log)"
"$exchange" "${ladder[@]}" --run.steps 2000 --measure.quench-every 100 --sampler.seed 3 --out cold.h5 > cold.log \
    || fail "cold-start run failed: $(tail -3 cold.log)"

"$compare" --shear shear.h5 --energy inherent --anneal hot.h5 --anneal-shorter shorter.h5 --anneal-heating cold.h5 \
    --ensemble-blocks 4 --out report --blocks 4 --bootstrap 200 > compare.log 2> compare.err \
    || fail "compare on the ensemble failed: $(cat compare.err)"
for f in summary.json report.md index.html energy_distribution.png energy_curve.png; do
    [ -s "report/$f" ] || fail "report/$f missing or empty"
done
grep -q 'inherent-structure ensemble' report/report.md || fail "the report does not name the measure"
grep -q '"cost_ratio": 4,' report/summary.json || fail "the cost ratio is not 4: $(grep -o '"cost_ratio": [^,]*' report/summary.json)"
[ "$(grep -o '"trunks_a": 4' report/summary.json | wc -l)" -eq 6 ] || fail "not 4 trunks (blocks) at each of the 3 T* in both tests"
grep -qE '"verdict": "(consistent|inconsistent|undetermined)"' report/summary.json || fail "no ergodicity verdict"
grep -qE '^convergence of E\(T\*\): (converged|not converged|not established)' compare.log || fail "no convergence verdict on the terminal"
grep -q '"control": null' report/summary.json || fail "an ensemble has no E-as-sampled control, but the summary has one"
# The flat measure leads: the report's first paragraph and the terminal's first line are about it,
# with a number only if its diagnostics pass (a 3-rung, 64-sphere ensemble: its weights decide).
head -3 report/report.md | grep -q 'flat measure over jammed states' || fail "the report does not lead with the flat measure"
head -1 compare.log | grep -q '^flat measure (Edwards, the paper.s): ' || fail "the terminal does not lead with the flat measure: $(head -1 compare.log)"
grep -q '"measures": {' report/summary.json || fail "no measures in the summary"
grep -q '"flat_measure": {' report/summary.json || fail "no flat_measure in the summary"
grep -qE '"flat": \{"determined": (true|false), "reason": ' report/summary.json || fail "the flat measure has no determined flag and reason"
if grep -q '"flat": {"determined": false' report/summary.json; then
    grep -q '"X_from_mean": null' report/summary.json || fail "a flat measure that is not determined still gives a number"
    grep -q 'neither confirmed nor refuted' report/report.md || fail "an undetermined flat measure does not say what that means"
fi
grep -q '"thermal inherent-structure ensemble' report/summary.json || fail "the summary's measure does not name the inherent-structure ensemble"
grep -q '| thermal inherent-structure ensemble (X_IS) |' report/report.md || fail "no X_IS row beside the flat measure"
grep -q 'Like with like: the stress of the inherent structures' report/report.md || fail "no stress comparison"
# Three shear rates against one ensemble: a row per rate, the trends, the verdict at the slowest.
for rate in 3e-3 3e-4; do
    "$shear" "${system[@]}" --run.stages shear --packing.from prep.h5 --shear.strain 0.004 --output.samples 40 --shear.inertial-number $rate \
        --measure.probe-force 1e-3 --measure.inherent-every 2 --out shear_$rate.h5 > shear_$rate.log || fail "shear at I = $rate failed"
done
"$compare" --shear shear.h5 --rate-shear shear_3e-3.h5 --rate-shear shear_3e-4.h5 --energy inherent --anneal hot.h5 --ensemble-blocks 4 \
    --out report_rates --blocks 4 --bootstrap 200 > rates.log 2>&1 || fail "compare with three rates failed: $(tail -2 rates.log)"
grep -q '^rates: d ln T_eff/d ln rate = ' rates.log || fail "no rate trend on the terminal"
grep -q '## Shear rate: toward gentle shear' report_rates/report.md || fail "no rate section in the report"
[ "$(grep -o '"shear_rate": [0-9.e+-]*, "inertial_number"' report_rates/summary.json | wc -l)" -eq 3 ] || fail "not 3 rate rows in the summary"
# Without basin data (replica_exchange measure.basins = 0) the flat measure is named as not computed.
"$exchange" "${ladder[@]}" --run.steps 2000 --measure.quench-every 100 --ladder.start hot --ladder.hot-steps 200 \
    --sampler.seed 1 --measure.basins 0 --out nobasins.h5 > nobasins.log || fail "run without basins failed"
"$compare" --shear shear.h5 --energy inherent --anneal nobasins.h5 --ensemble-blocks 4 --out report_nobasins --blocks 4 \
    --bootstrap 200 > nobasins_compare.log 2>&1 || fail "compare without basins failed: $(tail -2 nobasins_compare.log)"
grep -q 'not computed.*measure.basins = 1' nobasins_compare.log || fail "without basins the terminal does not say why: $(head -1 nobasins_compare.log)"

check() {  # check <name> <expected words in message> <args...>
    local name=$1 word=$2
    shift 2
    rm -rf out out.tmp
    "$compare" "$@" > stdout.txt 2> stderr.txt
    local code=$?
    local why=""
    [ $code -eq 2 ] || why="exit code $code, expected 2"
    grep -qiF -- "$word" stderr.txt || why="$why; message lacks '$word': $(head -c 300 stderr.txt)"
    ls -d out out.tmp > /dev/null 2>&1 && why="$why; left output"
    if [ -z "$why" ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL $name: $why"; fi
}
check elastic        "--energy inherent"  --shear shear.h5 --anneal hot.h5 --out out --blocks 4
check too-many       "--ensemble-blocks"  --shear shear.h5 --energy inherent --anneal hot.h5 --ensemble-blocks 40 --out out --blocks 4
check one-block      "--ensemble-blocks"  --shear shear.h5 --energy inherent --anneal hot.h5 --ensemble-blocks 1 --out out --blocks 4
"$exchange" --packing.from prep.h5 --ladder.temperatures "1 1.1 1.2" --ladder.swap-every 20 --measure.sample-every 20 --run.steps 2000 \
    --measure.quench-every 100 --sampler.seed 7 --out otherladder.h5 > otherladder.log || fail "the other ladder's run failed"
check two-ladders    "rung"              --shear shear.h5 --energy inherent --anneal hot.h5 --anneal otherladder.h5 --ensemble-blocks 4 --out out --blocks 4
echo '{"X_E": 1' > broken.json
check bad-summary    "--paper-method-summary" --shear shear.h5 --energy inherent --anneal hot.h5 --ensemble-blocks 4 --out out --blocks 4 --paper-method-summary broken.json
check rate-elastic   "--rate-shear"       --shear shear.h5 --rate-shear shear.h5 --anneal hot.h5 --out out --blocks 4
check flat-bootstrap "--flat-bootstrap"   --shear shear.h5 --energy inherent --anneal hot.h5 --ensemble-blocks 4 --out out --blocks 4 --flat-bootstrap 1
echo "compare_ensemble: $passed bad inputs rejected, $failed failed"
[ $failed -eq 0 ]
