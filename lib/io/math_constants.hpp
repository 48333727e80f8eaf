#pragma once
// C++17 has no std::numbers; one definition for every stage, so the value cannot drift.

namespace ccvfh {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace ccvfh
