// probe.cpp - see probe.h: the record of one pixel, and the pixel explained from it.
//
// The colour is computed again here from what the record holds, with the functions that drew
// it: shadePoint() and lightFactors() (runtime/shading), phongNormal() (phong_pixel.h). What is
// this file's own is the part a student checks by hand: the interpolation weights (the
// chapter's I_P as barycentric weights, perspective-correct, in double), the blend of
// translucent fills (P3D's BLEND: rgb = src a + dst (1 - a)) and the resolve (the samples'
// mean), so a mistake in either the renderer or the probe shows as a disagreement in the
// test `probe.*`.
#include "probe.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "phong_pixel.h"

namespace p3d::cpu {

namespace {

constexpr size_t kMaxWrites = 256;  // a pixel drawn over more often keeps its latest writes

std::string num(double v, int decimals = 3) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  if (b[0] == '-' && std::string(b).find_first_not_of("-0.") == std::string::npos)
    std::snprintf(b, sizeof b, "%.*f", decimals, 0.0);  // a tiny negative prints as 0.000, not -0.000
  return b;
}
// The overlay's lines are shorter (two decimals, the chapter's Greek letters; probe.h: brief).
struct Style {
  bool brief = false;
  std::string vec(glm::vec3 v) const {
    const int d = brief ? 2 : 3;
    return "(" + num(v.x, d) + ", " + num(v.y, d) + ", " + num(v.z, d) + ")";
  }
  const char* name(const char* ascii, const char* greek) const { return brief ? greek : ascii; }
};
// A colour in 0-255 (the API's units), unrounded.
std::string levels(glm::vec3 c) { return num(c.r * 255.0, 1) + ", " + num(c.g * 255.0, 1) + ", " + num(c.b * 255.0, 1); }
double degrees(float cosine) { return std::acos(std::clamp(double(cosine), -1.0, 1.0)) * 180.0 / M_PI; }

const char* modelName(int model) {
  switch (model) {
    case PROCESSING_SPECULAR: return "Processing's specular (Blinn-Phong, no N.L gate)";
    case PHONG_SPECULAR: return "Phong specular";
    case BLINN_SPECULAR: return "Blinn specular";
    case BLINN_GAUSSIAN: return "Blinn, Gaussian distribution";
    case BLINN_TROWBRIDGE_REITZ: return "Blinn, Trowbridge-Reitz distribution";
    case COOK_TORRANCE: return "Cook-Torrance";
    default: return "specular model ?";
  }
}
std::string modelParameters(const shading::MaterialParams& m) {
  switch (m.specularModel) {
    case PROCESSING_SPECULAR: case PHONG_SPECULAR: case BLINN_SPECULAR: return "n = " + num(m.shininess, 2);
    case BLINN_GAUSSIAN: case BLINN_TROWBRIDGE_REITZ: return "m = " + num(m.roughness, 3);
    default:
      return "m = " + num(m.roughness, 3) + ", eta = " + num(m.iorN.x, 3) +
             (m.iorK.x > 0 ? " + " + num(m.iorK.x, 3) + "i" : std::string());
  }
}

// The chapter's numbers for every light at one point: vectors, angles, each term (0-255),
// from lightFactors() and shadeLight(), the functions shadePoint() sums. Returns shadePoint().
glm::vec3 explainPoint(const shading::MaterialParams& m, const DrawState& st, const ProbeLabel& label, glm::vec3 P,
                       glm::vec3 N, const std::string& indent, const Style& y, std::vector<std::string>& out) {
  using namespace shading;
  const int model = m.specularModel;
  const glm::vec3 V = viewDirection(model, P, st.orthographic);
  out.push_back(indent + (y.brief ? "" : "P = " + y.vec(P) + "  ") + "N = " + y.vec(N) + "  V = " + y.vec(V));
  for (int i = 0; i < st.lightCount; i++) {
    const LightParams& l = st.lights[i];
    LightFactors t;
    lightFactors(m, l, l.flags, model, st.orthographic, P, N, t);
    LightSum one = {vec3(0.0f), vec3(0.0f), vec3(0.0f)};
    shadeLight(m, l, l.flags, model, st.orthographic, P, N, one);
    const std::string name = size_t(i) < label.lights.size() ? label.lights[size_t(i)] : "light " + std::to_string(i);
    if (l.flags == LIGHT_AMBIENT || l.flags == (LIGHT_AMBIENT | LIGHT_FALLOFF)) {
      out.push_back(indent + name + ": ambient " + levels(m.ka * one.ambient) + (t.falloff != 1.0f ? "  (falloff " + num(t.falloff) + ")" : ""));
      continue;
    }
    vec3 H;
    const bool hasH = halfVector(t.L, V, H);
    const vec3 R = reflectDir(t.L, N);
    out.push_back(indent + name + ": L = " + y.vec(t.L) + "  H = " + (hasH ? y.vec(H) : "none (L = -V)") + "  R = " + y.vec(R));
    std::string angles = indent + "  " + y.name("alpha ", "\u03b1 ") + num(degrees(dot(N, t.L)), 1) + "  " +
                         y.name("gamma ", "\u03b3 ") + num(degrees(dot(R, V)), 1);
    if (hasH)
      angles += "  " + std::string(y.name("xi ", "\u03be ")) + num(degrees(dot(N, H)), 1) + "  " +
                y.name("theta1 ", "\u03b8\u2081 ") + num(degrees(dot(V, H)), 1);
    angles += std::string(y.brief ? "\u00b0  " : " deg;  ") + "N.L " + num(dot(N, t.L)) + "  falloff " + num(t.falloff) +
              "  spot " + num(t.spot);
    out.push_back(angles);
    out.push_back(indent + "  ambient " + levels(m.ka * one.ambient) + "  diffuse " + levels(vec3(m.kd) * one.diffuse) +
                  "  specular " + levels(m.ks * one.specular));
    if (model == COOK_TORRANCE && (l.flags & LIGHT_SPECULAR) != 0) {
      float cL, cV, cH, cVH;
      if (cookTorranceCosines(N, t.L, V, cL, cV, cH, cVH)) {
        const vec3 F(fresnel(cVH, m.iorN.x, m.iorK.x), fresnel(cVH, m.iorN.y, m.iorK.y), fresnel(cVH, m.iorN.z, m.iorK.z));
        out.push_back(indent + "  F " + num(F.r) + " " + num(F.g) + " " + num(F.b) + "  D " + num(beckmann(cH, m.roughness)) +
                      "  G " + num(geometry(cH, cV, cL, cVH)) + "  N.V " + num(cV) + "  (F D G / N.V = " +
                      num(t.specular.r) + " " + num(t.specular.g) + " " + num(t.specular.b) + ")");
      } else {
        out.push_back(indent + "  F D G: 0 (N.L or N.V <= 0)");
      }
    }
  }
  if (positive(m.ke)) out.push_back(indent + "emissive " + levels(m.ke));
  return shadePoint(m, st.lights, st.lightCount, st.orthographic, P, N);
}

std::string methodName(const ProbeWrite& w) {
  if (w.state.shading == Shading::PerPixel) return "Phong shading";
  if (w.state.shading == Shading::Glyph) return "text";
  if (!w.lit[0].known && !w.lit[1].known && !w.lit[2].known) return "unlit";
  return w.lit[0].flat || w.lit[1].flat || w.lit[2].flat ? "flat shading" : "Gouraud shading";
}

// Perspective-correct weights of the corners at the pixel's centre (window coordinates):
// screen-space barycentrics b_k (planes in x, y), each over its corner's w, renormalised:
// w_k = (b_k / w_k) / sum_j (b_j / w_j). A triangle with no area takes the mean.
void weightsAt(const ProbeWrite& w, double cx, double cy, double out[3]) {
  const RasterVertex &a = w.v[0], &b = w.v[1], &c = w.v[2];
  const double area = (double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x);
  double bary[3];
  bary[0] = ((double(b.x) - cx) * (double(c.y) - cy) - (double(b.y) - cy) * (double(c.x) - cx)) / area;
  bary[1] = ((double(c.x) - cx) * (double(a.y) - cy) - (double(c.y) - cy) * (double(a.x) - cx)) / area;
  bary[2] = 1.0 - bary[0] - bary[1];
  double sum = 0;
  for (int k = 0; k < 3; k++) sum += bary[k] * w.v[k].invW;
  for (int k = 0; k < 3; k++) out[k] = bary[k] * w.v[k].invW / sum;
  if (!(std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2])))
    out[0] = out[1] = out[2] = 1.0 / 3.0;
}

