#!/usr/bin/env bash
# Builds the fuzzers of the parsers of user files with clang++ (libFuzzer + AddressSanitizer +
# UndefinedBehaviorSanitizer) in their own build folder and runs each in turn, the time split evenly
# among them: the data set (parseDataSet), the stereo calibration in its three kinds
# (parseStereoCalibration: OpenCV YAML/XML/JSON, Middlebury, KIT) and the poses of a descent
# (parsePoses), PCD and PLY clouds, and a UVC camera's VideoStreaming descriptors
# (parseVideoStreamingModes, what `landsite devices` reads of each camera). Fails (non-zero) if
# any of them finds a crash, leak, sanitizer report, failed check or timeout; libFuzzer leaves
# the input that did it in build-fuzz/fuzz/<target>/artifacts.
#
#   scripts/fuzz.sh [SECONDS]        (default 60, for all the fuzzers together)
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

# Each fuzzer, landsite_fuzz_TARGET, with the longest input it is given.
targets=(dataset calibration poses cloud uvc_descriptors)
declare -A max_len=([dataset]=4096 [calibration]=4096 [poses]=1024 [cloud]=4096 [uvc_descriptors]=1024)
cmake --build "$build" -j"${LANDSITE_FUZZ_JOBS:-2}" --target "${targets[@]/#/landsite_fuzz_}"

share=$(( seconds / ${#targets[@]} ))
[ "$share" -ge 1 ] || share=1
work="$build/fuzz"
for target in "${targets[@]}"; do
    # The seeds are written anew each run; the corpus grows from run to run.
    rm -rf "$work/$target/seeds"
    mkdir -p "$work/$target/seeds" "$work/$target/corpus" "$work/$target/artifacts"
done

# Data-set seeds: small valid data sets in each spelling the reader takes, so the fuzzer starts
# from inputs that get past the header.
seeds="$work/dataset/seeds"
printf 'P6\n#time=1239650120\n#pointcount=2\n#2.44123 -0.534123 3 128 64 0 1 0 4660\n#0.1 1e-05 -0 255 1.5 7 0 1 -3\n2 2\n255\n\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\xff' \
    >"$seeds/writer-spelling.ppm"
printf 'P6\r\n# time = 7\r\n# point count = 1\r\n# 0.5 -1.25 4 10 20 30 0 2 512\r\n3 1\r\n255\r\n\x00\x10\x20\x30\x40\x50\x60\x70\x80' \
    >"$seeds/open-spelling-crlf.ppm"
printf 'P6\n#time=-5\n#pointcount=1\n#1e+21 1e-45 -3.4028235e+38 0 0 0 0 0 -2147483648\n1 1\n1000\n\x01\x02\x03\xe8\x00\x07' \
    >"$seeds/sixteen-bit.ppm"
printf 'P6\n#time=0\n#pointcount=0\n1 2 15\n\x0d\x0a\x01\x02\x03\x04' >"$seeds/no-points.ppm"

cat >"$work/dataset/dict" <<'DICT'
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

# Calibration seeds: one accepted file of each kind and spelling the reader takes, written here
# after the real ones (the shared data's Middlebury and KIT calib.txt, what `landsite calibrate`
# writes), which are added too when ../shared/data is there.
seeds="$work/calibration/seeds"
cat >"$seeds/raw-cameras.yml" <<'YAML'
%YAML:1.0
---
image_width: 640
image_height: 480
M1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.3480326845051309e+02, 0., 3.3568643204394891e+02, 0.,
       5.3480326845051309e+02, 2.4066183054066337e+02, 0., 0., 1. ]
D1: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 2.9589439552724328e-01, -1.0354662043042675e+00, 0., 0., 0. ]
M2: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.3480326845051309e+02, 0., 3.3455744527912015e+02, 0.,
       5.3480326845051309e+02, 2.4205324573376600e+02, 0., 0., 1. ]
D2: [ -1.6916358306948096e-01, -1.1214173641213163e-01, 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 9.9977e-01, 5.0e-03, 2.0e-02, -5.1e-03, 9.9998e-01, -1.0e-02, -2.0e-02, 1.0e-02, 9.9975e-01 ]
T: [ -0.12, 0.001, 0.002 ]
YAML
cat >"$seeds/rectified.yml" <<'YAML'
%YAML:1.0
---
num_disparities: 64
P1: !!opencv-matrix
   rows: 3
   cols: 4
   dt: d
   data: [ 500., 0., 320., 0., 0., 500., 240., 0., 0., 0., 1., 0. ]
P2: !!opencv-matrix
   rows: 3
   cols: 4
   dt: d
   data: [ 500., 0., 330., -60., 0., 500., 240., 0., 0., 0., 1., 0. ]
R1: [ 1, 0, 0, 0, 1, 0, 0, 0, 1 ]
YAML
cat >"$seeds/rectified.xml" <<'XML'
<?xml version="1.0"?>
<opencv_storage>
<image_width>640</image_width>
<image_height>480</image_height>
<P1 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>4</cols>
  <dt>d</dt>
  <data>500. 0. 320. 0. 0. 500. 240. 0. 0. 0. 1. 0.</data></P1>
