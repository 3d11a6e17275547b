#!/usr/bin/env bash
# Installs everything texplore builds and tests with, from Debian 12's
# packages (run as root on a fresh machine). One package per line below.
set -euo pipefail
packages=(
  g++ cmake ninja-build pkg-config
  libboost-dev              # Boost.DLL 1.74 (header-only with BOOST_DLL_USE_STD_FS)
  libtbb-dev                # oneTBB 2021.8: planning arenas, parallel trials
  libyaml-cpp-dev           # yaml-cpp 0.7: experiment composition
  libeigen3-dev             # Eigen 3.4: M5 leaf regressions
  libcli11-dev              # CLI11 2.1 (header-only): the texplore command line
  libgtest-dev libgmock-dev # GoogleTest 1.12
  libbenchmark-dev          # Google Benchmark 1.7
  openmpi-bin libopenmpi-dev # OpenMPI 4.1: texplore sweep over many machines (optional)
  gnuplot-nox               # gnuplot 5.4: texplore plot (PNG/SVG learning curves)
  clang libclang-rt-14-dev  # clang 14 and its libFuzzer/sanitizer runtimes: fuzz/ (tools/test.sh)
  libroscpp-dev             # ROS 1 roscpp 1.15 (Noetic): ros_env, texplore ros-serve (-DTEXPLORE_WITH_ROS=ON)
  python3-rosmaster         # rosmaster: the ROS master the ROS tests start on a free port
  python3-genmsg python3-genpy # ROS's message tools: test_rl_msgs checks rl_msgs' MD5 sums and bytes against them
  python3-rostopic          # rostopic echo/pub (docs/ros.md)
)
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
echo "texplore: dependencies installed"
