# Shared by scripts/demo and scripts/test: install what is missing, then configure and build.
# Sourced, not run.

ARMCAP_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
ARMCAP_PACKAGES=(cmake g++ make libeigen3-dev libnlopt-cxx-dev libcli11-dev nlohmann-json3-dev
                 doctest-dev libboost-dev liborocos-kdl-dev liburdfdom-dev libdart-dev libdart-utils-urdf-dev
                 libmujoco-dev clang-format cppcheck clang-14 libclang-rt-14-dev parallel
                 pybind11-dev python3-dev python3-numpy python3-matplotlib)

# The tests' Slurm stage also needs a scheduler (scripts/slurm/test-cluster), their Python
# stage pytest (tests/python).
ARMCAP_TEST_PACKAGES=(slurm-wlm munge python3-pytest)

# armcap_install_packages [more packages...]: ARMCAP_PACKAGES and those given.
armcap_install_packages() {
  local missing=()
  for p in "${ARMCAP_PACKAGES[@]}" "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "armcap: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# armcap_build DIR TARGETS [extra cmake arguments...]; TARGETS one or more, space-separated
# ("armcap_cli armcap_python"); "all" builds everything.
armcap_build() {
  local dir="$1" targets
  read -r -a targets <<<"$2"
  shift 2
  cmake -S "$ARMCAP_ROOT" -B "$ARMCAP_ROOT/$dir" "$@" >/dev/null
  cmake --build "$ARMCAP_ROOT/$dir" --target "${targets[@]}" -j "$(nproc)"
}
