#include "config/mat_v5.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>

#include "util/error.hpp"

namespace tras::config::mat {
namespace {

// MAT v5 data types (the element tags).
enum : std::uint32_t {
  miINT8 = 1,
  miUINT8 = 2,
  miINT16 = 3,
  miUINT16 = 4,
  miINT32 = 5,
  miUINT32 = 6,
  miSINGLE = 7,
  miDOUBLE = 9,
  miINT64 = 12,
  miUINT64 = 13,
  miMATRIX = 14,
  miCOMPRESSED = 15,
  miUTF8 = 16,
  miUTF16 = 17,
  miUTF32 = 18,
};

std::size_t typeSize(std::uint32_t t) {
  switch (t) {
    case miINT8:
    case miUINT8:
    case miUTF8:
      return 1;
    case miINT16:
    case miUINT16:
    case miUTF16:
      return 2;
    case miINT32:
    case miUINT32:
    case miSINGLE:
    case miUTF32:
      return 4;
    case miDOUBLE:
    case miINT64:
    case miUINT64:
      return 8;
    default:
      return 0;
  }
}

bool isNumericType(std::uint32_t t) {
  return typeSize(t) > 0 && t != miUTF8 && t != miUTF16 && t != miUTF32;
}

std::string typeName(std::uint32_t t) {
  static const char* names[] = {
      "?",        "miINT8",   "miUINT8",      "miINT16",      "miUINT16",      "miINT32",
      "miUINT32", "miSINGLE", "reserved (8)", "miDOUBLE",     "reserved (10)", "reserved (11)",
      "miINT64",  "miUINT64", "miMATRIX",     "miCOMPRESSED", "miUTF8",        "miUTF16",
      "miUTF32"};
  if (t >= 1 && t <= 18) return names[t];
  return "unknown type " + std::to_string(t);
}

bool isNumericClass(MatClass c) {
  return static_cast<int>(c) >= static_cast<int>(MatClass::Double) &&
         static_cast<int>(c) <= static_cast<int>(MatClass::UInt64);
}

std::size_t round8(std::size_t n) {
  return n + (8 - n % 8) % 8;
}

// A tagged data element: type, data [data, data + size), the next element at `next`.
struct Elem {
  std::uint32_t type = 0;
  std::size_t at = 0, data = 0, size = 0, next = 0;
};

// Reads one buffer (the file, or one decompressed variable) with bounds on every access.
class Parser {
 public:
  Parser(const std::uint8_t* base, std::size_t size, bool swap, const std::string& label,
         std::string var, std::size_t file_offset, bool compressed, const Limits& lim)
      : b_(base),
        n_(size),
        swap_(swap),
        label_(label),
        var_(std::move(var)),
        file_offset_(file_offset),
        compressed_(compressed),
        lim_(lim) {}

  [[noreturn]] void fail(std::size_t at, const std::string& path, const std::string& msg) const {
    std::string key = var_.empty() ? std::string() : "variable '" + var_ + "', ";
    if (!path.empty() && path != var_) key += path + ", ";
    if (compressed_)
      key += "byte " + std::to_string(at) + " of the decompressed element at file byte " +
             std::to_string(file_offset_);
    else
      key += "byte " + std::to_string(at);
    throw InputError(label_, key, msg);
  }

  std::uint16_t u16(std::size_t at) const {
    std::uint16_t v;
    std::memcpy(&v, b_ + at, 2);
    return swap_ ? static_cast<std::uint16_t>((v >> 8) | (v << 8)) : v;
  }
  std::uint32_t u32(std::size_t at) const {
    std::uint32_t v;
    std::memcpy(&v, b_ + at, 4);
    return swap_ ? __builtin_bswap32(v) : v;
  }
  std::uint64_t u64(std::size_t at) const {
    std::uint64_t v;
    std::memcpy(&v, b_ + at, 8);
    return swap_ ? __builtin_bswap64(v) : v;
  }

