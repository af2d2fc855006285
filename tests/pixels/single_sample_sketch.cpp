// single_sample_sketch.cpp - a chapter sketch, unchanged, but single-sampled.
//
// P3D_SKETCH_SOURCE names one of sketches/*.cpp. Its size(...) call becomes
// (noSmooth(), size(...)), so smooth level 1 -> no multisampling; everything else is the
// sketch's own code. Without MSAA the runtime samples each pixel once, at its centre, exactly
// like the reference, so these runs are compared with a much tighter tolerance
// (test_sketch_pixels.cpp, SingleSamplePixels).
#include "processing.h"

#define size(...) (noSmooth(), size(__VA_ARGS__))
#include P3D_SKETCH_SOURCE
