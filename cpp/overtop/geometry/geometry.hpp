// Scene geometry: wall particles laid along the true polylines, and the fluid lattice.
#pragma once

#include <functional>
#include <vector>

#include "case/case.hpp"

namespace overtop::geometry {

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);
/// > 0 if p is left of the directed line a -> b.
double side(const Vec2& p, const Vec2& a, const Vec2& b);
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
bool point_in_polygon(const Vec2& p, const std::vector<Vec2>& poly);

struct WallPoints {
  std::vector<Vec2> pos;
  std::vector<Vec2> normal;   // unit normal into the fluid (left of the polyline)
  std::vector<int> wall;      // index of the wall in Case::walls
  std::vector<double> depth;  // distance behind the wall's surface (the polyline) (m)
};

/// Lays boundary particles for every wall: `layers` rows offset (k + 1/2) dp to the solid (right)
/// side of each segment, spaced dp along it, arcs of points around the outer side of corners
/// that turn left, and no two points closer than dp/2 where segments overlap at corners that turn
/// right. The wall surface is the polyline itself, half a spacing from the first row.
WallPoints lay_walls(const std::vector<WallSpec>& walls, double dp, int default_layers);

/// Signed distance-like test used by the fill: true if p is on the fluid side of the walls and
/// at least `clearance` from every wall segment.
bool in_fluid_side(const Vec2& p, const std::vector<WallSpec>& walls, double clearance);

struct FluidPoints {
  std::vector<Vec2> pos;
  std::vector<double> surface;  // y of the free surface above each point (m), for hydrostatics
  std::vector<int> region;      // index of the region in Case::fluid that placed the point
};

/// Fills the fluid regions on the lattice x = (i + 1/2) dp, y = (j + 1/2) dp. `surface_offset`
/// raises the still-water level of Level regions locally (a wave initialised in the domain):
/// each column is stretched to end half a spacing below its surface, with its number of points
/// rounded and the remainder carried to the next column (the wave keeps its volume). With no
/// wave and a whole number of rows over the depth, the columns are the plain lattice.
FluidPoints fill_fluid(const Case& c, double dp,
                       const std::function<double(double)>& surface_offset);

/// A fluid point behind a wall: on the solid (right) side of one of its segments, with its foot
/// inside the segment, closer to the segment than the wall's particle layers and one spacing
/// more (it sits in the wall's particles or against their back).
struct BehindWall {
  std::size_t point;  // index into the fluid points
  int wall;           // index in Case::walls
};

/// Every fluid point behind a wall (`default_layers` for a wall without its own `layers`). The
/// fill keeps only points on the fluid side of their nearest segment, so these are points that a
/// nearer segment let in: a thin wall crossing the fluid, or a wall walked the wrong way round
/// next to another. O(fluid points near each segment), with a hash grid of the points.
std::vector<BehindWall> fluid_behind_walls(const std::vector<Vec2>& fluid,
                                           const std::vector<WallSpec>& walls, double dp,
                                           int default_layers);

/// Lattice points of Polygon regions that the fill dropped because they lie on the solid side of
/// a wall beyond its particle layers and one spacing (the polygon reaches through the wall into
/// what its orientation calls solid): for each, the region and the point.
struct OutsideFluid {
  int region;
  Vec2 point;
};
std::vector<OutsideFluid> polygon_points_through_walls(const Case& c, double dp,
                                                       int default_layers);

/// Elevation (m) of the highest wall segment below y_top at abscissa x; NaN if none.
double bed_elevation(const std::vector<WallSpec>& walls, double x, double y_top);

}  // namespace overtop::geometry
