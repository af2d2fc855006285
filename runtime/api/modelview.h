// modelview.h - the one place a transform call replaces the modelview (transform.cpp).
#pragma once
#include <string>

#include <glm/glm.hpp>

namespace p3d {

// Sets the modelview to m, the result of `call`, unless one of its entries is not finite:
// finite arguments can still overflow the float range (translate(3e38, 0, 0) twice), after
// which every later shape would vanish. Then the call is ignored with one message naming
// it and its arguments `args`; returns false.
bool setModelview(const char* call, const std::string& args, const glm::mat4& m);

}  // namespace p3d
