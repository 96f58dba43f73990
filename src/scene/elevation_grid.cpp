// X3D 13.3.4 ElevationGrid -> Polygons: a grid of xDimension x zDimension points, x * xSpacing
// along X, z * zSpacing along Z, lifted by height. Each cell is two triangles, split as X_ITE
// splits them (p1 p2 p3, p1 p3 p4 below) so that its renders are a fair reference; colours and
// normals per point or per cell, texture coordinates per point or (x / (xDimension - 1),
// z / (zDimension - 1)).
#include <string>

#include "scene/geometry.h"
#include "scene/multi_texture.h"

namespace scene {

Polygons elevationGridPolygons(const x3d::ElevationGrid& node, x3d::Diagnostics& diag) {
  const std::string name = "<ElevationGrid>";
  Polygons out;
  if (node.xDimension < 2 || node.zDimension < 2) {
    diag.warning(node.loc, name + " needs xDimension and zDimension of at least 2 (has " +
                               std::to_string(node.xDimension) + " and " +
                               std::to_string(node.zDimension) + "); nothing drawn");
    return out;
  }
  const uint64_t xs = node.xDimension, zs = node.zDimension, points = xs * zs;
  if (points > kMaxGridPoints) {
    diag.warning(node.loc, name + ": " + std::to_string(xs) + " x " + std::to_string(zs) +
                               " points is more than " + std::to_string(kMaxGridPoints) +
                               "; nothing drawn");
    return out;
  }
  const uint64_t cells = (xs - 1) * (zs - 1);
  if (node.height.size() < points)
    diag.warning(node.loc, name + " has " + std::to_string(node.height.size()) +
                               " height values for " + std::to_string(points) +
                               " points; the missing ones are 0");

  out.points.reserve(points);
  for (uint64_t z = 0; z < zs; ++z)
    for (uint64_t x = 0; x < xs; ++x) {
      const uint64_t i = x + z * xs;
      out.points.push_back({node.xSpacing * x, i < node.height.size() ? node.height[i] : 0.0f,
                            node.zSpacing * z});
    }

  // Colours and normals: one per point, or one per cell; too few is one warning and none used.
  const uint64_t perColor = node.colorPerVertex ? points : cells;
  const uint64_t perNormal = node.normalPerVertex ? points : cells;
  if (node.color) {
    if (node.color->color.size() >= perColor) {
      out.colors = node.color->color;
      out.colorAlpha = node.color->kind == x3d::NodeKind::ColorRGBA;
    } else {
      diag.warning(node.loc, name + ": the Color node has " +
                                 std::to_string(node.color->color.size()) + " colours for " +
                                 std::to_string(perColor) + (node.colorPerVertex ? " points" : " cells") +
                                 "; colours are ignored");
    }
  }
  if (node.normal) {
    if (node.normal->vector.size() >= perNormal)
      out.normals = node.normal->vector;
    else
      diag.warning(node.loc, name + ": the Normal node has " +
                                 std::to_string(node.normal->vector.size()) + " vectors for " +
                                 std::to_string(perNormal) + (node.normalPerVertex ? " points" : " cells") +
                                 "; normals are generated instead");
  }
  bool givenTexCoords = false;
  const x3d::TextureCoordinate* texCoord = explicitTexCoord(node);  // or a MultiTextureCoordinate's
  if (texCoord) {
    givenTexCoords = texCoord->point.size() >= points;
    if (!givenTexCoords)
      diag.warning(node.loc, name + ": the TextureCoordinate node has " +
                                 std::to_string(texCoord->point.size()) + " points for " +
                                 std::to_string(points) +
                                 "; default texture coordinates are used instead");
  }
  if (givenTexCoords) {
    out.texCoords = texCoord->point;
  } else {
    out.texCoords.reserve(points);
    for (uint64_t z = 0; z < zs; ++z)
      for (uint64_t x = 0; x < xs; ++x)
        out.texCoords.push_back({static_cast<float>(x) / (xs - 1), static_cast<float>(z) / (zs - 1)});
  }

  // p1 - p4      p1 = (x, z), p2 = (x, z + 1), p3 = (x + 1, z + 1), p4 = (x + 1, z): seen from
  //  | \ |       +Y with X right and Z down the page these run counter-clockwise, so the
  // p2 - p3      grid faces up.
  out.corners.reserve(cells * 6);
  out.faceStart.reserve(cells * 2 + 1);
  for (uint64_t z = 0; z + 1 < zs; ++z)
    for (uint64_t x = 0; x + 1 < xs; ++x) {
      const int32_t cell = static_cast<int32_t>(x + z * (xs - 1));
      auto corner = [&](uint64_t cx, uint64_t cz) {
        const int32_t i = static_cast<int32_t>(cx + cz * xs);
        return Corner{.coord = i,
                      .normal = node.normalPerVertex ? i : cell,
                      .color = node.colorPerVertex ? i : cell,
                      .texCoord = i};
      };
      const Corner p1 = corner(x, z), p2 = corner(x, z + 1), p3 = corner(x + 1, z + 1),
                   p4 = corner(x + 1, z);
      if (node.ccw) {
        out.addFace({p1, p2, p3});
        out.addFace({p1, p3, p4});
      } else {
        out.addFace({p3, p2, p1});
        out.addFace({p4, p3, p1});
      }
    }
  out.creaseAngle = node.creaseAngle;
  out.normalPerVertex = node.normalPerVertex;
  return out;
}

}  // namespace scene
