// p3d_raycast.frag - a tessellated sphere drawn by finding, for each pixel, the facets of the
// projected mesh that cover it: a rasteriser for one known mesh, run per pixel.
//
// The mesh path sends Processing's sphere mesh (U columns, V bands, core/mesh.cpp) through the
// rasteriser. What a pixel gets there depends only on which front facet covers each of its
// samples and on that facet's three projected vertices: MSAA writes each covered sample the
// colour of its facet interpolated at the pixel centre (perspective-correct), and the resolve
// averages the samples. This shader computes the same from the same numbers:
//  * the transform-feedback pass (sphere_raycast.cpp) ran the mesh path's own vertex shader
//    over the mesh's vertices and kept, per vertex, its lit colour and clip position; here
//    each is turned into a window position snapped to 1/256 pixel, as the rasteriser does;
//  * the facet under the pixel centre is guessed from the centre's ray on the sphere's
//    latitude / longitude grid;
//  * which facet covers each covered sample is decided by the rasteriser's own test, edge
//    functions on the snapped window positions;
//  * a facet's colour at the pixel centre is the rasteriser's interpolation: screen-space
//    barycentrics l_i (from the same edge functions, extrapolated where the centre lies
//    outside the facet), made perspective-correct with the vertices' 1/w:
//        mu_i = l_i / w_i / sum_j (l_j / w_j),  colour = sum_i mu_i c_i,
//    and the depth is sum_i l_i z_i (window z is linear in screen space).
// Which samples are covered at all (the silhouette) is the rasteriser's: the proxy geometry
// (core/silhouette.h) has the mesh's own rim edges.
//
// Two variants. RAYCAST_EXACT (the ring along the rim, where facets are foreshortened below a
// pixel): each covered sample walks from the centre's facet across the edge it lies beyond
// until a facet holds it. Otherwise (the inner polygon, where facets are over a pixel or so):
// no loop, because llvmpipe runs every loop body and both sides of every branch for all the
// pixels it shades together; the centre and each sample take the centre's facet or the
// neighbour across the edge they lie beyond. Exact wherever no sample lies beyond two edges.
//
// The runtime prepends #version, the extensions, SAMPLES and one of RAYCAST_UNLIT,
// RAYCAST_GOURAUD, RAYCAST_PHONG (Phong: with lighting.h and p3d_shade.glsl first).
// Buffer textures (measured on llvmpipe: a texelFetch costs far less than a storage-buffer read).
// Per mesh vertex v: texel 2v its lit colour, 2v+1 its window position (x, y snapped to 1/256
// pixel, depth, 1/w), as the vertex pass left them.
uniform samplerBuffer vertexData;
// Per facet f: texel 3f its corners (mesh vertices, in the mesh's winding), 3f+1 the facets
// across the edges opposite them, 3f+2 those facets' corners off the edge (xyz) and where each
// sits among its facet's corners (w: 2 bits each).
uniform isamplerBuffer facetData;
uniform samplerBuffer objectPositions;  // Phong: per mesh vertex its object-space position
uniform mat4 ndcToObject;    // inverse(projection * modelview)
uniform vec2 viewportSize;
uniform int U, V;            // columns and bands of the sphere mesh
uniform float startRadius;   // where the first guess meets the ray: the exact variant, a little
                             // under the mesh's inscribed radius (the guess faces the eye); the
                             // other, midway between it and 1 (nearest the facets)
uniform int maxSteps;
uniform vec2 samplePositions[SAMPLES];  // within the pixel, as glGetMultisamplefv reports them
uniform int sampleCount;                // SAMPLES, as a uniform (see main)
#ifdef RAYCAST_PHONG
uniform mat4 modelview;
uniform mat3 normalMatrix;
#define FILL material.kd  // the fill: p3d_shade.glsl's material
#else
uniform vec4 kd;
#define FILL kd
#endif
out vec4 fragColor;

// The renderer sets glFrontFace(GL_CW): a front facet's window-space area is negative.
const float FRONT = -1.0;

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

