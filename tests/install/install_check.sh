#!/usr/bin/env bash
# `cmake --install` into a clean folder tree, moved elsewhere afterwards: every file is in place, the desktop
# entry and the MIME type are valid, and the installed binaries run and find their data beside themselves.
# usage: install_check.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/first/usr" > "$work/install.log"
# Relocatable: the tree works wherever it is put.
mv "$work/first" "$work/moved"
usr=$work/moved/usr
fail() { echo "FAIL: $*" >&2; exit 1; }

for f in bin/fdpedit bin/fdptool share/fdpedit/guide_faces/standard.wrl.gz share/fdpedit/guide_faces/standard.fdp share/fdpedit/guide_faces/standard-iris.png \
         share/fdpedit/demo/demo-face.wrl.gz share/fdpedit/profiles/fmc-correspondence.profile \
         share/applications/fdpedit.desktop share/mime/packages/fdpedit.xml \
         share/icons/hicolor/scalable/apps/fdpedit.svg share/doc/fdpedit/README.md; do
  [ -f "$usr/$f" ] || fail "not installed: $f"
done
[ -x "$usr/bin/fdpedit" ] && [ -x "$usr/bin/fdptool" ] || fail "binaries are not executable"

if command -v desktop-file-validate > /dev/null; then
  desktop-file-validate "$usr/share/applications/fdpedit.desktop" || fail "desktop entry is not valid"
fi
grep -q '^MimeType=.*application/x-mpeg4-fdp;' "$usr/share/applications/fdpedit.desktop" || fail "desktop entry lacks the .fdp type"
grep -q '^Icon=fdpedit$' "$usr/share/applications/fdpedit.desktop" || fail "desktop entry names another icon"
if command -v update-mime-database > /dev/null; then
  update-mime-database "$usr/share/mime"
  grep -q '^50:application/x-mpeg4-fdp:\*\.fdp$' "$usr/share/mime/globs2" || fail ".fdp is not mapped to its MIME type"
fi

"$usr/bin/fdptool" info "$usr/share/fdpedit/demo/demo-face.wrl.gz" > "$work/info.txt" || fail "fdptool info on the demo face"
grep -q "surfaces" "$work/info.txt" || fail "fdptool info printed no surfaces"
grep -q "demo-face-iris.png" "$work/info.txt" || fail "the installed demo face's eyes lost their texture"
if ! grep -q "^warnings: 0$" "$work/info.txt"; then fail "the installed demo face reads with warnings: $(cat "$work/info.txt")"; fi
"$usr/bin/fdptool" suggest "$usr/share/fdpedit/demo/demo-face.wrl.gz" -o "$work/demo.fdp" > "$work/suggest.txt" ||
  fail "fdptool suggest with the installed guide face"
grep -qF "guide face $(cd "$usr/share/fdpedit/guide_faces" && pwd -P)/standard.wrl.gz" "$work/suggest.txt" ||
  fail "fdptool did not use the installed guide face: $(cat "$work/suggest.txt")"
version=$(QT_QPA_PLATFORM=offscreen "$usr/bin/fdpedit" --version)
[[ "$version" == fdpedit\ [0-9]* ]] || fail "fdpedit --version printed '$version'"
echo "installed tree OK: $(find "$usr" -type f | wc -l) files"
