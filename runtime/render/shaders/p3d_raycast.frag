// p3d_raycast.frag - a tessellated sphere drawn by casting each pixel's rays at its facets.
//
// The mesh path sends Processing's sphere mesh (U columns, V bands, core/mesh.cpp) through the
// rasteriser. What a pixel gets there depends only on which front facet covers each of its
// samples and on that facet's three vertices: their lit colours (Gouraud) or positions and
// normals (Phong shading), interpolated perspective-correctly at the pixel centre. This shader
// computes the same: per sample, the facet its ray enters (found on the sphere's latitude /
// longitude grid and walked to with exact edge tests on the mesh's own float vertices), then
// the facet's interpolation at the pixel centre, so interior edges mix as MSAA mixes them and
// the silhouette is the polygon's, sample by sample (gl_SampleMask).
//
// Barycentrics by triple products: with o the ray origin and e the direction toward the eye,
// w_A = e . ((B - o) x (C - o)) (and cyclic) are proportional to the areas of the sub-triangles
// PBC, PCA, PAB of the ray's hit P on the facet's plane, i.e. to its barycentric coordinates,
// for any o on the ray. Their sum e . ((B - A) x (C - A)) is > 0 exactly when the facet faces the
// ray; all three >= 0: the ray passes through the facet. A negative w_A: the ray passes beyond
// the edge opposite A, so walk to the neighbour there. Stepping onto a facet that faces away
// means the ray passed the rim: it misses (the polyhedron is convex).
//
// The runtime prepends #version, the extension for gl_SampleMask and one of RAYCAST_UNLIT,
// RAYCAST_GOURAUD, RAYCAST_PHONG (Phong: with p3d_lighting/shading_models/p3d_shade first).
uniform vec2 columns[720];   // (cos, sin) of each column's longitude, the mesh's float32 values
uniform vec2 rings[720];     // (radius, y) of each ring; a vertex is (cos * radius, y, sin * radius)
uniform samplerBuffer vertexColors;     // Gouraud: each vertex's lit colour (transform feedback)
uniform mat4 ndcToObject;    // inverse(projection * modelview)
uniform mat4 objectToClip;   // projection * modelview
uniform vec2 viewportSize;
uniform int U, V;            // columns and bands of the sphere mesh
uniform float startRadius;   // a little under the polyhedron's inscribed radius
uniform int maxSteps;
uniform vec2 samplePositions[SAMPLES];  // within the pixel, as glGetMultisamplefv reports them
#ifdef RAYCAST_PHONG
uniform mat4 modelview;
uniform mat3 normalMatrix;
#else
uniform vec4 kd;
#endif
out vec4 fragColor;

int column(int i) { return i < 0 ? i + U : (i >= U ? i - U : i); }

// A corner is (ring, column): ring -1 is the +y pole, ring V - 1 the -y pole, rings 0..V-2
// in between (ring 0 next to +y). Its position, computed as core/mesh.cpp computes it (one
// float multiply each, so bit for bit the mesh's vertex; the runtime checks that).
vec3 cornerPosition(ivec2 c) {
  if (c.x < 0) return vec3(0.0, 1.0, 0.0);
  if (c.x >= V - 1) return vec3(0.0, -1.0, 0.0);
  vec2 cs = columns[column(c.y)], ry = rings[c.x];
  return vec3(cs.x * ry.x, ry.y, cs.y * ry.x);
}
// Its index in the mesh: U pole copies first, then U + 1 per ring (the last is the seam copy
// of column 0: same position, same colour), then the U copies of the -y pole.
int meshIndex(ivec2 c) {
  if (c.x < 0) return 0;
  if (c.x >= V - 1) return U + (V - 1) * (U + 1);
  return U + c.x * (U + 1) + column(c.y);
}

