// Shadows by the z-buffer approach (lecture 7.5.1): the scene scan-converted from each light
// into a depth buffer Z_l; a point P receives light l when nothing in Z_l lies nearer to the
// light than P. Directional lights get one parallel map framing the scene, spot lights (a
// point light with a Warn cone, 7.2.6) one perspective map over the cone, other point lights
// six perspective maps (a cube round the light).
//
// Remark 7.23.2 (a point of the surface falls between a map's reference points and shadows
// itself) is countered by moving P toward the light along its normal by `bias` texels before
// the test (the lecture's shift toward the light, scaled by the texel's size at P so it is
// the same at every distance; 1.5 texels more per texel of filter radius, as the filter looks
// that far aside). Hard shadows test one texel; percentage-closer filtering
// (Reeves et al. 1987) averages the tests of the (2 pcf + 1)^2 texels round it, a penumbra
// about 2 pcf + 1 texels wide.
#pragma once

#include <vector>

#include "kernel/mesh/mesh.h"
#include "render/camera.h"
#include "render/shading.h"

namespace gestalt {

struct ShadowOptions {
  int resolution = 1024;  // texels per side of each map (1 .. 8192)
  int pcf = 1;            // filter radius in texels: 0 hard shadows, 1 a 3x3 average, ...
  double bias = 1.5;      // normal offset in texels
};

class ShadowMap {
 public:
  // The maps of `light` for the scene `objects` (which need not outlive it). Throws
  // InvalidInput for bad options or an empty scene.
  ShadowMap(const Light& light, const std::vector<const Mesh*>& objects, const ShadowOptions& options = {});

  // The fraction of the light reaching `point` (world) with unit `normal`, in [0, 1]; 1 outside
  // every map (nothing there can cast a shadow).
  double Lit(const Vec3& point, const Vec3& normal) const;

  // The maps' cameras (1 or 6), for inspection.
  std::vector<Camera> Cameras() const;

 private:
  struct Map {
    Camera camera;
    std::vector<double> depth;  // camera depth of the nearest surface per texel, +inf where none
    double texelPerDepth;       // world size of a texel at camera depth 1 (perspective)
    double texel;               // world size of a texel (parallel)
  };
  double Test(const Map& map, const Vec3& point, const Vec3& normal) const;

  Light light_;
  ShadowOptions options_;
  std::vector<Map> maps_;
};

// The lighting with a shadow map for each light (Light::shadow), built for `objects`.
Lighting WithShadows(Lighting lighting, const std::vector<const Mesh*>& objects, const ShadowOptions& options = {});

}  // namespace gestalt
