// The limits a picture is held to against another renderer's reference (conformance_test.cpp
// and the window test's scenes driven by input): global ones, and per case 3x what the case
// measured when its line was last edited, never below the floors.
#pragma once
#include <algorithm>
#include <iomanip>
#include <sstream>
#include <string>

#include "image/compare.h"
#include "test_support.h"

namespace testing_support {

// Global limits (the reference README: two independent implementations land at MAE 0.0-0.1
// and <= 0.1% over 16; a wrong term is several levels over whole faces).
constexpr double kMaxMae = 1.0;
constexpr double kMaxShare = 0.01;
constexpr double kMaxShareRound = 0.02;  // tessellation moves round silhouettes
constexpr double kMaxBias = 0.5;
// Castle's Gouraud lights its own sphere tessellation (30x20) per vertex: the highlights
// inside the silhouette move with the vertices.
constexpr double kMaxBiasGouraudRound = 1.0;
// Per-case limits are 3x the measured value, but never below these floors (lavapipe's output
// moves by a few levels between CPUs, see DESIGN.md).
constexpr double kCaseFactor = 3.0;
constexpr double kFloorMae = 0.1;
constexpr double kFloorShare = 0.001;
constexpr double kFloorBias = 0.15;
// Below this much interior the bias is an average over too few pixels to mean anything.
constexpr double kMinInteriorForBias = 0.01;

struct Limits {
  double mae, share, bias;
};

inline Limits caseLimits(const Limits& global, double mae, double sharePercent, double bias) {
  auto limit = [](double globalLimit, double measured, double floor) {
    return std::min(globalLimit, std::max(floor, kCaseFactor * measured));
  };
  return {limit(global.mae, mae, kFloorMae), limit(global.share, sharePercent / 100.0, kFloorShare),
          limit(global.bias, bias, kFloorBias)};
}

// Empty when `d` is within `limits`, else what is over.
inline std::string overLimits(const image::Difference& d, const Limits& limits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3);
  if (d.meanAbsoluteError > limits.mae)
    out << " MAE " << d.meanAbsoluteError << " > " << limits.mae << ";";
  if (d.shareOver > limits.share)
    out << " share>16 " << d.shareOver * 100 << "% > " << limits.share * 100 << "%;";
  if (d.interiorShare >= kMinInteriorForBias && d.maxAbsBias() > limits.bias)
    out << " |bias| " << d.maxAbsBias() << " (R " << d.bias[0] << " G " << d.bias[1] << " B "
        << d.bias[2] << ") > " << limits.bias << ";";
  return out.str();
}

// Empty when `actual` is within `limits` of `expected`; else what is over, the numbers now, and
// the folder where NAME-actual.png and NAME-diff.png were written.
inline std::string imageOverLimits(const image::Image& actual, const image::Image& expected, const Limits& limits,
                                   const std::string& name) {
  if (actual.width != expected.width || actual.height != expected.height)
    return "the sizes differ: " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " against " +
           std::to_string(expected.width) + "x" + std::to_string(expected.height);
  image::Difference d = image::compare(actual, expected);
  std::string over = overLimits(d, limits);
  if (over.empty()) return over;
  std::ostringstream out;
  out << over << " now: MAE " << d.meanAbsoluteError << ", " << d.shareOver * 100 << "% over 16, |bias| "
      << d.maxAbsBias() << "; images in " << writeFailureImages(name, actual, expected);
  return out.str();
}

}  // namespace testing_support
