#!/usr/bin/env bash
# Installs everything IANA needs on Debian 12 (as root) and builds the workspace. Idempotent: a second run
# on a set-up machine skips apt and pip (package lists unchanged) in a few seconds.
#   scripts/setup.sh            install + build
#   scripts/setup.sh --no-build install only
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
BUILD=1
[ "${1:-}" = "--no-build" ] && BUILD=0

log() { printf '[setup %4ds] %s\n' "$SECONDS" "$*"; }

# --- Debian packages -------------------------------------------------------------------------------
mapfile -t APT_PACKAGES < <(sed -e 's/#.*//' scripts/apt-packages.txt | tr ' ' '\n' | sed '/^$/d')
# One dpkg-query for all packages keeps the check of a set-up machine under a second.
mapfile -t installed < <(dpkg-query -W -f='${Package} ${Status}\n' "${APT_PACKAGES[@]}" 2>/dev/null |
                         awk '$NF == "installed" {print $1}')
missing=()
for pkg in "${APT_PACKAGES[@]}"; do
  [[ " ${installed[*]} " == *" $pkg "* ]] || missing+=("$pkg")
done
if [ "${#missing[@]}" -gt 0 ]; then
  if [ "$(id -u)" != 0 ]; then
    log "missing Debian packages (run as root to install): ${missing[*]}"; exit 1
  fi
  log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${APT_PACKAGES[@]}"
else
  log "Debian packages: all ${#APT_PACKAGES[@]} installed"
fi

# --- Python venv with Debian's interpreter (sees rospy, cv_bridge, tf2) ------------------------------
VENV="$ROOT/.venv"
if [ ! -x "$VENV/bin/python3" ] || ! "$VENV/bin/python3" -c 'import rospy' 2>/dev/null; then
  log "creating $VENV from /usr/bin/python3"
  rm -rf "$VENV"
  /usr/bin/python3 -m venv --system-site-packages "$VENV"
fi
PIP_STAMP="$VENV/.iana-requirements.sha256"
pip_hash=$(cat scripts/constraints.txt scripts/requirements.txt scripts/requirements-nodeps.txt | sha256sum | cut -d' ' -f1)
if [ "$(cat "$PIP_STAMP" 2>/dev/null)" != "$pip_hash" ]; then
  log "installing PyPI extras into $VENV"
  "$VENV/bin/pip" install -q --disable-pip-version-check -c scripts/constraints.txt -r scripts/requirements.txt
  "$VENV/bin/pip" install -q --disable-pip-version-check --no-deps -r scripts/requirements-nodeps.txt
  "$VENV/bin/python3" -c 'import numpy, sys; sys.exit(0 if numpy.__version__ == "1.24.2" else "numpy is " + numpy.__version__ + ", Debian cv_bridge needs 1.24.2")'
  echo "$pip_hash" > "$PIP_STAMP"
else
  log "PyPI extras: up to date"
fi

# --- Build -------------------------------------------------------------------------------------------
if [ "$BUILD" = 1 ]; then
  # shellcheck disable=SC1091
  source "$VENV/bin/activate"
  log "building the workspace (catkin_make)"
  catkin_make -j2 -DCMAKE_BUILD_TYPE=Release
fi
log "done"
