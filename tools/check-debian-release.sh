#!/bin/bash
# Runs `make test` (or another target) as a new user would on a fresh Debian release: a
# minimal root made by debootstrap, with git, make and sudo only, a user with sudo, and a
# clone of this repository's HEAD. Not part of `make test`: it downloads the whole package
# set (~780 packages) and builds from cold: about 1 h on a busy 2-core machine. Needs root
# and debootstrap.
#   sudo bash tools/check-debian-release.sh trixie /var/tmp/lf-trixie [make target]
# LF_DEBIAN_MIRROR names the mirror (debootstrap's default otherwise); LF_DEMO_PORT is passed
# on. The root is kept for a rerun (delete it to start afresh); the servers the tests start
# listen on 127.0.0.1 of this machine. The last line names release, commit, exit status and
# wall time.
set -euo pipefail
release="${1:?usage: check-debian-release.sh RELEASE ROOT_DIR [make target]}"
root="${2:?usage: check-debian-release.sh RELEASE ROOT_DIR [make target]}"
target="${3:-test}"
repo="$(cd "$(dirname "$0")/.." && pwd)"
user=lf

[[ $(id -u) -eq 0 ]] || { echo "[check] ERROR: needs root (debootstrap, chroot)" >&2; exit 1; }
command -v debootstrap >/dev/null ||
  { echo "[check] ERROR: debootstrap is not installed (apt-get install debootstrap)" >&2; exit 1; }
case "$(realpath -m "$root")/" in
  "$repo"/*) echo "[check] ERROR: $root is inside the repository" >&2; exit 1 ;;
esac

if [[ ! -x "$root/usr/bin/apt-get" ]]; then
  echo "[check] debootstrap $release into $root"
  # shellcheck disable=SC2086
  debootstrap --variant=minbase "$release" "$root" ${LF_DEBIAN_MIRROR:-} >"$root.debootstrap.log" 2>&1 ||
    { echo "[check] ERROR: debootstrap failed; see $root.debootstrap.log" >&2; exit 1; }
fi

mounted=()
cleanup() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount "${mounted[i]}" || true; done
}
trap cleanup EXIT
for fs in proc sys dev dev/pts dev/shm; do
  mountpoint -q "$root/$fs" || { mount --bind "/$fs" "$root/$fs" && mounted+=("$root/$fs"); }
done
cp /etc/resolv.conf "$root/etc/resolv.conf"
grep -q "[[:space:]]$(hostname)\$" "$root/etc/hosts" || echo "127.0.1.1 $(hostname)" >>"$root/etc/hosts"

in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root "$@"; }
echo "[check] installing git, make and sudo; adding the user $user"
in_root bash -c "apt-get update -qq && DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -qq --no-install-recommends git make sudo ca-certificates >/dev/null"
in_root bash -c "id $user >/dev/null 2>&1 || useradd -m -s /bin/bash $user
  echo '$user ALL=(ALL) NOPASSWD:ALL' >/etc/sudoers.d/$user && chmod 440 /etc/sudoers.d/$user"

clone="$root/home/$user/leader_follower"
commit="$(git -C "$repo" rev-parse HEAD)"
echo "[check] cloning $commit (uncommitted changes are not part of the check)"
rm -rf "$clone"
git clone -q --no-local "$repo" "$clone"
git -C "$clone" checkout -q --detach "$commit"
in_root chown -R "$user:$user" "/home/$user/leader_follower"

echo "[check] make $target on $(in_root cat /etc/debian_version), as $user"
start=$(date +%s)
status=0
in_root su - "$user" -c "cd leader_follower && LF_DEMO_PORT=${LF_DEMO_PORT:-11511} make $target" ||
  status=$?
echo "[check] Debian $release, commit ${commit:0:7}: make $target exited $status" \
  "after $(($(date +%s) - start)) s"
exit $status
