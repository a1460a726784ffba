#!/usr/bin/env bash
# The test suite: about 35 minutes on 2 cores. Expects tools/setup.sh --tests to have run.
#
#  1. A clone that stands alone: the repository is cloned into an empty temporary folder, with
#     nothing beside it, and the working tree's uncommitted changes are copied in (there are
#     none in CI). There, the release build and every test but the `long` label: unit tests,
#     verification against closed-form answers, validation against experiments (dam break,
#     T-Cases 1 and 2, the hard cases), the slope study's quick mode, ParaView opening and
#     drawing the default case, README's commands, well-formed XML, resume after SIGKILL.
#     The reference data the validations read must come from the clone itself.
#  2. The unit and verification tests again under AddressSanitizer and UndefinedBehavior-
#     Sanitizer (debug preset, in place), less the twelve long runs its filter names.
#  3. The case-loader fuzz target for FUZZ_SECONDS (default 60; fuzz preset: clang 14 with
#     libFuzzer, ASan and UBSan, in place).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=$(nproc)
echo "test: the suite takes about 35 minutes on 2 cores: the release tests in a standalone clone," \
     "then the sanitizers, then ${FUZZ_SECONDS:-60} s of fuzzing"

for tool in pvbatch Xvfb clang++-14; do
  command -v "$tool" >/dev/null || { echo "test: $tool missing; run tools/setup.sh --tests first" >&2; exit 2; }
done

stage=$(mktemp -d "${TMPDIR:-/tmp}/talus_clone.XXXXXX")  # holds the clone and nothing else
scratch=$(mktemp -d)
keep_stage=1
trap 'rm -rf "$scratch"; if [ $keep_stage = 0 ]; then rm -rf "$stage"; else echo "test: the clone is kept in $stage"; fi' EXIT

# 1. The standalone clone.
if git rev-parse --git-dir >/dev/null 2>&1; then
  git -c advice.detachedHead=false clone --quiet "$root" "$stage/talus"
  clone=$stage/talus
  git -C "$clone" -c advice.detachedHead=false checkout --quiet --detach "$(git rev-parse HEAD)"
  # The working tree's uncommitted changes: tracked files as a patch, untracked ones copied.
  git diff --binary HEAD > "$scratch/uncommitted.patch"
  if [ -s "$scratch/uncommitted.patch" ]; then
    git -C "$clone" apply --binary "$scratch/uncommitted.patch"
    echo "test: the clone carries the working tree's uncommitted changes"
  fi
  git ls-files --others --exclude-standard -z | xargs -0 -r cp --parents -t "$clone"
else
  echo "test: $root is not a git repository; nothing to clone" >&2
  exit 2
fi
if [ "$(ls -A "$stage")" != talus ]; then
  echo "test: the clone's folder $stage holds more than the clone" >&2
  exit 1
fi
echo "test: release build and tests in the clone $clone"
(cd "$clone" && cmake --preset release >/dev/null && cmake --build --preset release -j "$jobs" &&
   ctest --preset release)
# The frames the ParaView client test rendered, kept beside this checkout's builds.
mkdir -p build/test_frames
cp "$clone"/build/release/tests/paraview_client/*.png build/test_frames/ 2>/dev/null &&
  echo "test: the ParaView frames are in build/test_frames/"

# 2. The sanitizers, in place.
cmake --preset debug >/dev/null
cmake --build --preset debug -j "$jobs"
ctest --preset debug  # its filter: the unit and verification labels

# 3. Fuzz the XML case loader from the seed corpus (the committed cases and the bad-input corpus):
# a crash, a hang (> 10 s on one input), a sanitizer report or an error that is not one line
# fails the suite.
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs"
corpus=$scratch/corpus
mkdir "$corpus"
cp xml_cases/*.xml tests/bad_input/cases/*.xml "$corpus"/
# A failing input is kept as build/fuzz/crash-* (or timeout-*, leak-*) to reproduce with
# `build/fuzz/fuzz_case_reader FILE`.
(cd "$corpus" && "$root/build/fuzz/fuzz_case_reader" -max_total_time="${FUZZ_SECONDS:-60}" -timeout=10 \
   -rss_limit_mb=2048 -dict="$root/tests/fuzz/case.dict" -artifact_prefix="$root/build/fuzz/" \
   -print_final_stats=1 "$corpus" 2>&1 | tail -40)
keep_stage=0
