#!/usr/bin/env bash
# Builds the data-set fuzzer with clang++ (libFuzzer + AddressSanitizer + UndefinedBehaviorSanitizer)
# in its own build folder and runs it for a bounded time. Fails (non-zero) on any crash, leak,
# sanitizer report or timeout; libFuzzer leaves the input that did it in build-fuzz/fuzz/artifacts.
#
#   scripts/fuzz.sh [SECONDS]        (default 60)
#
# Environment: LANDSITE_FUZZ_BUILD_DIR (default build-fuzz), LANDSITE_FUZZ_CXX (default clang++),
# LANDSITE_FUZZ_JOBS (build parallelism, default 2).
set -euo pipefail

seconds="${1:-60}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
    echo "usage: $0 [SECONDS]   (a positive number of seconds to fuzz, default 60)" >&2
    exit 2
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LANDSITE_FUZZ_BUILD_DIR:-$root/build-fuzz}"
cxx="${LANDSITE_FUZZ_CXX:-clang++}"
if ! command -v "$cxx" >/dev/null; then
    if command -v clang++-14 >/dev/null; then cxx=clang++-14; else
        echo "$0: clang++ not found; the fuzzer needs clang's libFuzzer" >&2
        exit 2
    fi
fi

# The whole tree is built with the sanitizers and fuzzer coverage, so that the library code under
# test is instrumented, not just the fuzzer's entry point.
cmake -S "$root" -B "$build" \
    -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" \
    -DLANDSITE_SANITIZE=ON \
    -DLANDSITE_BUILD_FUZZERS=ON \
    -DLANDSITE_BUILD_TESTS=OFF \
    -DLANDSITE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"${LANDSITE_FUZZ_JOBS:-2}" --target landsite_fuzz_dataset

work="$build/fuzz"
seeds="$work/dataset-seeds"
corpus="$work/dataset-corpus"   # grows from run to run
artifacts="$work/artifacts"
mkdir -p "$seeds" "$corpus" "$artifacts"

# Seeds: small valid data sets in each spelling the reader takes, so the fuzzer starts from inputs
# that get past the header.
printf 'P6\n#time=1239650120\n#pointcount=2\n#2.44123 -0.534123 3 128 64 0 1 0 4660\n#0.1 1e-05 -0 255 1.5 7 0 1 -3\n2 2\n255\n\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\xff' \
    >"$seeds/writer-spelling.ppm"
printf 'P6\r\n# time = 7\r\n# point count = 1\r\n# 0.5 -1.25 4 10 20 30 0 2 512\r\n3 1\r\n255\r\n\x00\x10\x20\x30\x40\x50\x60\x70\x80' \
    >"$seeds/open-spelling-crlf.ppm"
printf 'P6\n#time=-5\n#pointcount=1\n#1e+21 1e-45 -3.4028235e+38 0 0 0 0 0 -2147483648\n1 1\n1000\n\x01\x02\x03\xe8\x00\x07' \
    >"$seeds/sixteen-bit.ppm"
printf 'P6\n#time=0\n#pointcount=0\n1 2 15\n\x0d\x0a\x01\x02\x03\x04' >"$seeds/no-points.ppm"

dictionary="$work/dataset.dict"
cat >"$dictionary" <<'DICT'
"P6"
"\x0a"
"\x0d\x0a"
"#time="
"# time = "
"#pointcount="
"# point count = "
"255"
"65535"
"nan"
"inf"
"1e+38"
"-0"
DICT

echo "fuzzing parseDataSet for $seconds s (corpus $corpus)"
status=0
"$build/tests/fuzz/landsite_fuzz_dataset" \
    -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" -dict="$dictionary" \
    "$corpus" "$seeds" || status=$?
if [ "$status" -ne 0 ]; then
    echo "$0: the fuzzer failed (exit $status); the input is in $artifacts" >&2
    exit "$status"
fi
echo "no crash in $seconds s"
