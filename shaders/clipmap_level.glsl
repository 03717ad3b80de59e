// One region draw of a clipmap level (Asirvatham & Hoppe 2005), shared by clipmap_terrain.vert
// and clipmap_water.vert: no vertex buffers, gl_VertexID picks the vertex of the region's grid
// (or of the level's outer ring), and near the level's outer edge the vertex blends towards the
// coarser level over blend_width cells.

uniform int level;
uniform int n;
uniform bool coarsest;        // no coarser level to blend towards
uniform ivec2 origin_mod_2n;  // this level's origin (south-west vertex), modulo 2n
uniform ivec2 region;         // the region's first vertex, relative to the origin
uniform int region_width;     // cells; region_width + 1 vertices a row
uniform int boundary;         // 1: vertices of the level's outer ring (degenerate triangles)
uniform vec2 origin_rel_m;    // origin grid position minus the camera's ENU east/north
uniform float camera_up_m;    // the camera's ENU up
uniform float cell_m;         // this level's cell size
uniform vec2 viewer_cells;    // the viewer in this level's cells from its origin
uniform float blend_width;    // cells
uniform mat4 view_projection; // camera-relative ENU -> clip

// This vertex in its level's cells from the level's origin.
ivec2 vertex_local() {
  if (boundary == 1) {
    int side = gl_VertexID / n, k = gl_VertexID % n;
    return side == 0 ? ivec2(k, 0) : side == 1 ? ivec2(k, n - 1) : side == 2 ? ivec2(0, k)
                                                                             : ivec2(n - 1, k);
  }
  return region + ivec2(gl_VertexID % (region_width + 1), gl_VertexID / (region_width + 1));
}

// The weight of the coarser level's surface at vertex `local`: 0 inside, 1 at the outer edge.
float coarse_weight(ivec2 local) {
  if (coarsest) return 0.0;
  vec2 distance = abs(vec2(local) - viewer_cells);
  vec2 a = clamp((distance - (0.5 * float(n - 1) - blend_width - 1.0)) / blend_width, 0.0, 1.0);
  return max(a.x, a.y);
}
