#!/usr/bin/env bash
# Installs every build and test dependency of Pinch from Debian 12's packages (the only source we use).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PKGS=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev          # core: linear algebra
  libassimp-dev          # io: STL/OBJ/PLY/OFF/DAE import
  libfcl-dev libccd-dev  # collide: gripper vs part and pile
  libhdf5-dev            # io: grasp database
  nlohmann-json3-dev     # io: hand-edited JSON files
  libcli11-dev           # cli: the pinch command line
  libqhull-dev           # grasp: reference epsilon hull (libqhull_r)
  libcgal-dev            # geom: constructive solid geometry of the bundled con-rod
  libbullet-dev          # bin: physically simulated random piles
  libmujoco-dev          # bin: the picks' second physics engine
  libboost-dev           # bin: Boost.Math distributions for the pick experiment's tests and intervals
  liburdfdom-dev libsdformat-dev libtinyxml2-dev  # describe: URDF, SDF, and XML for our xacro expander
  libssl-dev             # io: SHA-256 content hashes of inputs
  libgtest-dev libgmock-dev libbenchmark-dev  # tests and benchmarks
  coinor-libclp-dev      # tests: COIN-OR's LP solver checks the load measure's closed form
  libosmesa6-dev         # render: headless off-screen GL 3.3 core context
  libgl-dev libegl-dev   # render: GL headers and the windowed context's libGL
  libglfw3-dev           # render/studio: the window and input
  python3-glad           # render: GL loader generated at build time (glad 2)
  libimgui-dev           # studio: Dear ImGui and its shipped backend sources
  libstb-dev             # render: PNG writing and reading (stb_image_write, stb_image)
  xvfb xauth             # tests: the real GLFW window under a virtual X server
  clang-14 libclang-rt-14-dev  # tests: libFuzzer targets and the sanitizer runtimes clang needs
  python3 python3-dev pybind11-dev  # python: the pinch module, built against Debian's own python3
  libopenmpi-dev openmpi-bin  # cli: pinch batch over MPI ranks (mpirun)
  python3-numpy python3-h5py python3-yaml  # python and tests: numpy arrays; the exports read back as the field's tools read them
  libopen3d-dev          # sensing: point clouds, FPFH features, DBSCAN segments and ICP for the sensed piles
)
# apt-get update only when the package lists are missing or older than a day
if [ -z "$(find /var/lib/apt/lists -maxdepth 1 -name '*Packages*' -mtime -1 2>/dev/null | head -n1)" ]; then
  $SUDO apt-get update -q
fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
echo "install-deps: all ${#PKGS[@]} packages present"
