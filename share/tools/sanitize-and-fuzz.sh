#!/usr/bin/env bash
# The sanitizer job, run by README command 2 (and so by CI) after the release build's tests:
# the tree built with clang, AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's
# coverage (-O1 -g, assertions on), then the tests labelled fast and the fuzzer's
# deterministic run (docs/user-guide.md, "Sanitizers and the fuzzer").
set -euo pipefail
cd "$(dirname "$0")/../.."
CC=clang CXX=clang++ cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DCMAKE_C_FLAGS_DEBUG="-O1 -g" \
  -DTSUCHI_SANITIZE=ON -DTSUCHI_FUZZ=ON -DTSUCHI_WERROR=ON -DTSUCHI_BUILD_TESTS=ON
cmake --build build-sanitize -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -L "fast|fuzz"