// A projected vertex (the vertex pass's numbers): its window position snapped to 1/256
// pixel (p: what the rasteriser decides coverage and facing with) and as computed (u: what
// llvmpipe's triangle setup derives the attribute planes from), window depth, 1/w.
struct Vert {
  vec2 p, u;
  float z, iw;
};
Vert vertexAt(int v) {
  vec4 w = texelFetch(vertexData, 2 * v + 1);
  Vert r;
  r.u = w.xy;
  r.p = round(w.xy * 256.0) / 256.0;
  r.z = w.z;
  r.iw = w.w;
  return r;
}

// Edge functions of point q against triangle (a, b, c), one per edge (opposite a, b, c): all
// >= 0 inside a front facet. They are twice the areas of qbc, qca, qab: the screen-space
// barycentrics of q, unnormalised.
vec3 edges(vec2 a, vec2 b, vec2 c, vec2 q) {
  return FRONT * vec3(cross2(c - b, q - b), cross2(a - c, q - c), cross2(b - a, q - a));
}

int worstEdge(vec3 e) { return (e.x <= e.y && e.x <= e.z) ? 0 : (e.y <= e.z ? 1 : 2); }

// A facet as the shader sees it: its mesh vertices and their projections.
struct Facet {
  int f;
  ivec3 v;
  Vert a, b, c;
};
Facet facetAt(int f) {
  Facet t;
  t.f = f;
  t.v = texelFetch(facetData, 3 * f).xyz;
  t.a = vertexAt(t.v.x);
  t.b = vertexAt(t.v.y);
  t.c = vertexAt(t.v.z);
  return t;
}

// Twice the facet's window-space area (snapped, as the rasteriser culls), positive when it
// faces the eye. Float edge functions of positions up to ~2^9 pixels cannot tell the sides
// of a facet seen edge-on at the rim (under ~1/200 pixel), so the walk does not stop at such
// a sliver even when it seems to face away: near the rim a sliver in one column can lie
// between two front facets of the next.
float frontArea(Vert a, Vert b, Vert c) { return FRONT * cross2(b.p - a.p, c.p - a.p); }
const float SLIVER = 1e-2;
bool isFront(Facet t) { return frontArea(t.a, t.b, t.c) > 0.0; }
bool isBack(Facet t) { return frontArea(t.a, t.b, t.c) < -SLIVER; }

// The facet across edge k of t (opposite corner k). It shares t's corners k+1 and k+2 and
// winds the other way along that edge, so its corners are (far, corner k+2, corner k+1)
// turned to start where the table has it: far sits at place `at`. Only far is fetched.
Facet across(Facet t, int k, ivec4 nb, ivec4 far) {
  Facet n;
  n.f = nb[k];
  int at = (far.w >> (2 * k)) & 3;
  Vert s1 = k == 0 ? t.b : (k == 1 ? t.c : t.a), s2 = k == 0 ? t.c : (k == 1 ? t.a : t.b);
  int v1 = t.v[(k + 1) % 3], v2 = t.v[(k + 2) % 3];
  Vert f = vertexAt(far[k]);
  if (at == 0) { n.v = ivec3(far[k], v2, v1); n.a = f; n.b = s2; n.c = s1; }
  else if (at == 1) { n.v = ivec3(v1, far[k], v2); n.a = s1; n.b = f; n.c = s2; }
  else { n.v = ivec3(v2, v1, far[k]); n.a = s2; n.b = s1; n.c = f; }
  return n;
}

vec3 colourOf(int v) { return texelFetch(vertexData, 2 * v).rgb; }

