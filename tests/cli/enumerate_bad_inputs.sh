#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# enumerate_stationary bad inputs: a clear message on stderr, exit code 2, and no output file
# (neither the .h5 nor the .txt, nor their temporaries).
set -u
exe="$1"
dir="$2"
rm -rf "$dir" && mkdir -p "$dir"
fail=0
check() { # name, expected substring, args...
    local name="$1" expect="$2"
    shift 2
    local out="$dir/$name.h5"
    "$exe" --out "$out" "$@" > "$dir/$name.stdout" 2> "$dir/$name.stderr"
    local rc=$?
    if [[ $rc -ne 2 ]]; then echo "FAIL $name: exit code $rc, expected 2"; fail=1; fi
    if ! grep -q -- "$expect" "$dir/$name.stderr"; then echo "FAIL $name: stderr lacks '$expect':"; cat "$dir/$name.stderr"; fail=1; fi
    if compgen -G "$dir/$name.*[th5]" > /dev/null && ls "$dir/$name".{h5,txt,h5.tmp,txt.tmp} 2>/dev/null | grep -q .; then
        echo "FAIL $name: output left behind"; ls "$dir"; fail=1
    fi
}
check zero_searches "enumerate.searches" --enumerate.searches 0
check box_below_diameter "overlap its own image" --system.large-count 1 --system.small-count 0 --system.phi 0.6
check dilute_no_contacts "no jammed stationary point" --system.phi 0.01 --enumerate.searches 20 --enumerate.raw-fraction 1
check bad_phi "system.phi" --system.phi 1.5
check bad_ratio "system.size-ratio" --system.size-ratio 0
check unknown_key "unrecognised" --system.colour red
exit $fail
