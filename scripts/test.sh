#!/usr/bin/env bash
# Installs dependencies, builds gaitswarm (warnings as errors) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build=${GAITSWARM_BUILD_DIR:-build/ci}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DGAITSWARM_WERROR=ON >/dev/null
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900

# The Slurm job script on a throw-away single-node Slurm (docs/cluster.md): about 70 s, plus up
# to a minute to install slurm-wlm and munge on a new machine. Needs root; 77 = skipped.
if [ "$(id -u)" -eq 0 ]; then scripts/slurm/single-node-test.sh "$build/bin/gaitswarm" || [ $? -eq 77 ]; fi

# The fuzz tests once more, built with AddressSanitizer (with LeakSanitizer) and UBSan, so a
# crash, leak or undefined behaviour on hostile input fails CI. Only the fuzz targets are built.
asan=${GAITSWARM_ASAN_BUILD_DIR:-build/ci-asan}
cmake -S . -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGAITSWARM_SANITIZE=ON -DGAITSWARM_WERROR=ON \
  -DGAITSWARM_BUILD_BENCH=OFF >/dev/null
# (The config-loader fuzz test runs in the build above; under ASan it would need most libraries
# rebuilt, about 5 minutes of the 30 CI has: its libFuzzer target is run by hand, docs/reliability.md.)
cmake --build "$asan" -j"$(nproc)" --target gaitswarm_simspark_fuzz_tests gaitswarm_net_fuzz_tests
ctest --test-dir "$asan" -L fuzz --output-on-failure --timeout 600
