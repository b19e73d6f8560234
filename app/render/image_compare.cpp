#include "app/render/image_compare.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

namespace ptnav::app::render {

std::string ImageComparison::summary(const ImageTolerance& tol) const {
  if (!same_size) return "the image sizes differ";
  const double pct = values > 0 ? 100.0 * static_cast<double>(failing) / static_cast<double>(values) : 0.0;
  return fmt::format("max delta {}, {} of {} channel values ({:.3f} %) beyond +-{} (at most {:.3f} % allowed), RMS {:.3f}",
                     max_delta, failing, values, pct, tol.channel, 100.0 * (1.0 - tol.min_fraction), rms);
}

ImageComparison compare_images(const Image& e, const Image& a, const ImageTolerance& tol) {
  ImageComparison c;
  c.same_size = e.width == a.width && e.height == a.height && e.rgb.size() == a.rgb.size();
  if (!c.same_size) return c;
  double sum2 = 0.0;
  c.values = static_cast<long>(e.rgb.size());
  for (std::size_t i = 0; i < e.rgb.size(); ++i) {
    const int d = std::abs(static_cast<int>(a.rgb[i]) - static_cast<int>(e.rgb[i]));
    c.max_delta = std::max(c.max_delta, d);
    if (d > tol.channel) ++c.failing;
    sum2 += static_cast<double>(d) * d;
  }
  c.rms = c.values > 0 ? std::sqrt(sum2 / static_cast<double>(c.values)) : 0.0;
  c.match = static_cast<double>(c.values - c.failing) >= tol.min_fraction * static_cast<double>(c.values);
  return c;
}

Image difference_image(const Image& e, const Image& a) {
  if (e.width != a.width || e.height != a.height || e.rgb.size() != a.rgb.size())
    throw std::invalid_argument(fmt::format("difference_image: {}x{} against {}x{}", e.width, e.height, a.width, a.height));
  Image d{e.width, e.height, std::vector<std::uint8_t>(e.rgb.size())};
  for (std::size_t i = 0; i < e.rgb.size(); ++i)
    d.rgb[i] = static_cast<std::uint8_t>((static_cast<int>(a.rgb[i]) - static_cast<int>(e.rgb[i]) + 255) / 2);
  return d;
}

}  // namespace ptnav::app::render
