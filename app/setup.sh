#!/usr/bin/env bash
# ptnav set-up: installs what is missing (Debian packages, npm packages), builds, then runs
#   bash app/setup.sh demo   -> builds the release preset and runs `ptnav demo` (simulation, built-in scenario, viewer page)
#   bash app/setup.sh test   -> what CI runs: the release suite; the unit tests under ASan+UBSan; the threaded
#                               tests under TSan; each fuzz target for PTNAV_FUZZ_SECONDS (60) s
#                               (stage times are printed at the end)
#   bash app/setup.sh deps   -> only installs dependencies
#   bash app/setup.sh link   -> only puts the built `ptnav` on the PATH
#   bash app/setup.sh asan-all -> every gtest, the fuzz replays and the CLI tests under ASan+UBSan (about 30 min more)
# demo and test also put `ptnav` on the PATH (symlink /usr/local/bin/ptnav, see link_ptnav; PTNAV_LINK overrides the path).
# Idempotent: when everything is present it only checks (dpkg-query) and rebuilds incrementally.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
mode="${1:-demo}"; shift || true

# The Debian packages ptnav builds and runs with, plus the browser, the plotting tool and python3-jsonschema
# (tests/readme/first_scenario_test.py validates the walk-through's report with it).
PKGS=(build-essential cmake ninja-build pkg-config libeigen3-dev liboctomap-dev libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libbullet-dev libbullet-extras-dev
  libassimp-dev liburdfdom-dev libyaml-cpp-dev nlohmann-json3-dev libprotobuf-dev protobuf-compiler
  libflatbuffers-dev flatbuffers-compiler liblz4-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  libspdlog-dev libfmt-dev libpng-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libopengl-dev libgl-dev
  libgles-dev libosmesa6-dev mesa-utils libcivetweb-dev civetweb chromium gnuplot-nox python3-jsonschema
  clang-14 libclang-rt-14-dev)  # clang + libFuzzer for the fuzz preset (tests/fuzz)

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

# Puts `ptnav` on the PATH: a symlink /usr/local/bin/ptnav -> build/release/app/ptnav. The binary finds
# its assets, configuration and web page through the source directory compiled into it, so the link
# works from any directory. A link or file there that is not ours is left alone (and said so).
link_ptnav() {
  local bin="$here/build/release/app/ptnav" link="${PTNAV_LINK:-/usr/local/bin/ptnav}"
  if [ -L "$link" ] || [ ! -e "$link" ]; then
    if ln -sfn "$bin" "$link" 2>/dev/null; then
      echo "[setup] ptnav is on the PATH: $link -> $bin"
    else
      echo "[setup] could not write $link; run ptnav as $bin"
    fi
  else
    echo "[setup] $link exists and is not a symlink, left alone; run ptnav as $bin"
  fi
}

build() {  # build PRESET [targets...]
  local preset="$1"; shift
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" "$@"
}

case "$mode" in
  deps) install_deps ;;
  link) link_ptnav ;;
  demo)
    install_deps
    build release --target ptnav
    link_ptnav
    exec ./build/release/app/ptnav demo "$@"
    ;;
  test)
    install_deps
    timings=()
    stage() {  # stage NAME COMMAND...: runs it and records its wall time
      local name="$1"; shift
      local t0=$SECONDS
      "$@"
      timings+=("$(printf '%-34s %4d s' "$name" $((SECONDS - t0)))")
    }
    stage "release build" build release
    link_ptnav
    echo "[setup] running the test suite (release)"
    stage "release tests" ctest --preset release "$@"
    # CI (2 cores, well inside 45 min): the unit tests (label asan) under ASan+UBSan. The whole
    # suite under ASan+UBSan (every gtest, the fuzz replays and the asan-built ptnav behind the CLI
    # tests) is `bash app/setup.sh asan-all`: it adds about half an hour on 2 cores.
    echo "[setup] the unit tests under ASan+UBSan (asan preset, label asan; the whole suite: bash app/setup.sh asan-all)"
    stage "asan build" build asan --target asan_unit_tests
    stage "asan tests" ctest --preset asan -L asan "$@"
    echo "[setup] the threaded tests under ThreadSanitizer (tsan preset, label tsan)"
    stage "tsan build" build tsan
    stage "tsan tests" ctest --preset tsan "$@"
    echo "[setup] fuzzing each target for ${PTNAV_FUZZ_SECONDS:-60} s (fuzz preset, clang + libFuzzer)"
    cmake --preset fuzz -DPTNAV_FUZZ_SECONDS="${PTNAV_FUZZ_SECONDS:-60}" >/dev/null
    stage "fuzz build" cmake --build --preset fuzz
    stage "fuzz runs" ctest --preset fuzz
    echo "[setup] stage times:"
    printf '  %s\n' "${timings[@]}"
    ;;
  asan-all)
    install_deps
    echo "[setup] every gtest and fuzz replay under ASan+UBSan (asan preset; browser tests excluded, see tests/CMakeLists.txt)"
    build asan --target sanitized_tests
    ctest --preset asan "$@"
    ;;
  *) echo "usage: bash app/setup.sh demo|test|deps|link|asan-all" >&2; exit 2 ;;
esac
