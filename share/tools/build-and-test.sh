#!/usr/bin/env bash
# README command 2 (and CI): install what is missing, build with warnings as errors, run the
# GoogleTest suite through ctest, then the sanitizer job (clang, ASan + UBSan: the fast tests
# and the fuzzer's deterministic run).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash share/tools/install-dependencies.sh --tests
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTSUCHI_WERROR=ON -DTSUCHI_BUILD_TESTS=ON
cmake --build build -j "$(nproc)"
ctest --test-dir build --output-on-failure -j "$(nproc)"
bash share/tools/sanitize-and-fuzz.sh
