#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

#include "cmdp/error.hpp"
#include "cmdp/viz/plots.hpp"
#include "viz/canvas.hpp"
#include "viz/views3d.hpp"

namespace cmdp {
namespace {

// A fixed palette: the 6 x 6 x 6 colour cube and 40 greys. The pictures are flat drawings, so
// quantising to it is enough (no dithering, no per-frame palettes).
constexpr int kGreys = 40;

struct Palette {
  ColorMapObject* map = GifMakeMapObject(256, nullptr);
  Palette() {
    for (int i = 0; i < 216; ++i) map->Colors[i] = {GifByteType(51 * (i / 36)), GifByteType(51 * (i / 6 % 6)), GifByteType(51 * (i % 6))};
    for (int i = 0; i < kGreys; ++i) {
      const auto v = static_cast<GifByteType>(std::lround(255.0 * i / (kGreys - 1)));
      map->Colors[216 + i] = {v, v, v};
    }
  }
  ~Palette() { GifFreeMapObject(map); }
  static GifByteType index(std::uint32_t px) {
    const int r = (px >> 16) & 255, g = (px >> 8) & 255, b = px & 255;
    const int cube = 36 * ((r + 25) / 51) + 6 * ((g + 25) / 51) + (b + 25) / 51;
    const int grey = (r + g + b) / 3;
    const int gi = static_cast<int>(std::lround(grey * (kGreys - 1) / 255.0));
    const auto err = [&](int cr, int cg, int cb) { return std::abs(r - cr) + std::abs(g - cg) + std::abs(b - cb); };
    const int gv = static_cast<int>(std::lround(255.0 * gi / (kGreys - 1)));
    const int cube_err = err(51 * (cube / 36), 51 * (cube / 6 % 6), 51 * (cube % 6));
    return static_cast<GifByteType>(err(gv, gv, gv) < cube_err ? 216 + gi : cube);
  }
};

void fail(const std::string& file, int code) {
  throw InputError(file, 0, std::string("cannot write the animation: ") + GifErrorString(code));
}

}  // namespace

void animate_rollout(const std::string& file, const Scene& scene, const std::vector<Pose>& path, const PlotOptions& opt,
                     int frame_ms) {
  if (viz::format_of(file, true) != viz::Format::Gif) throw InputError(file, 0, "animations are written as .gif");
  if (opt.width < 100 || opt.height < 100 || opt.width > 4000 || opt.height > 4000)
    throw InputError(file, 0, "animation size must be between 100 and 4000 pixels per side");
  if (path.empty()) throw InputError(file, 0, "nothing to animate: the path is empty");
  int err = 0;
  // open() rather than EGifOpenFileName, which creates files readable by their owner only.
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  if (fd < 0) throw InputError(file, 0, std::string("cannot write the animation: ") + std::strerror(errno));
  GifFileType* gif = EGifOpenFileHandle(fd, &err);
  if (!gif) {
    ::close(fd);
    fail(file, err);
  }
  const Palette palette;
  const auto check = [&](int rc) {
    if (rc == GIF_OK) return;
    const int code = gif->Error;
    EGifCloseFile(gif, &err);
    fail(file, code);
  };
  check(EGifPutScreenDesc(gif, opt.width, opt.height, 8, 0, palette.map));
  // Loop forever (the NETSCAPE2.0 application extension).
  check(EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE));
  check(EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0"));
  const unsigned char loop[3] = {1, 0, 0};
  check(EGifPutExtensionBlock(gif, 3, loop));
  check(EGifPutExtensionTrailer(gif));

  // Frame k: the body at step k over the trace so far (SE3: in the three views of viz/views3d.hpp).
  std::function<void(cairo_t*, std::size_t)> draw;
  const auto body_at = [&](cairo_t* cr, std::size_t k, const auto& view) {
    cairo_set_source_rgb(cr, 0.8, 0.0, 0.6);
    cairo_set_line_width(cr, 2.0);
    viz::draw_trace(cr, view, std::vector<Pose>(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(k + 1)));
    cairo_set_source_rgb(cr, 1.0, 0.6, 0.0);
    cairo_set_line_width(cr, 1.5);
    viz::draw_body(cr, view, scene, path[k], true);
    cairo_set_source_rgb(cr, 0.2, 0.0, 0.2);
    viz::draw_body(cr, view, scene, path[k], false);
  };
  if (scene.space->drawing() == StateSpace::Drawing::Views3d) {
    const viz::Sheet sheet = viz::sheet_views(scene, 70, 70, opt.width - 20.0, opt.height - 55.0);
    draw = [&, sheet](cairo_t* cr, std::size_t k) {
      viz::draw_views(cr, sheet, scene, [&](const viz::View& view) {
        viz::draw_regions(cr, view, scene);
        body_at(cr, k, view);
      });
    };
  } else {
    const Region ext = viz::scene_extent(scene);
    const viz::Axes a =
        viz::equal_aspect(70, 45, opt.width - 20.0, opt.height - 55.0, ext.axis[se2::kX], ext.axis[se2::kY]);
    draw = [&, a](cairo_t* cr, std::size_t k) {
      cairo_save(cr);
      viz::clip_to(cr, a);
      viz::draw_obstacles(cr, a, scene);
      viz::draw_regions(cr, a, scene);
      body_at(cr, k, a);
      cairo_restore(cr);
      viz::frame(cr, viz::in_scene_units(a, scene), viz::length_label(scene, "x"), viz::length_label(scene, "y"));
    };
  }
  std::vector<GifByteType> row(static_cast<std::size_t>(opt.width));
  for (std::size_t k = 0; k < path.size(); ++k) {
    viz::Canvas c(opt.width, opt.height);
    cairo_t* cr = c.cr();
    draw(cr, k);
    viz::title(c, opt.title + "  (step " + std::to_string(k) + " of " + std::to_string(path.size() - 1) + ")");
    cairo_surface_flush(c.surface());

    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSAL_UNSPECIFIED;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    gcb.DelayTime = std::max(2, (k + 1 == path.size() ? 10 * frame_ms : frame_ms) / 10);  // hold the last frame
    GifByteType ext_bytes[4];
    const std::size_t len = EGifGCBToExtension(&gcb, ext_bytes);
    check(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(len), ext_bytes));
    check(EGifPutImageDesc(gif, 0, 0, opt.width, opt.height, false, nullptr));
    const unsigned char* data = cairo_image_surface_get_data(c.surface());
    const int stride = cairo_image_surface_get_stride(c.surface());
    for (int y = 0; y < opt.height; ++y) {
      const auto* px = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
      for (int x = 0; x < opt.width; ++x) row[static_cast<std::size_t>(x)] = Palette::index(px[x]);
      check(EGifPutLine(gif, row.data(), opt.width));
    }
  }
  if (EGifCloseFile(gif, &err) != GIF_OK) fail(file, err);
}

}  // namespace cmdp
