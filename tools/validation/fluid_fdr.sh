#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The interacting-fluid FDR tests (tests/physics/fdr_fluid_test.cpp) with 8x the realisations of
# the CTest run: T_eff/T by the mobility and ISF routes to ~4%, and the negative controls.
#   tools/validation/fluid_fdr.sh [build-dir]        (about 6 minutes on 2 cores)
set -euo pipefail
build=${1:-build}
GRANTHERM_FLUID_REALISATIONS=${REALISATIONS:-96} "$build/tests/physics_tests" --gtest_filter='InteractingFluid.*'