<P2 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>4</cols>
  <dt>d</dt>
  <data>500. 0. 320. -60. 0. 500. 240. 0. 0. 0. 1. 0.</data></P2>
</opencv_storage>
XML
cat >"$seeds/rectified.json" <<'JSON'
{
    "image_width": 640,
    "image_height": 480,
    "P1": { "type_id": "opencv-matrix", "rows": 3, "cols": 4, "dt": "d",
        "data": [ 500.0, 0.0, 320.0, 0.0, 0.0, 500.0, 240.0, 0.0, 0.0, 0.0, 1.0, 0.0 ] },
    "P2": [ 500.0, 0.0, 320.0, -60.0, 0.0, 500.0, 240.0, 0.0, 0.0, 0.0, 1.0, 0.0 ],
    "Q": { "type_id": "opencv-matrix", "rows": 4, "cols": 4, "dt": "d",
        "data": [ 1, 0, 0, -320, 0, 1, 0, -240, 0, 0, 0, 500, 0, 0, 8.33, 0 ] }
}
JSON
# Middlebury's layout with the extra whitespace of the shared copies, keys out of order.
printf 'cam0=[ 1038.018 0 322.037 ; 0 1038.018 243.393 ; 0 0 1 ] \ncam1=[1038.018 0 375.308;0 1038.018 243.393;0 0 1]\r\n doffs= 53.271 \nbaseline= 176.252\n width= 718\nheight= 496\n ndisp= 73\n isint=0\n# vmin= 8\n' \
    >"$seeds/middlebury.txt"
# KIT's "name: values" lines, by rows, with and without the region of interest.
cat >"$seeds/kit-roi.txt" <<'KIT'
calib_time: 09-Mar-2010 16:52:08
roi: 2.600000e+01 1.369000e+03 7.000000e+01 4.410000e+02
P1: 6.452401e+02 0.000000e+00 6.619587e+02 0.000000e+00 0.000000e+00 6.452401e+02 2.641291e+02 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00
P1_roi: 6.452401e+02 0.000000e+00 6.359587e+02 0.000000e+00 0.000000e+00 6.452401e+02 1.941291e+02 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00
P2: 6.452401e+02 0.000000e+00 6.619587e+02 -3.682632e+02 0.000000e+00 6.452401e+02 2.641291e+02 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00
P2_roi: 6.452401e+02 0.000000e+00 6.359587e+02 -3.682632e+02 0.000000e+00 6.452401e+02 1.941291e+02 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00
KIT
printf 'P1: 700 0 600 0 0 700 180 0 0 0 1 0\nP2: 700 0 600 -380 0 700 180 0 0 0 1 0\n' >"$seeds/kit.txt"
shared="$root/../shared/data"
for file in middlebury/Adirondack/calib.txt karlsruhe/calib.txt opencv-calib/intrinsics.yml; do
    if [ -f "$shared/$file" ]; then cp "$shared/$file" "$seeds/shared-${file//\//-}"; fi
done

cat >"$work/calibration/dict" <<'DICT'
"%YAML:1.0"
"---"
"!!opencv-matrix"
"rows: "
"cols: "
"dt: d"
"data: [ "
"<?xml version=\"1.0\"?>"
"<opencv_storage>"
"type_id=\"opencv-matrix\""
"\"type_id\": \"opencv-matrix\""
"<rows>"
"<data>"
"image_width"
"image_height"
"num_disparities"
"M1"
"D1"
"R1"
"P2"
"Q"
"T"
"cam0="
"cam1="
"baseline="
"doffs="
"width="
"height="
"ndisp="
"P1_roi:"
"P2_roi:"
".nan"
".inf"
"nan"
"inf"
"1e308"
"e+300"
"e-300"
"-0"
"2147483648"
"99999999999"
DICT

# Poses seeds: the first byte is the number of frames (PosesFuzz.cpp), the rest the file.
seeds="$work/poses/seeds"
printf '\x04# u v: the ground origin in the first frame, metres\n0 0\n0.10 0.02\n\n0.21, 0.03\n-1e3 2.5e-1  # last\n' \
    >"$seeds/four.txt"
printf '\x02\r\n0 0\r\n  0.5\t-0.25 \r\n' >"$seeds/crlf.txt"
cat >"$work/poses/dict" <<'DICT'
"#"
","
"\x0a"
"\x0d\x0a"
"1e6"
"1e30"
"-0"
"nan"
"inf"
DICT

