// p3d_shading_ids.h - the ids of the chapter's specular models and shading methods, defined
// here once. This text is valid C++ and GLSL: processing.h includes it (the names a sketch
// passes to specularModel() and shadingMethod()), the runtime's state and the lighting source
// (runtime/shading/lighting.h) use it in C++, and the GL renderer puts the same text in front
// of its shaders.
#ifdef __cplusplus
#pragma once
#endif

// Specular reflection models ("...SPECULAR": how a light's highlight is computed)
const int PROCESSING_SPECULAR = 0;     // P3D's max(N.H, 0)^shininess, no N.L gate
const int PHONG_SPECULAR = 1;          // Phong: max(R.V, 0)^shininess, only where N.L > 0
const int BLINN_SPECULAR = 2;          // Blinn: max(N.H, 0)^shininess, only where N.L > 0
const int BLINN_GAUSSIAN = 3;          // Blinn 1977, Gaussian facets: exp(-(xi/m)^2)
const int BLINN_TROWBRIDGE_REITZ = 4;  // Blinn 1977, ellipsoid facets (m^2/(cos^2 xi (m^2-1)+1))^2
const int COOK_TORRANCE = 5;           // (F/pi) D G / ((N.L)(N.V)), Beckmann D, exact Fresnel F
// Shading methods ("..._SHADING": where the lighting is evaluated)
const int FLAT_SHADING = 0;     // constant: once per triangle, at its centroid, face normal
const int GOURAUD_SHADING = 1;  // per vertex, colours interpolated (P3D's way)
const int PHONG_SHADING = 2;    // normals interpolated and renormalised, lit per pixel
