#!/usr/bin/env bash
# Installs what synopsis needs (Debian 12, apt, idempotent), configures and builds.
#   ./build.sh               install + Release build (build/synopsis)
#   ./build.sh test          install + Release build + the whole test suite
#   ./build.sh sanitize      the test suite built with clang under ASan + UBSan (build-sanitize/)
#   ./build.sh fuzz SECONDS  every fuzz target for SECONDS each, from the sanitizer tree; "ci"
#                            instead of SECONDS: a fixed number of runs from seed 1 (fuzz/run.sh)
#   ./build.sh tsan          the threaded tests under ThreadSanitizer (build-tsan/)
set -euo pipefail
cd "$(dirname "$0")"
mode="${1:-build}"

packages=(cmake g++ pkg-config libeigen3-dev libopenimageio-dev openimageio-tools libopenexr-dev
          libembree-dev libtinyobjloader-dev libcli11-dev nlohmann-json3-dev libtbb-dev
          libcairo2-dev fonts-dejavu-core libgtest-dev libbenchmark-dev
          pybind11-dev python3-dev python3-numpy python3-pytest)
case "$mode" in sanitize|fuzz|tsan) packages+=(clang libclang-rt-14-dev) ;; esac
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

jobs="$(nproc)"
# A clang tree for the sanitizers: optimised enough to run the suite in minutes, line tables for
# the reports' stacks, Eigen's and the standard library's own asserts on (no NDEBUG).
clang_tree() {
  cmake -S . -B "$1" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
        -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only" -DSYNOPSIS_BUILD_BENCHMARKS=OFF "${@:2}" >/dev/null
  cmake --build "$1" -j "$jobs"
}

case "$mode" in
  build|test)
    # The Python module is built for Debian's interpreter, the one apt installs numpy and pytest for.
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
    cmake --build build -j "$jobs"
    if [ "$mode" = test ]; then ctest --test-dir build --output-on-failure -j "$jobs"; fi
    ;;
  sanitize)
    clang_tree build-sanitize -DSYNOPSIS_SANITIZE=ON -DSYNOPSIS_FUZZ=ON
    # The flag-by-style walk (Requests.*) runs the binary ~140 times; it checks the front's
    # contract, which the Release run covers, and would double this run's time. The signal tests
    # (Interrupt.*) time a process being killed, and the restart study (RankingStability.Restarts*)
    # repeats one solve many times: the Release run covers both, and under ASan they took 170 s.
    # The batch runs (Batch.*, BatchRun.*) and the golden pictures (Golden.*) render whole
    # libraries and pages through code the other renderer tests reach too: 244 s under ASan, so
    # they run in the Release suite only, which keeps CI well inside its time.
    ctest --test-dir build-sanitize --output-on-failure -j "$jobs" \
          -E '^(Requests\.|Interrupt\.|RankingStability\.RestartsThatReach|Batch\.|BatchRun\.|Golden\.)'
    ;;
  fuzz)
    clang_tree build-sanitize -DSYNOPSIS_SANITIZE=ON -DSYNOPSIS_FUZZ=ON
    fuzz/run.sh build-sanitize "${2:?seconds per target, or ci}"
    ;;
  tsan)
    clang_tree build-tsan -DSYNOPSIS_TSAN=ON
    # What runs on threads: parallel_for and everything on it, the renderer's tiles, batch --jobs.
    ctest --test-dir build-tsan --output-on-failure -j "$jobs" \
          -R 'Parallel|Thread|Threads|Determinism|JobCount|Batch|Smacof|Affinity|Render|Strobe'
    ;;
  *)
    echo "usage: ./build.sh [test | sanitize | fuzz SECONDS|ci | tsan]" >&2
    exit 2
    ;;
esac
