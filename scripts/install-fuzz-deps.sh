#!/usr/bin/env bash
# Installs what the libFuzzer build (fuzz/, -DTRACKDYN_BUILD_FUZZ=ON) needs on Debian 12, and only
# what is missing: clang (clang++ -> clang++-14) and libclang-rt-14-dev, which holds
# libclang_rt.fuzzer*.a and the sanitizer runtimes (only a Recommends of clang-14, so an install
# with --no-install-recommends lacks it and `clang++ -fsanitize=fuzzer` fails to link).
set -euo pipefail

packages=(clang libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-fuzz-deps: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
