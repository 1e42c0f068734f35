#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every program explains itself: --help exits 0 with a usage line and lists --help and --version;
# --version prints "<program> <version>", the version that goes into the output files (read back
# from a shear_md output's code_version); defaults print as written (0.3, 5e-05: no runs of ten
# digits); the option-table programs list their command-line options (--scene, --out, --resume).
#   help_version.sh <work-dir> <program>...
set -u
work=$1
shift
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failed=0
fail() { echo "FAIL $*"; failed=$((failed + 1)); }
shear=""
for exe in "$@"; do [ "$(basename "$exe")" = shear_md ] && shear=$exe; done
[ -n "$shear" ] || { echo "FAIL: no shear_md among the programs"; exit 1; }
"$shear" --particles.count 64 --packing.phi 0.3 --contact.friction 0 --run.stages prepare --out v.h5 > /dev/null \
    || { echo "FAIL: shear_md run for the code version failed"; exit 1; }
written=$(h5dump -a /code_version v.h5 | sed -n 's/.*(0): "\(.*\)".*/\1/p')
[ -n "$written" ] || { echo "FAIL: no code_version in the output"; exit 1; }
for exe in "$@"; do
    name=$(basename "$exe")
    out=$("$exe" --version 2>&1); code=$?
    [ $code -eq 0 ] || fail "$name --version: exit code $code"
    [ "$out" = "$name $written" ] || fail "$name --version printed '$out', expected '$name $written'"
    "$exe" --help > help.txt 2>&1; code=$?
    [ $code -eq 0 ] || fail "$name --help: exit code $code"
    grep -q '^usage: ' help.txt || fail "$name --help has no usage line"
    grep -q -- '--version' help.txt || fail "$name --help does not list --version"
    grep -qE -- '--help|-h' help.txt || fail "$name --help does not list --help"
    long=$(grep -oE '[0-9]{10,}' help.txt | head -3 | tr '\n' ' ')
    [ -z "$long" ] || fail "$name --help prints numbers not as written: $long"
    case $name in
    shear_md|edwards_anneal|replica_exchange)
        for o in --scene --out --resume; do grep -q -- "$o" help.txt || fail "$name --help does not list $o"; done ;;
    esac
done
echo "help/version: $# programs, $failed failures"
[ $failed -eq 0 ]
