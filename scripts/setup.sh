#!/usr/bin/env bash
# Installs the Debian 12 packages grabcut3d needs to build, test and run its demo.
# Idempotent: when every package is already installed it only checks and returns.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libpcl-dev libvtk9-dev libeigen3-dev libflann-dev
  libboost-dev libboost-graph-dev libboost-program-options-dev
  nlohmann-json3-dev
  googletest libgtest-dev
  # The viewer and `grabcut3d render`: VTK 9.1 of Debian renders through GLX only, so without a
  # display they run under xvfb-run, whose GLX is Mesa's software OpenGL (llvmpipe); Xlib to
  # check for a display first.
  xvfb xauth libgl1-mesa-dri libglx-mesa0 libx11-dev
  # `grabcut3d capture` reads .oni recordings and devices through PCL's OpenNI2Grabber: the
  # OpenNI2 headers, and the runtime with its OniFile driver (recordings) and PS1080 driver.
  libopenni2-dev libopenni2-0
  # The Python module (modules/python) and its tests: pybind11 and Python's headers to build it,
  # numpy for its arrays, pytest to run its tests, Open3D for the example and its test.
  pybind11-dev python3-dev python3-numpy python3-pytest python3-open3d
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
  "${missing[@]}" > /tmp/grabcut3d-apt.log 2>&1 || {
  tail -n 30 /tmp/grabcut3d-apt.log >&2
  echo "setup: apt-get install failed (log: /tmp/grabcut3d-apt.log)" >&2
  exit 1
}
echo "setup: done"
