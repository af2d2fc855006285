// The configuration read once in runtime/main: --renderer, the environment variables that
// stay (readEnvironment), and which window GLs count as software rasterisers.
#include <gtest/gtest.h>

#include <cstdlib>

#include "main/options.h"
#include "main/software_gl.h"

namespace {

using p3d::Options;

TEST(Options, RendererFlag) {
  Options o;
  std::string err;
  const char* a1[] = {"s", "--renderer", "cpu"};
  ASSERT_TRUE(p3d::parseOptions(3, a1, o, err)) << err;
  EXPECT_EQ(o.renderer, "cpu");
  const char* a2[] = {"s", "--renderer=gl"};
  ASSERT_TRUE(p3d::parseOptions(2, a2, o, err)) << err;
  EXPECT_EQ(o.renderer, "gl");
  const char* a3[] = {"s", "--renderer", "vulkan"};
  EXPECT_FALSE(p3d::parseOptions(3, a3, o, err));
  EXPECT_EQ(err, "--renderer must be cpu or gl, got 'vulkan'");
}

// Sets (or with nullptr unsets) the variables for one check, then restores nothing: each
// check sets every variable it reads.
void env(const char* name, const char* value) {
  if (value) setenv(name, value, 1);
  else unsetenv(name);
}

TEST(Options, EnvironmentIsReadOnceIntoTheOptions) {
  std::string err;
  env("P3D_BACKEND", "egl");
  env("P3D_FLOAT_TARGETS", "1");
  env("P3D_FONT", "/some/font.ttf");
  env("P3D_PROGRAM_CACHE", nullptr);
  env("P3D_CACHE_DIR", "/tmp/pc");
  Options o;
  ASSERT_TRUE(p3d::readEnvironment(o, err)) << err;
  EXPECT_EQ(o.backend, "egl");
  EXPECT_TRUE(o.backendFromEnvironment);
  EXPECT_TRUE(o.floatTargets);
  ASSERT_TRUE(o.font.has_value());
  EXPECT_EQ(*o.font, "/some/font.ttf");
  EXPECT_EQ(o.programCacheDir, "/tmp/pc");

  // A flag beats its variable; the cache directory falls back to XDG_CACHE_HOME, then HOME.
  Options f;
  f.backend = "osmesa";
  env("P3D_CACHE_DIR", nullptr);
  env("XDG_CACHE_HOME", "/xdg");
  env("P3D_FLOAT_TARGETS", "0");
  env("P3D_FONT", nullptr);
  ASSERT_TRUE(p3d::readEnvironment(f, err)) << err;
  EXPECT_EQ(f.backend, "osmesa");
  EXPECT_FALSE(f.backendFromEnvironment);
  EXPECT_FALSE(f.floatTargets);
  EXPECT_FALSE(f.font.has_value());
  EXPECT_EQ(f.programCacheDir, "/xdg/p3d");
  env("XDG_CACHE_HOME", nullptr);
  env("HOME", "/home/student");
  Options h;
  ASSERT_TRUE(p3d::readEnvironment(h, err)) << err;
  EXPECT_EQ(h.programCacheDir, "/home/student/.cache/p3d");
  env("P3D_PROGRAM_CACHE", "0");  // off
  Options off;
  ASSERT_TRUE(p3d::readEnvironment(off, err)) << err;
  EXPECT_EQ(off.programCacheDir, "");

  env("P3D_BACKEND", "metal");
  Options bad;
  EXPECT_FALSE(p3d::readEnvironment(bad, err));
  EXPECT_EQ(err, "P3D_BACKEND must be window, osmesa or egl, got 'metal'");
  env("P3D_BACKEND", nullptr);
  env("P3D_PROGRAM_CACHE", nullptr);
  env("P3D_FLOAT_TARGETS", nullptr);
}

TEST(Options, SoftwareGlIsANamedList) {
  // GL_RENDERER strings as the drivers report them.
  for (const char* s : {"llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", "Software Rasterizer (swrast)",
                        "Google SwiftShader", "ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero)))",
                        "D3D12 (Microsoft Basic Render Driver)"})
    EXPECT_TRUE(p3d::isSoftwareGl(s)) << s;
  for (const char* s : {"Mesa Intel(R) UHD Graphics 620 (KBL GT2)", "NVIDIA GeForce RTX 3060/PCIe/SSE2",
                        "AMD Radeon RX 6600 (radeonsi, navi23, LLVM 15.0.6, DRM 3.49)", "D3D12 (NVIDIA GeForce GTX 1650)",
                        "Apple M1", ""})
    EXPECT_FALSE(p3d::isSoftwareGl(s)) << s;
}

}  // namespace
