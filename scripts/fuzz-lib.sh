# Shared by .ci/fuzz and scripts/fuzz (sourced, not run): builds the libFuzzer targets
# (fuzz/) into build-fuzz/ with clang-14 under ASan + UBSan, and runs one of them for a
# bounded time on a fresh copy of its seed corpus. Any crash, leak, timeout, memory blow-up
# or sanitizer report fails the run and leaves the input in build-fuzz/artifacts/.
# The caller has set -euo pipefail and is in the source tree's root.

# Every target, in the order CI runs them (fuzz_import_gltf exists only where Assimp is).
fuzz_targets=(fuzz_basemesh fuzz_skeleton fuzz_animation fuzz_build_clip fuzz_import_gltf)

# Configures build-fuzz/ and builds the given targets (default: all of them, fuzz_all).
fuzz_build() {
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DSKIN_CORE_ONLY=ON \
        -DSKIN_BUILD_TESTS=OFF -DSKIN_BUILD_BENCH=OFF -DSKIN_FUZZ=ON
  cmake --build build-fuzz --target "${@:-fuzz_all}" -j"$(nproc)"
}

# fuzz_run TARGET SECONDS: one run; prints libFuzzer's final statistics, or on failure the
# end of its log and how to replay the input. Returns non-zero on failure.
fuzz_run() {
  local target=$1 seconds=$2
  local extra=()
  # glTF is JSON: the dictionary's keys and values get past the parser far sooner than
  # byte mutations; 64 KB is the target's own input limit.
  [ "$target" = fuzz_import_gltf ] && extra=(-dict=fuzz/gltf.dict -max_len=65536)
  # Leaks count as failures (libFuzzer's -detect_leaks follows ASan's); UBSan stops at the
  # first report so libFuzzer records it as a crash.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
  export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
  mkdir -p build-fuzz/artifacts
  # A copy: the corpus the run grows stays in build-fuzz, the committed seeds stay small.
  local work=build-fuzz/corpus/$target
  rm -rf "$work" && mkdir -p "$work" && cp fuzz/corpus/"$target"/* "$work/"
  echo "== $target: ${seconds}s"
  if ! build-fuzz/fuzz/"$target" "$work" -max_total_time="$seconds" -rss_limit_mb=2048 \
         -timeout=10 -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$target-" \
         "${extra[@]}" >"build-fuzz/$target.log" 2>&1; then
    tail -n 60 "build-fuzz/$target.log"
    echo "error: $target failed; reproduce with build-fuzz/fuzz/$target build-fuzz/artifacts/$target-*"
    return 1
  fi
  grep -E '^(stat::number_of_executed_units|stat::average_exec_per_sec|#[0-9]+ +DONE)' \
       "build-fuzz/$target.log" || true
}
