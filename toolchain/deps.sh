#!/usr/bin/env bash
# Installs the Debian packages the project needs, and nothing when all are
# there. Usage: toolchain/deps.sh [GROUP...]  (groups: files in
# toolchain/packages/, default all of them). Idempotent: it asks dpkg first
# and runs apt-get only for what is missing.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
groups=("$@")
if [ ${#groups[@]} -eq 0 ]; then
  for f in "$here"/packages/*.txt; do groups+=("$(basename "$f" .txt)"); done
fi

wanted=()
for g in "${groups[@]}"; do
  f="$here/packages/$g.txt"
  [ -f "$f" ] || { echo "deps: no package group '$g' (toolchain/packages/$g.txt)" >&2; exit 2; }
  while read -r pkg; do wanted+=("$pkg"); done < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$f" | awk '{print $1}')
done

# A name without ':arch' means the native one (or an Architecture: all
# package, which dpkg lists without a suffix).
native=$(dpkg --print-architecture)
installed() {
  local want="$1"
  case "$want" in *:*) ;; *) want="$want|$want:$native" ;; esac
  dpkg-query -W -f='${binary:Package} ${Status}\n' "${1%%|*}" 2>/dev/null |
    awk -v want="$want" 'BEGIN { n = split(want, w, "|") }
      { for (i = 1; i <= n; i++) if ($1 == w[i] && $2 $3 $4 == "installokinstalled") ok = 1 }
      END { exit ok ? 0 : 1 }'
}
missing=()
need_arm64=0
for p in "${wanted[@]}"; do
  case "$p" in *:arm64) need_arm64=1 ;; esac
  installed "$p" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
if [ $need_arm64 -eq 1 ] && ! dpkg --print-foreign-architectures | grep -qx arm64; then
  $SUDO dpkg --add-architecture arm64
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
