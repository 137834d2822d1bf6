#!/usr/bin/env bash
# Installs the Debian 12 packages codrive builds and runs with (run as root).
set -euo pipefail
packages=(cmake g++ make pkg-config coinor-libipopt-dev libopenblas0-serial libeigen3-dev libyaml-cpp-dev
          nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
          slurm-wlm munge parallel   # scripts/slurm_study.sh and its test (a local Slurm)
          libjs-chart.js             # codrive report: the plotting library inlined into each page
          chromium fonts-dejavu-core  # the report's test opens the page in headless Chromium
          strace                     # the test that a run reads each file once
          cyclonedds-dev cyclonedds-tools rosidl-tools python3-catkin-pkg python3-empy  # src/dds: DDS, ROS 2 msg -> IDL
          pybind11-dev python3-dev python3-pytest python3-numpy)  # the Python module (python/) and its tests
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
