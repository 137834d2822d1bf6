#!/usr/bin/env bash
# The main job: installs, builds, and runs codrive on the bundled default track and vehicle.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
./build/apps/codrive/codrive compare --out out/default
