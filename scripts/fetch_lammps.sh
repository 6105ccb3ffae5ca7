#!/usr/bin/env bash
# Fetch the LAMMPS 4Feb2025 orig tarball of Debian trixie's source package, verify its sha256
# and unpack it under build/src. apt's deb-src index lives in build/apt: the system's apt
# sources are not touched. (Debian does not serve the .dsc here, so apt-get source is not used.)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
state="$SDPD_BUILD/apt"
mkdir -p "$state/lists/partial" "$state/cache/archives/partial" "$state/sources.list.d" \
         "$state/preferences.d" "$SDPD_BUILD/downloads" "$SDPD_BUILD/src"
echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian trixie main" \
  > "$state/sources.list"
apt_opts=(-o "Dir::Etc::SourceList=$state/sources.list" -o "Dir::Etc::SourceParts=$state/sources.list.d"
          -o "Dir::State::Lists=$state/lists" -o "Dir::Cache=$state/cache"
          -o "Dir::Etc::PreferencesParts=$state/preferences.d" -o "Dir::Etc::Preferences=$state/none"
          -o Debug::NoLocking=1)
tarball="$SDPD_BUILD/downloads/lammps_${LAMMPS_VERSION_DEB}.orig.tar.xz"
if [ ! -f "$tarball" ] || ! echo "$LAMMPS_ORIG_SHA256  $tarball" | sha256sum -c --quiet 2>/dev/null; then
  say "LAMMPS source: reading Debian trixie's deb-src index (private state in $state)"
  apt-get "${apt_opts[@]}" update -q >"$SDPD_BUILD/logs/apt-src.log" 2>&1 \
    || { tail "$SDPD_BUILD/logs/apt-src.log"; die "apt-get update of the deb-src index failed"; }
  # print-uris lines: 'URI' FILENAME SIZE SHA256:...; pick the orig tarball of our version.
  uri=$(apt-get "${apt_opts[@]}" source --print-uris lammps 2>/dev/null \
        | awk -v f="lammps_${LAMMPS_VERSION_DEB}.orig.tar.xz" '$2 == f { gsub("\047", "", $1); print $1 }' \
        | head -n 1) || true
  [ -n "$uri" ] || uri="http://deb.debian.org/debian/pool/main/l/lammps/lammps_20250204%2bdfsg.1.orig.tar.xz"
  say "LAMMPS source: downloading $uri"
  curl -fL --retry 3 --progress-bar -o "$tarball.part" "$uri"
  mv "$tarball.part" "$tarball"
fi
echo "$LAMMPS_ORIG_SHA256  $tarball" | sha256sum -c --quiet \
  || { rm -f "$tarball"; die "checksum mismatch for $tarball (expected $LAMMPS_ORIG_SHA256)"; }
say "LAMMPS source: checksum verified, unpacking"
rm -rf "$SDPD_BUILD/src/lammps-4Feb2025"
tar -C "$SDPD_BUILD/src" -xf "$tarball"
touch "$SDPD_BUILD/src/.verified"
