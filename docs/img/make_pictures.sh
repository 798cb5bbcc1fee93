#!/usr/bin/env bash
# The README's pictures: sumo-gui's tracked view of the platoon, under a virtual display.
#     bash docs/img/make_pictures.sh      (needs xvfb-run: apt-get install xvfb)
set -euo pipefail
cd "$(dirname "$0")/../.."
shots=$(mktemp -d)
trap 'rm -rf "$shots"' EXIT
picture() {  # picture NAME TIME_S RUN_OPTIONS...
    local name=$1 time=$2
    shift 2
    xvfb-run -a -s "-screen 0 1600x1000x24" .venv/bin/platoon run --quiet --gui --gui-delay 0 \
        --duration "$(python3 -c "print($time + 0.1)")" --screenshot-every "$time" "$shots/$name" \
        --out "$shots/$name-run" "$@" > /dev/null
    cp "$shots/$name/frame_0001.png" "docs/img/$name.png"
    echo "wrote docs/img/$name.png (t = $time s)"
}
picture highway 90
picture motorway 246 --scenario motorway
