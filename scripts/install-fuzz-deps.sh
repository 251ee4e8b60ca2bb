#!/usr/bin/env bash
# Installs what the libFuzzer build (fuzz/, -DTRACKDYN_BUILD_FUZZ=ON) needs on Debian 12, and only
# what is missing: clang (clang++ -> clang++-14) and libclang-rt-14-dev, which holds
# libclang_rt.fuzzer*.a and the sanitizer runtimes (only a Recommends of clang-14, so an install
# with --no-install-recommends lacks it and `clang++ -fsanitize=fuzzer` fails to link).
set -euo pipefail
exec "$(dirname "$0")/install-deps.sh" --only clang libclang-rt-14-dev
