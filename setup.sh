#!/usr/bin/env bash
# fixdec setup: installs what is missing (Debian packages, idempotent), builds Release, then
#   bash setup.sh          runs the default case (cases/hanging-1.toml) and prints a summary
#   bash setup.sh test     runs the whole test suite through ctest and prints its result
#   bash setup.sh deps     only installs the packages
#   bash setup.sh asan     builds the asan-ubsan preset and runs the sanitizer subset (see README)
#   bash setup.sh format   checks that every C++ file is formatted by .clang-format (clang-format-14)
set -euo pipefail
cd "$(dirname "$0")"
mode="${1:-run}"
jobs="$(nproc 2>/dev/null || echo 2)"

packages=(build-essential cmake ninja-build pkg-config
  libeigen3-dev libgtest-dev libbenchmark-dev
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libfcl-dev libccd-dev libnanoflann-dev libtbb-dev libcli11-dev
  libtomlplusplus-dev nlohmann-json3-dev
  clang-14 libclang-rt-14-dev clang-format-14)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
[ "$mode" = deps ] && exit 0

if [ "$mode" = format ]; then
  # Every tracked C++ source, header and test; tests/data holds upstream files and
  # tests/layering/broken the layering check's fixtures (odd spacing on purpose): both left as is.
  unformatted=()
  while IFS= read -r f; do
    clang-format-14 --style=file --dry-run --Werror "$f" >/dev/null 2>&1 || unformatted+=("$f")
  done < <(git ls-files '*.cpp' '*.hpp' | grep -v -e '^tests/data/' -e '^tests/layering/broken/')
  if [ "${#unformatted[@]}" -gt 0 ]; then
    echo "format: ${#unformatted[@]} files differ from .clang-format (run clang-format-14 -i on them):" >&2
    printf '  %s\n' "${unformatted[@]}" >&2
    exit 1
  fi
  echo "format: every C++ file matches .clang-format"
  exit 0
fi

if [ "$mode" = asan ]; then
  # The sanitizer subset: every core test (engine, broad phases, parser, responses) and the
  # command-line tests that feed mutated and hard inputs through the binary.
  cmake --preset asan-ubsan -G Ninja >/dev/null
  cmake --build --preset asan-ubsan -j "$jobs" --target fixdec fixdec_core_tests fixdec_app_tests
  ctest --preset asan-ubsan -j "$jobs" -L fixdec_core_tests
  ctest --preset asan-ubsan -j "$jobs" -L fixdec_app_tests -R "RunCommand|MutatedInput|HardCase|Errors"
  exit $?
fi

# FIXDEC_WERROR=1 (set by .ci/run) builds with warnings as errors.
cmake --preset release -G Ninja -DFIXDEC_WERROR="${FIXDEC_WERROR:-OFF}" >/dev/null
cmake --build --preset release -j "$jobs"

case "$mode" in
  run)
    out="out/hanging-1"
    ./build/release/app/fixdec run cases/hanging-1.toml --out "$out"
    echo "outputs: $out/summary.json $out/frames.csv $out/discrepancies.jsonl"
    ;;
  test)
    ctest --preset release -j "$jobs"
    ;;
  *)
    echo "usage: bash setup.sh [run|test|deps]" >&2; exit 2 ;;
esac
