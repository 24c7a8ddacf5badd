#pragma once
// The test suite's one tolerance check: relative closeness with an absolute floor.
#include <cmath>
#include <gtest/gtest.h>

namespace periship::test {

inline ::testing::AssertionResult near_rel(double actual, double expected, double rel, double abs_floor = 0.0) {
  const double err = std::abs(actual - expected);
  if (err <= rel * std::abs(expected) + abs_floor) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << actual << " vs expected " << expected << ": error " << err << " exceeds "
                                       << rel << " relative (+" << abs_floor << " absolute)";
}

}  // namespace periship::test