  // The element tag at `at`, inside [at, end); long or small-data format.
  Elem tag(std::size_t at, std::size_t end, const std::string& path, const char* what) const {
    if (end > n_ || at > end || end - at < 8)
      fail(at, path,
           std::string("truncated: expected the ") + what + " (an 8-byte element tag), " +
               std::to_string(at > end ? 0 : end - at) + " bytes left");
    Elem e;
    e.at = at;
    const std::uint32_t w = u32(at);
    if (w >> 16) {  // small data element: bytes in the upper half, type in the lower
      e.type = w & 0xffff;
      e.size = w >> 16;
      if (e.size > 4)
        fail(at, path,
             std::string("malformed ") + what + ": a small data element declares " +
                 std::to_string(e.size) + " bytes (at most 4)");
      e.data = at + 4;
      e.next = at + 8;
      return e;
    }
    e.type = w;
    e.size = u32(at + 4);
    e.data = at + 8;
    if (e.size > end - e.data)
      fail(at, path,
           std::string("the ") + what + " declares " + std::to_string(e.size) +
               " bytes, but only " + std::to_string(end - e.data) +
               " are left (truncated or corrupt file)");
    e.next = std::min(e.data + round8(e.size), end);
    return e;
  }

  std::string text8(const Elem& e) const {
    std::string s(reinterpret_cast<const char*>(b_ + e.data), e.size);
    const auto z = s.find('\0');
    if (z != std::string::npos) s.resize(z);
    return s;
  }

  double number(std::uint32_t type, std::size_t at) const {
    switch (type) {
      case miINT8:
        return static_cast<std::int8_t>(b_[at]);
      case miUINT8:
        return b_[at];
      case miINT16:
        return static_cast<std::int16_t>(u16(at));
      case miUINT16:
        return u16(at);
      case miINT32:
        return static_cast<std::int32_t>(u32(at));
      case miUINT32:
        return u32(at);
      case miSINGLE: {
        const std::uint32_t w = u32(at);
        float f;
        std::memcpy(&f, &w, 4);
        return f;
      }
      case miDOUBLE: {
        const std::uint64_t w = u64(at);
        double d;
        std::memcpy(&d, &w, 8);
        return d;
      }
      case miINT64:
        return static_cast<double>(static_cast<std::int64_t>(u64(at)));
      default:  // miUINT64
        return static_cast<double>(u64(at));
    }
  }

  // Class, flags, dims and name of the miMATRIX whose data is [begin, end).
  struct Head {
    MatClass cls = MatClass::Double;
    bool complex = false, logical = false;
    std::vector<std::size_t> dims;
    std::size_t numel = 0;
    std::string name, class_name;
    std::size_t pos = 0;  // first element after the header
  };

  Head head(std::size_t begin, std::size_t end, const std::string& path) const {
    Head h;
    const Elem f = tag(begin, end, path, "array flags");
    if (f.type != miUINT32 || f.size != 8)
      fail(begin, path,
           "expected the array flags (miUINT32, 8 bytes), got " + typeName(f.type) + " with " +
               std::to_string(f.size) + " bytes (wrong tag, or not a MAT v5 array)");
    const std::uint32_t w = u32(f.data);
    const int c = static_cast<int>(w & 0xff);
    h.complex = (w >> 8) & 0x08;
    h.logical = (w >> 8) & 0x02;
    if (c < 1 || c > 17)
      fail(begin, path, "unknown array class " + std::to_string(c) + " (expected 1..17)");
    h.cls = static_cast<MatClass>(c);
    if (h.cls == MatClass::Opaque) {  // name, type system ("MCOS"), class name; no dims
      h.dims = {1, 1};
      h.numel = 1;
      std::size_t p = f.next;
      std::string parts[3];
      for (auto& s : parts) {
        if (p >= end || end - p < 8) break;
        const Elem e = tag(p, end, path, "object name");
        if (e.type != miINT8 && e.type != miUINT8) break;
        s = text8(e);
        p = e.next;
      }
      h.name = parts[0];
      h.class_name = parts[2].empty() ? parts[1] : parts[2];
      h.pos = end;
      return h;
    }
    const Elem d = tag(f.next, end, path, "dimensions");
    if (d.type != miINT32 || d.size % 4 != 0 || d.size < 8)
      fail(d.at, path,
           "expected the dimensions (miINT32, at least 2), got " + typeName(d.type) + " with " +
               std::to_string(d.size) + " bytes");
    h.numel = 1;
    bool overflow = false;
    for (std::size_t k = 0; k < d.size / 4; ++k) {
      const auto v = static_cast<std::int32_t>(u32(d.data + 4 * k));
      if (v < 0) fail(d.at, path, "negative dimension " + std::to_string(v));
      const auto u = static_cast<std::size_t>(v);
      h.dims.push_back(u);
      if (u != 0 && h.numel > std::numeric_limits<std::size_t>::max() / u) overflow = true;
      h.numel *= u;
    }
    if (overflow) fail(d.at, path, "dimensions " + dimText(h.dims) + " overflow the element count");
    const Elem nm = tag(d.next, end, path, "array name");
    if (nm.type != miINT8 && nm.type != miUINT8)
      fail(nm.at, path, "expected the array name (miINT8), got " + typeName(nm.type));
    h.name = text8(nm);  // names of nested elements are ignored, whatever they hold
    h.pos = nm.next;
    return h;
  }

