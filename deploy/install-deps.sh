#!/usr/bin/env bash
# Installs every Debian package handpick needs to build, test and run. Idempotent: packages
# already present are skipped and `apt-get update` runs at most once per call.
# Works as root or through sudo. Nothing else is ever installed by hand.
#
#   deploy/install-deps.sh            everything: build, run, every test and CI job
#   deploy/install-deps.sh --demo     only what building and running the programs needs
#                                     (deploy/run-demo.sh: no test tools, clang or Chromium)
set -euo pipefail

# Building and running the programs.
packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates ccache
  cyclonedds-dev cyclonedds-tools
  libeigen3-dev libprotobuf-dev protobuf-compiler
  libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev zlib1g-dev
  libzstd-dev liblz4-dev libgpiod-dev
  libboost1.81-dev libssl-dev
  libsqlite3-dev  # the harvest log (shared/harvest_log)
  # The camera process (robot_server/camera): GStreamer 1.22, x264enc (-ugly), V4L2, JPEG
  # decoding; its live video over WebRTC: webrtcbin (-bad), rtph264pay (-good), libnice's ICE
  # elements (-nice).
  libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev libgstreamer-plugins-bad1.0-dev
  gstreamer1.0-plugins-base gstreamer1.0-plugins-good gstreamer1.0-plugins-bad
  gstreamer1.0-plugins-ugly gstreamer1.0-nice gstreamer1.0-tools
)
# The tests, the benchmarks and the CI jobs.
test_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev
  liborocos-kdl-dev  # the IK benchmark's baseline (KDL)
  zstd lz4  # command-line tools: tests/js/mcap_validate.mjs decompresses MCAP chunks (Node 18)
  iproute2 openssl procps
  sqlite3  # the command-line shell: tests read harvest logs independently of the code
  ffmpeg  # ffprobe/ffmpeg decode the recorded camera video (tests/robot_server/camera)
  clang-14 libclang-rt-14-dev llvm-14
  iptables libnetfilter-queue-dev tcpdump
  faketime  # libfaketime: each program its own wall clock (tests/network/two_clocks_test.cc)
  coturn  # turnserver: the camera's video through a TURN relay (tests/robot_server/camera/camera_turn_test.cc)
  chromium dpkg-dev file systemd
)
case "${1:-}" in
  --demo) ;;
  "") packages+=("${test_packages[@]}")
      # Node.js and npm for the checks in tests/js; a machine that already has a newer Node.js
      # (with its own npm) keeps it.
      command -v npm >/dev/null || packages+=(nodejs npm) ;;
  -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "install-deps: unknown argument '$1' (see --help)" >&2; exit 2 ;;
esac

sudo_cmd=()
if [[ $(id -u) != 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root or install sudo" >&2; exit 2; }
  sudo_cmd=(sudo)
fi

# One dpkg-query for the whole list (a second run asks nothing else): it prints the packages it
# knows, installed or not; those not printed as installed are missing.
declare -A installed=()
while read -r name state; do
  [[ $state == "install ok installed" ]] && installed[$name]=1
done < <(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null || true)
missing=()
for p in "${packages[@]}"; do
  [[ -n ${installed[$p]:-} ]] || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
# unsafe-io: dpkg skips its fsync after every unpacked file (slow on a fresh root's many
# files); an install cut off by a power loss is redone by running this again.
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
  -o Dpkg::Options::=--force-unsafe-io "${missing[@]}" >/dev/null
echo "install-deps: done"
