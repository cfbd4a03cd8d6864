#!/usr/bin/env bash
# tests/view/view_impact.sh BUILD_DIR [hrp2-launch view-impact options: --pairs N --seconds S --max-fps F --nice N ...]
#
# What watching costs (hrp2-launch view-impact, offboard/launch/view_impact.h):
# make run's robot on the wall clock N times without and N times with
# hrp2-view, started as the main job starts it; RESULT view and RESULT
# view-impact lines. This wrapper only gives the viewer a display: its own
# Xvfb (xvfb-run -a), unless HRP2_VIEW_DISPLAY=1 uses $DISPLAY; on a machine
# without a GPU that is Mesa's software GL, whose drawing takes CPU (gl= says
# which). Uses DDS: each run leases a domain of its own. Wall-clock figures on
# a shared machine are noisy: rerun on a quiet one before quoting them.
set -u
build=$1; shift
launch=("$build/offboard/launch/hrp2-launch" view-impact "$@")
if [ "${HRP2_VIEW_DISPLAY:-0}" = 1 ]; then exec "${launch[@]}"; fi
exec xvfb-run -a -s "-screen 0 1280x800x24" "${launch[@]}"
