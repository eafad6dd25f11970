#!/usr/bin/env bash
# Runs each libFuzzer target for a bounded time, one after another (never in parallel: CI has 2 cores).
#
#   tests/fuzz/run_fuzzers.sh [SECONDS_PER_TARGET] [BUILD_DIR] [TARGET...]
#
# SECONDS_PER_TARGET defaults to 60 (what CI uses); BUILD_DIR to build-fuzz, configured with
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
#         -DRIGSCOPE_BUILD_FUZZERS=ON -DRIGSCOPE_BUILD_TESTS=OFF -DRIGSCOPE_BUILD_GUI=OFF -DRIGSCOPE_BUILD_BENCHMARKS=OFF
# (this script builds the targets). TARGETs: import pipeline profile engine_mapping vrm_humanoid output_names
# (default: all).
# The working corpus of each target lives in BUILD_DIR/fuzz/<target>/corpus (kept between runs, seeded from
# tests/fuzz/seeds, the malformed corpus tests/core/io/malformed, the profile golden files and the .ht/.tres
# golden files of tests/cli/map); crashes go
# to BUILD_DIR/fuzz/<target>/artifacts. Exits 1 when any target found a crash, leak, timeout or OOM.
# RIGSCOPE_FUZZ_KEEP_GOING=1 (long campaigns) keeps fuzzing after a finding (libFuzzer -fork=1, one core)
# instead of stopping at the first one. RIGSCOPE_FUZZ_TIMEOUT: seconds after which one input is a hang (20).
set -uo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-60}"
build="${2:-build-fuzz}"
shift 2 2>/dev/null || shift $#
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(import pipeline profile engine_mapping vrm_humanoid output_names)

cmake --build "$build" --target $(printf 'rigscope_fuzz_%s ' "${targets[@]}") || exit 2

keep_going=()
if [ "${RIGSCOPE_FUZZ_KEEP_GOING:-0}" = 1 ]; then
  keep_going=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
fi

status=0
for target in "${targets[@]}"; do
  work="$build/fuzz/$target"
  mkdir -p "$work/corpus" "$work/artifacts"
  if [ "$target" = profile ]; then
    cp -n tests/core/profile/data/*.json "$work/corpus/" 2>/dev/null
  elif [ "$target" = engine_mapping ]; then
    cp -n tests/cli/map/golden_rig.ht tests/cli/map/golden_rig.tres tests/fuzz/seeds/*.ht tests/fuzz/seeds/*.tres \
      "$work/corpus/" 2>/dev/null
  elif [ "$target" = vrm_humanoid ]; then
    cp -n tests/fuzz/seeds/*vrm* tests/core/io/malformed/vrm*.gltf "$work/corpus/" 2>/dev/null
  elif [ "$target" = output_names ]; then
    cp -n tests/fuzz/seeds/output_names/* "$work/corpus/" 2>/dev/null
  else
    cp -n tests/fuzz/seeds/* tests/core/io/malformed/*.gl* "$work/corpus/" 2>/dev/null
  fi
  echo "== rigscope_fuzz_$target for ${seconds}s"
  # ASan's default allocator limit would report a policy refusal of a huge count as a crash: the targets
  # use small read limits instead, and -rss_limit_mb catches real amplification.
  ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}" \
  UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
    "$build/tests/fuzz/rigscope_fuzz_$target" -max_total_time="$seconds" -timeout="${RIGSCOPE_FUZZ_TIMEOUT:-20}" -rss_limit_mb=2560 \
      -max_len=65536 -dict=tests/fuzz/gltf.dict -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
      "${keep_going[@]}" "$work/corpus" 2>&1 | tail -n 25
  [ "${PIPESTATUS[0]}" -eq 0 ] || status=1
done
exit $status
