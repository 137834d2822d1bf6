#!/usr/bin/env bash
# Installs, builds and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh -DCODRIVE_BUILD_BENCH=ON
cd build && ctest --output-on-failure -j"$(nproc)" --timeout 900
