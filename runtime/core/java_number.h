// java_number.h - numbers as Java 17 writes them: Float.toString and Double.toString.
//
// Processing runs on Java 17, whose digits are not always the shortest that read back (Java 19
// changed that): 4.74811552E8f prints as "4.74811552E8" there. These give Java 17's text
// exactly (java_number.cpp says how); the C++ port of a .pde sketch prints through them.
#pragma once

#include <string>

namespace p3d {

std::string javaFloatText(float v);    // Float.toString(v): "1.0", "0.33333334", "1.0E-5", "NaN"
std::string javaDoubleText(double v);  // Double.toString(v)

}  // namespace p3d