// A facet is (band b, column i, half h). Band 0 is the +y cap, band V-1 the -y cap, bands in
// between have two triangles per column. Corners in the mesh's order (the same winding).
void corners(ivec3 f, out ivec2 a, out ivec2 b, out ivec2 c) {
  int n = f.x, i = f.y;
  if (n == 0) { a = ivec2(0, i); b = ivec2(-1, i); c = ivec2(0, i + 1); }
  else if (n == V - 1) { a = ivec2(V - 1, i); b = ivec2(V - 2, i); c = ivec2(V - 2, i + 1); }
  else if (f.z == 0) { a = ivec2(n, i); b = ivec2(n - 1, i); c = ivec2(n - 1, i + 1); }
  else { a = ivec2(n, i); b = ivec2(n - 1, i + 1); c = ivec2(n, i + 1); }
}

// The facet across the edge opposite corner k.
ivec3 neighbour(ivec3 f, int k) {
  int b = f.x, i = f.y;
  if (b == 0) {
    if (k == 0) return ivec3(0, column(i + 1), 0);
    if (k == 2) return ivec3(0, column(i - 1), 0);
    return ivec3(1, i, 0);  // band 1, or the -y cap when V == 2
  }
  if (b == V - 1) {
    if (k == 1) return ivec3(b, column(i + 1), 0);
    if (k == 2) return ivec3(b, column(i - 1), 0);
    return b - 1 == 0 ? ivec3(0, i, 0) : ivec3(b - 1, i, 1);
  }
  if (f.z == 0) {
    if (k == 1) return ivec3(b, i, 1);
    if (k == 2) return ivec3(b, column(i - 1), 1);
    return b - 1 == 0 ? ivec3(0, i, 0) : ivec3(b - 1, i, 1);
  }
  if (k == 0) return ivec3(b, column(i + 1), 0);
  if (k == 2) return ivec3(b, i, 0);
  return ivec3(b + 1, i, 0);  // band b+1 is the -y cap when b + 1 == V - 1: its half is 0 too
}

vec3 weights(vec3 o, vec3 e, vec3 A, vec3 B, vec3 C) {
  vec3 a = A - o, b = B - o, c = C - o;
  return vec3(dot(e, cross(b, c)), dot(e, cross(c, a)), dot(e, cross(a, b)));
}

// atan(y, x) to about 1e-5 (llvmpipe's atan and acos are slow; a guess needs no more).
float quickAtan(float y, float x) {
  float ax = abs(x), ay = abs(y);
  float a = min(ax, ay) / max(max(ax, ay), 1e-30);
  float s = a * a;
  float r = ((-0.0464964749 * s + 0.15931422) * s - 0.327622764) * s * a + a;
  if (ay > ax) r = 1.57079637 - r;
  if (x < 0.0) r = 3.14159274 - r;
  return y < 0.0 ? -r : r;
}

// The facet whose cell of the latitude/longitude grid holds direction q (a first guess; the
// walk corrects it).
ivec3 guessFacet(vec3 q) {
  const float PI_ = 3.14159265358979;
  float theta = quickAtan(length(q.xz), q.y);
  float phi = quickAtan(q.z, q.x);
  if (phi < 0.0) phi += 2.0 * PI_;
  int b = clamp(int(theta * float(V) / PI_), 0, V - 1);
  int i = clamp(int(phi * float(U) / (2.0 * PI_)), 0, U - 1);
  return ivec3(b, i, 0);
}

// The window point's ray in object space: origin on the near plane, e toward the eye.
void rayAt(vec2 window, out vec3 o, out vec3 e) {
  vec2 ndc = 2.0 * window / viewportSize - 1.0;
  vec4 n = ndcToObject * vec4(ndc, -1.0, 1.0);
  vec4 f = ndcToObject * vec4(ndc, 1.0, 1.0);
  o = n.xyz / n.w;
  e = o - f.xyz / f.w;
}

// Where to start walking: the unit sphere's entry point, pulled in radially (in the picture)
// to the inscribed radius so that the guessed facet faces the ray.
ivec3 startFacet(vec3 o, vec3 e) {
  vec3 d = -normalize(e);
  vec3 m = o - dot(o, d) * d;  // the ray's closest point to the centre
  float len = length(m);
  if (len > startRadius) m *= startRadius / len;
  return guessFacet(m - sqrt(max(1.0 - dot(m, m), 0.0)) * d);
}

