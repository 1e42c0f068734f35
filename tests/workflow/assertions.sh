# SPDX-License-Identifier: MIT
# The assertion helper of the workflow tests (sourced): check NAME CONDITION runs one assertion
# and prints "ok - NAME" or "FAIL - NAME", counting both in $pass and $fail.
#   check NAME 'cond1 && cond2'   one argument: evaluated as a whole (compound conditions count)
#   check NAME cmd arg...         several arguments: run as one command
# (Written `check NAME [ a ] && [ b ]`, the shell would run `[ b ]` outside check and ignore it:
# quote compound conditions. tests/workflow/assertions_selftest.sh checks both forms.)
pass=0
fail=0
check() {
    local name=$1
    shift
    local passed_
    if [ $# -eq 1 ]; then
        eval "$1" && passed_=1 || passed_=0
    else
        "$@" && passed_=1 || passed_=0
    fi
    if [ "$passed_" -eq 1 ]; then echo "ok - $name"; pass=$((pass + 1)); else echo "FAIL - $name"; fail=$((fail + 1)); fi
}
# finish: the counts, and exit code 0 only when no check failed.
finish() { echo "$pass passed, $fail failed"; [ "$fail" -eq 0 ]; exit; }
# requireSnakemake: a workflow test without Snakemake fails at once, saying why.
requireSnakemake() {
    command -v snakemake > /dev/null || { echo "FAIL - snakemake is not installed (scripts/install-deps installs it)"; exit 1; }
}
