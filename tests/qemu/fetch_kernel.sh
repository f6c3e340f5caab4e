#!/usr/bin/env bash
# Fetches Debian's stock kernel for the SocketCAN VM test into a cache directory and prints the
# directory with what the test needs from it (boot/vmlinuz-* and the CAN modules under
# lib/modules/*/). Idempotent: the package (.deb) stays in the cache, and a kernel already
# unpacked there is reused without asking apt.
#
# The versioned image package is the one the `linux-image-amd64` metapackage depends on (apt-cache
# depends), fetched with `apt-get download` and unpacked with `dpkg -x`: nothing is installed.
#
# usage: fetch_kernel.sh CACHE_DIR
set -euo pipefail
cache=${1:?usage: fetch_kernel.sh CACHE_DIR}
mkdir -p "$cache"
cache=$(cd "$cache" && pwd)

say() { printf 'fetch_kernel: %s\n' "$*" >&2; }
fail() { printf 'fetch_kernel: FAILED: %s\n' "$*" >&2; exit 1; }

resolve() {
  apt-cache depends linux-image-amd64 2>/dev/null |
    awk '$1 == "Depends:" && $2 ~ /^linux-image-[0-9]/ { print $2; exit }'
}

# An already unpacked kernel, newest first (for the offline case).
cached() {
  local d
  for d in $(ls -1d "$cache"/linux-image-*-amd64 2>/dev/null | sort -rV); do
    if [ -f "$d/.unpacked" ]; then echo "$d"; return 0; fi
  done
  return 1
}

pkg=$(resolve || true)
if [ -z "$pkg" ] && [ "$(id -u)" -eq 0 ]; then
  say "linux-image-amd64 is unknown to apt-cache; running apt-get update"
  apt-get update -q >&2 || true
  pkg=$(resolve || true)
fi
if [ -z "$pkg" ]; then
  if d=$(cached); then
    say "apt cannot resolve linux-image-amd64; using the cached $(basename "$d")"
    echo "$d"
    exit 0
  fi
  fail "cannot resolve linux-image-amd64 with apt-cache (run apt-get update?)"
fi

dir="$cache/$pkg"
if [ -f "$dir/.unpacked" ]; then
  echo "$dir"
  exit 0
fi

deb=$(ls -1 "$cache/${pkg}"_*.deb 2>/dev/null | head -n 1 || true)
if [ -z "$deb" ]; then
  say "downloading $pkg"
  # apt-get download writes to the current directory; as root it warns that it cannot drop to the
  # _apt user for a directory _apt cannot write: harmless.
  if ! (cd "$cache" && apt-get download -q "$pkg" >&2); then
    if [ "$(id -u)" -eq 0 ]; then
      say "download failed; running apt-get update and retrying"
      apt-get update -q >&2 || true
      (cd "$cache" && apt-get download -q "$pkg" >&2) || true
    fi
  fi
  deb=$(ls -1 "$cache/${pkg}"_*.deb 2>/dev/null | head -n 1 || true)
  if [ -z "$deb" ]; then
    if d=$(cached); then
      say "cannot download $pkg; using the cached $(basename "$d")"
      echo "$d"
      exit 0
    fi
    fail "cannot download $pkg"
  fi
fi

say "unpacking $(basename "$deb")"
# dpkg -x unpacks the whole package (about 400 MB of modules); only the kernel and the CAN
# modules the test loads are kept, the package stays cached beside them.
rm -rf "$dir.tmp" "$dir.new"
dpkg -x "$deb" "$dir.tmp"
vmlinuz=$(ls -1 "$dir.tmp"/boot/vmlinuz-* 2>/dev/null | head -n 1)
[ -n "$vmlinuz" ] || fail "$deb has no boot/vmlinuz-*"
mkdir -p "$dir.new/boot"
cp "$vmlinuz" "$dir.new/boot/"
(cd "$dir.tmp" && find lib/modules \( -name 'can.ko*' -o -name 'can-dev.ko*' -o -name 'can-raw.ko*' \
   -o -name 'vcan.ko*' \) -print) | while read -r m; do
  mkdir -p "$dir.new/$(dirname "$m")"
  cp "$dir.tmp/$m" "$dir.new/$m"
done
rm -rf "$dir.tmp" "$dir"
mv "$dir.new" "$dir"
touch "$dir/.unpacked"
echo "$dir"
