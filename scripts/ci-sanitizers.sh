#!/usr/bin/env bash
# CI's second pass (after the README's test command): the quick tests once more under
# AddressSanitizer and UndefinedBehaviorSanitizer and a short libFuzzer run of every input
# parser from its committed seed corpus (fuzz/README.md); the fuzz run goes first, as it is
# the shorter.
#
# One clang build folder serves both: FORKBENCH_FUZZ builds every library with libFuzzer's
# coverage instrumentation and the sanitizers, so the libraries are compiled once.
#   FUZZ_SECONDS  seconds per fuzz target (default 30)
#   BUILD_DIR     build folder (default build-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds="${FUZZ_SECONDS:-30}"
build="${BUILD_DIR:-build-sanitize}"

./scripts/install-debian-deps.sh
# clang and its runtime libraries (libFuzzer, the sanitizers' runtimes).
packages=(clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

start=$(date +%s)
# Without MPI: OpenMPI's own allocations at exit are not ours to check (the MPI test skips).
CC=clang CXX=clang++ cmake -S . -B "$build" -DFORKBENCH_SANITIZE=ON -DFORKBENCH_FUZZ=ON -DFORKBENCH_MPI=OFF
cmake --build "$build" -j2
built=$(date +%s)

# halt_on_error and a stack trace for UBSan; ASan's defaults otherwise, but for a leak of
# Debian's Simbody that LeakSanitizer would report at the exit of every simulation (lsan.supp).
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"

# Each target starts from its seeds; what it finds new goes to a scratch folder, crashes
# to $build/fuzz-artifacts/ (and fail the run).
mkdir -p "$build/fuzz-artifacts"
for seeds in fuzz/corpus/*/; do
  target=$(basename "$seeds")
  scratch="$build/fuzz-scratch/$target"
  rm -rf "$scratch" && mkdir -p "$scratch"
  log="$build/fuzz-scratch/$target.log"
  echo "+ fuzz $target for ${fuzz_seconds} s"
  if ! "$build/fuzz/${target}_fuzzer" -max_total_time="$fuzz_seconds" -max_len=16384 -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/${target}-" \
      "$scratch" "$seeds" > "$log" 2>&1; then
    tail -n 80 "$log"
    echo "fuzz target $target failed: the input is in $build/fuzz-artifacts/" >&2
    exit 1
  fi
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec)' "$log"
done
fuzzed=$(date +%s)

ctest --test-dir "$build" --output-on-failure -LE long -j2
tested=$(date +%s)
echo "sanitizer pass: build $((built - start)) s, fuzzing $((fuzzed - built)) s, quick tests $((tested - fuzzed)) s"
