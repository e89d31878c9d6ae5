#!/usr/bin/env bash
# Regenerates the sample renders in docs/sim/: simulated camera images beside their LiDAR intensity images
# (the cloud seen through the same camera with the ground-truth extrinsic), for judging the simulator by eye.
# Usage: scripts/sim-gallery.sh [BUILD_DIR]   (builds the tool there first if it is missing)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
tool="$build/raves-calib"
[ -x "$tool" ] || "$root/scripts/build.sh" "$build" -DRAVES_BUILD_TESTS=OFF -DRAVES_BUILD_BENCH=OFF
cases=$(mktemp -d)
trap 'rm -rf "$cases"' EXIT
gallery=$root/docs/sim
mkdir -p "$gallery"

render() {  # NAME, then simulate's options
  local name=$1
  shift
  "$tool" simulate "$@" --out "$cases/$name" --preview "$gallery/$name.png"
}
render outdoor_livox_pinhole --scene outdoor --lidar livox-avia --camera pinhole --integration 1 --seed 3
render indoor_board_vlp16_pinhole --scene checkerboard --checkerboard-base indoor --lidar vlp16 --camera pinhole --seed 1
render semi_os1_fisheye --scene semi-structured --lidar os1-128 --camera fisheye --seed 2
render outdoor_hdl64_fullframe --scene outdoor --lidar hdl64 --camera fullframe --width 1500 --seed 5
render indoor_livox_pinhole --scene indoor --lidar livox-avia --camera pinhole --integration 2 --seed 4
render outdoor_drive_movers_os1_pinhole --scene outdoor --lidar os1-128 --camera pinhole --frames 3 --motion drive \
  --movers 4 --seed 6
echo "wrote $(ls "$gallery"/*.png | wc -l) images to $gallery"
