#!/usr/bin/env bash
# Installs what is needed, builds, simulates an outdoor scene (Livox-like LiDAR, pinhole camera, 2 s static
# accumulation) with a known extrinsic, calibrates it with no initial guess and prints the error.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build" -DRAVES_BUILD_TESTS=OFF -DRAVES_BUILD_BENCH=OFF
tool="$root/build/raves-calib"
out="$root/out/demo"
rm -rf "$out"
"$tool" simulate --scene outdoor --lidar livox-avia --camera pinhole --integration 2 --seed 7 --out "$out/scene"
# A calibration that cannot be verified says so and exits non-zero; the demo still shows its result and error.
"$tool" calibrate --cloud "$out/scene/cloud.pcd" --image "$out/scene/image.png" --camera "$out/scene/camera.yaml" \
  --out "$out/result" || echo "(calibrate exited with status $?)"
echo "against the simulated ground truth:"
"$tool" evaluate --extrinsic "$out/result/calibration.json" --ground-truth "$out/scene/ground_truth.json"
echo "overlays, heat map and coloured cloud are in $out/result"