// One triangle's colour at the pixel (rgba, 0-1, unclamped), with its explanation.
glm::vec4 explainTriangle(const ProbeWrite& w, double cx, double cy, const Style& y, std::vector<std::string>& out) {
  const DrawState& st = w.state;
  const ProbeLabel& lb = w.label;
  const std::string method = methodName(w);
  std::string head = lb.shape + " (draw " + std::to_string(lb.draw) + ", " + lb.part + (w.back ? ", back face" : "") +
                     "): " + method;
  if (method != "unlit" && method != "text") head += ", " + std::string(modelName(st.material.specularModel)) + ", " +
                                                     modelParameters(st.material);
  out.push_back(head);
  double wt[3];
  weightsAt(w, cx, cy, wt);
  glm::vec4 colour(0);
  if (st.shading == Shading::Glyph) {
    out.push_back("  the font's coverage times the fill: alpha " + num(w.colour.a));
    return w.colour;
  }
  if (st.shading == Shading::PerPixel) {  // Phong shading: P and N interpolated, lit here
    float a[kMaxAttributes];
    for (int i = 0; i < st.attributes; i++)
      a[i] = float(wt[0] * w.attr[0][i] + wt[1] * w.attr[1][i] + wt[2] * w.attr[2][i]);
    shading::MaterialParams m = st.material;
    if (st.vertexColours) m.kd = glm::vec4(a[6], a[7], a[8], a[9]), m.ka = glm::vec3(a[10], a[11], a[12]);
    const glm::vec3 P(a[0], a[1], a[2]), N = phongNormal(P, glm::vec3(a[3], a[4], a[5]), w.back);
    out.push_back("  weights " + num(wt[0]) + " " + num(wt[1]) + " " + num(wt[2]) + " mix the corners' P and N; lit at the pixel:");
    const glm::vec3 c = explainPoint(m, st, lb, P, N, "  ", y, out);
    colour = glm::vec4(c, m.kd.a);
  } else {
    const bool flat = method == "flat shading";
    glm::vec4 corner[3];
    for (int k = 0; k < 3; k++) {
      const ProbeVertex& v = w.lit[k];
      corner[k] = glm::vec4(w.attr[k][0], w.attr[k][1], w.attr[k][2], w.attr[k][3]);
      if (!v.known) continue;
      shading::MaterialParams m = st.material;
      m.kd = v.kd, m.ka = v.ka;
      const glm::vec3 N = w.back && st.twoSided ? -v.N : v.N;  // the back set was lit with -N
      std::vector<std::string> terms;
      const glm::vec3 c = explainPoint(m, st, lb, v.P, N, "    ", y, terms);
      corner[k] = glm::vec4(c, v.kd.a);
      if (flat && k > 0) continue;  // the three corners were lit at the same centroid
      // Brief: only the corner that weighs most.
      if (y.brief && !flat && (wt[k] < wt[(k + 1) % 3] || wt[k] < wt[(k + 2) % 3])) continue;
      out.push_back(flat ? "  lit once, at the triangle's centroid:" : "  corner " + std::to_string(k) + ":");
      out.insert(out.end(), terms.begin(), terms.end());
    }
    for (int k = 0; k < 3; k++) colour += float(wt[k]) * corner[k];
    if (method != "unlit") {
      std::string mix = "  corners ";
      for (int k = 0; k < 3; k++)
        mix += (k ? " | " : "") + levels(glm::vec3(corner[k])) + (w.lit[k].known ? "" : " (cut by clipping)");
      out.push_back(mix);
    }
    out.push_back("  weights " + num(wt[0]) + " " + num(wt[1]) + " " + num(wt[2]) + " (perspective-correct I_P)");
  }
  out.push_back("  colour " + levels(glm::vec3(colour)) + ", alpha " + num(colour.a) + (st.blend ? " (blended)" : ""));
  return colour;
}

