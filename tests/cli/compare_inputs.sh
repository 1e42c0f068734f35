#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# compare on a tiny real study (shear_md with the Einstein probe and inherent structures, a 2x2 T*
# ladder of edwards_anneal from the same packing): the report and its inherent-structure control
# exist, their summary numbers are finite and their figures are non-empty; and every bad input (wrong kind of file, missing result, disjoint
# systems, bad options) gives exit code 2, a message naming the problem, and no output at all.
#   compare_inputs.sh <shear_md> <edwards_anneal> <compare> <work-dir>
set -u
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
# The same ladder as its own shorter twin: every shift is 0, so the combined z is 0 and it is converged.
grep -q '"shorter_anneal": {"combined_z": 0, "converged": true' report3/summary.json \
    || fail "a ladder against itself is not converged with z = 0: $(grep -o '"shorter_anneal": {[^}]*' report3/summary.json)"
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

echo "compare_inputs: $passed bad inputs rejected, $failed failed"
[ $failed -eq 0 ]
