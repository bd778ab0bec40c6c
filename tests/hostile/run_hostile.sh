#!/bin/bash
# The issue-16 hostile inputs (make_hostile.py) through `gestalt info`: each must be refused
# (exit 2 with the expected words) or read (exit 0), within 5 s (HOSTILE_SECONDS) and 1 GB.
# usage: run_hostile.sh GESTALT [OUT_DIR]
set -u
G=$(realpath "$1")
D=${2:-$(mktemp -d)}
HERE=$(cd "$(dirname "$0")" && pwd)
PY=$(command -v /usr/bin/python3 || command -v python3)
"$PY" "$HERE/make_hostile.py" "$D" || exit 1
pass=0 fail=0
check() {  # file, expected exit code, words expected on stderr (or in stdout for exit 0)
  local file=$1 want=$2 words=$3
  local out rc secs kb
  out=$(cd "$D/$(dirname "$file")" && /usr/bin/time -f "TIME %e %M %x" timeout 20 "$G" info "$(basename "$file")" 2>&1)
  rc=$(echo "$out" | grep '^TIME' | tail -1 | cut -d' ' -f4)
  read -r secs kb <<<"$(echo "$out" | grep '^TIME' | tail -1 | cut -d' ' -f2,3)"
  if [[ "$rc" == "$want" ]] && grep -qF -- "$words" <<<"$out" && awk "BEGIN{exit !($secs <= ${HOSTILE_SECONDS:-5} && $kb <= 1048576)}"; then
    pass=$((pass + 1)); printf 'ok    %-26s %5.2f s %7d kB\n' "$file" "$secs" "$kb"
  else
    fail=$((fail + 1)); printf 'FAIL  %-26s exit %s (want %s), %s s, %s kB: %s\n' "$file" "$rc" "$want" "$secs" "$kb" "$(grep -v '^TIME' <<<"$out" | head -2 | tr '\n' ' ')"
  fi
}
check chain40000.3mf 2 "components nest 1001 objects deep"
check placements2e17.3mf 0 "triangles   524288"
check placements4M.3mf 2 "placements"
check inflate64MiB.3mf 0 "triangles   4"
check nested5000.csg 2 "nesting 1001 levels deep"
check sphere_fn4000.csg 2 "sphere() would make ~15,999,996 triangles"
check sphere_fn30000.csg 2 "sphere() would make ~899,999,996 triangles"
check extrude_slices1e20.csg 2 "linear_extrude() would make"
check nodes8000.gltf 0 "triangles   640000"
check noview_1e8.gltf 2 "has count 100,000,000"
check noview_indices3e8.gltf 2 "has count 300,000,000"
check sub/escape_zero.gltf 2 "declares 1,099,511,627,776 bytes"
check sub/escape_passwd.gltf 2 "outside the folder"
check ext.gltf 0 "triangles   1"
check l_prism.obj 0 "area        22"
check cube_1e-150.obj 0 "area        6e-300"
check cube_1e300.obj 0 "volume      inf"
echo "$pass passed, $fail failed"
[[ $fail == 0 ]]
