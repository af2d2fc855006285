// fake_osmesa.cpp - a stand-in libOSMesa for the tests of context creation failures.
//
// It loads and exports the four functions the OSMesa backend looks up, but its context fails
// the way the environment variable FAKE_OSMESA says:
//   nocontext  OSMesaCreateContextAttribs returns NULL (e.g. no GL 3.3 core profile)
//   nocurrent  OSMesaMakeCurrent fails
//   noprocs    a context, but OSMesaGetProcAddress finds no GL function
//   oldgl      a context whose glGetString(GL_VERSION) says "2.1"
// Used with P3D_OSMESA_LIBRARY=<path of this library>.
#include <cstdlib>
#include <cstring>

namespace {
const char* mode() {
  const char* m = std::getenv("FAKE_OSMESA");
  return m ? m : "nocontext";
}
bool is(const char* m) { return std::strcmp(mode(), m) == 0; }
int gContext;  // any non-null address serves as the context handle
const unsigned char* fakeGetString(unsigned) { return reinterpret_cast<const unsigned char*>("2.1 Fake"); }
}  // namespace

extern "C" {
void* OSMesaCreateContextAttribs(const int*, void*) { return is("nocontext") ? nullptr : &gContext; }
unsigned char OSMesaMakeCurrent(void*, void*, unsigned, int, int) { return is("nocurrent") ? 0 : 1; }
void OSMesaDestroyContext(void*) {}
void* OSMesaGetProcAddress(const char* name) {
  if (is("oldgl") && std::strcmp(name, "glGetString") == 0) return reinterpret_cast<void*>(&fakeGetString);
  return nullptr;
}
}
