#pragma once
// Screenshot regression against PNG goldens (tests/golden/render/NAME.png).
//
//   - The images match when at least 99.5 % of the channel values differ by at most 2 (Drake's
//     ImagesAreSimilar defaults; app/render/image_compare.hpp).
//   - On a mismatch NAME.actual.png, NAME.expected.png and NAME.diff.png are written to the
//     failure folder ($PTNAV_GOLDEN_OUT, else <tmp>/ptnav-golden) and their paths are printed with
//     max delta, failing count, RMS, GL_RENDERER and GL_VERSION.
//   - A missing golden is written and the test fails (review the picture, then commit it).
//   - UPDATE_GOLDEN=1 rewrites every golden the test renders (and the test passes).
#include <cstdlib>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "app/render/image_compare.hpp"
#include "app/render/offscreen_renderer.hpp"

namespace ptnav::testing {

inline std::filesystem::path golden_dir() { return std::filesystem::path(PTNAV_SOURCE_DIR) / "tests" / "golden" / "render"; }

inline std::filesystem::path golden_failure_dir() {
  const char* d = std::getenv("PTNAV_GOLDEN_OUT");
  return d && *d ? std::filesystem::path(d) : std::filesystem::temp_directory_path() / "ptnav-golden";
}

inline bool update_golden() {
  const char* u = std::getenv("UPDATE_GOLDEN");
  return u && std::string(u) == "1";
}

// Compares `actual` with DIR/NAME.png (DIR defaults to tests/golden/render).
inline ::testing::AssertionResult matches_golden(const std::string& name, const app::render::Image& actual,
                                                 const app::render::OffscreenRenderer& renderer,
                                                 const std::filesystem::path& dir = golden_dir(),
                                                 const std::filesystem::path& failure_dir = golden_failure_dir()) {
  namespace fs = std::filesystem;
  using namespace app::render;
  const fs::path golden = dir / (name + ".png");
  if (update_golden() || !fs::exists(golden)) {
    const bool missing = !fs::exists(golden);
    fs::create_directories(dir);
    write_png(actual, golden.string());
    if (missing && !update_golden())
      return ::testing::AssertionFailure() << "golden " << golden << " was missing: written now; review it and commit it";
    return ::testing::AssertionSuccess();
  }
  const Image expected = read_png(golden.string());
  const ImageTolerance tol;
  const ImageComparison c = compare_images(expected, actual, tol);
  if (c.match) return ::testing::AssertionSuccess();
  fs::create_directories(failure_dir);
  const fs::path a = failure_dir / (name + ".actual.png"), e = failure_dir / (name + ".expected.png"),
                 d = failure_dir / (name + ".diff.png");
  write_png(actual, a.string());
  write_png(expected, e.string());
  if (c.same_size) write_png(difference_image(expected, actual), d.string());
  return ::testing::AssertionFailure()
         << "'" << name << "' differs from " << golden << ": " << c.summary(tol)
         << (c.same_size ? "" : fmt::format(" (golden {}x{}, actual {}x{})", expected.width, expected.height, actual.width, actual.height))
         << "\n  GL_RENDERER: " << renderer.gl_renderer() << "\n  GL_VERSION: " << renderer.gl_version()
         << "\n  actual:   " << a.string() << "\n  expected: " << e.string() << "\n  diff:     " << d.string()
         << "\n  (regenerate after a deliberate change: UPDATE_GOLDEN=1 ctest --preset release -R render_golden)";
}

}  // namespace ptnav::testing
