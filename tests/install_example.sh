#!/bin/sh
# Installs the build into a temporary prefix, builds examples/render.cpp against it twice (the
# CMake package and pkg-config), runs both on a scene at a time, and checks what they print
# and write: what a user of the installed library does. Run by ctest (install_example).
set -eu
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A box that turns (so the time matters), with one field vkx3d warns about.
scene=$work/turning.x3d
cat > "$scene" <<'X3D'
<X3D><Scene>
<Transform DEF='Spin'><Shape><Appearance><Material diffuseColor='0.9 0.4 0.1' shine='1'/></Appearance><Box/></Shape></Transform>
<TimeSensor DEF='Clock' cycleInterval='4' loop='true'/>
<OrientationInterpolator DEF='Turn' key='0 1' keyValue='0 1 0 0 0 1 0 3.14'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='Turn' toField='set_fraction'/>
<ROUTE fromNode='Turn' fromField='value_changed' toNode='Spin' toField='set_rotation'/>
</Scene></X3D>
X3D
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/include/vkx3d/vkx3d.h"
cmake -S "$source/examples" -B "$work/example" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/example" > "$work/build.log"
pc=$(find "$work/prefix" -name vkx3d.pc)
PKG_CONFIG_PATH=$(dirname "$pc") c++ -O1 "$source/examples/render.cpp" \
  $(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --cflags --libs vkx3d) -o "$work/render_pc"
# The library must not pull in GLFW (the window is the binary's, not the library's).
if ldd "$(find "$work/prefix" -name 'libvkx3d.so.*' | head -n 1)" | grep -q glfw; then
  echo "libvkx3d links GLFW"; exit 1
fi
libdir=$(dirname "$(find "$work/prefix" -name 'libvkx3d.so' | head -n 1)")
for program in "$work/example/render" "$work/render_pc"; do
  LD_LIBRARY_PATH=$libdir "$program" "$scene" 1.5 "$work/out.png" > "$work/out.txt"
  cat "$work/out.txt"
  grep -q "^rendered .* at t = 1.5 s on " "$work/out.txt"
  grep -q "turning.x3d:2: warning: .*shine" "$work/out.txt"  # the scene's diagnostics
  head -c 8 "$work/out.png" | od -An -c | grep -q "P   N   G"
  rm "$work/out.png"
done
# A scene that does not load: its error is printed and the exit code is 2.
echo '<X3D><Scene><Shape>' > "$work/broken.x3d"
status=0
LD_LIBRARY_PATH=$libdir "$work/example/render" "$work/broken.x3d" 0 "$work/out.png" > "$work/out.txt" || status=$?
cat "$work/out.txt"
test "$status" -eq 2
grep -q "broken.x3d:.*error: malformed XML" "$work/out.txt"
echo "install_example: ok"
