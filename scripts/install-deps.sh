#!/usr/bin/env bash
# Installs every Debian 12 package Lookout needs to build, test, run and package.
# Idempotent: packages already present are left alone. Run as root (or with sudo).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git clang-format
  # core libraries
  libopencv-dev libopencv-contrib-dev libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev
  libcli11-dev libspdlog-dev libfmt-dev
  # GUI: Qt 5.15 and the VTK 9.1 built against it
  qtbase5-dev qtbase5-dev-tools libqt5opengl5-dev libvtk9-dev libvtk9-qt-dev
  # the alert tones: Qt Multimedia, and its audio plugins (PulseAudio, ALSA) to find an output
  qtmultimedia5-dev libqt5multimedia5-plugins
  # video codecs for recordings (FFV1 in Matroska), the libav the writer uses, tools to inspect them
  ffmpeg libavformat-dev libavcodec-dev libavutil-dev
  # GStreamer back-end for live cameras (rtspsrc, decoders); -ugly has x264enc, -rtsp and the
  # -dev packages the loopback RTSP server the live tests stream from
  gstreamer1.0-plugins-base gstreamer1.0-plugins-good gstreamer1.0-plugins-ugly gstreamer1.0-libav
  gstreamer1.0-tools gstreamer1.0-rtsp libgstrtspserver-1.0-dev libgstreamer1.0-dev
  libgstreamer-plugins-base1.0-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth
  # fuzzing the parsers (scripts/fuzz.sh): clang with libFuzzer and the sanitizers' runtimes,
  # llvm-symbolizer for readable reports
  clang libclang-rt-14-dev llvm
  # scripts/soak.sh's summary
  python3
  # geodesy of the navigation layer (src/core/nav/geodesy.cc, issue 18)
  libgeographiclib-dev
  # gpsdecode, the independent AIS decoder the nav tests compare against (issue 18); gpsd and
  # gpsfake (gpsd-clients) for the bridge tests' real gpsd; libgps for the gpsd:// input
  gpsd-clients gpsd libgps-dev
  # the Debian package: dpkg-shlibdeps for its dependencies, lintian and desktop-file-validate
  # to check it (scripts/check-package.sh)
  dpkg-dev lintian desktop-file-utils
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
