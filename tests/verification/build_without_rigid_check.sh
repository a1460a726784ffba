#!/bin/bash
# A build without the rigid module holds no rigid-body code (docs/design.md, "Where the code
# differs from the picture"): configures and builds `talus` with TALUS_MODULES="fluid;soil" in
# BUILD_DIR (default build/norigid, incremental), then checks that
#   - `talus modules` lists neither rigid/bodies nor <rock>;
#   - nm finds no symbol of namespace talus::rigid in the executable (with the rigid module
#     built in there are some 45: the laws, the module);
#   - the bad-input corpus passes against it, the <rock> cases refused as a type this build
#     does not know, with one line and exit 2.
# usage: build_without_rigid_check.sh SOURCE_DIR [BUILD_DIR]
set -euo pipefail
src=$1
bld=${2:-$src/build/norigid}
cmake -S "$src" -B "$bld" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTALUS_MODULES="fluid;soil" \
  -DTALUS_BUILD_TESTS=OFF > /dev/null
cmake --build "$bld" --target talus > /dev/null
exe=$bld/talus
fail=0
mods=$("$exe" modules)
if grep -q "rigid\|<rock>" <<< "$mods"; then echo "FAIL talus modules lists rigid: $mods"; fail=1;
else echo "PASS talus modules: $(tr '\n' ' ' <<< "$mods")"; fi
n=$(nm -C "$exe" | grep -c 'talus::rigid::' || true)
if [ "$n" -ne 0 ]; then echo "FAIL $n symbols of talus::rigid in $exe"; fail=1;
else echo "PASS no symbol of talus::rigid in $exe"; fi
if python3 "$src/tests/bad_input/run_bad_cases.py" "$exe" "$src/tests/bad_input/cases" > "$bld/bad_input.log"; then
  echo "PASS bad-input corpus: $(tail -1 "$bld/bad_input.log")"
else echo "FAIL bad-input corpus: $(grep FAIL "$bld/bad_input.log" | head -3)"; fail=1; fi
exit $fail
