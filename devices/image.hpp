#pragma once
// A camera frame as plain bytes, so devices does not tie its callers to OpenCV.
#include <cstdint>
#include <vector>

namespace cog::devices {

/// An RGB image: rows top to bottom, 3 bytes (R, G, B; 0-255) per pixel, no padding.
struct Image {
  int width = 0;   ///< pixels
  int height = 0;  ///< pixels
  std::vector<std::uint8_t> rgb;  ///< width*height*3 bytes, row-major, top row first
  /// Robot time (s) of the moment the frame shows (its exposure); < 0 when its source
  /// does not say, and the grabber stamps it with its own time.
  double t = -1;
  /// Pointer to pixel (x, y): x is the column from the left, y the row from the top.
  const std::uint8_t* at(int x, int y) const { return rgb.data() + 3 * (y * width + x); }
};

}  // namespace cog::devices
