// number_text.cpp - reads NumberText.java's lines on stdin and checks p3d::javaFloatText and
// javaDoubleText against Java 17's text of each value; prints the first differences.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "core/java_number.h"

int main() {
  std::string dh, ds, fh, fs;
  long n = 0, bad = 0;
  while (std::cin >> dh >> ds >> fh >> fs) {
    n++;
    std::uint64_t db = std::stoull(dh, nullptr, 16);
    std::uint32_t fb = std::uint32_t(std::stoul(fh, nullptr, 16));
    double d;
    float f;
    std::memcpy(&d, &db, 8);
    std::memcpy(&f, &fb, 4);
    std::string a = p3d::javaDoubleText(d), b = p3d::javaFloatText(f);
    if (a != ds && bad++ < 10) std::printf("double %s: Java %s, here %s\n", dh.c_str(), ds.c_str(), a.c_str());
    if (b != fs && bad++ < 10) std::printf("float %s: Java %s, here %s\n", fh.c_str(), fs.c_str(), b.c_str());
  }
  std::printf("pde_number: %ld doubles and %ld floats, %ld texts differ from Java 17's\n", n, n, bad);
  return n > 0 && bad == 0 ? 0 : 1;
}
