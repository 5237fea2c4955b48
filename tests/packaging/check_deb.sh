#!/usr/bin/env bash
# Builds the .deb with cpack into a temporary directory and checks, with
# dpkg-deb, that it holds what an install on a fresh Debian 12 needs and
# declares the packages that provide the rest. Fails on the first thing
# missing, naming it.
#
# usage: check_deb.sh CPACK CPACK_CONFIG VERSION INSTALL_PREFIX DATA_DIR RESOURCE_DIR
#   DATA_DIR      where the programs look for their data (PASSAGE_INSTALL_DATADIR)
#   RESOURCE_DIR  the source tree's resources/, whose runtime data must all be shipped
set -euo pipefail

if [ $# -ne 6 ]; then
  echo "usage: $0 CPACK CPACK_CONFIG VERSION INSTALL_PREFIX DATA_DIR RESOURCE_DIR" >&2
  exit 2
fi
cpack="$1" config="$2" version="$3" prefix="$4" datadir="$5" resources="$6"

failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

for tool in dpkg-deb dpkg-shlibdeps file; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool not found (apt-get install dpkg-dev file)" >&2; exit 1; }
done

work="$(mktemp -d "${TMPDIR:-/tmp}/passage-deb-test.XXXXXX")"
trap 'rm -rf "$work"' EXIT

echo "== cpack -G DEB into $work"
if ! "$cpack" -G DEB --config "$config" -B "$work/out" >"$work/cpack.log" 2>&1; then
  cat "$work/cpack.log" >&2
  echo "FAIL: cpack did not build the package" >&2
  exit 1
fi

arch="$(dpkg --print-architecture)"
deb="$work/out/passage_${version}_${arch}.deb"
if [ ! -f "$deb" ]; then
  echo "FAIL: expected $(basename "$deb"); cpack wrote:" >&2
  ls -l "$work/out" >&2
  exit 1
fi
echo "== $(basename "$deb")"

dpkg-deb -I "$deb" >"$work/info"
dpkg-deb -c "$deb" >"$work/list"
cat "$work/info"

# --- control fields --------------------------------------------------------
field() { sed -n "s/^ $1: //p" "$work/info"; }
[ "$(field Package)" = passage ] || fail "Package is '$(field Package)', expected passage"
[ "$(field Version)" = "$version" ] || fail "Version is '$(field Version)', expected $version"
[ "$(field Architecture)" = "$arch" ] || fail "Architecture is '$(field Architecture)', expected $arch"
[ "$(field Section)" = science ] || fail "Section is '$(field Section)', expected science"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
[ -n "$(field Description)" ] || fail "no Description"

depends="$(field Depends)"
echo "== Depends: $depends"
[ -n "$depends" ] || fail "no Depends field"
# One package name per entry, without version constraints or alternatives' bars.
dep_names="$(printf '%s\n' "$depends" | sed 's/[,|]/\n/g' | sed 's/(.*//; s/^ *//; s/ *$//' | sed '/^$/d')"
need_dep() { # regex (whole name), why
  printf '%s\n' "$dep_names" | grep -Eqx "$1" || fail "Depends lacks $1 ($2)"
}
need_dep 'libqt6widgets6'     'shlibdeps: the window'
need_dep 'libqt6charts6'      'shlibdeps: the rpm chart'
need_dep 'libgdal[0-9]+'      'shlibdeps: land and forecast files'
need_dep 'libproj[0-9]+'      'shlibdeps: geodesics'
need_dep 'libqt6svg6'         'explicit: SVG icon plugins'
need_dep 'qt6-qpa-plugins'    'explicit: the xcb platform plugin'
need_dep 'fonts-dejavu-core'  'explicit'
need_dep 'gdal-data'          'explicit'
need_dep 'proj-data'          'explicit'

# --- files -----------------------------------------------------------------
# dpkg-deb -c prints "perms owner size date time ./path"; keep the paths.
awk '{print $NF}' "$work/list" | sed 's|^\./|/|; s|/$||' >"$work/paths"
have() { # absolute path in the package, what it is
  grep -Fqx "$1" "$work/paths" || fail "missing $1 ($2)"
}
bindir="$prefix/bin"
share="$prefix/share"
have "$bindir/passage"                                  'the desktop planner'
have "$bindir/passage-cli"                              'the command-line planner'
have "$prefix/libexec/passage/passage-forecast-probe"   'reads NetCDF forecasts in a process of its own'
have "$share/applications/passage.desktop"              'desktop entry'
have "$share/icons/hicolor/scalable/apps/passage.svg"   'icon'
have "$share/metainfo/io.passage.Passage.metainfo.xml"  'AppStream metadata'
grep -Eq "^${datadir}/land/[^/]+\.geojson$" "$work/paths" || fail "no land/*.geojson under $datadir"

# Every runtime file of resources/ (land, ports, fonts, their SOURCE.md and
# LICENSE*), at the same relative path under the data directory.
shipped=0
while IFS= read -r -d '' f; do
  rel="${f#"$resources"/}"
  case "$rel" in screenshots/*|icons/*|*.qrc|.*|*/.*) continue ;; esac
  have "$datadir/$rel" "resources/$rel"
  shipped=$((shipped + 1))
