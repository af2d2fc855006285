// throws_in_draw.cpp - a test sketch whose draw() throws on frame 2 (runtime failure: exit 1).
#include <stdexcept>

#include "processing.h"

void draw() {
  background(0);
  if (frameCount == 2) throw std::runtime_error("index 7 out of bounds");
}
