#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every program refuses an unusable --out before it starts its work: exit code 2 within seconds, a
# message naming --out and what is wrong, and nothing written. File outputs (shear_md,
# edwards_anneal, replica_exchange, enumerate_stationary, flow_curves): the output, its .tmp or its
# .checkpoint.h5 an existing directory, or a directory that does not exist. Report directories
# (compare, study_report), which replace an older report: a regular file there, or a directory
# that is not a report of theirs (it must survive untouched), or a parent that does not exist.
# (An unwritable directory cannot be made for root, which CI runs as; requireOutput checks it.)
#   unusable_out.sh <shear_md> <edwards_anneal> <replica_exchange> <enumerate_stationary> <flow_curves>
#                   <compare> <study_report> <source-dir> <work-dir>
set -u
shear=$1; anneal=$2; exchange=$3; enumerate=$4; flow=$5; compare=$6; report=$7; src=$8; work=$9
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
passed=0
failed=0
"$shear" --particles.count 64 --packing.phi 0.68 --contact.friction 0 --run.stages prepare --out prep.h5 > prep.log 2>&1 \
    || { echo "FAIL: the preparation failed (prep.log)"; exit 1; }

# refused NAME WORDS -- COMMAND...: exit 2 within 10 s, WORDS in stderr, and the work directory
# unchanged but for what the case itself made
refused() {
    local name=$1 words=$2
    shift 3
    local before after start elapsed rc
    before=$(find . | sort)
    start=$(date +%s.%N)
    timeout 60 "$@" > "$name.out" 2> "$name.err"
    rc=$?
    elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
    after=$(find . -not -name "$name.out" -not -name "$name.err" | sort)
    if [ "$rc" -eq 2 ] && grep -q -- "--out" "$name.err" && grep -q -- "$words" "$name.err" && [ "$before" = "$after" ] \
        && awk -v e="$elapsed" 'BEGIN { exit !(e < 10) }'; then
        echo "ok - $name: exit 2 in $elapsed s: $(head -c 200 "$name.err")"
        passed=$((passed + 1))
    else
        echo "FAIL - $name: exit $rc in $elapsed s, stderr: $(head -c 300 "$name.err"); written: $(diff <(echo "$before") <(echo "$after") | head -5 | tr '\n' ' ')"
        failed=$((failed + 1))
    fi
}

mkdir -p isdir.h5 tmpdir.h5.tmp ckdir.h5.checkpoint.h5
files=(
    "shear_md|$shear --particles.count 64 --packing.phi 0.68 --run.stages prepare"
    "edwards_anneal|$anneal --schedule $src/tests/cli/anneal_tree_long.ini --particles.count 64 --packing.phi 0.68"
    "replica_exchange|$exchange --packing.from prep.h5 --ladder.temperatures 1,1.1"
    "enumerate_stationary|$enumerate --system.large-count 2 --system.small-count 2 --enumerate.searches 10"
    "flow_curves|$flow a.h5 b.h5 c.h5 d.h5"
)
for entry in "${files[@]}"; do
    name=${entry%%|*}
    read -r -a command <<< "${entry#*|}"
    refused "$name-out-directory" "is a directory" -- "${command[@]}" --out isdir.h5
    refused "$name-tmp-directory" "is a directory" -- "${command[@]}" --out tmpdir.h5
    refused "$name-checkpoint-directory" "is a directory" -- "${command[@]}" --out ckdir.h5
    refused "$name-no-parent" "does not exist" -- "${command[@]}" --out missing/run.h5
done

echo "not a report" > plain_file
mkdir -p foreign foreign_tmp.tmp && echo "keep me" > foreign/data.txt && echo "keep me" > foreign_tmp.tmp/data.txt
printf 'kind\tfriction\tphi\trate\tforce\tseed\tpath\n' > manifest.tsv
reports=(
    "compare|$compare --shear a.h5 --anneal b.h5"
    "study_report|$report --study s --manifest manifest.tsv --summary runs.tsv"
)
for entry in "${reports[@]}"; do
    name=${entry%%|*}
    read -r -a command <<< "${entry#*|}"
    refused "$name-out-file" "is a file" -- "${command[@]}" --out plain_file
    refused "$name-foreign-directory" "is not a $name report" -- "${command[@]}" --out foreign
    refused "$name-foreign-tmp" "is not a $name report" -- "${command[@]}" --out foreign_tmp
    refused "$name-no-parent" "does not exist" -- "${command[@]}" --out missing/report
done
kept=$(cat foreign/data.txt foreign_tmp.tmp/data.txt plain_file | tr '\n' ' ')
if [ "$kept" = "keep me keep me not a report " ]; then echo "ok - the foreign directories and the file are untouched"; passed=$((passed + 1))
else echo "FAIL - a foreign file was changed: $kept"; failed=$((failed + 1)); fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
