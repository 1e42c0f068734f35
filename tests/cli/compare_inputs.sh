#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# compare on a tiny real study (shear_md with the Einstein probe and inherent structures, a 2x2 T*
# ladder of edwards_anneal from the same packing): the report and its inherent-structure control
# exist, their summary numbers are finite and their figures are non-empty; and every bad input (wrong kind of file, missing result, disjoint
# systems, bad options) gives exit code 2, a message naming the problem, and no output at all.
# The convergence check: a cooling ladder against its 4x shorter twin and its heating twin
# (tools/cooling_ladder.sh, tools/heating_ladder.sh) reports per T* both differences and a verdict.
#   compare_inputs.sh <shear_md> <edwards_anneal> <compare> <work-dir>
set -u
tools=$(cd "$(dirname "$0")/../../tools" && pwd)
shear=$1
anneal=$2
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
"$shear" "${system[@]}" --run.stages shear --packing.from prep.h5 --shear.strain 0.002 --output.samples 20 \
    --out noteff.h5 > noteff.log || fail "shear run without T_eff failed"
"$shear" "${system[@]}" --run.stages shear --packing.from prep.h5 --shear.strain 0.002 --output.samples 20 \
    --measure.probe-force 1e-3 --out noinherent.h5 > noinherent.log || fail "shear run without inherent structures failed"
# Two T* (in units of E/N) with two seeds each.
printf '[schedule]\nsample-every = 100\n' > ladder.ini
for t in 1e-3 1e-1; do
    for s in 1 2; do
        printf '[path T%s_s%s]\nseed = %s\nsegment = steps=300 T_star=%s T_aux=1e-2\nsegment = steps=600 T_aux=->1e-12\n' \
            "$t" "$s" "$s" "$t" >> ladder.ini
    done
done
"$anneal" --schedule ladder.ini --particles.count 64 --packing.phi 0.68 --packing.from prep.h5 --out anneal.h5 > anneal.log \
    || fail "anneal failed"
"$shear" --particles.count 64 --packing.phi 0.72 --contact.friction 0 --run.stages prepare --out other.h5 \
    > other.log || fail "prepare at another phi failed"
"$anneal" --schedule ladder.ini --particles.count 64 --packing.phi 0.72 --packing.from other.h5 --out other_phi.h5 \
    > other_phi.log || fail "anneal at another phi failed"
"$shear" --particles.count 50 --packing.phi 0.68 --contact.friction 0 --run.stages prepare --out fewer.h5 \
    > fewer.log || fail "prepare with 50 particles failed"
"$anneal" --schedule ladder.ini --particles.count 50 --packing.phi 0.68 --packing.from fewer.h5 --out other_n.h5 \
    > other_n.log || fail "anneal with 50 particles failed"

# The smoke test: a report with finite T_eff, a verdict, and non-empty figures in both formats.
"$compare" --shear shear.h5 --anneal anneal.h5 --out report --blocks 4 --bootstrap 200 > compare.log 2> compare.err \
    || fail "compare failed: $(cat compare.err)"
[ -d report.tmp ] && fail "report.tmp left behind"
for f in summary.json report.md index.html energy_distribution.png energy_distribution.svg energy_curve.png \
         energy_curve.svg annealing_paths.png annealing_paths.svg error_vs_time.png error_vs_time.svg; do
    [ -s "report/$f" ] || fail "report/$f missing or empty"
done
grep -q '"T_eff": [-0-9.e]*,' report/summary.json || fail "T_eff is not a finite number: $(grep T_eff report/summary.json)"
grep -q '"T_eff_err": [0-9.e-]*,' report/summary.json || fail "T_eff_err is not a finite number"
grep -qE '"verdict": "(consistent|inconsistent|undetermined)"' report/summary.json || fail "no verdict"
grep -q '"code_version"' report/summary.json || fail "no code_version"
grep -q 'report:' compare.log || fail "compare does not say where the report is"
head -c 8 report/energy_curve.png | grep -q PNG || fail "energy_curve.png is not a PNG"
grep -q '<svg' report/energy_curve.svg || fail "energy_curve.svg is not SVG"

# The control on inherent structures: a full report of its own, referenced from the main one, and
# its shear energies are minima: never above the energies as sampled (a quench only descends).
for f in summary.json report.md index.html energy_curve.png energy_curve.svg; do
    [ -s "report/inherent/$f" ] || fail "report/inherent/$f missing or empty"
done
grep -q '"control": {"energy": "inherent_energy"' report/summary.json || fail "the summary has no inherent control"
grep -q '"energy": "inherent_energy"' report/inherent/summary.json || fail "the control's summary is not on inherent energies"
elastic=$(grep -o '"shear_energy": {"mean": [-0-9.e+]*' report/summary.json | grep -o '[-0-9.e+]*$')
inherent=$(grep -o '"shear_energy": {"mean": [-0-9.e+]*' report/inherent/summary.json | grep -o '[-0-9.e+]*$')
awk -v a="$inherent" -v b="$elastic" 'BEGIN { exit !(a > 0 && a <= b) }' \
    || fail "<E_inherent>_shear = $inherent is not in (0, <E>_shear = $elastic]"