// The facet being looked at: its grid cell, corner indices and corner positions.
struct Facet {
  ivec3 f;
  ivec2 a, b, c;
  vec3 A, B, C;
};
Facet facetAt(ivec3 f) {
  Facet t;
  t.f = f;
  corners(f, t.a, t.b, t.c);
  t.A = cornerPosition(t.a);
  t.B = cornerPosition(t.b);
  t.C = cornerPosition(t.c);
  return t;
}

vec2 toWindow(vec3 p) {
  vec4 c = objectToClip * vec4(p, 1.0);
  return (c.xy / c.w * 0.5 + 0.5) * viewportSize;
}

// A sample the ray puts just outside t's rim edge opposite corner k: the rasteriser snaps
// vertices to 1/256 pixel, and a sample exactly on the snapped edge is kept on a left edge
// (the inside to its right) and dropped on a right edge. Samples exactly on
// a vertical silhouette edge are common (symmetric spheres, sample positions at 1/8 pixel).
bool rimKept(Facet t, int k, vec2 sampleWindow) {
  vec3 P = k == 0 ? t.B : t.A, Q = k == 2 ? t.B : t.C, R = k == 0 ? t.A : (k == 1 ? t.B : t.C);
  vec2 p = round(toWindow(P) * 256.0) / 256.0, q = round(toWindow(Q) * 256.0) / 256.0;
  vec2 r = toWindow(R);
  vec2 edge = q - p;
  vec2 n = vec2(-edge.y, edge.x);
  if (dot(n, r - p) < 0.0) n = -n;  // toward the inside
  float len = length(n);
  if (!(len > 0.0)) return false;
  // Off the snapped edge by more than the float noise: as the ray says, outside.
  if (abs(dot(n, sampleWindow - p)) > 1e-4 * len) return false;
  return n.x > 0.0 || (n.x == 0.0 && n.y < 0.0);
}

bool inside(vec3 w) { return w.x >= 0.0 && w.y >= 0.0 && w.z >= 0.0 && w.x + w.y + w.z > 0.0; }

int worstEdge(vec3 w) { return (w.x <= w.y && w.x <= w.z) ? 0 : (w.y <= w.z ? 1 : 2); }

// One step of the walk from t (which faces the ray) across its edge k. 0: the ray is in t;
// 1: stepped on; 2: beyond that edge is the rim, so the ray misses, unless it is a tie that
// the fill rule keeps in t (3).
int step(vec3 o, vec3 e, inout Facet t, vec2 win) {
  vec3 w = weights(o, e, t.A, t.B, t.C);
  if (inside(w)) return 0;
  int k = worstEdge(w);
  Facet n = facetAt(neighbour(t.f, k));
  vec3 wn = weights(o, e, n.A, n.B, n.C);
  if (!(wn.x + wn.y + wn.z > 0.0)) return rimKept(t, k, win) ? 3 : 2;
  t = n;
  return 1;
}

// Walks from facet t (facing the ray unless `fresh`) to the facet the ray enters; false when
// the ray misses, with t left on the last facet that faced the ray. `win`: the ray's window
// position (for the fill rule on the rim).
bool locate(vec3 o, vec3 e, inout Facet t, bool fresh, vec2 win) {
  if (fresh) {
    vec3 w = weights(o, e, t.A, t.B, t.C);
    if (!(w.x + w.y + w.z > 0.0)) t = facetAt(guessFacet(normalize(e)));  // where the sphere faces this ray
  }
  // The first two steps unrolled: most rays end within them, and llvmpipe runs a loop much
  // slower than the same work in straight-line code.
  int r = step(o, e, t, win);
  if (r != 1) return r != 2;
  r = step(o, e, t, win);
  if (r != 1) return r != 2;
  for (int n = 0; n < maxSteps; n++) {
    r = step(o, e, t, win);
    if (r != 1) return r != 2;
  }
  return false;
}

