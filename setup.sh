#!/usr/bin/env bash
# tras-workbench setup: installs the Debian 12 packages the project needs (only the missing
# ones; non-interactive; needs root or sudo for that), then configures and builds (Release)
# into build/. Then, optionally:
#   ./setup.sh --run    run the main job: the default tuning campaign (the paper reproduced)
#   ./setup.sh --test   run the whole test suite (ctest)
#   ./setup.sh --install  install tras, the runtime headers/libraries and tras-runtime.pc into
#                         ${TRAS_PREFIX:-/usr/local} (cmake --install; tras on the PATH)
set -euo pipefail
cd "$(dirname "$0")"

mode="${1:-}"
case "$mode" in
  ""|--run|--test|--install) ;;
  -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
  *) echo "setup.sh: unknown option '$mode' (expected --run, --test or --install)" >&2; exit 2 ;;
esac

# Exactly what the build and the tests use (see README "Dependencies").
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libceres-dev libnlopt-cxx-dev libnlopt-dev libsundials-dev libtbb-dev
  liblapack-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libmatio-dev zlib1g-dev
  libgtest-dev libbenchmark-dev gnuplot-nox:gnuplot
  libpagmo-dev libopenmpi-dev openmpi-bin libxsimd-dev
)
# Only the test suite needs these (exported .m/.mat loaded in Octave; the HTML report opened in
# headless Chromium); the tests skip with a message where they are absent.
if [ "$mode" = "--test" ]; then
  packages+=(octave:octave-cli octave-control chromium:chromium)
fi
missing=()
for entry in "${packages[@]}"; do
  p="${entry%%:*}" cmd="${entry#*:}"   # "package:command": any package providing the command will do
  if [ "$cmd" != "$entry" ] && command -v "$cmd" >/dev/null 2>&1; then continue; fi
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup.sh: installing ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"

case "$mode" in
  --run) ./build/tras tune scenarios/campaigns/paper.yaml ;;
  --test) ctest --test-dir build --output-on-failure -j"$jobs" ;;
  --install) cmake --install build --prefix "${TRAS_PREFIX:-/usr/local}" ;;
esac