  static std::string dimText(const std::vector<std::size_t>& d) {
    std::string s;
    for (std::size_t k = 0; k < d.size(); ++k) {
      if (k) s += 'x';
      s += std::to_string(d[k]);
    }
    return s;
  }

  // The miMATRIX element whose data is [begin, end) (end - begin may be 0: an empty array).
  Array matrix(std::size_t begin, std::size_t end, const std::string& path, int depth) const {
    Array a;
    a.offset = begin >= 8 ? begin - 8 : 0;
    if (begin == end) return a;  // an empty miMATRIX: [] (0x0 double)
    if (depth > lim_.max_depth)
      fail(begin, path,
           "nested deeper than " + std::to_string(lim_.max_depth) + " levels (corrupt file?)");
    const Head h = head(begin, end, path);
    a.cls = h.cls;
    a.dims = h.dims;
    a.logical = h.logical;
    a.complex = h.complex;
    a.class_name = h.class_name;
    const std::size_t numel = h.numel;
    std::size_t p = h.pos;
    if (isNumericClass(h.cls)) {
      const Elem re = tag(p, end, path, "real part");
      if (!isNumericType(re.type))
        fail(re.at, path, "expected numeric data, got " + typeName(re.type) + " (wrong tag)");
      const std::size_t es = typeSize(re.type);
      if (re.size % es != 0 || re.size / es != numel)
        fail(re.at, path,
             "the data holds " + std::to_string(re.size) + " bytes of " + typeName(re.type) +
                 ", but the dimensions " + dimText(h.dims) + " need " + std::to_string(numel) +
                 " elements");
      if (h.complex) return a;  // refused by the caller: no data kept
      a.real.resize(numel);     // numel <= bytes present (checked above)
      for (std::size_t i = 0; i < numel; ++i) a.real[i] = number(re.type, re.data + i * es);
      return a;
    }
    switch (h.cls) {
      case MatClass::Char: {
        if (numel == 0 && p >= end) return a;
        const Elem e = tag(p, end, path, "character data");
        const std::size_t es = typeSize(e.type);
        if (es == 0 || e.type == miSINGLE || e.type == miDOUBLE || e.type == miINT64 ||
            e.type == miUINT64)
          fail(e.at, path, "expected character data, got " + typeName(e.type));
        if (e.size % es != 0 ||
            (es > 1 || e.type != miUTF8 ? e.size / es != numel : e.size < numel))
          fail(e.at, path,
               "the character data holds " + std::to_string(e.size) + " bytes of " +
                   typeName(e.type) + ", but the dimensions " + dimText(h.dims) + " need " +
                   std::to_string(numel) + " characters");
        a.text = chars(e, es);
        return a;
      }
      case MatClass::Struct:
      case MatClass::Object: {
        if (h.cls == MatClass::Object) {
          const Elem cn = tag(p, end, path, "class name");
          if (cn.type != miINT8 && cn.type != miUINT8)
            fail(cn.at, path, "expected the class name (miINT8), got " + typeName(cn.type));
          a.class_name = text8(cn);
          p = cn.next;
        }
        const Elem fl = tag(p, end, path, "field name length");
        if (fl.type != miINT32 || fl.size != 4)
          fail(fl.at, path,
               "expected the field name length (miINT32, 4 bytes), got " + typeName(fl.type) +
                   " with " + std::to_string(fl.size) + " bytes");
        const auto len = static_cast<std::int32_t>(u32(fl.data));
        const Elem fn = tag(fl.next, end, path, "field names");
        if (fn.type != miINT8 && fn.type != miUINT8)
          fail(fn.at, path, "expected the field names (miINT8), got " + typeName(fn.type));
        if (fn.size > 0 && (len <= 0 || fn.size % static_cast<std::size_t>(len) != 0))
          fail(fl.at, path,
               "field name length " + std::to_string(len) + " does not divide the " +
                   std::to_string(fn.size) + " bytes of field names");
        const std::size_t nf = fn.size == 0 ? 0 : fn.size / static_cast<std::size_t>(len);
        for (std::size_t f = 0; f < nf; ++f) {
          const std::size_t at = fn.data + f * static_cast<std::size_t>(len);
          std::string name(reinterpret_cast<const char*>(b_ + at), static_cast<std::size_t>(len));
          const auto z = name.find('\0');
          if (z != std::string::npos) name.resize(z);
          if (name.empty()) fail(at, path, "field " + std::to_string(f + 1) + " has no name");
          if (std::find(a.fields.begin(), a.fields.end(), name) != a.fields.end())
            fail(at, path, "field '" + name + "' appears twice");
          a.fields.push_back(std::move(name));
        }
        items(a, fn.next, end, path, depth, numel, nf);
        return a;
      }
      case MatClass::Cell:
        items(a, p, end, path, depth, numel, 1);
        return a;
      default:  // Sparse, Function, Opaque: detected, data not read
        return a;
    }
  }

