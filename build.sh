#!/usr/bin/env bash
# Installs what synopsis needs (Debian 12, apt, idempotent), configures and builds into build/.
#   ./build.sh        install + build (build/synopsis)
#   ./build.sh test   install + build + run the whole test suite
set -euo pipefail
cd "$(dirname "$0")"

packages=(cmake g++ pkg-config libeigen3-dev libopenimageio-dev openimageio-tools libopenexr-dev
          libembree-dev libtinyobjloader-dev libcli11-dev nlohmann-json3-dev libtbb-dev
          libcairo2-dev fonts-dejavu-core libgtest-dev libbenchmark-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"

if [ "${1:-}" = "test" ]; then
  ctest --test-dir build --output-on-failure -j "$(nproc)"
fi
