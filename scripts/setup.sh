#!/usr/bin/env bash
# Installs every Debian package MALT-RT needs. Idempotent and non-interactive:
# packages already present are skipped, so a second run is a no-op.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  dpkg-dev file   # cpack's Debian packages: dpkg-shlibdeps, and file to find the ELF files
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev liblcm-dev liblcm-bin libboost-math-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  can-utils libsocketcan-dev
  qemu-system-x86 linux-image-amd64 busybox-static cpio kmod
  gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi libstdc++-arm-none-eabi-newlib
  crossbuild-essential-arm64 qemu-user qemu-system-arm
  python3 python3-matplotlib gnuplot-nox
  libomp-dev
  liggghts openmpi-bin
  clang
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
