#!/usr/bin/env bash
# Regenerates docs/img/*.png: Rerun's viewer (rerun-sdk 0.36.3) renders each recording headlessly, in the layout
# the recording carries, under Xvfb with Mesa's software Vulkan (the viewer needs an R32Float target that Mesa's GL
# lacks). Needs, on Debian: xvfb mesa-vulkan-drivers xdotool pngquant imagemagick, python3, and a `rerun` CLI on PATH
# (or in $RERUN).
#
#     tools/screenshots.sh [NAME…]  # from the repository root; builds helistab in release mode; NAME: only the
#                                   # pictures named (dynamic_roll, tilt_ramp_tip, trial, hms)
#
# The viewer opens a finished recording at its end, so each scene is run only up to the instant the picture shows.
set -euo pipefail
cd "$(dirname "$0")/.."
rerun="${RERUN:-rerun}"
cargo build --release --quiet
bin="$PWD/target/release/helistab"
work="$(mktemp -d /tmp/helistab-shots.XXXXXX)"
display=":${SCREENSHOT_DISPLAY:-97}"
Xvfb "$display" -screen 0 1920x1200x24 >"$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
export DISPLAY="$display" WGPU_BACKEND=vulkan
sleep 1

# Whether the picture NAME is asked for (all when none is named).
wanted=("$@")
want() {
    [[ ${#wanted[@]} -eq 0 ]] && return 0
    local w
    for w in "${wanted[@]}"; do [[ "$w" == "$1" ]] && return 0; done
    return 1
}

# A scenario cut at `duration_s` (its relative paths made absolute), run into $work/NAME; the run stops there, not
# after the onset's outcome is decided (`[outcome] after_onset_s = 0`).
cut_run() {
    local name="$1" scenario="$2" duration="$3"
    local dir
    dir="$(cd "$(dirname "$scenario")" && pwd)"
    sed -e "s|^duration_s = .*|duration_s = $duration|" \
        -e "s|\"\.\./|\"$dir/../|g" "$scenario" >"$work/$name.toml"
    printf '\n[outcome]\nafter_onset_s = 0.0\n' >>"$work/$name.toml"
    "$bin" run "$work/$name.toml" --out "$work/$name" >/dev/null
}

# The viewer exits with 102 once it has written the picture.
shot() {
    local rrd="$1" png="$2"
    local rc=0
    # The pointer kept off the window while the viewer starts, so that no hover tooltip is in the picture.
    (for _ in $(seq 200); do xdotool mousemove 1919 1199 2>/dev/null || true; sleep 0.1; done) &
    local mover=$!
    # The viewer's start-up notifications cover the top right for a few seconds: a picture with them is retaken.
    local attempt covered
    for attempt in 1 2 3 4 5 6; do
        rm -f "$png"
        timeout 120 "$rerun" "$rrd" --window-size 1600x1000 --screenshot-to "$png" >"$work/viewer.log" 2>&1 || rc=$?
        if [[ ! -s "$png" ]]; then
            kill "$mover" 2>/dev/null || true
            echo "screenshots: the viewer wrote no $png (exit $rc):" >&2
            tail -20 "$work/viewer.log" >&2
            exit 1
        fi
        covered="$(python3 tools/notification_area.py "$png")"
        python3 -c "import sys; sys.exit(float(sys.argv[1]) > 0.35)" "$covered" && break
        echo "screenshots: notifications cover $covered of the corner (attempt $attempt), retaking" >&2
    done
    kill "$mover" 2>/dev/null || true
    # 256 colours: a sixth of the size, the same picture to the eye.
    pngquant --quality 60-90 --speed 1 --force --output "$png" "$png"
    echo "$png"
}

# The dynamic roll just after the port wheel unloads (0.977 s).
if want dynamic_roll; then
    cut_run dynamic_roll scenarios/reference/dynamic_roll.toml 1.0
    shot "$work/dynamic_roll/recording.rrd" docs/img/dynamic_roll_onset.png
fi
# The tilt ramp at its tipping onset (64.76 s).
if want tilt_ramp_tip; then
    cut_run tilt_ramp_tip scenarios/reference/tilt_ramp_tip.toml 64.8
    shot "$work/tilt_ramp_tip/recording.rrd" docs/img/tilt_ramp_tip_onset.png
fi
# The synthetic trial, whole.
if want trial; then
    "$bin" trial scenarios/trials/s76_synthetic/trial.toml --out "$work/trial" >/dev/null
    shot "$work/trial/recording.rrd" docs/img/trial_s76_synthetic.png
fi
# The shipped HMS record, whole: the display at its end.
if want hms; then
    "$bin" hms scenarios/hms/hms.toml --out "$work/hms" >/dev/null
    shot "$work/hms/recording.rrd" docs/img/hms_example.png
fi
rm -rf "$work"
