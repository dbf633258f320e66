#pragma once
// A byte-by-byte MAT v5 writer for test fixtures (no matio): exact control over the layout
// (endianness, header text, field-name length, names of field elements, char encoding,
// small-data elements, compression). Used by make_mat_v5_fixtures.cpp and test_mat_v5.cpp.
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace tras::test::matw {

using Bytes = std::vector<std::uint8_t>;

// Data types and classes of the MAT v5 format.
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
};
enum : int {
  kCell = 1,
  kStruct = 2,
  kChar = 4,
  kDouble = 6,
  kSingle = 7,
  kUInt8 = 9,
  kInt16 = 10,
  kInt32 = 12,
  kOpaque = 17,  ///< MCOS object: `text` is the class name (no real object data)
};

/// A value to write: numeric (class `cls`, stored as `type`), char, struct or cell.
struct Val {
  int cls = kDouble;
  std::uint32_t type = miDOUBLE;  ///< numeric storage type, or the char encoding
  std::vector<std::size_t> dims;
  std::vector<double> num;  ///< column-major
  std::string text;
  std::vector<std::string> fields;
  std::vector<Val> items;  ///< struct: element-major, field by field; cell: elements
};

inline Val matrix(std::size_t rows, std::size_t cols, std::vector<double> v, int cls = kDouble,
                  std::uint32_t type = miDOUBLE) {
  Val a;
  a.cls = cls, a.type = type, a.dims = {rows, cols}, a.num = std::move(v);
  return a;
}
inline Val chars(const std::string& s, std::uint32_t type = miUINT16) {
  Val a;
  a.cls = kChar, a.type = type, a.dims = {s.empty() ? 0u : 1u, s.size()}, a.text = s;
  return a;
}
inline Val structure(std::size_t rows, std::size_t cols, std::vector<std::string> fields,
                     std::vector<Val> items) {
  Val a;
  a.cls = kStruct, a.dims = {rows, cols}, a.fields = std::move(fields), a.items = std::move(items);
  return a;
}

/// Layout choices.
struct Layout {
  bool big_endian = false;
  std::string header_text = "MATLAB 5.0 MAT-file";  ///< padded with spaces to 116 bytes
  int field_name_length = 32;
  bool name_field_elements = false;  ///< write the field's name as its element's array name
  bool compress = false;             ///< each variable as a miCOMPRESSED element
};

class Writer {
 public:
  explicit Writer(Layout l) : l_(std::move(l)) {}

  Bytes header() const {
    Bytes h(128, ' ');
    std::memcpy(h.data(), l_.header_text.data(), std::min<std::size_t>(116, l_.header_text.size()));
    for (int k = 116; k < 124; ++k) h[k] = 0;  // no subsystem data
    h[124] = l_.big_endian ? 0x01 : 0x00;
    h[125] = l_.big_endian ? 0x00 : 0x01;
    h[126] = l_.big_endian ? 'M' : 'I';
    h[127] = l_.big_endian ? 'I' : 'M';
    return h;
  }

  /// One top-level variable (miMATRIX, or miCOMPRESSED around it).
  Bytes variable(const std::string& name, const Val& v) const {
    Bytes m = matrixElement(v, name);
    if (!l_.compress) return m;
    uLongf n = compressBound(static_cast<uLong>(m.size()));
    Bytes z(n);
    compress2(z.data(), &n, m.data(), static_cast<uLong>(m.size()), 6);
    z.resize(n);
    Bytes out;
    put32(out, miCOMPRESSED);
    put32(out, static_cast<std::uint32_t>(z.size()));
    out.insert(out.end(), z.begin(), z.end());  // compressed elements are not padded
    return out;
  }

  Bytes file(const std::vector<std::pair<std::string, Val>>& vars) const {
    Bytes f = header();
    for (const auto& [n, v] : vars) {
      const Bytes b = variable(n, v);
      f.insert(f.end(), b.begin(), b.end());
    }
    return f;
  }

  void put16(Bytes& b, std::uint16_t v) const { putN(b, v, 2); }
  void put32(Bytes& b, std::uint32_t v) const { putN(b, v, 4); }
  void put64(Bytes& b, std::uint64_t v) const { putN(b, v, 8); }
  /// The low `n` bytes of v in the file's byte order.
  void putN(Bytes& b, std::uint64_t v, int n) const {
    for (int k = 0; k < n; ++k) {
      const int shift = 8 * (l_.big_endian ? n - 1 - k : k);
      b.push_back(static_cast<std::uint8_t>((v >> shift) & 0xff));
    }
  }

