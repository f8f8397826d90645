# Shared by scripts/test and scripts/demo: install what is missing, configure and build (Release).
# Sourced, not run. Expects to be sourced from the repository root.

# Every Debian package the project needs to build and test. Keep README.md's list in step.
SSL_PACKAGES=(
  cmake ninja-build g++ make pkg-config
  libcli11-dev libeigen3-dev libfmt-dev nlohmann-json3-dev
  libprotobuf-dev protobuf-compiler
  catch2 libbenchmark-dev libcairo2-dev zlib1g-dev libsimdjson-dev libbox2d-dev libsodium-dev liblua5.4-dev
  clang libclang-rt-14-dev
)

ssl_log() { printf '[%s] %s\n' "$(basename "$0")" "$*" >&2; }

# One `apt-get update`, then `apt-get install -y` of exactly the packages that are missing.
ssl_install_missing() {
  local missing=() pkg
  for pkg in "${SSL_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
      missing+=("$pkg")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  if [ "$(id -u)" -ne 0 ]; then
    ssl_log "missing Debian packages: ${missing[*]}"
    ssl_log "run this script as root, or: sudo apt-get install -y ${missing[*]}"
    return 1
  fi
  ssl_log "installing missing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Configures build/ (Release) when it is new or its options changed, then builds with all cores.
ssl_build() {
  local werror="${SSL_WERROR:-OFF}"
  local want="-DCMAKE_BUILD_TYPE=Release -DSSL_WERROR=${werror}"
  if [ ! -f build/CMakeCache.txt ] || [ "$(cat build/.ssl-configured 2>/dev/null)" != "$want" ]; then
    ssl_log "configuring build/ ($want)"
    mkdir -p build
    # shellcheck disable=SC2086
    cmake -S . -B build -G Ninja $want >build/configure.log 2>&1 || {
      cat build/configure.log >&2
      return 1
    }
    echo "$want" >build/.ssl-configured
  fi
  ssl_log "building with $(nproc) cores"
  cmake --build build --parallel "$(nproc)"
}