// The rasteriser's interpolation of a facet (corners a, b, c; their colours ca, cb, cc for
// Gouraud, mesh vertices va, vb, vc for Phong) at window point q (the pixel centre), and
// its depth there.
vec3 interpolate(Vert a, Vert b, Vert c, vec3 ca, vec3 cb, vec3 cc, ivec3 v, vec2 q, out float depth) {
  vec3 l = edges(a.u, b.u, c.u, q);
  float area = l.x + l.y + l.z;
  l = abs(area) > 0.0 ? l / area : vec3(1.0 / 3.0);  // an edge-on facet: its middle (no NaN)
  depth = dot(l, vec3(a.z, b.z, c.z));
  vec3 m = l * vec3(a.iw, b.iw, c.iw);
  float ms = m.x + m.y + m.z;
  m = abs(ms) > 0.0 ? m / ms : vec3(1.0 / 3.0);
#if defined(RAYCAST_GOURAUD)
  vec3 col = m.x * ca + m.y * cb + m.z * cc;
#elif defined(RAYCAST_PHONG)
  // p3d_phong.frag on the interpolated eye-space position and normal (the sphere's normals
  // are its positions); front faces only.
  vec3 hit = m.x * texelFetch(objectPositions, v.x).xyz + m.y * texelFetch(objectPositions, v.y).xyz +
             m.z * texelFetch(objectPositions, v.z).xyz;
  vec3 ecPosition = (modelview * vec4(hit, 1.0)).xyz;
  vec3 ecNormalRaw = normalMatrix * hit;
  float len = length(ecNormalRaw);
  vec3 toEye = length(ecPosition) > 0.0 ? -normalize(ecPosition) : vec3(0.0, 0.0, 1.0);
  vec3 N = len > 1e-6 ? ecNormalRaw / len : toEye;
  vec3 col = shade(material.kd, material.ka, ecPosition, N);
#else
  vec3 col = FILL.rgb;
#endif
  return clamp(col, 0.0, 1.0);  // each sample is clamped when written (RGBA8)
}

#if defined(RAYCAST_GOURAUD)
#define COLOUR(v) colourOf(v)
#else
#define COLOUR(v) vec3(0.0)
#endif

// The window depth of facet t's plane at q.
float facetDepth(Facet t, vec2 q) {
  vec3 l = edges(t.a.u, t.b.u, t.c.u, q);
  float area = l.x + l.y + l.z;
  l = abs(area) > 0.0 ? l / area : vec3(1.0 / 3.0);
  return dot(l, vec3(t.a.z, t.b.z, t.c.z));
}

