#!/usr/bin/env bash
# Installs the Debian packages mmbench needs that are missing. Idempotent; silent when nothing
# is missing. Runs as root, or through sudo when it is there.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libmujoco-dev libqhull-dev       # MuJoCo 2.2.2 (its CMake config names qhull's headers)
  libeigen3-dev liborocos-kdl-dev liburdfdom-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev googletest libgtest-dev
  libosmesa6-dev libpng-dev libassimp-dev libtinyxml2-dev
  libmeshoptimizer-dev              # import-urdf --simplify-visuals
  libboost-math-dev                 # Boost.Math: the statistics' distributions
  libnlopt-cxx-dev                  # NLopt: mmbench tune's searches
  python3-scipy                     # tests/stats: SciPy's reference values
  libglfw3-dev xvfb xauth           # mmbench view; its test runs under Xvfb
  python3-matplotlib python3-numpy  # scripts/plot_*.py
  python3-dev python3-pybind11 python3-pytest python3-pandas  # the Python module and its tests
  jupyter-nbconvert python3-ipykernel  # examples/python's notebook, executed headless by a test
  jupyter-notebook                  # and opened: jupyter notebook examples/python/rank.ipynb
  ffmpeg                            # render's and ablation --render's video.mp4; ffprobe for its test
  parallel                          # GNU parallel: the sweep test's shards at once
  slurm-wlm munge                   # a single-node Slurm 22.05: tests/scripts/slurm_test.sh
  clang libclang-rt-14-dev          # libFuzzer and clang's sanitizers: scripts/test.sh's fuzzing
  chromium                          # headless: tests/scripts/report_chromium_test.sh loads a report
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
((${#missing[@]} == 0)) && exit 0

sudo=""
[[ $(id -u) -ne 0 ]] && sudo=sudo
echo "setup: installing ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