  // numel * per elements, each a miMATRIX (struct: field by field within each element).
  void items(Array& a, std::size_t p, std::size_t end, const std::string& path, int depth,
             std::size_t numel, std::size_t per) const {
    if (numel == 0 || per == 0) return;
    const std::size_t left = p <= end ? end - p : 0;
    if (numel > left / 8 / per)  // every element needs at least an 8-byte tag
      fail(p, path,
           "declares " + dimText(a.dims) + " elements" +
               (per > 1 ? " of " + std::to_string(per) + " fields" : std::string()) +
               ", more than the " + std::to_string(left) + " bytes left can hold");
    a.items.reserve(numel * per);
    for (std::size_t e = 0; e < numel; ++e)
      for (std::size_t f = 0; f < per; ++f) {
        std::string sub = path + (a.cls == MatClass::Cell ? "{" : "(") + std::to_string(e + 1) +
                          (a.cls == MatClass::Cell ? "}" : ")");
        if (a.cls != MatClass::Cell) sub += "." + a.fields[f];
        const Elem el = tag(p, end, sub, "element");
        if (el.type != miMATRIX)
          fail(el.at, sub,
               "expected a miMATRIX element, got " + typeName(el.type) + " (wrong tag)");
        a.items.push_back(matrix(el.data, el.data + el.size, sub, depth + 1));
        p = el.next;
      }
  }

