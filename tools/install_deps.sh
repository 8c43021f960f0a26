#!/usr/bin/env bash
# Installs every Debian package in tools/debian-packages.txt. Idempotent: does nothing when all
# are installed; runs `apt-get update` only when a package is missing and the package lists are
# absent or the first install attempt fails.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mapfile -t pkgs < <(grep -v -E '^\s*(#|$)' "$here/debian-packages.txt" | awk '{print $1}')

missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#pkgs[@]} Debian packages installed"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
echo "deps: installing ${#missing[@]} missing packages: ${missing[*]}"
if ! ls /var/lib/apt/lists/*_Packages >/dev/null 2>&1; then
  $SUDO apt-get update -q
fi
if ! $SUDO apt-get install -y -q "${missing[@]}"; then
  echo "deps: install failed; refreshing the package lists and trying again"
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q "${missing[@]}"
fi