# Cloud seeds: PCD in its three data kinds and PLY in ascii and binary, as PCL and landsite write them.
seeds="$work/cloud/seeds"
pcd_header() {  # DATA kind, WIDTH, HEIGHT
    printf '# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH %s\nHEIGHT %s\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %s\nDATA %s\n' "$2" "$3" "$(( $2 * $3 ))" "$1"
}
{ pcd_header ascii 2 2; printf '1 2 3 4.2108e+06\nnan nan nan 0\n0.5 0.25 2 1.5e-38\n-1 -1 4 0\n'; } >"$seeds/organised-ascii.pcd"
{ pcd_header binary 2 1; printf '\x00\x00\x80\x3f\x00\x00\x00\x40\x00\x00\x40\x40\x00\x00\xff\x00\x00\x00\xc0\x7f\x00\x00\xc0\x7f\x00\x00\xc0\x7f\x00\xff\x00\x00'; } >"$seeds/binary.pcd"
# binary_compressed: sizes (compressed 9, uncompressed 16) then an LZF literal run of 16 bytes would
# need 17; this one is a short literal block the decoder may refuse, enough to reach the path.
{ pcd_header binary_compressed 1 1; printf '\x11\x00\x00\x00\x10\x00\x00\x00\x0f\x00\x00\x80\x3f\x00\x00\x00\x40\x00\x00\x40\x40\x00\x00\xff\x00'; } >"$seeds/compressed.pcd"
printf 'ply\nformat ascii 1.0\ncomment landsite organised 2 1\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n1 2 3 255 0 0\nnan 1 1 0 255 0\n' >"$seeds/ascii.ply"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty int disparity\nend_header\n\x00\x00\x80\x3f\x00\x00\x00\x40\x00\x00\x40\x40\x10\x00\x00\x00' >"$seeds/binary.ply"
printf '# landsite depth 1\ndepth = d.png\ncolor = c.png\nfx = 525\nfy = 525\ncx = 319.5\ncy = 239.5\ndepth_scale = 5000\nbaseline = 0.05\ntime = 7\n' >"$seeds/frame.depth"
cat >"$work/cloud/dict" <<'DICT'
"# landsite depth 1"
"depth = "
"color = "
"fx = "
"FIELDS"
"SIZE"
"TYPE"
"COUNT"
"WIDTH"
"HEIGHT"
"POINTS"
"DATA"
"binary_compressed"
"binary"
"ascii"
"rgb"
"rgba"
"# landsite time="
" zd="
"ply"
"format binary_little_endian 1.0"
"format binary_big_endian 1.0"
"element vertex"
"property float"
"property uchar"
"property list uchar int vertex_indices"
"comment landsite organised"
"end_header"
"nan"
DICT

# UVC descriptor seeds: a VideoStreaming interface's class-specific descriptors as a camera sends
# them (input header, a YUY2 format with two frames of discrete rates, MJPEG with a continuous one).
seeds="$work/uvc_descriptors/seeds"
printf '\x0e\x24\x01\x02\x00\x00\x81\x00\x02\x00\x00\x00\x01\x00''\x1b\x24\x04\x01\x02YUY2\x00\x00\x10\x00\x80\x00\x00\xaa\x00\x38\x9b\x71\x10\x01\x00\x00\x00\x00''\x22\x24\x05\x01\x00\x00\x05\xe0\x01\x00\x00\x00\x01\x00\x00\x00\x02\x00\xb0\x04\x00\x15\x16\x05\x00\x02\x15\x16\x05\x00\x2a\x2c\x0a\x00''\x1e\x24\x05\x02\x00\x80\x02\xf0\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\xb0\x04\x00\x15\x16\x05\x00\x01\x15\x16\x05\x00''\x0b\x24\x06\x02\x01\x01\x01\x00\x00\x00\x00''\x26\x24\x07\x01\x00\x00\x0a\xc0\x03\x00\x00\x00\x01\x00\x00\x00\x02\x00\x60\x12\x00\x15\x16\x05\x00\x00\x15\x16\x05\x00\x80\x84\x1e\x00\x15\x16\x05\x00' \
    >"$seeds/yuyv-mjpeg.bin"
cat >"$work/uvc_descriptors/dict" <<'DICT'
"\x24\x04"
"\x24\x05"
"\x24\x06"
"\x24\x07"
"\x24\x10"
"YUY2"
"NV12"
"\x00\x00\x10\x00\x80\x00\x00\xaa\x00\x38\x9b\x71"
DICT

failed=()
for target in "${targets[@]}"; do
    dir="$work/$target"
    echo "fuzzing $target for $share s (corpus $dir/corpus)"
    # Each fuzzer's output is kept, so that a failure's report can be shown again at the end: the
    # fuzzers after it would push it out of a log's tail.
    "$build/tests/fuzz/landsite_fuzz_$target" \
        -max_total_time="$share" -max_len="${max_len[$target]}" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$dir/artifacts/" -dict="$dir/dict" \
        "$dir/corpus" "$dir/seeds" 2>&1 | tee "$dir/last-run.log" || failed+=("$target")
done
if [ "${#failed[@]}" -ne 0 ]; then
    for target in "${failed[@]}"; do
        echo "---- the $target fuzzer's report (the end of $work/$target/last-run.log):" >&2
        grep -v -E '^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse|INITED)' "$work/$target/last-run.log" | tail -n 60 >&2
    done
    for target in "${failed[@]}"; do
        echo "$0: the $target fuzzer failed; the input is in $work/$target/artifacts" >&2
    done
    exit 1
fi
echo "no finding in $seconds s (${#targets[@]} fuzzers, $share s each)"
