// One marching-cubes cell: which of its 12 edges the surface crosses and how the crossings join
// into polygons, derived per cell from the 6 faces instead of a 256-entry case table.
//
// On each face the crossing segments are traced (0, 1 or 2 of them); a face with 4 crossings
// (inside corners on one diagonal) is resolved by the asymptotic decider (Nielson & Hamann,
// "The asymptotic decider", IEEE Visualization 1991): the bilinear interpolant's saddle is
// inside iff the product of the inside diagonal's values exceeds the outside diagonal's. Both
// cells that share a face compute the same two products from the same four values, so they
// agree on its segments and the surface is watertight; the segments then close into loops.
//
// Corners: c = x + 2y + 4z. Edges: axis * 4 + (bit on axis+1) + 2 * (bit on axis+2), so edge
// 0..3 run along x, 4..7 along y, 8..11 along z.
#pragma once

#include <cstdint>

namespace voxray::iso_detail {

// The polygons of one cell as local edge ids, counter-clockwise seen from outside (value < iso).
struct CellLoops {
    uint8_t edges[12];      // loop after loop
    uint8_t loop_end[6];    // loop n is edges[loop_end[n-1] (or 0) .. loop_end[n])
    int loops = 0;
};

// w[c] = value - iso at corner c; inside is w > 0 (NaN and -inf count as outside).
void cell_loops(const float w[8], CellLoops& out);

// The two corners an edge joins, lower corner first (the one with the edge's axis bit 0).
void edge_corners(int edge, int& c0, int& c1);

// Triangulates one loop (edge ids in order) as a fan whose diagonals never join two edges of a
// common cube face: such a diagonal could also be made by the neighbour sharing that face and
// would then carry four triangles. Writes (n - 2) triangles as local positions in the loop and
// returns true; returns false when no fan start avoids it (the caller then adds a centre vertex).
bool fan_triangulation(const uint8_t* loop, int n, uint8_t (*triangles)[3]);

}  // namespace voxray::iso_detail
