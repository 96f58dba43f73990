#!/bin/sh
# X_ITE's pictures (400x300, PHONG) of the project's own glTF files, tests/gltf/*.gltf (made
# by tests/gltf/make_gltf.py), each opened by itself: tests/refs/xite/gltf/NAME.png, which
# tests/gltf_conformance_test.cpp compares with vkx3d's. Made with ../shared/tools/xite.
# Usage: tests/refs/xite/make_gltf_refs.sh XITE_DIR   (run from the repository root; XITE_DIR
# is a copy of ../shared/tools/xite where `npm ci` has run)
set -eu
xite=${1:?usage: $0 XITE_DIR}
root=$(pwd)
cd "$xite"
for model in "$root"/tests/gltf/*.gltf; do
  name=$(basename "$model" .gltf)
  node render.mjs "$model" "$root/tests/refs/xite/gltf/$name.png" \
    --width 400 --height 300 --option StraightenHorizon=false --shading PHONG
done
