// bench_floor.cpp - the benchmark's floor: a 400x300 P3D frame that only clears (and, at the
// end of the frame, resolves the multisampled buffer and finishes the GPU work). Nothing is
// drawn, so its frame time is what no drawing can go below.
#include "processing.h"

void setup() { size(400, 300, P3D); }

void draw() { background(32); }
