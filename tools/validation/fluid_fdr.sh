#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The interacting-fluid FDR validation twins (tests/validation/fluid_fdr_validation_test.cpp,
# CTest label validation): 960 realisations at rest and 640 gently sheared, T_eff/T by the
# mobility and ISF routes to <= 3%, bounded at 3 sigma.
#   tools/validation/fluid_fdr.sh [build-dir]        (about 20 minutes on one free core)
set -euo pipefail
build=${1:-build-ci}
"$build/tests/validation_tests" --gtest_filter='InteractingFluidValidation.*'
