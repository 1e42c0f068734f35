#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The interacting-fluid FDR tests (tests/physics/fdr_fluid_test.cpp) with 4x the realisations of
# the CTest run (160 instead of 40): T_eff/T by the mobility and ISF routes to ~6%, and the
# negative controls.
#   tools/validation/fluid_fdr.sh [build-dir]        (about 12 minutes on one core)
set -euo pipefail
build=${1:-build}
GRANTHERM_FLUID_REALISATIONS=${REALISATIONS:-160} "$build/tests/physics_tests" --gtest_filter='InteractingFluid.*'