"$compare" --shear shear.h5 --anneal anneal.h5 --anneal-shorter anneal.h5 --target-strain 1 --target-seeds 8 \
    --out report3 --blocks 4 --bootstrap 200 > compare3.log 2> compare3.err || fail "compare with the checks failed: $(cat compare3.err)"
grep -q 'Convergence in annealing length' report3/report.md || fail "no convergence section"
# The page leads with its answer: the verdict, then a figure, before any table.
first_img=$(grep -n '<img' report/index.html | head -1 | cut -d: -f1)
first_table=$(grep -n '<table' report/index.html | head -1 | cut -d: -f1)
first_verdict=$(grep -n 'Verdict: ' report/index.html | head -1 | cut -d: -f1)
[ -n "$first_img" ] && [ -n "$first_table" ] && [ "$first_verdict" -le "$first_img" ] && [ "$first_img" -lt "$first_table" ] \
    || fail "index.html does not open with the verdict and a figure before the first table (verdict line $first_verdict, img $first_img, table $first_table)"
# The terminal's verdict line carries the caveat of the report's first line.
grep '^verdict:' compare3.log | grep -q 'convergence of E(T\*) not established' \
    || fail "the terminal verdict lacks the report's caveat: $(grep '^verdict:' compare3.log)"
grep -q 'Convergence of E_final(T\*): not established' report3/report.md || fail "the report's verdict lacks the caveat"
grep '^verdict:' compare.log | grep -q 'not checked' || fail "without --anneal-shorter the terminal verdict does not say convergence is unchecked"
grep -q 'Convergence in annealing length not checked' report/report.md || fail "without --anneal-shorter the report does not say so"
# The same ladder as its own shorter twin: every shift is 0, so it agrees at every T* with p = 1; but
# it is not 4x cheaper and there is no heating ladder, so convergence is not established.
grep -q '"cheaper": {"max_abs_z": 0, "max_abs_z_p": 1, "sum_z": 0, "sum_z_p": 1, "p_value": 1, "global_pass": true, "all_within": true' \
    report3/summary.json || fail "a ladder against itself does not agree with z = 0, p = 1: $(grep -o '"cheaper": {[^[]*' report3/summary.json)"
grep -q '"verdict": "not established"' report3/summary.json || fail "a ladder against itself: convergence not 'not established'"
grep -q '"hysteresis": "not tested"' report3/summary.json || fail "the summary does not say hysteresis was not tested"
grep -q 'hysteresis not tested' report3/report.md || fail "the report does not say hysteresis was not tested"
grep -q 'only 1× cheaper' report3/report.md || fail "the report does not say the twin is not cheaper"
grep -q '^convergence of E(T\*): not established: .*hysteresis not tested' compare3.log \
    || fail "the terminal does not state the convergence verdict: $(grep convergence compare3.log)"
grep -q '"extrapolated": {"shear_strain": 1,' report3/summary.json || fail "no extrapolation in the summary"
# The extrapolation is the (run time)^(-1/2) law: sigma(T_eff) at strain 1 = sigma now * sqrt(0.004/1),
# to 2%: the run time is that of the last sample, within one of 40 sampling intervals (2.5%, so
# 1.25% in the square root) of strain/rate.
now=$(grep -o '"T_eff_err": [-0-9.e+]*' report3/summary.json | head -1 | grep -o '[-0-9.e+]*$')
later=$(grep -o '"extrapolated": {[^}]*' report3/summary.json | grep -o '"T_eff_err": [-0-9.e+]*' | grep -o '[-0-9.e+]*$')
awk -v a="$later" -v b="$now" 'BEGIN { r = a / (b * sqrt(0.004)); exit !(r > 0.98 && r < 1.02) }' \
    || fail "extrapolated T_eff_err = $later is not $now * sqrt(0.004)"
# Without inherent structures in the shear run the control is skipped, and the report says why.
"$compare" --shear noinherent.h5 --anneal anneal.h5 --out report4 --blocks 4 --bootstrap 50 > /dev/null 2>&1 \
    || fail "compare without inherent structures failed"
[ -e report4/inherent ] && fail "a control report without inherent structures"
grep -q 'Not computed: .*measure.inherent-every' report4/report.md || fail "the report does not say why there is no control"

# A cooling ladder (3 trunks, leaves at 3 T*), its 4x shorter twin and its heating twin: every
# T* gets both differences with errors and a pass/fail, the annealing cost ratio is 4, and the
# terminal states the verdict. With 3 + 3 trunks the permutation has 10 distinct splits, so no p
# falls below 0.1 and the verdict cannot be a false "not converged" from the global statistic.
"$tools/cooling_ladder.sh" 3 200 400 400 "1e-1 1e-2 1e-3" 1e-2 1e-12 > cooling.ini
"$tools/cooling_ladder.sh" 3 200 100 100 "1e-1 1e-2 1e-3" 1e-2 1e-12 > cooling_shorter.ini
"$tools/heating_ladder.sh" 3 200 400 400 "1e-3 1e-2 1e-1" 1e-2 1e-12 > heating.ini
for l in cooling cooling_shorter heating; do
    "$anneal" --schedule $l.ini --particles.count 64 --packing.phi 0.68 --packing.from prep.h5 --out $l.h5 > $l.log \
        || fail "anneal of $l.ini failed"
