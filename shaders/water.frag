#version 450 core
// The sea's fragments: range as the terrain's, stepped to the waves' surface where the level's
// vertices are too coarse to carry it (below); the normal from the cascades' slopes
// (filtered by the hardware's mipmaps to the pixel's footprint, blended over depth bands like the
// displacement) plus the wakes' slopes; the G-buffer's surface attachment gets that normal and the sea-water class, so
// the ladar and infrared passes see the waves (ladar/laser_surface.hpp, lcc/infrared.hpp).
// Foam — whitecaps where the choppy map folds, the wakes' foam (render/water_pass.hpp), and shore
// foam in a band along the terrain's coastline, exp(-|depth| / (d (1 + 0.6 noise))) of the signed
// depth of the bilinear terrain (smooth across the DEM's cells: no cell-shaped foam on a coarse
// DEM), its width varied by a periodic noise fixed to the sea (the first cascade's patch
// coordinates) that fades to its mean where a pixel outgrows it — is one coverage in
// [0, 1], written as the sea's second class (sea_foam, weighted by the coverage) in the blend
// attachment, so the IR sees foam's emissivity and the ladar its diffuse return
// (lcc/surface_blend.hpp), and drawn in the visual with the sea_foam row's albedo.
// Visual (WITH_VISUAL): Fresnel reflection of the sky gradient (the table of
// radiometry/fresnel.hpp at 0.55 um), sun glint from the slopes the cascades do not resolve
// (Cox & Munk 1954: a Gaussian slope distribution whose variance is the Cox-Munk total minus the
// resolved part), the water body's upwelling light, the foam; haze as the terrain's. In the terrain shader's units: a white
// Lambertian surface facing the sun is 1.

#include "sea_waves.glsl"

in vec3 v_position_rel_m;
in vec2 v_uv[kMaxCascades];
in float v_depth_m;
in float v_valid;
in vec2 v_wake_slope;  // the boats' wakes (clipmap_water.vert)
in float v_wake_foam;
in vec3 v_sea_offset;  // the vertices' displacement and height, interpolated
in float v_lod_cells;

layout(binding = 3) uniform sampler2DArray slopes;        // d height / dx, d height / dy

uniform float cell_m;
uniform bool refine_range;  // this level's cells are too coarse to carry the waves (water_pass.cpp)
uniform float max_range_m;
uniform vec3 sun_direction_enu;
uniform vec3 horizon_radiance;
uniform vec3 zenith_radiance;
uniform bool use_sky_map;  // a user's sky (render/terrain_pass.hpp kSkyMapUnit)
layout(binding = 7) uniform samplerCube sky_map;
uniform float visibility_m;
uniform float fresnel[33];          // R at cos(incidence) = i / 32
uniform float glint_variance;       // unresolved mean square slope
uniform float shore_foam_depth_m;   // foam at the shore fades over this depth
uniform vec3 foam_albedo;           // the sea_foam row's
const float kSeaFoam = 23.0;        // lcc::Material::kSeaFoam

layout(location = 0) out vec4 out_visual;
layout(location = 1) out float out_range_m;
layout(location = 2) out vec4 out_surface;
layout(location = 3) out vec4 out_blend;  // sea_foam by its coverage, no region variation

float fresnel_reflectance(float cos_incidence) {
  float x = clamp(cos_incidence, 0.0, 1.0) * 32.0;
  int i = min(int(x), 31);
  return mix(fresnel[i], fresnel[i + 1], x - float(i));
}

// Four sines of the first cascade's patch coordinates (whole wave vectors: periodic with the
// patch), each faded out where its phase moves more than a radian a pixel; in [-1, 1].
float shore_noise(vec2 uv_dx, vec2 uv_dy) {
  const vec2 k[4] = vec2[4](vec2(13.0, 5.0), vec2(-11.0, 17.0), vec2(23.0, -19.0), vec2(31.0, 29.0));
  const float phase[4] = float[4](0.0, 1.3, 2.9, 4.4);
  float n = 0.0;
  for (int i = 0; i < 4; ++i) {
    float footprint = 6.2831853 * (abs(dot(k[i], uv_dx)) + abs(dot(k[i], uv_dy)));
    n += 0.25 * (1.0 - smoothstep(0.5, 1.0, footprint)) * sin(6.2831853 * dot(k[i], v_uv[0]) + phase[i]);
  }
  return n;
}

