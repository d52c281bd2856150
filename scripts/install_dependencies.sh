#!/usr/bin/env bash
# Installs, with apt-get, the Debian packages this project builds with that are
# not installed yet. Usage: scripts/install_dependencies.sh [extra packages...]
set -euo pipefail
packages=(cmake g++ make libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev
          libtbb-dev libcgal-demo libpng-dev libgtest-dev gnuplot-nox
          clang libclang-rt-14-dev clang-format "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
