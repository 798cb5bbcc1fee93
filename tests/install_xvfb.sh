#!/bin/sh
# The virtual X server the GUI test draws on (tests/platoon_traci/test_gui.py starts it through
# xvfb-run when there is no display). Installs the Debian package xvfb when Xvfb is missing, as
# root or through sudo; without either it says so, and the GUI test is then skipped. Never fails.
command -v Xvfb >/dev/null 2>&1 && exit 0
if [ "$(id -u)" = 0 ]; then as_root=""; else as_root="sudo -n"; fi
if { $as_root apt-get -qq update \
     && $as_root env DEBIAN_FRONTEND=noninteractive \
        apt-get -qq install -y --no-install-recommends xvfb; } >/dev/null 2>&1; then
  exit 0
fi
echo "no xvfb (apt-get needs root or sudo): the GUI test is skipped" >&2
exit 0
