#!/usr/bin/env bash
# Frames per second of `shadelab view` per technique key, at 512x512, under an Xvfb of its own
# (llvmpipe through GLX): every frame redrawn, panel included, median of 3 runs. Prints a table:
# frames per second, and CPU ms per frame (all threads: llvmpipe's rasterizer threads shade the
# fragments; the main thread's share: vertex work and binning), which depends less on the load
# than the frame rate does. Asserts nothing (README "The viewer" quotes it).
# Usage: bench/viewer_fps.sh [SHADELAB] [FRAMES] [LAB...]   (from the repository root)
set -uo pipefail
shadelab=${1:-build/harness/shadelab} frames=${2:-60}
shift 2 2>/dev/null || shift $#
labs=("$@")
[ ${#labs[@]} -gt 0 ] || labs=(parallax bidon caillou)
work=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$work/display" 2>/dev/null &
xvfb=$!
trap 'kill $xvfb; rm -rf "$work"' EXIT
for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
export DISPLAY=:$(cat "$work/display")
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
for lab in "${labs[@]}"; do
  "$shadelab" view "$lab" --reference --size 512 512 --bench "$frames" --cache "$work/cache" | grep -v "^  "
done
