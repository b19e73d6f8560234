#include "app/render/image.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <png.h>
#include <fmt/format.h>

namespace ptnav::app::render {

namespace {

png_image rgb_header(const Image& image) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(image.width);
  img.height = static_cast<png_uint_32>(image.height);
  img.format = PNG_FORMAT_RGB;
  return img;
}

void check_size(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
    throw std::invalid_argument(fmt::format("image of {}x{} with {} bytes", image.width, image.height, image.rgb.size()));
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
  check_size(image);
  png_image img = rgb_header(image);
  png_alloc_size_t size = 0;
  // first call: the size; second: the bytes
  if (!png_image_write_to_memory(&img, nullptr, &size, 0, image.rgb.data(), 0, nullptr))
    throw std::runtime_error(fmt::format("PNG encoding failed: {}", img.message));
  std::vector<std::uint8_t> out(size);
  if (!png_image_write_to_memory(&img, out.data(), &size, 0, image.rgb.data(), 0, nullptr))
    throw std::runtime_error(fmt::format("PNG encoding failed: {}", img.message));
  out.resize(size);
  return out;
}

void write_png(const Image& image, const std::string& path) {
  const std::vector<std::uint8_t> bytes = encode_png(image);
  if (path == "-") {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
      throw std::runtime_error("cannot write the PNG to standard output");
    return;
  }
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f) throw std::runtime_error(fmt::format("cannot write '{}'", path));
}

Image read_png(const std::string& path) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str()))
    throw std::runtime_error(fmt::format("cannot read PNG '{}': {}", path, img.message));
  img.format = PNG_FORMAT_RGB;
  Image out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgb.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr)) {
    png_image_free(&img);
    throw std::runtime_error(fmt::format("cannot decode PNG '{}': {}", path, img.message));
  }
  return out;
}

}  // namespace ptnav::app::render