  std::string chars(const Elem& e, std::size_t es) const {
    std::string out;
    auto put = [&](std::uint32_t c) {
      if (c < 0x80) {
        out += static_cast<char>(c);
      } else if (c < 0x800) {
        out += static_cast<char>(0xc0 | (c >> 6));
        out += static_cast<char>(0x80 | (c & 0x3f));
      } else if (c < 0x10000) {
        out += static_cast<char>(0xe0 | (c >> 12));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
        out += static_cast<char>(0x80 | (c & 0x3f));
      } else {
        c = std::min<std::uint32_t>(c, 0x10ffff);
        out += static_cast<char>(0xf0 | (c >> 18));
        out += static_cast<char>(0x80 | ((c >> 12) & 0x3f));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
        out += static_cast<char>(0x80 | (c & 0x3f));
      }
    };
    const std::size_t n = e.size / es;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = e.data + i * es;
      if (es == 1)
        out += static_cast<char>(b_[at]);
      else
        put(es == 2 ? u16(at) : u32(at));
    }
    return out;
  }

  std::size_t size() const { return n_; }

 private:
  const std::uint8_t* b_;
  std::size_t n_;
  bool swap_;
  const std::string& label_;
  std::string var_;
  std::size_t file_offset_;
  bool compressed_;
  const Limits& lim_;
};

[[noreturn]] void fileError(const std::string& label, std::size_t at, const std::string& msg) {
  throw InputError(label, "byte " + std::to_string(at), msg);
}

// Inflates the miCOMPRESSED data [p, p + n): one miMATRIX element, its declared size bounded
// by the limit before the buffer grows (and it grows only as output arrives).
std::vector<std::uint8_t> inflateElement(const std::uint8_t* p, std::size_t n, bool swap,
                                         const std::string& label, std::size_t at,
                                         const Limits& lim) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) fileError(label, at, "zlib initialisation failed");
  struct End {
    z_stream* z;
    ~End() { inflateEnd(z); }
  } guard{&z};
  std::vector<std::uint8_t> out(8);
  std::size_t total = 8, have = 0;
  bool know_total = false, ended = false;
  z.next_in = const_cast<Bytef*>(p);
  std::size_t in_left = n;
  while (!know_total || have < total) {
    if (!know_total && have == 8) {
      std::uint32_t w[2];
      std::memcpy(w, out.data(), 8);
      if (swap) w[0] = __builtin_bswap32(w[0]), w[1] = __builtin_bswap32(w[1]);
      if (w[0] != miMATRIX)
        fileError(label, at,
                  "the compressed element holds " + typeName(w[0]) +
                      ", expected a miMATRIX (wrong tag or corrupt data)");
      total = 8 + static_cast<std::size_t>(w[1]);
      if (total > lim.max_inflated)
        fileError(label, at,
                  "the compressed variable declares " + std::to_string(w[1]) +
                      " bytes uncompressed, more than the limit of " +
                      std::to_string(lim.max_inflated));
      know_total = true;
      continue;
    }
    if (ended)
      fileError(label, at,
                "the compressed data ends after " + std::to_string(have) + " of " +
                    std::to_string(total) + " bytes (truncated or corrupt)");
    if (out.size() == have) out.resize(std::min(total, std::max<std::size_t>(have * 2, 65536)));
    const std::size_t want = (know_total ? out.size() : 8) - have;
    z.next_out = out.data() + have;
    z.avail_out = static_cast<uInt>(std::min<std::size_t>(want, 1u << 30));
    const std::size_t chunk = std::min<std::size_t>(in_left, 1u << 30);
    z.avail_in = static_cast<uInt>(chunk);
    const int rc = inflate(&z, Z_NO_FLUSH);
    in_left -= chunk - z.avail_in;
    const std::size_t got = static_cast<std::size_t>(z.next_out - (out.data() + have));
    have += got;
    if (rc == Z_STREAM_END) {
      ended = true;
    } else if (rc == Z_BUF_ERROR) {
      if (got == 0) ended = true;
    } else if (rc != Z_OK) {
      fileError(label, at,
                std::string("corrupt compressed data (zlib: ") + (z.msg ? z.msg : "error") + ")");
    }
  }
  out.resize(total);
  return out;
}

}  // namespace

