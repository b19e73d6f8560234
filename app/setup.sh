#!/usr/bin/env bash
# ptnav set-up: installs what is missing (Debian packages, npm packages), builds, then runs
#   bash app/setup.sh demo   -> builds the release preset and runs `ptnav demo` (simulation, built-in scenario, viewer page)
#   bash app/setup.sh test   -> builds release + asan presets and runs the whole test suite (what CI runs)
#   bash app/setup.sh deps   -> only installs dependencies
# Idempotent: when everything is present it only checks (dpkg-query) and rebuilds incrementally.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
mode="${1:-demo}"; shift || true

# The Debian packages ptnav builds and runs with, plus the browser and plotting tools.
PKGS=(build-essential cmake ninja-build pkg-config libeigen3-dev liboctomap-dev libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libbullet-dev libbullet-extras-dev
  libassimp-dev liburdfdom-dev libyaml-cpp-dev nlohmann-json3-dev libprotobuf-dev protobuf-compiler
  libflatbuffers-dev flatbuffers-compiler liblz4-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  libspdlog-dev libfmt-dev libpng-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libopengl-dev libgl-dev
  libgles-dev libosmesa6-dev mesa-utils libcivetweb-dev civetweb chromium gnuplot-nox)

install_deps() {
  local missing=()
  for p in "${PKGS[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "[setup] installing ${#missing[@]} Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "[setup] Debian packages: all ${#PKGS[@]} present"
  fi
  # Node.js with npm: the machine's own if present (it may come from another repository), else Debian's.
  if ! command -v npm >/dev/null 2>&1; then
    echo "[setup] installing Debian nodejs + npm"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nodejs npm
  fi
  if [ -f assets/web/package-lock.json ]; then
    if [ ! -d assets/web/node_modules ] || [ assets/web/package-lock.json -nt assets/web/node_modules/.package-lock.json ]; then
      echo "[setup] npm ci in assets/web"
      (cd assets/web && npm ci --no-audit --no-fund --loglevel=error)
    else
      echo "[setup] npm packages: present"
    fi
  fi
}

build() {  # build PRESET [targets...]
  local preset="$1"; shift
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" "$@"
}

case "$mode" in
  deps) install_deps ;;
  demo)
    install_deps
    build release --target ptnav
    exec ./build/release/app/ptnav demo "$@"
    ;;
  test)
    install_deps
    build release
    echo "[setup] running the test suite (release)"
    ctest --preset release "$@"
    echo "[setup] building and running the unit tests under ASan+UBSan (label 'asan': the unit tests listed in tests/CMakeLists.txt PTNAV_ASAN_TESTS)"
    build asan --target asan_unit_tests
    ctest --preset asan -L asan "$@"
    ;;
  *) echo "usage: bash app/setup.sh demo|test|deps" >&2; exit 2 ;;
esac
