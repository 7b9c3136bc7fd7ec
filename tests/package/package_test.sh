#!/usr/bin/env bash
# package_test.sh CPACK BUILD_DIR SCRATCH: make the .deb, unpack it into SCRATCH, run the installed
# program from there, and check what the package holds and depends on.
set -euo pipefail
cpack=$1 build=$2 scratch=$3
rm -rf "$scratch"; mkdir -p "$scratch/out" "$scratch/root"
fail() { echo "package_test: $*" >&2; exit 1; }

"$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/out" >"$scratch/cpack.log" 2>&1 ||
  { cat "$scratch/cpack.log" >&2; fail "cpack failed"; }
deb=$(ls "$scratch"/out/evmc_*.deb 2>/dev/null | head -n 1)
[ -n "$deb" ] || fail "no evmc_*.deb in $scratch/out"
echo "package: $(basename "$deb")"

depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for lib in libqt6core6 libqt6widgets6 libqt6serialport6 libode; do
  grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib"
done

dpkg-deb -x "$deb" "$scratch/root"
r=$scratch/root/usr
for f in bin/evmc bin/evmc-txemu share/applications/evmc.desktop share/icons/hicolor/scalable/apps/evmc.svg \
         share/mime/packages/evmc.xml share/man/man1/evmc.1 share/evmc/scripts/pivot.json \
         share/evmc/shapes/chair.json share/evmc/translations/evmc_de.qm share/doc/evmc/README.md; do
  [ -e "$r/$f" ] || fail "the package lacks /usr/$f"
done
if [ -e "$build/bin/evmc-txsim" ]; then [ -e "$r/bin/evmc-txsim" ] || fail "the package lacks evmc-txsim"; fi
if [ -e "$build/firmware/avr/evmc-transmitter.hex" ]; then
  [ -e "$r/share/evmc/firmware/evmc-transmitter.hex" ] || fail "the package lacks the transmitter image"
fi
grep -q 'glob pattern="\*.evmc"' "$r/share/mime/packages/evmc.xml" || fail "the MIME type does not claim *.evmc"
if command -v desktop-file-validate >/dev/null; then desktop-file-validate "$r/share/applications/evmc.desktop"; fi

# The installed program, run from the scratch root with the build and source trees out of reach.
cd "$scratch"
version=$("$r/bin/evmc" --version) || fail "evmc --version failed"
echo "$version"
grep -qE '^evmc [0-9]+\.[0-9]+\.[0-9]+$' <<<"$version" || fail "unexpected --version output: $version"
out=$("$r/bin/evmc" run-script "$r/share/evmc/scripts/pivot.json") || fail "evmc run-script failed"
grep -q "pivot (180 degrees) on cube 1" <<<"$out" || fail "run-script printed: $out"
"$r/bin/evmc" check "$r/share/evmc/shapes/chair.json" | grep -q "OK (19 cubes" || fail "evmc check of the installed chair failed"
echo "package_test: OK"
