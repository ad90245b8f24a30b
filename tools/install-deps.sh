#!/bin/bash
# Installs the Debian packages in tools/debian-packages.txt that are not installed yet
# (LF_DEBIAN_PACKAGES names another list, one package a line).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
list="${LF_DEBIAN_PACKAGES:-$here/debian-packages.txt}"
mapfile -t wanted < <(grep -v -e '^#' -e '^$' "$list")

missing=()
for pkg in "${wanted[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
  [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "[deps] all ${#wanted[@]} Debian packages are installed"
  exit 0
fi

if [[ $(id -u) -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null; then
  as_root=(sudo)
else
  echo "[deps] ERROR: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi

echo "[deps] installing ${#missing[@]} Debian packages: ${missing[*]}"
"${as_root[@]}" apt-get update -qq
# One apt-cache call for all of them; its whole output is read (grep -q would close the
# pipe early, and under pipefail apt-cache's SIGPIPE would count as "not available").
policy="$(apt-cache policy "${missing[@]}" 2>/dev/null || true)"
mapfile -t available < <(awk '/^[^ ]/ { pkg = $1; sub(/:$/, "", pkg) }
  /^  Candidate: / && $2 != "(none)" { print pkg }' <<<"$policy")
unavailable=()
for pkg in "${missing[@]}"; do
  found=false
  for have in "${available[@]}"; do [[ "$have" == "$pkg" ]] && { found=true; break; }; done
  $found || unavailable+=("$pkg")
done
if [[ ${#unavailable[@]} -gt 0 ]]; then
  echo "[deps] ERROR: not available from this machine's apt sources: ${unavailable[*]}" >&2
  echo "[deps] leader_follower needs Debian 12 or 13 (or Ubuntu 24.04) with the main component." >&2
  exit 1
fi
log="${TMPDIR:-/tmp}/leader_follower-apt.log"
if ! DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y --no-install-recommends \
    "${missing[@]}" >"$log" 2>&1; then
  echo "[deps] ERROR: apt-get install failed; last lines of $log:" >&2
  tail -n 20 "$log" >&2
  exit 1
fi
echo "[deps] installed (log: $log)"