// A colour channel stored in an RGBA8 sample: the nearest level, halves to even (cvtps2dq).
float stored8(float v) { return std::nearbyint(unit(v) * 255.0f) / 255.0f; }

}  // namespace

void ProbePixel::noteClear(glm::vec4 colour, uint32_t samples, const char* source) {
  for (ProbeWrite& old : writes) old.samples &= ~samples;
  writes.erase(std::remove_if(writes.begin(), writes.end(), [](const ProbeWrite& o) { return o.samples == 0; }),
               writes.end());
  ProbeWrite w;
  w.kind = ProbeWrite::Clear;
  w.source = source;
  w.samples = samples;
  w.colour = colour;
  writes.push_back(w);
}

void ProbeCapture::noteTriangle(ProbePixel& p, const Frame& f, size_t state, const RasterVertex* const v[3],
                                const float* const attr[3], bool back, uint32_t samples, const float colour[4]) const {
  std::vector<ProbeWrite>& writes = p.writes;
  ProbeWrite w;
  w.samples = samples;
  w.colour = glm::vec4(colour[0], colour[1], colour[2], colour[3]);
  w.state = f.states[state];
  if (state < labels.size()) w.label = labels[state];
  w.back = back;
  for (int k = 0; k < 3; k++) {
    w.v[k] = *v[k];
    std::copy_n(attr[k], std::min(w.state.attributes, kMaxAttributes), w.attr[k]);
    const size_t i = size_t(v[k] - f.vertices.data());
    if (i < vertices.size()) w.lit[k] = vertices[i];
  }
  // An opaque write hides what was in its samples before: those writes no longer matter.
  if (!w.state.blend) {
    for (ProbeWrite& old : writes) old.samples &= ~samples;
    writes.erase(std::remove_if(writes.begin(), writes.end(), [](const ProbeWrite& o) { return o.samples == 0; }),
                 writes.end());
  }
  if (writes.size() >= kMaxWrites) writes.erase(writes.begin());
  writes.push_back(w);
}

