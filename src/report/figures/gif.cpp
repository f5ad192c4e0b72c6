#include "report/figures/gif.hpp"

#include <gif_lib.h>

#include <stdexcept>

#include <fmt/format.h>

namespace vaup::figures {

namespace {

int append(GifFileType* gif, const GifByteType* data, int length) {
  static_cast<std::string*>(gif->UserData)
      ->append(reinterpret_cast<const char*>(data), static_cast<std::size_t>(length));
  return length;
}

void check(int status, GifFileType* gif, const char* what) {
  if (status != GIF_OK)
    throw std::runtime_error(fmt::format("GIF: {}: {}", what, GifErrorString(gif->Error)));
}

void validate(const GifAnimation& a) {
  if (a.width <= 0 || a.height <= 0 || a.width > 0xffff || a.height > 0xffff)
    throw std::invalid_argument(fmt::format("GIF: bad size {}x{}", a.width, a.height));
  if (a.palette.empty() || a.palette.size() > 256)
    throw std::invalid_argument(
        fmt::format("GIF: a palette needs 1 to 256 colours, not {}", a.palette.size()));
  if (a.frames.empty()) throw std::invalid_argument("GIF: no frames");
  const auto pixels = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    const auto& f = a.frames[i];
    if (f.pixels.size() != pixels)
      throw std::invalid_argument(
          fmt::format("GIF: frame {} has {} pixels, not {}", i, f.pixels.size(), pixels));
    if (f.delay_cs < 0 || f.delay_cs > 0xffff)
      throw std::invalid_argument(fmt::format("GIF: frame {}: bad delay {}", i, f.delay_cs));
    for (auto p : f.pixels)
      if (p >= a.palette.size())
        throw std::invalid_argument(
            fmt::format("GIF: frame {}: colour {} outside the palette", i, int{p}));
  }
}

struct Closer {
  GifFileType* gif;
  ~Closer() {
    if (gif) EGifCloseFile(gif, nullptr);
  }
};

}  // namespace

std::string encode_gif(const GifAnimation& a) {
  validate(a);
  int bits = 1;
  while ((1u << bits) < a.palette.size()) ++bits;
  std::vector<GifColorType> colours(std::size_t{1} << bits, GifColorType{0, 0, 0});
  for (std::size_t i = 0; i < a.palette.size(); ++i)
    colours[i] = GifColorType{a.palette[i].r, a.palette[i].g, a.palette[i].b};
  ColorMapObject* map = GifMakeMapObject(static_cast<int>(colours.size()), colours.data());
  if (!map) throw std::runtime_error("GIF: cannot make a colour map");
  struct MapFree {
    ColorMapObject* m;
    ~MapFree() { GifFreeMapObject(m); }
  } map_free{map};

  std::string bytes;
  int error = 0;
  Closer file{EGifOpen(&bytes, &append, &error)};
  if (!file.gif) throw std::runtime_error(fmt::format("GIF: {}", GifErrorString(error)));
  GifFileType* gif = file.gif;
  EGifSetGifVersion(gif, true);
  check(EGifPutScreenDesc(gif, a.width, a.height, bits, 0, map), gif, "screen");
  // NETSCAPE2.0: loop forever.
  check(EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE), gif, "loop");
  check(EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0"), gif, "loop");
  const GifByteType loop[3] = {1, 0, 0};
  check(EGifPutExtensionBlock(gif, 3, loop), gif, "loop");
  check(EGifPutExtensionTrailer(gif), gif, "loop");
  std::vector<GifPixelType> line(static_cast<std::size_t>(a.width));
  for (const auto& f : a.frames) {
    GraphicsControlBlock gcb{DISPOSE_DO_NOT, false, f.delay_cs, NO_TRANSPARENT_COLOR};
    GifByteType ext[4];
    const auto n = EGifGCBToExtension(&gcb, ext);
    check(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext), gif,
          "frame delay");
    check(EGifPutImageDesc(gif, 0, 0, a.width, a.height, false, nullptr), gif, "frame");
    for (int y = 0; y < a.height; ++y) {
      const auto* row = f.pixels.data() + static_cast<std::size_t>(y) * line.size();
      line.assign(row, row + line.size());
      check(EGifPutLine(gif, line.data(), a.width), gif, "pixels");
    }
  }
  GifFileType* done = file.gif;
  file.gif = nullptr;
  if (EGifCloseFile(done, &error) != GIF_OK)
    throw std::runtime_error(fmt::format("GIF: {}", GifErrorString(error)));
  return bytes;
}

}  // namespace vaup::figures
