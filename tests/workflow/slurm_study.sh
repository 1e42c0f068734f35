#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The CI study submitted through the SLURM profile (workflow/profiles/slurm) to a real
# single-node SLURM started by scripts/local-slurm: every job either ran as an sbatch job or, for
# the local rules, here; short jobs went in groups; sbatch got the rules' --time and --mem; the
# report is complete with finite numbers. Needs root (the SLURM daemons): fails, not skips,
# without it.
#   slurm_study.sh <source-dir> <build-dir> <work-dir>
set -u
src=$1
build=$2
work=$3
cd "$src" || exit 1
. tests/workflow/assertions.sh
if [ "$(id -u)" -ne 0 ]; then
    echo "FAIL - the SLURM test needs root: scripts/local-slurm runs munged, slurmctld and slurmd as root (CI runs as root)"
    exit 1
fi
command -v snakemake > /dev/null && command -v sbatch > /dev/null \
    || { echo "FAIL - snakemake or slurm-wlm is not installed (scripts/install-deps installs them)"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || exit 1
cluster=$work/slurm
export SLURM_PORT=${SLURM_PORT:-16827}     # not the default ports, so a developer's cluster can keep running
scripts/local-slurm start "$cluster" > "$work/slurm-start.log" 2>&1
started=$?
check "scripts/local-slurm starts slurmctld, slurmd and munged ($(tail -1 "$work/slurm-start.log"))" [ "$started" -eq 0 ]
[ "$started" -eq 0 ] || { cat "$work/slurm-start.log"; finish; }
trap 'scripts/local-slurm stop "$cluster"' EXIT
export SLURM_CONF=$cluster/slurm.conf
export USER=${USER:-root}

start=$(date +%s)
timeout 600 snakemake --profile workflow/profiles/slurm --configfile data/studies/ci.yaml \
    --config "results=$work/results" "build=$build" > "$work/run.log" 2>&1
rc=$?
check "the CI study runs through the SLURM profile (exit code 0; log $work/run.log)" [ "$rc" -eq 0 ]
[ "$rc" -eq 0 ] || tail -n 40 "$work/run.log"
echo "# CI study on the local SLURM: $(( $(date +%s) - start )) s"

ids=$(grep -o "external jobid '[0-9]*'" "$work/run.log" | grep -o '[0-9]\+' | sort -u)
groups=$(grep -c "Submitted group job" "$work/run.log")
check "jobs went to SLURM ($(echo $ids | wc -w) sbatch jobs, $groups of them groups of short jobs)" '[ -n "$ids" ] && [ "$groups" -ge 1 ]'
completed=0 limits=0
for id in $ids; do
    info=$(scontrol show job "$id" 2> /dev/null)
    echo "$info" | grep -q "JobState=COMPLETED" && completed=$((completed + 1))
    # the rules' runtime [min] and mem_mb arrive as the job's limits
    echo "$info" | grep -Eq "TimeLimit=([0-9]+-)?[0-9]{2}:[0-9]{2}:[0-9]{2}" && echo "$info" | grep -Eq "MinMemory(Node|CPU)=[0-9]+M" && limits=$((limits + 1))
done
n=$(echo $ids | wc -w)
check "every sbatch job COMPLETED ($completed of $n)" [ "$completed" -eq "$n" ]
check "every sbatch job carries a --time and --mem from the rules' resources ($limits of $n)" [ "$limits" -eq "$n" ]
# Without grouping, each job is its own sbatch with the rule's runtime and mem_mb: rerun two runs so.
# (a probe run: deleting an unperturbed run would rerun its probe twins too, which take its pressure)
rm -f "$work/results/shear/frictional/phi0.6623/r1e-2/F0.03_s1.h5" "$work/results/emulsion/anneal_ladder_s1.h5"
timeout 300 snakemake --profile workflow/profiles/slurm --configfile data/studies/ci.yaml \
    --config "results=$work/results" "build=$build" group_below_minutes=-1 > "$work/single.log" 2>&1
check "two deleted runs rerun as single sbatch jobs (exit code 0; log $work/single.log)" [ $? -eq 0 ]
singles=$(grep -o "Submitted job [0-9]* with external jobid '[0-9]*'" "$work/single.log" | grep -o "'[0-9]*'" | tr -d "'")
requests=$(awk '/^rule (shear|anneal):/ { on = 1 } on && /resources:/ { match($0, /runtime=[0-9]+/); r = substr($0, RSTART + 8, RLENGTH - 8); match($0, /mem_mb=[0-9]+/); m = substr($0, RSTART + 7, RLENGTH - 7); print r "min/" m "M"; on = 0 }' "$work/single.log" | sort | tr '\n' ' ')
granted=$(for id in $singles; do scontrol show job "$id" | awk '{ for (i = 1; i <= NF; ++i) { if ($i ~ /^TimeLimit=/) { split(substr($i, 11), t, ":"); tl = t[1] * 60 + t[2] } if ($i ~ /^MinMemoryNode=/) mem = substr($i, 15) } } END { print tl "min/" mem }'; done | sort | tr '\n' ' ')
check "their sbatch limits are the rules' requests (requested: $requests; SLURM: $granted)" '[ -n "$singles" ] && [ "$requests" = "$granted" ] && [ "$(echo $singles | wc -w)" -eq 2 ]'

table=$work/results/report/table.tsv
rows=$(($(wc -l < "$table" 2> /dev/null || echo 1) - 1))
# NaN only where the source says why (flow_curves' not_measured_because on the fit's group)
nonfinite=0
while IFS=$'\t' read -r quantity friction phi rate species value error unit source; do
    object=${source#*:}
    h5dump -A -g "${object%/*}" "${source%%:*}" 2> /dev/null | grep -q not_measured_because || nonfinite=$((nonfinite + 1))
done < <(awk -F'\t' 'NR > 1 && ($6 !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ || $7 !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/)' "$table" 2> /dev/null)
check "the report's table holds $rows fitted numbers, finite or saying why not ($nonfinite not)" '[ "$rows" -ge 80 ] && [ "$nonfinite" -eq 0 ]'
check "16 figures drawn" [ "$(ls "$work"/results/report/*.png 2> /dev/null | wc -l)" -eq 16 ]
finish
