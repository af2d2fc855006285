// time_date.cpp - second(), minute(), hour(), day(), month(), year() (Processing's "Input:
// Time & Date"): the computer's clock in local time, as java.util.Calendar gives it. They
// read the real clock even headless (millis() is the one that is virtual there).
#include <ctime>

#include "processing.h"

namespace {
std::tm now() {
  std::time_t t = std::time(nullptr);
  std::tm out{};
  localtime_r(&t, &out);
  return out;
}
}  // namespace

int second() { return now().tm_sec; }
int minute() { return now().tm_min; }
int hour() { return now().tm_hour; }
int day() { return now().tm_mday; }
int month() { return now().tm_mon + 1; }
int year() { return now().tm_year + 1900; }
