#pragma once
// An 8-bit RGB image (rows top to bottom) and its PNG form (libpng's simplified API).
#include <cstdint>
#include <string>
#include <vector>

namespace ptnav::app::render {

// Pixels as read back from the renderer, the first row at the top of the picture.
struct Image {
  int width{0};                      // [px]
  int height{0};                     // [px]
  std::vector<std::uint8_t> rgb;     // width·height·3 bytes, row-major, top row first
  // The pixel at column x (0 = left), row y (0 = top).
  const std::uint8_t* at(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  bool operator==(const Image&) const = default;
};

// Encodes `image` as PNG bytes. Throws std::runtime_error when libpng fails.
std::vector<std::uint8_t> encode_png(const Image& image);
// Writes `image` as PNG to `path` ("-": standard output). Throws std::runtime_error naming the
// path when it cannot be written.
void write_png(const Image& image, const std::string& path);
// Reads a PNG file (any colour type; converted to 8-bit RGB). Throws std::runtime_error naming the path.
Image read_png(const std::string& path);

}  // namespace ptnav::app::render
