#pragma once
// Comparing a rendered image with a golden one, as screenshot regression tests do.
//
// The default tolerance is Drake's ImagesAreSimilar (systems/sensors/test_utilities): a channel
// value passes when it differs by at most 2, and the images match when at least 99.5 % of all
// channel values pass. The difference picture follows dm_control's: 0.5·(actual − expected + 255)
// per channel, so equal pixels are mid grey, brighter where the actual is brighter.
#include <cstdint>
#include <string>

#include "app/render/image.hpp"

namespace ptnav::app::render {

// When two images count as the same.
struct ImageTolerance {
  int channel{2};               // largest |Δ| of one channel value that passes [0..255]
  double min_fraction{0.995};   // fraction of channel values that must pass
  bool operator==(const ImageTolerance&) const = default;
};

// The outcome of a comparison.
struct ImageComparison {
  bool same_size{false};    // the sizes agree (otherwise nothing else is computed)
  bool match{false};        // same size and enough values pass
  int max_delta{0};         // largest |Δ| of any channel value
  long failing{0};          // channel values with |Δ| > tolerance.channel
  long values{0};           // channel values compared (width·height·3)
  double rms{0.0};          // root mean square of Δ over all channel values
  // "max Δ 37, 1234 of 230400 channel values (0.54 %) beyond ±2, RMS 3.1" (or the two sizes).
  std::string summary(const ImageTolerance& tolerance = {}) const;
};

// Compares `actual` with `expected`.
ImageComparison compare_images(const Image& expected, const Image& actual, const ImageTolerance& tolerance = {});

// The difference picture (same size as both; throws std::invalid_argument when sizes differ).
Image difference_image(const Image& expected, const Image& actual);

}  // namespace ptnav::app::render
