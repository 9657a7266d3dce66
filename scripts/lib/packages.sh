# shellcheck shell=bash
# The Debian 12 packages Kiesel needs, and a function that installs the
# missing ones. Sourced by scripts/setup.sh and scripts/test.sh; this is the
# only place the list lives.
#
#   build-essential cmake ninja-build ccache pkg-config   compilers and build tools
#   libyaml-cpp-dev                      find_package(yaml-cpp): scene files
#   libhdf5-dev                          find_package(HDF5 COMPONENTS C): results
#   libcli11-dev libspdlog-dev libfmt-dev  find_package(CLI11/spdlog/fmt): the CLI
#   libgtest-dev libgmock-dev            find_package(GTest): tests
#   libbenchmark-dev                     Google Benchmark: bench/
#   libomp-dev                           OpenMP runtime for clang (gcc brings libgomp)
#   clang-format                         the style check of scripts/test.sh (scripts/format.sh --check)
#   clang libclang-rt-14-dev             libFuzzer targets (fuzz/, scripts/fuzz.sh): clang and its
#                                        sanitizer/fuzzer runtimes (only recommended by clang, and
#                                        recommendations are not installed)
#   libthrust-dev libcub-dev             Thrust for the device engine on the host where there is
#                                        no CUDA toolkit (its own copy, CCCL, is preferred)
#   python3-vtk9                         a test reads our .vtp files back with VTK's own reader
#   python3-numpy python3-h5py           checks that read results with h5py (/usr/bin/python3)
#   pybind11-dev python3-dev             the Python module (python/, docs/python.md): pybind11's CMake
#                                        package and the headers of /usr/bin/python3
#   python3-pytest                       the Python module's tests (python/tests, one CTest entry)
#   python3-matplotlib                   the plot in docs/python.md's tutorial, which the tests run
#   qt6-base-dev                         kiesel-gui (apps/kiesel-gui): Qt 6 Widgets, Gui, OpenGL and Test
#   libqt6opengl6-dev                    QOpenGLWidget (Qt6::OpenGLWidgets), which Debian 12 packages apart
#   qt6-charts-dev                       Qt Charts (Qt6::Charts): the plots of kiesel-gui's Analysis panel
#   xvfb xauth                           the GUI test runs under `xvfb-run -a` (xauth: xvfb-run's cookie)
#   libgl1-mesa-dri libglx-mesa0         Mesa's llvmpipe: OpenGL 3.3 core (4.5) in software, for Xvfb

KIESEL_DEBIAN_PACKAGES=(
    build-essential cmake ninja-build ccache pkg-config
    libyaml-cpp-dev libhdf5-dev
    libcli11-dev libspdlog-dev libfmt-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    libomp-dev clang libclang-rt-14-dev clang-format
    libthrust-dev libcub-dev
    python3-numpy python3-h5py python3-vtk9
    pybind11-dev python3-dev python3-pytest python3-matplotlib
    qt6-base-dev libqt6opengl6-dev qt6-charts-dev xvfb xauth libgl1-mesa-dri libglx-mesa0
)

kiesel_log() { printf '[kiesel] %s\n' "$*"; }

# Prints the packages of KIESEL_DEBIAN_PACKAGES that are not installed.
kiesel_missing_packages() {
    local pkg status
    for pkg in "${KIESEL_DEBIAN_PACKAGES[@]}"; do
        status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
        if [[ "$status" != "install ok installed" ]]; then
            printf '%s\n' "$pkg"
        fi
    done
}

# Installs the missing packages: apt-get update and install only when
# something is missing; as root directly, otherwise through sudo.
kiesel_ensure_packages() {
    if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
        kiesel_log "error: dpkg-query/apt-get not found; these scripts expect Debian 12." >&2
        kiesel_log "Install the equivalents of: ${KIESEL_DEBIAN_PACKAGES[*]}" >&2
        return 1
    fi
    local missing=()
    mapfile -t missing < <(kiesel_missing_packages)
    if ((${#missing[@]} == 0)); then
        kiesel_log "all ${#KIESEL_DEBIAN_PACKAGES[@]} required Debian packages are installed"
        return 0
    fi
    local sudo=()
    if ((EUID != 0)); then
        if command -v sudo >/dev/null 2>&1; then
            sudo=(sudo)
        else
            kiesel_log "error: missing Debian packages: ${missing[*]}" >&2
            kiesel_log "error: not running as root and sudo is not available; install them as root:" >&2
            kiesel_log "  apt-get update && apt-get install -y --no-install-recommends ${missing[*]}" >&2
            return 1
        fi
    fi
    kiesel_log "installing missing Debian packages: ${missing[*]}"
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
}

# Configures and builds a CMake preset (default: release).
kiesel_build() {
    local preset=${1:-release}
    kiesel_log "configuring: cmake --preset $preset"
    cmake --preset "$preset"
    kiesel_log "building: cmake --build --preset $preset"
    cmake --build --preset "$preset"
}