vec3 sky(vec3 direction) {
  if (use_sky_map) return texture(sky_map, direction).rgb;
  return mix(horizon_radiance, zenith_radiance, pow(clamp(direction.z, 0.0, 1.0), 0.5));
}

void main() {
  vec2 uv_dx = dFdx(v_uv[0]), uv_dy = dFdy(v_uv[0]);  // before any discard
  if (v_valid < 0.999) discard;
  float range_m = length(v_position_rel_m);
  if (range_m > max_range_m) discard;
  out_range_m = range_m;
  ivec2 band;
  vec2 weight;
  band_weights(v_depth_m, band, weight);
  vec2 slope = v_wake_slope;
  float foam = 0.0;
  for (int c = 0; c < cascades; ++c) {
    for (int k = 0; k < 2; ++k) {
      if (weight[k] == 0.0) continue;
      slope += weight[k] * texture(slopes, vec3(v_uv[c], float(band[k] * cascades + c))).xy;
    }
    foam = max(foam, texture(displacement, vec3(v_uv[c], float(c))).w);  // deep-water whitecaps
  }
  vec3 normal = normalize(vec3(-slope, 1.0));
  // The range step (docs/design.md "Ocean"): where this level's cells are coarser than a 32nd of
  // the peak wavelength, the triangles' linear interpolation between vertices flattens the
  // waves; the fields read here as the vertices read them differ from the interpolated offset
  // by that loss, and one step along the ray to the plane through the surface point with this
  // normal recovers it. Skipped at grazing incidence, where the plane is a poor guide, and
  // bounded by a cell.
  if (refine_range && v_depth_m > 0.0) {
    float facing = dot(v_position_rel_m / range_m, normal);
    if (facing < -0.25) {
      vec3 loss = sea_offset(v_uv, band, weight, v_lod_cells) - v_sea_offset;
      out_range_m = range_m + clamp(dot(loss, normal) / facing, -cell_m, cell_m);
    }
  }
  out_surface = vec4(normal, 1.0);  // lcc::Material::kSeaWater
  float shore = shore_foam_depth_m > 0.0
                    ? exp(-abs(v_depth_m) / (shore_foam_depth_m * (1.0 + 0.6 * shore_noise(uv_dx, uv_dy))))
                    : 0.0;
  float coverage = 1.0 - (1.0 - clamp(max(foam, shore), 0.0, 1.0)) * (1.0 - clamp(v_wake_foam, 0.0, 1.0));
  out_blend = coverage > 0.0 ? vec4(kSeaFoam, coverage, 0.0, 0.0) : vec4(255.0, 0.0, 0.0, 0.0);
#ifdef WITH_VISUAL
  vec3 to_eye = -v_position_rel_m / range_m;
  float cos_view = max(dot(normal, to_eye), 1e-3);
  float reflectance = fresnel_reflectance(cos_view);
  vec3 reflected = reflect(-to_eye, normal);
  reflected.z = abs(reflected.z);  // rays that would hit the sea again see the low sky
  vec3 colour = reflectance * sky(reflected);
  float sun_up = step(0.0, sun_direction_enu.z);
  vec3 half_vector = normalize(to_eye + sun_direction_enu);
  float cos_beta = max(half_vector.z * normal.z + dot(half_vector.xy, normal.xy), 1e-3);
  float tan2 = (1.0 - cos_beta * cos_beta) / (cos_beta * cos_beta);
  float slopes_pdf = exp(-tan2 / glint_variance) / (3.14159265 * glint_variance);
  float glint = fresnel_reflectance(dot(to_eye, half_vector)) * slopes_pdf * 3.14159265 /
                (4.0 * pow(cos_beta, 4.0) * cos_view);
  colour += sun_up * glint * vec3(1.0, 0.98, 0.92);
  float lit = max(dot(normal, sun_direction_enu), 0.0) * sun_up + 0.25 * (0.5 + 0.5 * normal.z);
  vec3 body = mix(vec3(0.06, 0.11, 0.09), vec3(0.010, 0.022, 0.030), smoothstep(1.0, 15.0, v_depth_m));
  colour += (1.0 - reflectance) * body * lit;
  colour = mix(colour, foam_albedo * lit, coverage);
  float transmittance = exp(-3.912 * range_m / visibility_m);
  out_visual = vec4(mix(horizon_radiance, colour, transmittance), 1.0);
#else
  out_visual = vec4(0.0);
#endif
}
