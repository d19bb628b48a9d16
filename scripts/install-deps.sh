#!/usr/bin/env bash
# Installs the Debian packages the project needs, only those missing. Safe to
# run again: with everything present it does nothing.
set -euo pipefail

packages=(
  g++ cmake make
  libeigen3-dev libbox2d-dev libnanoflann-dev
  libcli11-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  libmujoco-dev
  libopenmpi-dev openmpi-bin iproute2
  python3-matplotlib python3-numpy python3-scipy
  pybind11-dev python3-dev python3-pytest
  python3-venv python3-pip python3-setuptools python3-wheel
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
echo "installing: ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
