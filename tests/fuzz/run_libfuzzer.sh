#!/usr/bin/env bash
# Builds a libFuzzer target with clang (ASan + UBSan) and runs it on a seed corpus: a fixed
# libFuzzer seed and a fixed number of runs (so CI is repeatable), bounded by SECONDS.
# Usage: run_libfuzzer.sh SOURCE_DIR WORK_DIR TARGET SECONDS [RUNS]
#   TARGET: scene (core/scene parser) | mesh (oracle/mesh_io readers)
# Exit 0 when the run finished without a crash, leak, or sanitizer report.
set -euo pipefail
src="$1"; work="$2"; target="$3"; seconds="$4"; runs="${5:-100000}"
clang="$(command -v clang++-14 || command -v clang++ || true)"
[ -n "$clang" ] || { echo "run_libfuzzer: clang++ not found (bash setup.sh deps installs clang-14)"; exit 1; }
rm -rf "$work/corpus-$target"
mkdir -p "$work/corpus-$target" "$work/crashes-$target"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -fno-fast-math -I"$src" -I/usr/include/eigen3 -DFIXDEC_VERSION=\"fuzz\")
case "$target" in
  scene)
    sources=("$src/tests/fuzz/scene_parser_fuzzer.cpp" "$src/core/scene/scene_parser.cpp" "$src/core/scene/effect_parser.cpp"
             "$src/core/scene/toml_reader.cpp")
    # toml++ 3.3.0 asserts (TOML_ASSERT_ASSUME in parse_key) on inputs such as "[\n" just before
    # it reports them as the syntax errors they are; its asserts are disabled here (toml++ is
    # built header-only into the target) so the fuzzer tests fixdec's handling, not that assert.
    flags+=("-DTOML_ASSERT(expr)=((void)0)")
    libs=()
    for f in "$src"/cases/*.toml "$src"/cases/hard/*.toml; do cp "$f" "$work/corpus-$target/"; done ;;
  mesh)
    sources=("$src/tests/fuzz/mesh_reader_fuzzer.cpp" "$src"/oracle/mesh_io/*.cpp)
    libs=()
    # The first byte of an input picks the format (0 obj, 1 off, 2 ply).
    n=0
    for f in "${FIXDEC_DATA_DIR:-$src/tests/data}"/*/*.obj "${FIXDEC_DATA_DIR:-$src/tests/data}"/*/*.off \
             "${FIXDEC_DATA_DIR:-$src/tests/data}"/*/*.ply; do
      [ -f "$f" ] || continue
      [ "$(stat -c %s "$f")" -lt 200000 ] || continue
      case "$f" in *.obj) b='\x00';; *.off) b='\x01';; *.ply) b='\x02';; esac
      { printf "$b"; cat "$f"; } > "$work/corpus-$target/seed$n"; n=$((n+1))
    done
    [ "$n" -gt 0 ] || { echo "run_libfuzzer: no seed meshes found in ${FIXDEC_DATA_DIR:-$src/tests/data}"; exit 1; } ;;
  *) echo "run_libfuzzer: unknown target $target"; exit 2 ;;
esac
bin="$work/fuzz-$target"
if [ ! -x "$bin" ] || [ -n "$(find "${sources[@]}" -newer "$bin" 2>/dev/null)" ]; then
  "$clang" "${flags[@]}" "${sources[@]}" "${libs[@]}" -o "$bin"
fi
cd "$work"
ASAN_OPTIONS=detect_leaks=1 "$bin" -seed=1 -runs="$runs" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -artifact_prefix="$work/crashes-$target/" -print_final_stats=1 "$work/corpus-$target" 2>&1 | tail -25
