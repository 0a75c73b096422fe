#!/usr/bin/env bash
# Builds the Debian package of a configured and built tree and checks it (README "Install as a
# Debian package"):
#   scripts/check-package.sh BUILD_DIR [--install]
#   1. cpack -G DEB in BUILD_DIR (configured with -DCMAKE_INSTALL_PREFIX=/usr: cpack refuses
#      otherwise, since the programs would look for their scenarios elsewhere);
#   2. lintian on the .deb: any error fails, warnings are printed;
#   3. the package extracted with dpkg-deb -x into a temporary root: its desktop entry passes
#      desktop-file-validate; its lookout prints --help and --version and renders two frames of
#      the demo scenario in the package; its lookout-gui prints --version;
#   4. with --install (root only; scripts/test.sh passes it when run as root, as .ci/run is, on
#      a throwaway machine): apt-get installs the
#      .deb with the dependencies dpkg-shlibdeps gave it, the installed lookout runs, and the
#      installed lookout-gui generates the demo from /usr/share/lookout and saves a screenshot.
#      A package that was not installed before is purged again afterwards.
set -euo pipefail

usage() { echo "usage: $0 BUILD_DIR [--install]" >&2; exit 2; }
[ $# -ge 1 ] || usage
build_dir="$(cd "$1" && pwd)"
shift
install=0
for arg in "$@"; do
  case "$arg" in
    --install) install=1 ;;
    *) usage ;;
  esac
done
[ -f "$build_dir/CPackConfig.cmake" ] || { echo "check-package: $build_dir is not a configured build tree" >&2; exit 2; }

step() { echo "check-package: $*"; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# 1. The package.
step "cpack -G DEB in $build_dir"
(cd "$build_dir" && cpack -G DEB -B "$tmp/cpack" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log" >&2; exit 1; }
debs=("$tmp"/cpack/*.deb)
if [ ${#debs[@]} -ne 1 ] || [ ! -f "${debs[0]}" ]; then
  echo "check-package: expected one .deb, got: ${debs[*]}" >&2
  exit 1
fi
deb="$build_dir/$(basename "${debs[0]}")"
mv "${debs[0]}" "$deb"
step "built $deb"
dpkg-deb -f "$deb" Package Version Architecture Depends Recommends | sed 's/^/  /'

# 2. Lintian: errors fail, warnings are printed.
step "lintian"
lintian_rc=0
lintian --fail-on error --tag-display-limit 0 "$deb" >"$tmp/lintian.log" 2>&1 || lintian_rc=$?
sed 's/^/  /' "$tmp/lintian.log"
errors=$(grep -c '^E: ' "$tmp/lintian.log" || true)
warnings=$(grep -c '^W: ' "$tmp/lintian.log" || true)
step "lintian: $errors errors, $warnings warnings"
if [ "$lintian_rc" -ne 0 ] || [ "$errors" -ne 0 ]; then
  echo "check-package: lintian failed (exit $lintian_rc)" >&2
  exit 1
fi

# 3. The extracted package: its desktop entry is valid, its programs run.
root="$tmp/root"
dpkg-deb -x "$deb" "$root"
desktop="$root/usr/share/applications/io.github.lookout.Lookout.desktop"
if [ -f "$desktop" ]; then
  desktop-file-validate "$desktop"
  step "desktop entry valid (desktop-file-validate)"
fi
data="$root/usr/share/lookout/scenarios"
[ -f "$data/demo.yaml" ] || { echo "check-package: the package has no usr/share/lookout/scenarios/demo.yaml" >&2; exit 1; }
step "extracted: lookout --version, --help"
"$root/usr/bin/lookout" --version
"$root/usr/bin/lookout" --help >"$tmp/help.txt"
grep -q '^Subcommands:' "$tmp/help.txt" || { cat "$tmp/help.txt"; exit 1; }
step "extracted: lookout sim of the packaged demo.yaml, 2 frames; lookout info"
"$root/usr/bin/lookout" sim "$data/demo.yaml" -o "$tmp/sim" --frames 2 | sed 's/^/  /'
"$root/usr/bin/lookout" info "$tmp/sim" | sed 's/^/  /'
if [ -x "$root/usr/bin/lookout-gui" ]; then
  # lookout-gui reads the bundled demo scenario: from where the package puts it, /usr/share
  # (cpack refuses a tree built for another prefix; this checks the binary that was packaged).
  grep -qaF /usr/share/lookout "$root/usr/bin/lookout-gui" ||
    { echo "check-package: usr/bin/lookout-gui does not look in /usr/share/lookout" >&2; exit 1; }
  step "extracted: lookout-gui --version"
  QT_QPA_PLATFORM=offscreen "$root/usr/bin/lookout-gui" --version
fi

# 4. The real install (root only: it changes the machine).
if [ "$install" -eq 1 ]; then
  [ "$(id -u)" -eq 0 ] || { echo "check-package: --install needs root" >&2; exit 2; }
  # One install check at a time on a machine (two test runs would purge each other's package).
  exec 9>/run/lock/lookout-check-package.lock
  flock 9
  was_installed=0
  dpkg-query -W -f='${Status}' lookout 2>/dev/null | grep -q "install ok installed" && was_installed=1
  step "apt-get install $deb"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    -o DPkg::Lock::Timeout=600 "$deb" >"$tmp/apt.log" 2>&1 ||
    { cat "$tmp/apt.log" >&2; exit 1; }
  [ "$was_installed" -eq 1 ] || trap 'dpkg --purge lookout >/dev/null; rm -rf "$tmp"' EXIT
  step "installed: $(dpkg-query -W -f='${Package} ${Version} ${Status}' lookout)"
  step "installed: /usr/bin/lookout --version, --help"
  /usr/bin/lookout --version
  /usr/bin/lookout --help >/dev/null
  if [ -x /usr/bin/lookout-gui ]; then
    # A fresh home, so the demo is generated from the installed scenarios and no settings of
    # this machine's user are read or written.
    home="$tmp/home"
    mkdir -p "$home"
    gui=(env -u XDG_DATA_HOME -u XDG_CONFIG_HOME HOME="$home" LOOKOUT_DATA_DIR=/usr/share/lookout
         /usr/bin/lookout-gui --screenshot "$tmp/shot.png" --after-frames 5)
    step "installed: lookout-gui --screenshot (generates the demo from /usr/share/lookout)"
    if [ -n "${DISPLAY:-}" ]; then
      "${gui[@]}"
    else
      xvfb-run -a -s "-screen 0 1920x1080x24" "${gui[@]}"
    fi
    if [ ! -s "$tmp/shot.png" ] || [ ! -f "$home/.local/share/lookout/demo/recording.yaml" ]; then
      echo "check-package: lookout-gui saved no screenshot or generated no demo" >&2
      exit 1
    fi
    step "installed: lookout-gui generated the demo and saved a $(stat -c %s "$tmp/shot.png")-byte screenshot"
  fi
fi
step "ok"
