#!/usr/bin/env bash
# Builds and runs the test suite: release build, every test except the `long` label (unit,
# verification, validation, bad-input corpus), then the unit and verification tests again
# under AddressSanitizer and UndefinedBehaviorSanitizer (debug preset), then the case-loader
# fuzz target for a bounded time (fuzz preset: clang 14 with libFuzzer, ASan and UBSan;
# installed here if missing).
# Expects tools/setup.sh to have run. FUZZ_SECONDS (default 60) sets the fuzzing time.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release

cmake --preset debug >/dev/null
cmake --build --preset debug -j "$jobs"
ctest --preset debug  # its filter: the unit and verification labels

# Fuzz the XML case loader from the seed corpus (the committed cases and the bad-input corpus):
# a crash, a hang (> 10 s on one input), a sanitizer report or an error that is not one line
# fails the suite.
fuzz_pkgs=(clang-14 libclang-rt-14-dev libomp-14-dev)
fuzz_missing=()
for p in "${fuzz_pkgs[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || fuzz_missing+=("$p"); done
if [ ${#fuzz_missing[@]} -gt 0 ]; then
  SUDO=""; if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "test: installing ${fuzz_missing[*]} for the fuzz target"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${fuzz_missing[@]}"
fi
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs"
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
cp xml_cases/*.xml tests/bad_input/cases/*.xml "$corpus"/
root=$(pwd)
# A failing input is kept as build/fuzz/crash-* (or timeout-*, leak-*) to reproduce with
# `build/fuzz/fuzz_case_reader FILE`.
(cd "$corpus" && "$root/build/fuzz/fuzz_case_reader" -max_total_time="${FUZZ_SECONDS:-60}" -timeout=10 \
   -rss_limit_mb=2048 -dict="$root/tests/fuzz/case.dict" -artifact_prefix="$root/build/fuzz/" \
   -print_final_stats=1 "$corpus" 2>&1 | tail -40)
