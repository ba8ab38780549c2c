# Shared by the tools: the project root, the dependencies, and the build.
# shellcheck shell=bash
GROUNDHOG_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
GROUNDHOG_JOBS=${GROUNDHOG_JOBS:-$(nproc)}

# groundhog_build DIR [cmake options...]: installs what is missing, configures and builds into DIR.
groundhog_build() {
  local dir=$1
  shift
  "$GROUNDHOG_ROOT/tools/install-deps.sh"
  cmake -S "$GROUNDHOG_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >"$dir/configure.log" 2>&1 \
    || { cat "$dir/configure.log" >&2; return 1; }
  cmake --build "$dir" -j "$GROUNDHOG_JOBS"
}
