#!/usr/bin/env bash
# Installs the Debian 12 packages this project needs, only those that are missing.
# Non-interactive; waits for the dpkg lock instead of failing when another apt is running.
# Usage: scripts/deps.sh [build|test|fuzz]   (test adds Xvfb, xdotool, ImageMagick, xprop,
# OpenJDK 17 (the .pde tests compare with what Java prints) and
# Xlib's headers (the close-button helper) for the window tests; fuzz adds clang and its
# libFuzzer runtime)
set -euo pipefail

want=(build-essential cmake pkg-config
      libglfw3-dev libglm-dev libosmesa6-dev libegl-dev libegl-mesa0 libpng-dev libgtest-dev
      libfreetype-dev fonts-dejavu-core)
case "${1:-build}" in
  test) want+=(xvfb xauth xdotool imagemagick x11-utils libx11-dev openjdk-17-jdk-headless) ;;
  fuzz) want+=(clang libclang-rt-14-dev) ;;
esac

missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null; then sudo="sudo"; else
    echo "deps: need root to install: ${missing[*]} (run as root, or install sudo)" >&2; exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
lock=(-o DPkg::Lock::Timeout=600)
$sudo apt-get "${lock[@]}" update -q >/dev/null || echo "deps: apt-get update failed; trying the install anyway" >&2
$sudo apt-get "${lock[@]}" install -y -q --no-install-recommends "${missing[@]}" >/dev/null
echo "deps: done" >&2