const char* className(MatClass c) {
  switch (c) {
    case MatClass::Cell:
      return "cell";
    case MatClass::Struct:
      return "struct";
    case MatClass::Object:
      return "object";
    case MatClass::Char:
      return "char";
    case MatClass::Sparse:
      return "sparse";
    case MatClass::Double:
      return "double";
    case MatClass::Single:
      return "single";
    case MatClass::Int8:
      return "int8";
    case MatClass::UInt8:
      return "uint8";
    case MatClass::Int16:
      return "int16";
    case MatClass::UInt16:
      return "uint16";
    case MatClass::Int32:
      return "int32";
    case MatClass::UInt32:
      return "uint32";
    case MatClass::Int64:
      return "int64";
    case MatClass::UInt64:
      return "uint64";
    case MatClass::Function:
      return "function handle";
    case MatClass::Opaque:
      return "MCOS object";
  }
  return "?";
}

std::size_t Array::numel() const {
  std::size_t n = 1;
  for (std::size_t d : dims) n *= d;
  return n;
}

bool Array::isNumeric() const {
  return isNumericClass(cls) && !complex && real.size() == numel();
}

const Array* Array::field(std::string_view name, std::size_t e) const {
  if (!isStruct() || fields.empty()) return nullptr;
  const auto it = std::find(fields.begin(), fields.end(), name);
  if (it == fields.end()) return nullptr;
  const std::size_t idx = e * fields.size() + static_cast<std::size_t>(it - fields.begin());
  return idx < items.size() ? &items[idx] : nullptr;
}

bool Array::hasField(std::string_view name) const {
  return std::find(fields.begin(), fields.end(), name) != fields.end();
}

std::string Array::fieldList() const {
  std::string s;
  for (const auto& f : fields) s += (s.empty() ? "" : ", ") + f;
  return s.empty() ? "none" : s;
}

std::string Array::describe() const {
  if (cls == MatClass::Opaque)
    return "MCOS object of class '" + (class_name.empty() ? std::string("?") : class_name) + "'";
  std::string s;
  for (std::size_t k = 0; k < dims.size(); ++k) {
    if (k) s += 'x';
    s += std::to_string(dims[k]);
  }
  s += std::string(" ") + (complex ? "complex " : "") + (logical ? "logical" : className(cls));
  if (cls == MatClass::Object) s += " of class '" + class_name + "'";
  return s;
}

MatFormat sniffMat(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "", "cannot open the file");
  unsigned char h[128] = {};
  f.read(reinterpret_cast<char*>(h), 128);
  if (f.gcount() < 128) return MatFormat::V4OrOther;
  const bool le = h[126] == 'I' && h[127] == 'M', be = h[126] == 'M' && h[127] == 'I';
  if (!le && !be) return MatFormat::V4OrOther;
  const int version = le ? h[124] | (h[125] << 8) : (h[124] << 8) | h[125];
  if (version == 0x0200) return MatFormat::V73;
  return version == 0x0100 ? MatFormat::V5 : MatFormat::V4OrOther;
}

MatV5File MatV5File::open(const std::string& path, const Limits& limits) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) throw InputError(path, "", "cannot open the file");
  const std::streamoff n = f.tellg();
  if (n < 0) throw InputError(path, "", "cannot read the file");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(n));
  f.seekg(0);
  if (n > 0 && !f.read(reinterpret_cast<char*>(bytes.data()), n))
    throw InputError(path, "", "cannot read the file");
  return fromBytes(std::move(bytes), path, limits);
}