done < <(find "$resources" -type f -print0)
[ "$shipped" -gt 0 ] || fail "found no runtime files in $resources"
for licence in land/SOURCE.md land/LICENSE.world-atlas.txt fonts/LICENSE-DejaVu.txt \
               ports/SOURCE.md ports/LICENSE.sea-ports.txt; do
  have "$datadir/$licence" 'licence of shipped data'
done
if grep -Fq "$datadir/screenshots" "$work/paths"; then fail "screenshots are shipped; they are for the README only"; fi

# --- the contents agree with each other -----------------------------------
dpkg-deb -x "$deb" "$work/root"
root="$work/root"

# The data directory checked above is PASSAGE_INSTALL_DATADIR, the path
# compiled into the programs, so the land file is where they will look.
# (Not grepped from the binaries: GCC builds such short strings from
# immediate stores, so the path does not appear in them as text.)
# The packaged, stripped programs must still run.
for prog in passage passage-cli; do
  exe="$root$bindir/$prog"
  [ -f "$exe" ] || continue
  file -b "$exe" | grep -Eq '^ELF .*(executable|shared object)' ||
    fail "$bindir/$prog is not an ELF program: $(file -b "$exe")"
  if ! out="$(QT_QPA_PLATFORM=offscreen ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0}" "$exe" --version 2>&1)"; then
    fail "$bindir/$prog --version failed: $out"
  elif ! printf '%s\n' "$out" | grep -Fq "$version"; then
    fail "$bindir/$prog --version says '$out', expected $version"
  fi
done

desktop="$root$share/applications/passage.desktop"
if [ -f "$desktop" ]; then
  exec_prog="$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "$desktop")"
  icon="$(sed -n 's/^Icon=//p' "$desktop")"
  [ -f "$root$bindir/$exec_prog" ] || fail "passage.desktop runs '$exec_prog', not in $bindir"
  [ "$icon" = passage ] || fail "passage.desktop names icon '$icon', the package installs 'passage'"
  if command -v desktop-file-validate >/dev/null; then
    desktop-file-validate "$desktop" || fail "desktop-file-validate rejects passage.desktop"
  else
    echo "note: desktop-file-validate not installed (desktop-file-utils); entry not validated"
  fi
fi

metainfo="$root$share/metainfo/io.passage.Passage.metainfo.xml"
if [ -f "$metainfo" ]; then
  grep -Fq '<launchable type="desktop-id">passage.desktop</launchable>' "$metainfo" ||
    fail "metainfo does not launch passage.desktop"
  grep -Fq "<release version=\"$version\"" "$metainfo" ||
    fail "metainfo has no <release> for version $version"
  if command -v appstreamcli >/dev/null; then
    appstreamcli validate --no-net "$metainfo" || fail "appstreamcli rejects the metainfo"
  else
    echo "note: appstreamcli not installed (appstream); metainfo not validated"
  fi
fi

if [ "$prefix" != /usr ]; then
  echo "note: the package installs under $prefix; a Debian release is configured with -DCMAKE_INSTALL_PREFIX=/usr"
fi

echo "== $(wc -l <"$work/paths") entries, $shipped resource files"
if [ "$failures" -gt 0 ]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "OK: $(basename "$deb")"
