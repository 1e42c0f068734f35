#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The HTML reports in a real browser (report_in_browser.py): Debian's headless Chromium opens the
# CI study's index.html (workflow.ci_study) and the paper-method/ report beside the ergodicity
# study's (workflow.ergodicity_study) at 1280x800 and finds no broken image, no console error, a
# verdict in the first screen and the first figure there or above the first table; damaged copies
# must fail. Screenshots of the first screens: <work-dir>/ci_study.png, paper_method.png.
#   report_in_browser.sh <python3 with selenium> <ci-study report> <paper-method report> <work-dir>
set -u
python=$1
ci=$2
paper=$3
work=$4
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" || exit 1
"$python" -c "import selenium" 2> /dev/null || { echo "FAIL: $python has no selenium (scripts/install-deps installs python3-selenium)"; exit 1; }
for exe in /usr/bin/chromium /usr/bin/chromedriver; do
    [ -x "$exe" ] || { echo "FAIL: no $exe (scripts/install-deps installs chromium, chromium-driver)"; exit 1; }
done
start=$(date +%s.%N)
"$python" "$here/report_in_browser.py" "$work" ci_study="$ci" paper_method="$paper"
rc=$?
echo "# report_in_browser: $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s; screenshots in $work"
exit $rc