vec3 facetColour(Facet t, vec2 q, out float depth) {
  return interpolate(t.a, t.b, t.c, COLOUR(t.v.x), COLOUR(t.v.y), COLOUR(t.v.z), t.v, q, depth);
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

// The facet (its id, as sphere_raycast.cpp numbers them) whose cell of the latitude /
// longitude grid holds direction q. The mesh's angles come from Processing's half-degree
// table (core/mesh.cpp): column i starts at floor(i * 720 / U) half-degrees of longitude,
// band b at floor(b * 360 / V) half-degrees from the +y pole, so the cell is found on those
// integers (the plain i = phi U / 2 pi can be a cell off). Within the cell's quad, h = 0 is
// the triangle with its upper-left corner, h = 1 the one with its lower-right.
int guessFacet(vec3 q) {
  const float HALF_DEGREES = 360.0 / 3.14159265358979;
  float theta = quickAtan(length(q.xz), q.y) * HALF_DEGREES;  // 0 at +y, 360 at -y
  float phi = quickAtan(q.z, q.x) * HALF_DEGREES;
  if (phi < 0.0) phi += 720.0;
  float sv = 360.0 / float(V), su = 720.0 / float(U);
  int b = clamp(int(theta / sv), 0, V - 1), i = clamp(int(phi / su), 0, U - 1);
  if (b > 0 && floor(float(b) * sv) > theta) b--;
  else if (b < V - 1 && floor(float(b + 1) * sv) <= theta) b++;
  if (i > 0 && floor(float(i) * su) > phi) i--;
  else if (i < U - 1 && floor(float(i + 1) * su) <= phi) i++;
  float b0 = floor(float(b) * sv), b1 = b == V - 1 ? 360.0 : floor(float(b + 1) * sv);
  float i0 = floor(float(i) * su), i1 = i == U - 1 ? 720.0 : floor(float(i + 1) * su);
  float fv = (theta - b0) / max(b1 - b0, 1e-6), fu = (phi - i0) / max(i1 - i0, 1e-6);
  int h = fu + fv > 1.0 ? 1 : 0;
  return b == 0 ? i : (b == V - 1 ? U + 2 * (V - 2) * U + i : U + 2 * ((b - 1) * U + i) + h);
}

// The centre's ray in object space (direction d, away from the eye) and where it meets the
// sphere of radius startRadius. A ray that passes outside it (a pixel at the rim) takes the
// point of that sphere's outline nearest the ray, turned toward the eye by a facet and a half
// so that the guess faces the eye and lies a step or two from the rim.
int startFacet(vec2 window, out vec3 d) {
  vec2 ndc = 2.0 * window / viewportSize - 1.0;
  vec4 n = ndcToObject * vec4(ndc, -1.0, 1.0);
  vec4 f = ndcToObject * vec4(ndc, 1.0, 1.0);
  vec3 o = n.xyz / n.w;
  d = normalize(f.xyz / f.w - o);
  vec3 m = o - dot(o, d) * d;  // the ray's closest point to the centre
  float len = length(m), R = startRadius;
  if (len < R) return guessFacet(m - sqrt(R * R - len * len) * d);
  float alpha = 1.5 * max(3.14159265 / float(V), 6.2831853 / float(U));
  return guessFacet((len > 0.0 ? m / len : vec3(1.0, 0.0, 0.0)) * cos(alpha) - d * sin(alpha));
}

#ifdef RAYCAST_EXACT
// Sample q lies on the line of t's edge k (from corner k+1 to corner k+2), within float noise,
// and beyond it is the rim. The rasteriser keeps a sample exactly on an edge for a left edge
// (the inside to its right) or a horizontal top edge, and drops it otherwise; samples exactly
// on the rim are common (symmetric spheres, sample positions at 1/16 pixel).
bool rimKept(Facet t, int k, float e) {
  Vert P = k == 0 ? t.b : (k == 1 ? t.c : t.a), Q = k == 0 ? t.c : (k == 1 ? t.a : t.b),
       R = k == 0 ? t.a : (k == 1 ? t.b : t.c);
  vec2 edge = Q.p - P.p;
  vec2 n = vec2(-edge.y, edge.x);
  if (dot(n, R.p - P.p) < 0.0) n = -n;  // toward the inside
  float len = length(n);
  if (!(len > 0.0) || abs(e) > 1e-4 * len) return false;  // off the edge by more than the noise
  return n.x > 0.0 || (n.x == 0.0 && n.y < 0.0);
}

// Walks from t across the edge q lies most beyond until a front facet holds q, crossing
// slivers; returns the last front facet. Stepping onto a facet that faces away means q is
// beyond the rim: `covered` says whether the mesh covers it all the same (a tie on the edge).
Facet locate(Facet t, vec2 q, out bool covered) {
  Facet lastFront = t;
  covered = true;
  for (int n = 0; n < maxSteps; n++) {
    vec3 e = edges(t.a.p, t.b.p, t.c.p, q);
    bool front = isFront(t);
    if (front) lastFront = t;
    if (front && min(e.x, min(e.y, e.z)) >= 0.0) break;
    int k = worstEdge(e);
    ivec4 nb = texelFetch(facetData, 3 * t.f + 1), far = texelFetch(facetData, 3 * t.f + 2);
    Facet next = across(t, k, nb, far);
    if (isBack(next)) {
      // Beyond t's edge k is the rim. From a sliver that does not face the eye either, q was
      // already outside every front facet.
      covered = front && (e[k] >= 0.0 || rimKept(t, k, e[k]));
      break;
    }
    t = next;
  }
  return lastFront;
}
#endif

void main() {
  vec2 centre = gl_FragCoord.xy;
  vec3 ray;
  Facet t = facetAt(startFacet(centre, ray));
  vec3 colour;
  float depth;
#ifdef RAYCAST_EXACT
  if (!isFront(t)) t = facetAt(guessFacet(-ray));  // a guess past the rim: where the sphere faces the ray
  // The centre's facet (its plane gives the depth), then each sample walks on from it. The
  // samples' loop has a trip count the compiler cannot unroll: the walk is compiled twice,
  // not five times (llvmpipe's JIT at start-up: 840 -> ~640 ms for `shininess` without
  // Mesa's shader cache). The rasteriser covered every sample (the proxy is larger than the
  // outline), so the walk also decides which the mesh covers.
  bool covered;
  t = locate(t, centre, covered);
  int mask = 0;
  vec3 sum = vec3(0.0);
  float n = 0.0;
  vec2 pixel = floor(centre);
  for (int s = 0; s < sampleCount; s++) {
    Facet g = locate(t, pixel + samplePositions[s], covered);
    if (!covered) continue;
    mask |= 1 << s;
    float d;
    sum += facetColour(g, centre, d);
    n += 1.0;
  }
  if (mask == 0) discard;
  colour = sum / n;
  depth = facetDepth(t, centre);
  gl_SampleMask[0] = mask;
#else
  // The centre's facet t and its three neighbours: the centre and each sample take the one
  // they are in (or the neighbour across the edge they lie most beyond). Neighbour k is
  // (far k, corner k+2, corner k+1); its corners' order does not matter here.
  ivec4 nb = texelFetch(facetData, 3 * t.f + 1), far = texelFetch(facetData, 3 * t.f + 2);
  Vert f0 = vertexAt(far.x), f1 = vertexAt(far.y), f2 = vertexAt(far.z);
  vec3 ca = COLOUR(t.v.x), cb = COLOUR(t.v.y), cc = COLOUR(t.v.z);
  float dt, d0, d1, d2;
  vec3 ct = interpolate(t.a, t.b, t.c, ca, cb, cc, t.v, centre, dt);
  vec3 c0 = interpolate(f0, t.c, t.b, COLOUR(far.x), cc, cb, ivec3(far.x, t.v.z, t.v.y), centre, d0);
  vec3 c1 = interpolate(f1, t.a, t.c, COLOUR(far.y), ca, cc, ivec3(far.y, t.v.x, t.v.z), centre, d1);
  vec3 c2 = interpolate(f2, t.b, t.a, COLOUR(far.z), cb, ca, ivec3(far.z, t.v.y, t.v.x), centre, d2);
  bool front0 = frontArea(f0, t.c, t.b) > 0.0, front1 = frontArea(f1, t.a, t.c) > 0.0,
       front2 = frontArea(f2, t.b, t.a) > 0.0;
  vec3 ec = edges(t.a.p, t.b.p, t.c.p, centre);
  // The centre's own facet, for the depth (and the colour without MSAA).
  depth = dt;
  colour = ct;
  if (min(ec.x, min(ec.y, ec.z)) < 0.0) {
    int k = worstEdge(ec);
    if (k == 0 && front0) depth = d0, colour = c0;
    if (k == 1 && front1) depth = d1, colour = c1;
    if (k == 2 && front2) depth = d2, colour = c2;
  }
#if SAMPLES > 1 && !defined(RAYCAST_UNLIT)
  // Every sample is covered here (the inner polygon lies inside the outline).
  vec3 sum = vec3(0.0);
  vec2 pixel = floor(centre);
  for (int s = 0; s < SAMPLES; s++) {
    vec3 e = edges(t.a.p, t.b.p, t.c.p, pixel + samplePositions[s]);
    vec3 c = ct;
    if (min(e.x, min(e.y, e.z)) < 0.0) {
      int k = worstEdge(e);
      c = (k == 0 && front0) ? c0 : ((k == 1 && front1) ? c1 : ((k == 2 && front2) ? c2 : ct));
    }
    sum += c;
  }
  colour = sum / float(SAMPLES);
#endif
#endif
  fragColor = vec4(colour, FILL.a);
  gl_FragDepth = clamp(depth, 0.0, 1.0);
}
