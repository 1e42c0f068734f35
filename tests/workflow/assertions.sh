# SPDX-License-Identifier: MIT
# The assertion helper of the workflow tests (sourced): check NAME COMMAND... runs one assertion
# and prints "ok - NAME" or "FAIL - NAME", counting both in $pass and $fail.
pass=0
fail=0
check() {
    local name=$1
    shift
    if "$@"; then echo "ok - $name"; pass=$((pass + 1)); else echo "FAIL - $name"; fail=$((fail + 1)); fi
}
