#!/usr/bin/env bash
# Installs the Debian 12 packages mintime needs, only those that are missing.
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev libboost-dev libnlopt-cxx-dev nlohmann-json3-dev libcli11-dev liburdfdom-dev libyaml-cpp-dev
  libgtest-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "installing missing Debian packages: ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
