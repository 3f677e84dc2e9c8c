#pragma once
// A small PNG decoder for the browser test's screenshots: 8-bit RGB or RGBA, not interlaced (what
// Chromium writes), all five row filters; zlib inflates the data. Throws std::runtime_error.
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace okr_test {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major, 3 bytes a pixel
  const std::uint8_t* at(int x, int y) const { return &rgb[3 * (static_cast<std::size_t>(y) * width + x)]; }
};

inline Image readPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto fail = [&](const std::string& what) { return std::runtime_error(path + ": " + what); };
  const std::string kSignature = "\x89PNG\r\n\x1a\n";
  if (file.compare(0, kSignature.size(), kSignature) != 0) throw fail("not a PNG file");
  auto u32 = [&](std::size_t p) {
    const auto* b = reinterpret_cast<const std::uint8_t*>(file.data() + p);
    return std::uint32_t{b[0]} << 24 | std::uint32_t{b[1]} << 16 | std::uint32_t{b[2]} << 8 | b[3];
  };
  Image img;
  int channels = 0;
  std::string compressed;
  for (std::size_t p = kSignature.size(); p + 8 <= file.size();) {
    const std::uint32_t length = u32(p);
    const std::string type = file.substr(p + 4, 4);
    if (p + 12 + length > file.size()) throw fail("truncated chunk " + type);
    const std::size_t data = p + 8;
    if (type == "IHDR") {
      img.width = static_cast<int>(u32(data));
      img.height = static_cast<int>(u32(data + 4));
      const int depth = static_cast<std::uint8_t>(file[data + 8]), colour = static_cast<std::uint8_t>(file[data + 9]);
      const int interlace = static_cast<std::uint8_t>(file[data + 12]);
      if (depth != 8 || (colour != 2 && colour != 6) || interlace != 0)
        throw fail("only 8-bit RGB/RGBA non-interlaced PNGs are read");
      channels = colour == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      compressed.append(file, data, length);
    } else if (type == "IEND") {
      break;
    }
    p += 12 + length;
  }
  if (channels == 0 || img.width <= 0 || img.height <= 0) throw fail("no image header");
  const std::size_t stride = static_cast<std::size_t>(img.width) * channels;
  std::vector<std::uint8_t> raw((stride + 1) * img.height);
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(compressed.data()), compressed.size()) != Z_OK ||
      raw_size != raw.size())
    throw fail("corrupt image data");
  // Undo the per-row filters (PNG specification, section 9).
  std::vector<std::uint8_t> pixels(stride * img.height), zero(stride, 0);
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* src = &raw[y * (stride + 1) + 1];
    std::uint8_t* row = &pixels[y * stride];
    const std::uint8_t* up = y > 0 ? &pixels[(y - 1) * stride] : zero.data();
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<std::size_t>(channels) ? row[i - channels] : 0;
      const int b = up[i], c = i >= static_cast<std::size_t>(channels) ? up[i - channels] : 0;
      int predictor = 0;
      switch (filter) {
        case 0:
          predictor = 0;
          break;
        case 1:
          predictor = a;
          break;
        case 2:
          predictor = b;
          break;
        case 3:
          predictor = (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default:
          throw fail("unknown row filter " + std::to_string(filter));
      }
      row[i] = static_cast<std::uint8_t>(src[i] + predictor);
    }
  }
  img.rgb.resize(3 * static_cast<std::size_t>(img.width) * img.height);
  for (std::size_t k = 0; k < static_cast<std::size_t>(img.width) * img.height; ++k)
    for (int ch = 0; ch < 3; ++ch) img.rgb[3 * k + ch] = pixels[k * channels + ch];
  return img;
}

}  // namespace okr_test
