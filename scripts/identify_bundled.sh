#!/usr/bin/env bash
# Regenerates the planning sections (tyre, aero, chassis.yaw_inertia_kgm2) of the bundled
# config/vehicle.yaml by identifying them on its own sim: plant (codrive identify), so the
# planning model stays the one identified from the plant. Run it after changing the plant section;
# tests/identify/bundled_vehicle_test.cpp checks that it has been run.
set -euo pipefail
cd "$(dirname "$0")/.."
binary=build/apps/codrive/codrive
if [ ! -x "$binary" ]; then
  echo "identify_bundled.sh: build codrive first (bash scripts/build.sh)" >&2
  exit 1
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$binary" identify --vehicle config/vehicle.yaml --out "$out"
cp "$out/vehicle.yaml" config/vehicle.yaml
echo "identify_bundled.sh: config/vehicle.yaml updated (see the header comment); identify.json:" >&2
cat "$out/identify.json" >&2