MatV5File MatV5File::fromBytes(std::vector<std::uint8_t> bytes, const std::string& label,
                               const Limits& limits) {
  MatV5File m;
  m.label_ = label;
  m.limits_ = limits;
  m.bytes_ = std::move(bytes);
  const auto& b = m.bytes_;
  if (b.size() < 128)
    throw InputError(label, "header",
                     "not a MAT v5 file: " + std::to_string(b.size()) +
                         " bytes, shorter than the 128-byte header");
  const bool le = b[126] == 'I' && b[127] == 'M', be = b[126] == 'M' && b[127] == 'I';
  if (!le && !be)
    throw InputError(label, "header",
                     "not a MAT v5 file: no endian indicator 'IM'/'MI' at byte 126 (a MAT v4 "
                     "file or another format? save with -v7 or -v6)");
  m.swap_ = be;  // hosts are little-endian (x86, ARM)
  const int version = le ? b[124] | (b[125] << 8) : (b[124] << 8) | b[125];
  if (version == 0x0200) throw InputError(label, "header", "a MAT v7.3 (HDF5) file, not MAT v5");
  if (version != 0x0100) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "%04x", version);
    throw InputError(label, "header",
                     std::string("unknown MAT version 0x") + hex + " (expected 0x0100)");
  }
  m.header_text_.assign(reinterpret_cast<const char*>(b.data()), 116);
  const auto z = m.header_text_.find('\0');
  if (z != std::string::npos) m.header_text_.resize(z);
  while (!m.header_text_.empty() && m.header_text_.back() == ' ') m.header_text_.pop_back();
  m.index();
  return m;
}

void MatV5File::index() {
  const std::size_t n = bytes_.size();
  std::size_t p = 128;
  while (p < n) {
    if (n - p < 8) {
      bool zeros = true;
      for (std::size_t k = p; k < n; ++k) zeros = zeros && bytes_[k] == 0;
      if (zeros) break;  // trailing padding
      fileError(label_, p,
                "truncated: " + std::to_string(n - p) + " bytes left, less than an element tag");
    }
    Parser top(bytes_.data(), n, swap_, label_, "", p, false, limits_);
    const Elem e = top.tag(p, n, "", "variable element");
    Variable v;
    v.offset = p;
    if (e.type == miCOMPRESSED) {
      v.compressed = true;
      std::vector<std::uint8_t> raw =
          inflateElement(bytes_.data() + e.data, e.size, swap_, label_, p, limits_);
      Parser in(raw.data(), raw.size(), swap_, label_, "", p, true, limits_);
      const Elem inner = in.tag(0, raw.size(), "", "compressed variable");
      if (inner.size > 0) {
        const auto h = in.head(inner.data, inner.data + inner.size, "");
        v.name = h.name, v.cls = h.cls;
      }
      inflated_.push_back(std::move(raw));
      p = e.data + e.size;  // compressed elements are not padded
    } else if (e.type == miMATRIX) {
      if (e.size > 0) {
        const auto h = top.head(e.data, e.data + e.size, "");
        v.name = h.name, v.cls = h.cls;
      }
      inflated_.emplace_back();
      p = e.next;
    } else {
      fileError(label_, p,
                "expected a variable (miMATRIX or miCOMPRESSED element), got " + typeName(e.type) +
                    " (wrong tag, or not a MAT v5 file)");
    }
    vars_.push_back(std::move(v));
  }
}

const Variable* MatV5File::find(std::string_view name) const {
  for (const auto& v : vars_)
    if (!v.name.empty() && v.name == name) return &v;
  return nullptr;
}

std::string MatV5File::variableList() const {
  std::string s;
  for (const auto& v : vars_)
    if (!v.name.empty()) s += (s.empty() ? "" : ", ") + v.name;
  return s.empty() ? "none" : s;
}

Array MatV5File::read(std::string_view name) const {
  const Variable* v = find(name);
  if (!v)
    throw InputError(label_, "variable '" + std::string(name) + "'",
                     "not found in the file (variables: " + variableList() + ")");
  const std::size_t i = static_cast<std::size_t>(v - vars_.data());
  const std::string var(name);
  if (v->compressed) {
    const auto& raw = inflated_[i];
    Parser in(raw.data(), raw.size(), swap_, label_, var, v->offset, true, limits_);
    const Elem e = in.tag(0, raw.size(), var, "variable element");
    Array a = in.matrix(e.data, e.data + e.size, var, 0);
    a.offset = v->offset;
    return a;
  }
  Parser top(bytes_.data(), bytes_.size(), swap_, label_, var, v->offset, false, limits_);
  const Elem e = top.tag(v->offset, bytes_.size(), var, "variable element");
  return top.matrix(e.data, e.data + e.size, var, 0);
}

}  // namespace tras::config::mat
