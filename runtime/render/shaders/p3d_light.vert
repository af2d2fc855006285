// p3d_light.vert - P3D's lit vertex shader (Gouraud: light each vertex, interpolate colours).
// The runtime prepends #version, the light-slot defines and p3d_lighting.glsl, and replaces
// the LIGHTS marker below with one block per light in use (only the terms that light and
// this material can produce), so a scene pays only for what it shows.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 modelview;    // object -> eye
uniform mat4 projection;
uniform mat3 normalMatrix; // direction of the inverse transpose of modelview

uniform vec4 kd;           // fill (diffuse) colour and alpha
uniform vec3 ka, ks, ke;   // ambient, specular, emissive reflectance
uniform float shininess;

uniform vec4 lightPosition[8];  // w = 0: directional
uniform vec3 lightNormal[8];
uniform vec3 lightAmbient[8];
uniform vec3 lightDiffuse[8];
uniform vec3 lightSpecular[8];
uniform vec3 lightFalloff[8];
uniform vec2 lightSpot[8];      // cos(cutoff), concentration

out vec4 vertColor;
out vec4 backVertColor;

void main() {
  vec4 eyePos = modelview * vec4(position, 1.0);
  gl_Position = projection * eyePos;
  vec3 ecVertex = eyePos.xyz;
  vec3 ecNormal = normalize(normalMatrix * normal);
  vec3 ecNormalInv = -ecNormal;

  vec3 totalAmbient = vec3(0.0);
  vec3 totalFrontDiffuse = vec3(0.0), totalBackDiffuse = vec3(0.0);
  vec3 totalFrontSpecular = vec3(0.0), totalBackSpecular = vec3(0.0);
  vec3 lightDir;
  float falloff, spotf;

  //@LIGHTS@

  // No clamping here: colours over 1 are interpolated and clamped when written (RGBA8).
  vertColor = vec4(totalAmbient * ka + totalFrontDiffuse * kd.rgb + totalFrontSpecular * ks + ke, kd.a);
#if TWO_SIDED
  backVertColor = vec4(totalAmbient * ka + totalBackDiffuse * kd.rgb + totalBackSpecular * ks + ke, kd.a);
#else
  backVertColor = vertColor;
#endif
}
