// auto_detail.h - sphereDetailAuto() (an extension, not Processing): the smallest sphere
// detail whose error stays under a target for the sphere's size on screen and the shading
// method. The error model and its constants are measured by build/bin/speed-vs-error on the
// chapter scenes (docs/speed-vs-error.md, "Automatic detail").
#pragma once
#include "state.h"

namespace p3d {

// Default target: half an 8-bit level of RMSE inside the silhouette.
constexpr float kAutoDetailDefaultTarget = 0.5f;
// Never more than this (a 256 x 256 sphere is 130,560 triangles; beyond it Processing's
// 0.5-degree sine table repeats angles and the error stops falling).
constexpr int kAutoDetailMax = 256;

// The detail for a sphere of `radiusPx` pixels on screen (the radius of its outline) under
// `method`, for an interior RMSE of at most `target` levels: the smallest d with
//   shading:    A (pi/d)^p <= sqrt(target^2 - 0.29^2)  (the tessellation's share; 8-bit
//               rounding adds 0.29 in quadrature), A and p per method, fitted (auto_detail.cpp);
//               Gouraud's A grows with the highlight's steepness (see highlightSteepness),
//               since its vertices must sample the peak;
//   silhouette: radiusPx (1 - cos(pi/d)) <= 0.5 px  (the chord's sagitta)
// clamped to 3..kAutoDetailMax. `capped` is set when the cap was needed.
int autoSphereDetail(double radiusPx, ShadingMethod method, double target, double steepness = 0,
                     bool* capped = nullptr);
// How steep the highlight is: peak * sqrt(nEff), with nEff an equivalent Blinn exponent
// (shininess for PROCESSING_SPECULAR and BLINN_SPECULAR, 4 x shininess for PHONG_SPECULAR as
// R.V turns twice as fast as N.H, 2 / m^2 for the microfacet models, whose lobe of roughness
// m is ~ cos^(2/m^2)) and peak the highlight's height relative to 1 (k_s times the light's
// specular, and for COOK_TORRANCE F0 / (4 m^2), its value at normal incidence); 0 without one.
double highlightSteepness(const Material& m, const LightSet& lights);

// The detail the last sphere() drawn under sphereDetailAuto() used (0 before any).
int lastAutoSphereDetail();
// The automatic detail for sphere(r) drawn now (api/sphere_auto.cpp): its radius on screen from
// the current modelview and projection, the current shading method and target.
int sphereAutoDetailFor(float r);
void setLastAutoSphereDetail(int d);

}  // namespace p3d
