#pragma once
// A PNG read back for pixel checks in the picture tests.
#include <cairo.h>

#include <array>
#include <string>

namespace cmdp_test {

struct Png {
  cairo_surface_t* img;
  explicit Png(const std::string& path) : img(cairo_image_surface_create_from_png(path.c_str())) {}
  ~Png() { cairo_surface_destroy(img); }
  Png(const Png&) = delete;
  Png& operator=(const Png&) = delete;
  bool ok() const { return cairo_surface_status(img) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(img); }
  int height() const { return cairo_image_surface_get_height(img); }
  // Red, green, blue at pixel (x, y).
  std::array<int, 3> at(double x, double y) const {
    cairo_surface_flush(img);
    const int px = static_cast<int>(x), py = static_cast<int>(y);
    const unsigned char* d = cairo_image_surface_get_data(img) + py * cairo_image_surface_get_stride(img) + 4 * px;
    return {d[2], d[1], d[0]};  // BGRA in memory on little-endian
  }
};

}  // namespace cmdp_test
