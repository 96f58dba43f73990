#!/bin/sh
# The X_ITE references of scenes/tone_mapping.x3d (300x200, PHONG), one per ToneMapping
# operator at Exposure 1.5 (tone_mapping-<operator>.png), made with ../shared/tools/xite.
# Usage: tests/refs/xite/make_tone_mapping_refs.sh XITE_DIR   (run from the repository root;
# XITE_DIR is a copy of ../shared/tools/xite where `npm ci` has run)
set -eu
xite=${1:?usage: $0 XITE_DIR}
root=$(pwd)
cd "$xite"
for op in NONE ACES_NARKOWICZ ACES_HILL ACES_HILL_EXPOSURE_BOOST KHR_PBR_NEUTRAL; do
  name=$(echo "$op" | tr A-Z a-z)
  node render.mjs "$root/scenes/tone_mapping.x3d" "$root/tests/refs/xite/tone_mapping-$name.png" --width 300 --height 200 \
    --option StraightenHorizon=false --option ToneMapping=$op --option Exposure=1.5
done
