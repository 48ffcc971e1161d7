#!/usr/bin/env bash
# Deterministic output across the matrix: linework built with gcc and clang,
# Debug and Release (one build directory each, without tests), renders
# every golden scene with 1 and 3 threads; each output must equal golden/
# byte for byte (tests/golden.sh, which also runs `linework diff` on any
# mismatch). The gcc Release build is the one .ci/run has just made.
set -euo pipefail
cd "$(dirname "$0")/../.."
for cxx in g++ clang++; do
  for type in Debug Release; do
    if [ "$cxx" = g++ ] && [ "$type" = Release ] && [ -x build/linework ]; then
      bin=build/linework
    else
      dir=build-det/$cxx-$type
      start=$(date +%s)
      cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=$type -DCMAKE_CXX_COMPILER=$cxx -DLINEWORK_TESTS=OFF >/dev/null
      cmake --build "$dir" --target linework -j2 >"$dir.log" 2>&1 || { tail -40 "$dir.log"; exit 1; }
      echo "built $cxx $type in $(( $(date +%s) - start )) s"
      bin=$dir/linework
    fi
    echo "--- $cxx $type: golden scenes with 1 and 3 threads"
    GOLDEN_THREADS="1 3" tests/golden.sh "$bin"
  done
done
echo "determinism: gcc and clang, Debug and Release, 1 and 3 threads: all byte-identical to golden/"