  /// A data element; `small` allows the 4-byte small-data format for <= 4 bytes.
  Bytes element(std::uint32_t type, const Bytes& data, bool small = true) const {
    Bytes b;
    if (small && !data.empty() && data.size() <= 4) {
      put32(b, (static_cast<std::uint32_t>(data.size()) << 16) | type);
      b.insert(b.end(), data.begin(), data.end());
      b.resize(8, 0);
      return b;
    }
    put32(b, type);
    put32(b, static_cast<std::uint32_t>(data.size()));
    b.insert(b.end(), data.begin(), data.end());
    b.resize(b.size() + (8 - b.size() % 8) % 8, 0);
    return b;
  }

  Bytes encode(std::uint32_t type, const std::vector<double>& v) const {
    Bytes b;
    for (double x : v) {
      switch (type) {
        case miINT8:
        case miUINT8:
          b.push_back(static_cast<std::uint8_t>(static_cast<int>(x)));
          break;
        case miINT16:
        case miUINT16:
          put16(b, static_cast<std::uint16_t>(static_cast<int>(x)));
          break;
        case miINT32:
        case miUINT32:
          put32(b, static_cast<std::uint32_t>(static_cast<std::int64_t>(x)));
          break;
        case miINT64:
        case miUINT64:
          put64(b, static_cast<std::uint64_t>(static_cast<std::int64_t>(x)));
          break;
        case miSINGLE: {
          const float f = static_cast<float>(x);
          std::uint32_t w;
          std::memcpy(&w, &f, 4);
          put32(b, w);
          break;
        }
        default: {
          std::uint64_t w;
          std::memcpy(&w, &x, 8);
          put64(b, w);
        }
      }
    }
    return b;
  }

  Bytes matrixElement(const Val& v, const std::string& name) const {
    Bytes body;
    Bytes flags;
    put32(flags, static_cast<std::uint32_t>(v.cls));
    put32(flags, 0);
    append(body, element(miUINT32, flags));
    if (v.cls == kOpaque) {  // name, type system, class name, then a uint32 metadata array
      append(body, element(miINT8, Bytes(name.begin(), name.end())));
      append(body, element(miINT8, Bytes{'M', 'C', 'O', 'S'}));
      append(body, element(miINT8, Bytes(v.text.begin(), v.text.end())));
      append(body, matrixElement(matrix(1, 2, {3707764736.0, 2.0}, 13, miUINT32), ""));
      return element(miMATRIX, body, false);
    }
    Bytes dims;
    for (std::size_t d : v.dims) put32(dims, static_cast<std::uint32_t>(d));
    append(body, element(miINT32, dims));
    append(body, element(miINT8, Bytes(name.begin(), name.end())));
    if (v.cls == kChar) {
      Bytes t;
      if (v.type == miUINT16)
        for (char c : v.text) put16(t, static_cast<std::uint8_t>(c));
      else
        t.assign(v.text.begin(), v.text.end());
      if (!v.text.empty()) append(body, element(v.type, t));
    } else if (v.cls == kStruct) {
      Bytes len;
      put32(len, static_cast<std::uint32_t>(l_.field_name_length));
      append(body, element(miINT32, len));
      Bytes names;
      for (const auto& f : v.fields) {
        Bytes n(static_cast<std::size_t>(l_.field_name_length), 0);
        std::memcpy(n.data(), f.data(), std::min(f.size(), n.size() - 1));
        append(names, n);
      }
      append(body, element(miINT8, names, false));
      for (std::size_t i = 0; i < v.items.size(); ++i)
        append(body,
               matrixElement(v.items[i], l_.name_field_elements ? v.fields[i % v.fields.size()]
                                                                : std::string()));
    } else if (v.cls == kCell) {
      for (const auto& it : v.items) append(body, matrixElement(it, ""));
    } else {
      append(body, element(v.type, encode(v.type, v.num)));
    }
    return element(miMATRIX, body, false);
  }

 private:
  static void append(Bytes& a, const Bytes& b) { a.insert(a.end(), b.begin(), b.end()); }
  Layout l_;
};

}  // namespace tras::test::matw
