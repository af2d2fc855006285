// bench_platform.cpp - what the headless platform itself costs, before any of this project's
// rendering: loading libOSMesa (it pulls in libLLVM), creating a GL 3.3 core context, the first
// clear; then the cost of filling pixels at 400x300 with 4x MSAA (a quad with a one-line
// fragment shader, clear + draw + glFinish against clear + glFinish), the floor under any way
// of drawing a sphere. A benchmark: prints a table, asserts nothing.
//
//   build/bin/bench_platform [--runs N]     (each run is a fresh process: the load is measured cold)
#include <dlfcn.h>
#include <glad/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

double nowMs() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

GLuint compile(GLenum kind, const char* src) {
  GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  return s;
}

// One process: prints "load create make clear" ms, then "fill side samples clear_ms quad_ms".
int child() {
  const double t0 = nowMs();
  void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
  if (!lib) return std::fprintf(stderr, "bench_platform: no libOSMesa.so.8\n"), 1;
  const double t1 = nowMs();
  auto create = reinterpret_cast<OSMesaContext (*)(const int*, OSMesaContext)>(dlsym(lib, "OSMesaCreateContextAttribs"));
  auto make = reinterpret_cast<GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei)>(dlsym(lib, "OSMesaMakeCurrent"));
  auto proc = reinterpret_cast<GLADloadfunc>(dlsym(lib, "OSMesaGetProcAddress"));
  if (!create || !make || !proc) return 1;
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = create(attribs, nullptr);
  if (!ctx) return 1;
  const double t2 = nowMs();
  static unsigned char pixels[400 * 300 * 4];
  if (!make(ctx, pixels, GL_UNSIGNED_BYTE, 400, 300) || !gladLoadGL(proc)) return 1;
  const double t3 = nowMs();
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  const double t4 = nowMs();
  std::printf("%.2f %.2f %.2f %.2f\n", t1 - t0, t2 - t1, t3 - t2, t4 - t3);

  GLuint fb, colour, depth;
  glGenFramebuffers(1, &fb);
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 400, 300);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH24_STENCIL8, 400, 300);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
  GLuint prog = glCreateProgram();
  glAttachShader(prog, compile(GL_VERTEX_SHADER, "#version 330 core\nuniform vec4 r;\nvoid main() {\n"
                                                 "  gl_Position = vec4((gl_VertexID & 1) != 0 ? r.z : r.x,\n"
                                                 "                     (gl_VertexID & 2) != 0 ? r.w : r.y, 0.0, 1.0);\n}\n"));
  glAttachShader(prog, compile(GL_FRAGMENT_SHADER, "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(0.5, 0.7, 0.2, 1.0); }\n"));
  glLinkProgram(prog);
  glUseProgram(prog);
  GLuint vao;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glEnable(GL_DEPTH_TEST);
  for (int side : {96, 192, 288}) {
    glUniform4f(glGetUniformLocation(prog, "r"), -side / 400.0f, -side / 300.0f, side / 400.0f, side / 300.0f);
    std::vector<double> clear, quad;
    for (int i = 0; i < 120; i++) {
      const bool draw = i % 2 == 1;
      const double a = nowMs();
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
      if (draw) glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
      glFinish();
      if (i >= 20) (draw ? quad : clear).push_back(nowMs() - a);
    }
    std::printf("fill %d %.3f %.3f\n", side, median(clear), median(quad));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  for (int i = 1; i < argc; i++) {
    if (std::strcmp(argv[i], "--child") == 0) return child();
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
  }
  std::vector<double> load, create, make, clear;
  std::vector<std::vector<double>> fillClear(3), fillQuad(3);
  const int sides[] = {96, 192, 288};
  for (int r = 0; r < runs; r++) {
    FILE* p = popen((std::string("'") + argv[0] + "' --child").c_str(), "r");
    if (!p) return 1;
    char line[256];
    double a, b, c, d;
    int side;
    while (std::fgets(line, sizeof line, p)) {
      if (std::sscanf(line, "fill %d %lf %lf", &side, &a, &b) == 3) {
        for (int k = 0; k < 3; k++)
          if (sides[k] == side) fillClear[size_t(k)].push_back(a), fillQuad[size_t(k)].push_back(b);
      } else if (std::sscanf(line, "%lf %lf %lf %lf", &a, &b, &c, &d) == 4) {
        load.push_back(a), create.push_back(b), make.push_back(c), clear.push_back(d);
      }
    }
    if (pclose(p) != 0) return std::fprintf(stderr, "bench_platform: the child failed\n"), 1;
  }
  std::printf("OSMesa (llvmpipe) alone, medians of %d fresh processes:\n\n", runs);
  std::printf("| dlopen libOSMesa ms | create context ms | make current + load GL ms | first clear ms | total ms |\n");
  std::printf("|---------------------|-------------------|---------------------------|----------------|----------|\n");
  std::printf("| %19.1f | %17.1f | %25.1f | %14.1f | %8.1f |\n\n", median(load), median(create), median(make), median(clear),
              median(load) + median(create) + median(make) + median(clear));
  std::printf("| quad, 400x300 4x MSAA | pixels | clear + finish ms | clear + quad + finish ms | the quad ms |\n");
  std::printf("|-----------------------|--------|-------------------|--------------------------|-------------|\n");
  for (int k = 0; k < 3; k++)
    std::printf("| %3dx%-3d               | %6d | %17.3f | %24.3f | %11.3f |\n", sides[k], sides[k], sides[k] * sides[k],
                median(fillClear[size_t(k)]), median(fillQuad[size_t(k)]),
                median(fillQuad[size_t(k)]) - median(fillClear[size_t(k)]));
  return 0;
}
