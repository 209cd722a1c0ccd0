#!/usr/bin/env bash
# Installs Strider's Debian packages (only those missing), then configures and builds.
# Usage: scripts/setup.sh [BUILD_DIR]    (default: build; STRIDER_BUILD_TYPE, default Release)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-"$root/build"}

# Every package the project needs, from Debian 12's archive and nowhere else.
packages=(
  build-essential   # gcc, g++, make; cc also compiles exported C programs in tests
  cmake
  ninja-build
  clang-format      # the format check that runs with the tests
  clang             # scripts/fuzz.sh: the libFuzzer targets of tests/fuzz
  libclang-rt-14-dev # libFuzzer and the sanitizers' runtimes for clang
  libgtest-dev
  libgmock-dev
  libbenchmark-dev  # Google Benchmark, for bench/
  libpagmo-dev      # pagmo2, the peer that bench/pagmo_peer compares Strider with
  linux-perf        # bench/run: the share of CPU time inside ODE
  time              # bench/run: /usr/bin/time measures peak memory per rank
  libcli11-dev      # the strider command line
  pkg-config
  libode-dev        # Open Dynamics Engine 0.16, double precision
  libeigen3-dev
  libhdf5-dev       # run files and trajectories
  libtomlplusplus-dev # configuration files
  libboost-serialization-dev # checkpoints and migrants
  openmpi-bin       # mpirun
  slurm-wlm         # tests/cluster: a one-node Slurm cluster the tests start (sbatch, srun)
  munge             # Slurm's authentication, for that cluster
  libopenmpi-dev    # the island model's MPI transport
  python3           # command-line tests
  python3-h5py      # tests read HDF5 files back as a user's notebook does
  python3-numpy
  python3-pandas    # notebooks/: run files as DataFrames
  python3-matplotlib # notebooks/: the figures
  python3-pil       # notebooks/: the gait animation (GIF) and its test
  jupyter-nbconvert # notebooks/: executed headless by the tests and by users
  python3-ipykernel # notebooks/: the Python kernel nbconvert executes them in
  libjs-three       # strider view: three.js, inlined into the viewer's page
  chromium          # strider view's tests open the page in a headless browser
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${STRIDER_BUILD_TYPE:-Release}" >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
