# Shared by scripts/run, scripts/test and scripts/bench: install what is missing, configure, build.
# Sourced, not run. Sets FDP_ROOT and FDP_BUILD.

FDP_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
FDP_BUILD=${FDP_BUILD:-$FDP_ROOT/build}

# Debian 12 packages. Why each is here is in README.md ("Dependencies").
FDP_PACKAGES=(
  cmake ninja-build g++ pkg-config ccache
  qt6-base-dev libqt6opengl6-dev qt6-svg-dev libglm-dev libosmesa6-dev zlib1g-dev libpng-dev python3-glad libassimp-dev
  nlohmann-json3-dev
  libgtest-dev libbenchmark-dev libcoin-dev clang libclang-rt-14-dev libdlib-dev libdlib-data
  xvfb xauth desktop-file-utils universal-ctags clang-format-14
)

fdp_install_packages() {
  local missing=() p
  for p in "${FDP_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -eq 0 ]; then
    echo "== installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "fdpedit needs these Debian packages; install them with:" >&2
    echo "  sudo apt-get install -y ${missing[*]}" >&2
    return 1
  fi
}

# Configures FDP_BUILD the first time from a preset of CMakePresets.json (default: "default", RelWithDebInfo);
# more cmake options may follow the preset's name. FDP_BUILD replaces the preset's own build folder.
fdp_configure() {
  local preset=${1:-default}
  shift || true
  if [ ! -f "$FDP_BUILD/CMakeCache.txt" ]; then
    cmake -S "$FDP_ROOT" --preset "$preset" -B "$FDP_BUILD" "$@"
  fi
}

# Everything: the programs, every test suite, the benchmarks.
fdp_build() {
  fdp_configure "$@"
  cmake --build "$FDP_BUILD" --parallel "$(nproc)"
}

# Only the editor and fdptool, what scripts/run runs: a first run builds about half of the targets.
fdp_build_programs() {
  fdp_configure
  cmake --build "$FDP_BUILD" --parallel "$(nproc)" --target fdpedit fdptool
}
