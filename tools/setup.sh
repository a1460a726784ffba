#!/usr/bin/env bash
# Installs what Talus needs on Debian/Ubuntu (only what is missing). Safe to run again.
#   tools/setup.sh           the solver and its Python tools (talus_tools, pip install -e .),
#                            then builds the release preset
#   tools/setup.sh --tests   also what the test suite needs: ParaView and Xvfb (ParaView is
#                            tested as a client), clang 14 with libFuzzer (the fuzz stage);
#                            it builds nothing, as tools/test.sh builds what it tests
set -euo pipefail
cd "$(dirname "$0")/.."
tests=0
for a in "$@"; do
  case "$a" in
    --tests) tests=1 ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "setup: unknown option '$a' (expected --tests)" >&2; exit 2 ;;
  esac
done

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

PKGS=(cmake ninja-build g++ git libeigen3-dev libhdf5-dev libtinyxml2-dev libexpat1-dev libgtest-dev
      nlohmann-json3-dev python3 python3-pip)
if [ $tests = 1 ]; then
  PKGS+=(paraview xvfb clang-14 libclang-rt-14-dev libomp-14-dev)
fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi

# Python tools: the package talus_tools (tools/talus_tools, pyproject.toml) installed in place,
# with numpy, h5py and matplotlib; again if the one installed is another checkout's.
here=$(pwd)
installed=$(cd / && python3 -c "import numpy, h5py, matplotlib, talus_tools; print(talus_tools.__file__)" 2>/dev/null || true)
if [ "$installed" != "$here/tools/talus_tools/__init__.py" ]; then
  echo "setup: installing the Python tools (pip install -e .: talus_tools, numpy, h5py, matplotlib)"
  python3 -m pip install --quiet -e "$here" 2>/dev/null ||
    python3 -m pip install --quiet --break-system-packages -e "$here" ||
    echo "setup: warning: pip could not install talus_tools; tools/ scripts and the tests still" \
         "work (they find it beside them, CTest sets PYTHONPATH=tools); for bench/ scripts" \
         "set PYTHONPATH=$here/tools" >&2
fi

if [ $tests = 1 ]; then
  # tools/test.sh builds what it tests (the release build in its clone, debug and fuzz here).
  echo "setup: installed what the tests need; tools/test.sh builds"
  exit 0
fi
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
echo "setup: built build/release/talus"
