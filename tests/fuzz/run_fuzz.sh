#!/bin/bash
# Builds the libFuzzer targets (clang from Debian, ASan + UBSan) and runs each for a bounded
# time on its seed corpus (tests/fuzz/corpus/<target>, copied so the repository's seeds stay as
# they are), with a fixed seed: a shorter run explores a prefix of a longer one, so a clean long
# run here means a clean bounded run in CI on the same code. The readers' sources are compiled
# instrumented here; everything else links from the normal (g++) build's static libraries, so
# only a few files are compiled.
# usage: run_fuzz.sh BUILD_DIR [SECONDS_PER_TARGET] [TARGET...]   (default 60 s, all targets)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
BUILD=$(cd "$1" && pwd)
SECONDS_EACH=${2:-60}
shift $(( $# >= 2 ? 2 : 1 ))
TARGETS=${*:-fuzz_mesh_readers fuzz_csg fuzz_bpt}
OUT=$BUILD/fuzz
mkdir -p "$OUT/obj"
CXX=${FUZZ_CXX:-clang++}
command -v "$CXX" >/dev/null || { echo "run_fuzz.sh: $CXX not found (Debian package clang)"; exit 1; }
FLAGS=(-std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined
       -fsanitize=fuzzer-no-link -DNDEBUG -I"$ROOT" -isystem /usr/include/eigen3 -w)
# The instrumented sources: what reads untrusted bytes.
SOURCES=(io/stl.cpp io/obj.cpp io/off.cpp io/ply.cpp io/ply_header.cpp io/threemf_read.cpp io/gltf_read.cpp
         io/bpt_reader.cpp io/csg_reader.cpp io/csg_reader_ops.cpp io/dxf.cpp
         io/internal/byte_stream.cpp io/internal/text_scanner.cpp io/internal/polygons.cpp io/internal/zip.cpp
         io/internal/xml_scanner.cpp io/internal/base64.cpp io/internal/confined_path.cpp io/internal/csg_syntax.cpp
         io/internal/csg_polyhedron.cpp)
OBJECTS=()
for s in "${SOURCES[@]}"; do
  o="$OUT/obj/$(echo "$s" | tr / _).o"
  if [[ ! -f "$o" || "$ROOT/$s" -nt "$o" ]]; then
    ccache "$CXX" "${FLAGS[@]}" -c "$ROOT/$s" -o "$o" 2>/dev/null || "$CXX" "${FLAGS[@]}" -c "$ROOT/$s" -o "$o"
  fi
  OBJECTS+=("$o")
done
# The normal build's libraries and their dependencies, from the gestalt command's link line.
LIBS=$(grep -A3 "^build tools/gestalt:" "$BUILD/build.ninja" | sed -n 's/^ *LINK_LIBRARIES = //p' | head -1)
[[ -n "$LIBS" ]] || { echo "run_fuzz.sh: no link line for tools/gestalt in $BUILD/build.ninja"; exit 1; }
# -timeout=60: one input may take that long under ASan on a loaded 2-core machine before it counts as a
# hang (a difference of coincident $fn=64 spheres on the exact engine took 15 s there: a slow case, not a hang).
status=0
for t in $TARGETS; do
  ( cd "$BUILD" && "$CXX" "${FLAGS[@]}" -fsanitize=fuzzer "$HERE/$t.cpp" "${OBJECTS[@]}" $LIBS -ltbb -lpthread -o "$OUT/$t" )
  corpus="$OUT/corpus_$t"
  rm -rf "$corpus" && mkdir -p "$corpus" && cp "$HERE/corpus/$t"/* "$corpus/"
  echo "== $t: $SECONDS_EACH s"
  if ! (cd "$OUT" && ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "./$t" -seed=1 -max_total_time="$SECONDS_EACH" -timeout=60 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
        "$corpus" 2>&1 | tee "$OUT/$t.log" | grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY|.*runtime error)" ); then
    :
  fi
  if grep -qE "==[0-9]+==ERROR|runtime error|Test unit written|ERROR: libFuzzer" "$OUT/$t.log"; then
    echo "FAILED: $t (see $OUT/$t.log; the input is written beside it as crash-*/timeout-*/oom-*)"
    status=1
  fi
done
exit $status
