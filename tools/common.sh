# Shared by the tools: the project root, the dependencies, and the build.
# shellcheck shell=bash
GROUNDHOG_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
GROUNDHOG_JOBS=${GROUNDHOG_JOBS:-$(nproc)}

# groundhog_build DIR [cmake options...]: installs what is missing, configures and builds into DIR.
groundhog_build() {
  "$GROUNDHOG_ROOT/tools/install-deps.sh"
  groundhog_configure_and_build "$@"
}

# groundhog_configure_and_build DIR [cmake options...]: the same, with the dependencies already installed.
groundhog_configure_and_build() {
  local dir=$1
  shift
  cmake -S "$GROUNDHOG_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >"$dir/configure.log" 2>&1 \
    || { cat "$dir/configure.log" >&2; return 1; }
  cmake --build "$dir" -j "$GROUNDHOG_JOBS"
}
