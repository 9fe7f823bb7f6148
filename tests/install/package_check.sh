#!/usr/bin/env bash
# `cpack` makes a Debian package; unpacked into a clean folder tree it holds the whole installation, declares
# the Debian 12 libraries it needs, and its binaries run from there. (scripts/package-check goes further: it
# installs the package with apt into a fresh Debian 12 made by debootstrap and starts the editor there.)
# usage: package_check.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"
(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out" > "$work/cpack.log") ||
  { cat "$work/cpack.log"; fail "cpack"; }
deb=$(ls "$work"/out/fdpedit_*_amd64.deb 2> /dev/null | head -1)
[ -n "$deb" ] || fail "no .deb made: $(ls "$work/out")"

depends=$(dpkg-deb -f "$deb" Depends)
for lib in libqt6widgets6 libqt6openglwidgets6 libqt6svg6 libosmesa6 zlib1g; do
  [[ "$depends" == *"$lib"* ]] || fail "Depends lacks $lib: $depends"
done
[ "$(dpkg-deb -f "$deb" Package)" = fdpedit ] || fail "package name"

dpkg-deb -x "$deb" "$work/root"
usr=$work/root/usr
for f in bin/fdpedit bin/fdptool share/applications/fdpedit.desktop share/mime/packages/fdpedit.xml \
         share/icons/hicolor/scalable/apps/fdpedit.svg share/fdpedit/guide_faces/standard.wrl.gz; do
  [ -f "$usr/$f" ] || fail "not in the package: $f"
done
if readelf -S "$usr/bin/fdptool" | grep -q '\.debug_info'; then fail "binaries are not stripped"; fi
"$usr/bin/fdptool" suggest "$usr/share/fdpedit/demo/demo-face.wrl.gz" -o "$work/demo.fdp" > "$work/suggest.txt" ||
  fail "fdptool suggest from the unpacked package"
grep -qF "guide face $(cd "$usr/share/fdpedit/guide_faces" && pwd -P)/standard.wrl.gz" "$work/suggest.txt" ||
  fail "the unpacked fdptool did not use its own guide face"
echo "package OK: $(basename "$deb"), $(stat -c %s "$deb") bytes"
