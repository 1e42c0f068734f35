#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The workflow tests' check helper must fail on a false second condition of a compound assertion
# and on a false command, and pass only when every part holds.
set -u
. "$(dirname "$0")/assertions.sh"
check "compound, second part false (must FAIL)" '[ 1 -eq 1 ] && [ 1 -eq 2 ]'
check "compound, first part false (must FAIL)" '[ 1 -eq 2 ] && [ 1 -eq 1 ]'
check "command with arguments, false (must FAIL)" [ 1 -eq 2 ]
check "compound, both true" '[ 1 -eq 1 ] && [ 2 -eq 2 ]'
check "command with arguments, true" [ 3 -ge 2 ]
x="a b"
check "variables expand when checked" '[ "$x" = "a b" ]'
echo "$pass passed, $fail failed (expected 3 passed, 3 failed)"
[ "$pass" -eq 3 ] && [ "$fail" -eq 3 ]
