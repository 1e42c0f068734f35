#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# prepare.friction: the packing of a frictional scene made at mu = 0 is the frictionless scene's
# packing, bit for bit (at mu = 0 every tangential force is cut to exactly zero, and the normal
# forces are the same code), with an empty tangential history; the default keeps the scene's mu
# and gives another packing; the shear that follows runs with contact.friction switched on (the
# one-process prepare+shear run equals a shear at mu = 0.3 from the mu = 0 packing); bad values
# exit 2 naming the key, with no output.
#   prepare_friction.sh <shear_md> <work-dir>
set -u
exe=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
small=(--particles.count 64 --packing.phi 0.68)

"$exe" "${small[@]}" --contact.friction 0 --run.stages prepare --out frictionless.h5 > a.log || fail "frictionless preparation failed"
"$exe" "${small[@]}" --contact.friction 0.3 --prepare.friction 0 --run.stages prepare --out mu0.h5 > b.log \
    || fail "preparation at prepare.friction = 0 failed"
"$exe" "${small[@]}" --contact.friction 0.3 --run.stages prepare --out scene_mu.h5 > c.log || fail "default preparation failed"
for d in /prepared/position /prepared/box_length /packing/pressure /packing/coordination; do
    h5diff frictionless.h5 mu0.h5 "$d" "$d" > /dev/null || fail "$d of the mu = 0 preparation differs from the frictionless scene's"
done
# The tangential history, 4 numbers per pair slot (F_t and the contact radius a), has F_t = 0.
nonzero=$(h5dump -d /prepared/contact_history -y -w 0 mu0.h5 | sed -n '/DATA {/,/}/p' | tr ', ' '\n\n' \
    | grep -E '^-?[0-9.]+(e[-+]?[0-9]+)?$' | awk 'NR % 4 != 0 && $1 != 0' | wc -l)
slots=$(h5dump -d /prepared/contact_history -y -w 0 mu0.h5 | sed -n '/DATA {/,/}/p' | tr ', ' '\n\n' \
    | grep -cE '^-?[0-9.]+(e[-+]?[0-9]+)?$')
[ "$slots" -gt 0 ] || fail "no tangential history read from the mu = 0 preparation"
[ "$nonzero" -eq 0 ] || fail "the mu = 0 preparation left $nonzero non-zero tangential forces in its history"
h5diff -q frictionless.h5 scene_mu.h5 /prepared/position /prepared/position > /dev/null \
    && fail "the default (prepare.friction = contact) gave the frictionless packing: friction was off"
h5dump -g /parameters mu0.h5 | grep -q 'ATTRIBUTE "prepare.friction"' || fail "the output does not record prepare.friction"

# Friction switched on for the shear: one process (prepare at mu = 0, shear at mu = 0.3) equals a
# shear at mu = 0.3 from the mu = 0 packing, and differs from a shear at mu = 0 from it.
shear=(--shear.strain 0.004 --output.samples 10)
"$exe" "${small[@]}" --contact.friction 0.3 --prepare.friction 0 "${shear[@]}" --out both.h5 > d.log || fail "prepare+shear failed"
"$exe" "${small[@]}" --contact.friction 0.3 --run.stages shear --packing.from mu0.h5 "${shear[@]}" --out on.h5 > e.log \
    || fail "shear from the mu = 0 packing failed"
"$exe" "${small[@]}" --contact.friction 0 --run.stages shear --packing.from mu0.h5 "${shear[@]}" --out off.h5 > f.log \
    || fail "frictionless shear from the mu = 0 packing failed"
h5diff --exclude-path /error_vs_time both.h5 on.h5 /results > /dev/null || fail "the one-process shear is not the mu = 0.3 shear"
h5diff -q off.h5 on.h5 /results > /dev/null && fail "a shear at mu = 0.3 gave the frictionless results"

# Bad values: exit 2, the key named, no output.
for bad in 0.5 -1 abc 0.1x; do
    rm -f bad.h5*
    "$exe" "${small[@]}" --contact.friction 0.3 --prepare.friction "$bad" --out bad.h5 > /dev/null 2> err.txt
    code=$?
    [ $code -eq 2 ] || fail "prepare.friction = $bad: exit code $code, expected 2"
    grep -q "prepare.friction = '$bad'" err.txt || fail "prepare.friction = $bad: message lacks the key: $(cat err.txt)"
    ls bad.h5* > /dev/null 2>&1 && fail "prepare.friction = $bad: left an output file"
done
echo "prepare.friction: all checks passed"