done
"$compare" --shear shear.h5 --anneal cooling.h5 --anneal-shorter cooling_shorter.h5 --anneal-heating heating.h5 \
    --out report5 --blocks 4 --bootstrap 200 > compare5.log 2> compare5.err || fail "compare with a heating ladder failed: $(cat compare5.err)"
grep -q '"hysteresis": "tested"' report5/summary.json || fail "the heating ladder is not in the summary"
grep -qE '"verdict": "(converged|not converged|not established)",' report5/summary.json || fail "no convergence verdict"
grep -q '"cost_ratio": 4,' report5/summary.json || fail "the annealing cost ratio is not 4: $(grep -o '"cost_ratio": [^,]*' report5/summary.json)"
[ "$(grep -o '"trunks_a": 3' report5/summary.json | wc -l)" -eq 6 ] || fail "not 3 trunks per T* in both tests (trunks from the schedule)"
grep -q '"heating": {"max_abs_z": [0-9.e+-]*, "max_abs_z_p": [0-9.e+-]*,' report5/summary.json || fail "no heating test in the summary"
for h in 'this − cheaper' 'cooling − heating' 'within 2σ' 'global p' 'false alarm of'; do
    grep -qF "$h" report5/report.md || fail "report5/report.md lacks '$h'"
    grep -qF "$h" report5/index.html || fail "report5/index.html lacks '$h'"
done
[ "$(grep -cE '^\| [0-9.e+-]+ \|.*\| (pass|FAIL) \|.*\| (pass|FAIL) \|$' report5/report.md)" -eq 3 ] \
    || fail "not 3 T* rows with both pass/fail columns in report5/report.md"
grep -qE '^convergence of E\(T\*\): (converged|not converged|not established)' compare5.log || fail "no convergence verdict on the terminal"
if grep -q '"verdict": "not converged"' report5/summary.json; then
    grep -q '^verdict: .*; but E(T\*) is NOT converged' compare5.log || fail "the verdict line does not state the non-convergence"
fi
grep -q '^verdict: .*NOT converged' compare3.log && fail "the verdict line states non-convergence where none was found"
grep -q 'hysteresis not tested' report5/report.md && fail "hysteresis reported untested although a heating ladder was given"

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
    if [ -z "$why" ]; then
        passed=$((passed + 1))
    else
        failed=$((failed + 1))
        echo "FAIL $name: $why"
    fi
}
check anneal-as-shear  "wrong kind"     --shear anneal.h5 --anneal anneal.h5 --out out --blocks 4
check shear-as-anneal  "wrong kind"     --shear shear.h5 --anneal shear.h5 --out out --blocks 4
check no-teff          "missing result" --shear noteff.h5 --anneal anneal.h5 --out out --blocks 4
check no-paths         "wrong kind"     --shear shear.h5 --anneal prep.h5 --out out --blocks 4
check disjoint-phi     "disjoint"       --shear shear.h5 --anneal anneal.h5 --anneal other_phi.h5 --out out --blocks 4
check disjoint-n       "N = 50"         --shear shear.h5 --anneal other_n.h5 --out out --blocks 4
check missing-file     "nowhere.h5"     --shear nowhere.h5 --anneal anneal.h5 --out out
check not-hdf5         "ladder.ini"     --shear ladder.ini --anneal anneal.h5 --out out
check no-out           "--out"          --shear shear.h5 --anneal anneal.h5
check no-anneal        "--anneal"       --shear shear.h5 --out out
check unknown-option   "--speed"        --shear shear.h5 --anneal anneal.h5 --out out --speed 3
check bad-number       "--blocks"       --shear shear.h5 --anneal anneal.h5 --out out --blocks x
check too-many-blocks  "blocks"         --shear shear.h5 --anneal anneal.h5 --out out --blocks 1000
check out-parent       "does not exist" --shear shear.h5 --anneal anneal.h5 --out nodir/out
check bad-energy       "inherent and elastic" --shear shear.h5 --anneal anneal.h5 --out out --energy potential
check no-inherent      "measure.inherent-every" --shear noinherent.h5 --anneal anneal.h5 --out out --energy inherent
check bad-target       "--target-strain" --shear shear.h5 --anneal anneal.h5 --out out --target-strain -1
check missing-heating  "nowhere.h5"     --shear shear.h5 --anneal anneal.h5 --anneal-heating nowhere.h5 --out out --blocks 4
check heating-phi      "disjoint"       --shear shear.h5 --anneal anneal.h5 --anneal-heating other_phi.h5 --out out --blocks 4
check heating-as-shear "wrong kind"     --shear shear.h5 --anneal anneal.h5 --anneal-heating shear.h5 --out out --blocks 4

echo "compare_inputs: $passed bad inputs rejected, $failed failed"
[ $failed -eq 0 ]
