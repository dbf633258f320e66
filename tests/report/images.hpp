#pragma once
// Test helpers: a minimal PNG decoder (8-bit grey/RGB/RGBA, non-interlaced, zlib) and an SVG
// well-formedness check, to verify figures and screenshots without outside tools.
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tras::report::test {

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;  ///< row-major, `channels` bytes per pixel
  std::string error;                 ///< non-empty if decoding failed
};

inline std::string readBytes(const std::string& file) {
  std::ifstream f(file, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) |
         (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

/// Decodes a PNG file (checks signature, chunk CRCs, IHDR, IDAT, IEND).
inline Image decodePng(const std::string& file) {
  Image im;
  const std::string s = readBytes(file);
  if (s.size() < 8 || s.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) {
    im.error = "not a PNG signature";
    return im;
  }
  std::string idat;
  int depth = 0, ctype = -1, interlace = 0;
  bool iend = false;
  for (std::size_t p = 8; p + 12 <= s.size() && !iend;) {
    const std::uint32_t len = be32(s, p);
    if (p + 12 + len > s.size()) {
      im.error = "truncated chunk";
      return im;
    }
    const std::string type = s.substr(p + 4, 4);
    const std::uint32_t crc = be32(s, p + 8 + len);
    if (crc32(crc32(0, nullptr, 0), reinterpret_cast<const Bytef*>(s.data() + p + 4), 4 + len) !=
        crc) {
      im.error = "bad CRC in " + type;
      return im;
    }
    const std::string data = s.substr(p + 8, len);
    if (type == "IHDR") {
      im.width = static_cast<int>(be32(data, 0));
      im.height = static_cast<int>(be32(data, 4));
      depth = std::uint8_t(data[8]);
      ctype = std::uint8_t(data[9]);
      interlace = std::uint8_t(data[12]);
    } else if (type == "IDAT") {
      idat += data;
    } else if (type == "IEND") {
      iend = true;
    }
    p += 12 + len;
  }
  if (!iend || im.width <= 0 || im.height <= 0) {
    im.error = "missing IHDR/IEND";
    return im;
  }
  if (depth != 8 || interlace != 0 || (ctype != 0 && ctype != 2 && ctype != 4 && ctype != 6)) {
    im.error = "unsupported PNG (depth " + std::to_string(depth) + ", colour type " +
               std::to_string(ctype) + ")";
    return im;
  }
  im.channels = ctype == 0 ? 1 : ctype == 2 ? 3 : ctype == 4 ? 2 : 4;
  const std::size_t stride = static_cast<std::size_t>(im.width) * im.channels;
  std::vector<std::uint8_t> raw((stride + 1) * im.height);
  uLongf n = raw.size();
  if (uncompress(raw.data(), &n, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) !=
          Z_OK ||
      n != raw.size()) {
    im.error = "bad zlib stream";
    return im;
  }
  im.pixels.assign(stride * im.height, 0);
  const int bpp = im.channels;
  for (int y = 0; y < im.height; ++y) {
    const std::uint8_t f = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    std::uint8_t* out = &im.pixels[y * stride];
    const std::uint8_t* up = y > 0 ? &im.pixels[(y - 1) * stride] : nullptr;
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= static_cast<std::size_t>(bpp) ? out[x - bpp] : 0;
      const int b = up ? up[x] : 0;
      const int c = up && x >= static_cast<std::size_t>(bpp) ? up[x - bpp] : 0;
      int v = in[x];
      switch (f) {
        case 0:
          break;
        case 1:
          v += a;
          break;
        case 2:
          v += b;
          break;
        case 3:
          v += (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default:
          im.error = "bad filter type";
          return im;
      }
      out[x] = static_cast<std::uint8_t>(v & 255);
    }
  }
  return im;
}

/// Luminance statistics of an image: variance and the fraction of pixels darker than 240.
struct Stats {
  double mean = 0, variance = 0, dark_fraction = 0;
};
inline Stats luminance(const Image& im) {
  Stats st;
  const std::size_t n = static_cast<std::size_t>(im.width) * im.height;
  if (n == 0) return st;
  double s = 0, s2 = 0;
  std::size_t dark = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &im.pixels[i * im.channels];
    const double l = im.channels >= 3 ? 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2] : p[0];
    s += l, s2 += l * l;
    dark += l < 240;
  }
  st.mean = s / n;
  st.variance = s2 / n - st.mean * st.mean;
  st.dark_fraction = static_cast<double>(dark) / n;
  return st;
}

/// "" if `text` is well-formed XML with an <svg> root (tags balanced, comments/CDATA/PIs
/// skipped); else what is wrong.
inline std::string checkSvg(const std::string& text) {
  std::vector<std::string> stack;
  std::string root;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] != '<') {
      ++i;
      continue;
    }
    auto skip = [&](const char* open, const char* close) {
      if (text.compare(i, std::strlen(open), open) != 0) return false;
      const std::size_t e = text.find(close, i);
      i = e == std::string::npos ? text.size() : e + std::strlen(close);
      return true;
    };
    if (skip("<?", "?>") || skip("<!--", "-->") || skip("<![CDATA[", "]]>") || skip("<!", ">"))
      continue;
    const std::size_t e = text.find('>', i);
    if (e == std::string::npos) return "unterminated tag";
    std::string tag = text.substr(i + 1, e - i - 1);
    i = e + 1;
    if (!tag.empty() && tag[0] == '/') {
      const std::string name = tag.substr(1, tag.find_first_of(" \t\n") - 1);
      if (stack.empty() || stack.back() != name) return "unbalanced </" + name + ">";
      stack.pop_back();
      continue;
    }
    const bool self = !tag.empty() && tag.back() == '/';
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (root.empty()) root = name;
    if (!self) stack.push_back(name);
  }
  if (root != "svg") return "root element is <" + root + ">, not <svg>";
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  return "";
}

}  // namespace tras::report::test
