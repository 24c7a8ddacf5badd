#!/usr/bin/env bash
# Installs the Debian 12 packages periship needs, only those missing (no downloads beyond apt).
set -euo pipefail
packages=(build-essential cmake pkg-config libomp-dev libyaml-cpp-dev nlohmann-json3-dev libhdf5-dev libeigen3-dev
          libbullet-dev libbullet-extras-dev libcgal-dev libcli11-dev libgtest-dev googletest libbenchmark-dev
          python3-matplotlib python3-h5py python3-numpy python3-yaml python3-pil openmpi-bin)
# ParaView's Python, for the one test that opens results.xdmf in ParaView (skipped without it):
# about 0.9 GB, so only when asked for.
if [ "${PERISHIP_WITH_PARAVIEW:-0}" = 1 ]; then packages+=(python3-paraview); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
