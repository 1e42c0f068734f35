#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The CMake package: install the build into a temporary prefix, configure and build a 20-line
# project outside the tree with find_package(grantherm) and grantherm::core, and run its Hertz step.
#   install_consumer.sh <build-dir> <consumer-source> <work-dir>
set -u
build=$1
source=$2
work=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" 2>&1 || fail "install failed: $(tail -5 "$work/install.log")"
for f in granthermConfig.cmake granthermConfigVersion.cmake granthermTargets.cmake; do
    [ -f "$work/prefix/lib/cmake/grantherm/$f" ] || fail "$f not installed"
done
cmake -S "$source" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" 2>&1 \
    || fail "find_package(grantherm) failed: $(tail -15 "$work/configure.log")"
cmake --build "$work/consumer" > "$work/build.log" 2>&1 || fail "the consumer does not build: $(tail -15 "$work/build.log")"
"$work/consumer/hertz_step" || fail "the consumer's Hertz step is wrong"
echo "package: installed, found, linked, and the Hertz step pushes the spheres apart"
