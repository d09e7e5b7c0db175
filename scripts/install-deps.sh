#!/usr/bin/env bash
# Installs every Debian package rotorsweep needs to build, test and plot.
# Idempotent: packages already present are skipped; uses sudo when not root.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libeigen3-dev
  libsundials-dev
  libsqlite3-dev sqlite3
  nlohmann-json3-dev
  libcli11-dev
  libvalijson-dev
  libgtest-dev libgmock-dev
  libbenchmark-dev
  gnuplot-nox
  clang-format
  clang libclang-rt-14-dev libomp-dev
  ccache
  libopenmpi-dev openmpi-bin
  slurm-wlm munge  # scripts/local-slurm.sh: the one-node cluster of the Slurm tests (issue 13)
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