ProbeReport explainProbe(const ProbePixel& capture, const SamplePattern& pattern, bool floatTargets, int x, int y,
                         bool brief) {
  Style style;
  style.brief = brief;
  ProbeReport r;
  const int S = pattern.count;
  const double cx = capture.x + 0.5, cy = capture.y + 0.5;  // the pixel's centre, where colour is evaluated
  glm::vec4 value[kMaxSamples], unrounded[kMaxSamples];  // per sample, 0-1
  for (int s = 0; s < S; s++) value[s] = unrounded[s] = glm::vec4(0);
  std::string who[kMaxSamples];
  for (int s = 0; s < S; s++) who[s] = "nothing drawn";
  std::vector<std::string> body;
  for (const ProbeWrite& w : capture.writes) {
    std::string samples;
    int count = 0;
    for (int s = 0; s < S; s++)
      if (w.samples >> s & 1) samples += (count++ ? " " : "") + std::to_string(s);
    const std::string share = "samples " + samples + " (" + std::to_string(count) + " of " + std::to_string(S) + ")";
    glm::vec4 src;
    if (w.kind == ProbeWrite::Clear) {
      src = w.colour;
      const std::string source = w.source;
      body.push_back((source == "before" ? "the picture before the probe" : source) + " " + levels(glm::vec3(src)) +
                     ": " + share);
    } else {
      src = explainTriangle(w, cx, cy, style, body);
      body.push_back("  " + share);
    }
    for (int s = 0; s < S; s++) {
      if (!(w.samples >> s & 1)) continue;
      glm::vec4 c;
      if (w.kind == ProbeWrite::Triangle && w.state.blend) {  // P3D's BLEND over the sample
        const float a = unit(src.a);
        for (int ch = 0; ch < 3; ch++) c[ch] = unit(src[ch]) * a + value[s][ch] * (1.0f - a);
        c.a = floatTargets ? std::min(a + value[s].a, 1.0f) : a + value[s].a;
      } else {
        for (int ch = 0; ch < 4; ch++) c[ch] = unit(src[ch]);
      }
      unrounded[s] = c;
      for (int ch = 0; ch < 4; ch++) value[s][ch] = floatTargets ? c[ch] : stored8(c[ch]);
      who[s] = w.kind == ProbeWrite::Clear ? std::string(w.source)
               : brief ? "draw " + std::to_string(w.label.draw)
                       : w.label.shape + " (draw " + std::to_string(w.label.draw) + ")";
    }
    r.covered = true;
  }
  // The resolve: the samples' mean (raster.cpp's resolveTile: in float, in sample order).
  glm::vec3 mean(0), meanUnrounded(0);
  for (int s = 0; s < S; s++) mean += glm::vec3(value[s]), meanUnrounded += glm::vec3(unrounded[s]);
  const float inv = 1.0f / float(S);
  for (int ch = 0; ch < 3; ch++) {
    const float m = S == 1 ? mean[ch] : mean[ch] * inv;
    r.rgb[ch] = floatTargets ? int(unit(m) * 255.0f + 0.5f) : int(std::nearbyint(m * 255.0f));
    r.unrounded[ch] = meanUnrounded[ch] * inv * 255.0f;
  }
  char head[160];
  std::snprintf(head, sizeof head, "pixel %d,%d: %d, %d, %d  (before rounding %.2f, %.2f, %.2f; %d sample%s)", x, y, r.rgb[0],
                r.rgb[1], r.rgb[2], r.unrounded[0], r.unrounded[1], r.unrounded[2], S, S == 1 ? "" : "s");
  r.lines.push_back(head);
  r.lines.insert(r.lines.end(), body.begin(), body.end());
  if (S > 1) {
    std::string each = "each sample:";
    for (int s = 0; s < S; s++)
      each += (s ? " |" : "") + std::string(" ") + std::to_string(s) + " " + who[s] + " " +
              std::to_string(int(std::nearbyint(value[s].r * 255.0f))) + "," +
              std::to_string(int(std::nearbyint(value[s].g * 255.0f))) + "," +
              std::to_string(int(std::nearbyint(value[s].b * 255.0f)));
    r.lines.push_back(each);
  }
  if (!r.covered) r.lines.push_back("nothing was drawn into this pixel since the probe was set");
  return r;
}

}  // namespace p3d::cpu