// Facet t interpolated along the pixel-centre ray (oc, ec), as the rasteriser interpolates a
// triangle's attributes at the pixel centre even where the centre lies outside it; `hit` is
// the point on the facet's plane, for the depth.
vec3 facetColour(Facet t, vec3 oc, vec3 ec, vec3 os, vec3 es, out vec3 hit) {
  vec3 w = weights(oc, ec, t.A, t.B, t.C);
  float s = w.x + w.y + w.z;
  if (!(s > 1e-12)) {  // edge-on for the centre: use the sample's own ray
    w = weights(os, es, t.A, t.B, t.C);
    s = w.x + w.y + w.z;
  }
  w /= s;
  hit = w.x * t.A + w.y * t.B + w.z * t.C;
#if defined(RAYCAST_GOURAUD)
  vec3 col = w.x * texelFetch(vertexColors, meshIndex(t.a)).rgb + w.y * texelFetch(vertexColors, meshIndex(t.b)).rgb +
             w.z * texelFetch(vertexColors, meshIndex(t.c)).rgb;
#elif defined(RAYCAST_PHONG)
  // p3d_phong.frag on the interpolated eye-space position and normal (the sphere's normals
  // are its positions); front faces only.
  vec3 ecPosition = (modelview * vec4(hit, 1.0)).xyz;
  vec3 ecNormalRaw = normalMatrix * hit;
  float len = length(ecNormalRaw);
  vec3 toEye = length(ecPosition) > 0.0 ? -normalize(ecPosition) : vec3(0.0, 0.0, 1.0);
  vec3 N = len > 1e-6 ? ecNormalRaw / len : toEye;
  vec3 col = shade(ecPosition, N);
#else
  vec3 col = kd.rgb;
#endif
  return clamp(col, 0.0, 1.0);  // each sample is clamped when written (RGBA8)
}

void main() {
  vec3 oc, ec;
  rayAt(gl_FragCoord.xy, oc, ec);
  // The centre's facet first (or, for a centre that misses, the last one facing it).
  Facet t = facetAt(startFacet(oc, ec));
  locate(oc, ec, t, true, gl_FragCoord.xy);
  vec2 pixel = floor(gl_FragCoord.xy);
  vec3 os[SAMPLES], es[SAMPLES];
  vec2 win[SAMPLES];
  int inT = 0;
  for (int k = 0; k < SAMPLES; k++) {
    win[k] = pixel + samplePositions[k];
    rayAt(win[k], os[k], es[k]);
    if (inside(weights(os[k], es[k], t.A, t.B, t.C))) inT |= 1 << k;
  }
  const int all = (1 << SAMPLES) - 1;
  vec3 hit0;
  vec3 colour0 = facetColour(t, oc, ec, os[0], es[0], hit0);
  if (inT == all) {  // most pixels: every sample in one facet
    fragColor = vec4(colour0, kd.a);
    gl_SampleMask[0] = all;  // (a shader that writes it must write it on every path)
  } else {  // an edge or the rim runs through the pixel: find each sample's facet
    int mask = 0, covered = 0;
    vec3 sum = vec3(0.0), colour = colour0, hit;
    ivec3 coloured = t.f;
    bool first = true;
    Facet walked = t;  // samples outside t walk on from here
    for (int k = 0; k < SAMPLES; k++) {
      Facet g = t;
      if ((inT & (1 << k)) == 0) {
        if (!locate(os[k], es[k], walked, false, win[k])) continue;
        g = walked;
      }
      if (g.f != coloured) {
        colour = facetColour(g, oc, ec, os[k], es[k], hit);
        coloured = g.f;
      } else {
        hit = hit0;
      }
      if (first) hit0 = hit;
      first = false;
      sum += colour;
      covered++;
      mask |= 1 << k;
    }
    if (covered == 0) discard;
    // The covered samples' mean: written to each covered sample, it resolves to what the
    // samples' own colours resolve to.
    fragColor = vec4(sum / float(covered), kd.a);
    gl_SampleMask[0] = mask;
  }
  vec4 clip = objectToClip * vec4(hit0, 1.0);
  gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
}
