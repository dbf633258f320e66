// The C header (constexpr / const arrays, no dependencies): writer and reader.
#include <cstdio>
#include <sstream>

#include "export/format_detail.hpp"
#include "util/error.hpp"
#include "util/file.hpp"

namespace tras::exporter {
namespace {
std::string escapeC(const std::string& s) {
  std::string r;
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';  // no raw control characters in a literal
    if (c == '"' || c == '\\') r.push_back('\\');
    r.push_back(c);
  }
  return r;
}
}  // namespace

std::string toCHeader(const GainSet& s) {
  const std::string cs = detail::checksumOf(s);
  std::ostringstream o;
  o << detail::headerLines(s, "// ", cs);
  o << "// Names: tras_<variable> (variables as in the .m file; matrices row-major [rows][cols]).\n"
       "// No dependencies; C99 or C++11 and later.\n"
       "#ifndef TRAS_GAINS_H\n#define TRAS_GAINS_H\n"
       "#ifdef __cplusplus\n#define TRAS_GAINS_CONST static constexpr\n#else\n"
       "#define TRAS_GAINS_CONST static const\n#endif\n";
  // Which variables follow (read by src/runtime_c/tras_gains_header.h, the C loader).
  o << "#define TRAS_GAINS_SCHEMA_VERSION " << runtime::kGainSchemaVersion << "\n";
  o << "#define TRAS_GAINS_"
    << (s.gains.controller == "ccpidc"   ? "CCPIDC"
        : s.gains.structure == "coupled" ? "COUPLED"
                                         : "DECOUPLED")
    << " 1\n";
  for (const Variable& v : variables(s.gains, cs)) {
    o << "TRAS_GAINS_CONST ";
    if (v.is_text) {
      o << "char tras_" << v.name << "[] = \"" << escapeC(v.text) << "\";";
    } else if (v.rows == 1 && v.cols == 1) {
      o << "double tras_" << v.name << " = " << detail::mNumber(v.values[0]) << ";";
    } else {
      o << "double tras_" << v.name << "[" << v.rows << "][" << v.cols << "] = {"
        << detail::matrixRows(v, "{", "}", ", ") << "};";
    }
    o << "  // " << (v.unit.empty() ? "" : "[" + v.unit + "] ") << v.doc << "\n";
  }
  o << "#undef TRAS_GAINS_CONST\n#endif  // TRAS_GAINS_H\n";
  return o.str();
}

namespace detail {

std::vector<Variable> readH(const std::string& path) {
  std::vector<Variable> out;
  std::stringstream in(util::readFile(path, "cannot read file"));
  std::string line;
  const std::string lead = "TRAS_GAINS_CONST ";
  while (std::getline(in, line)) {
    if (line.rfind(lead, 0) != 0) continue;
    std::string rest = line.substr(lead.size());
    Variable v;
    const auto eq = rest.find(" = ");
    if (eq == std::string::npos) throw InputError(path, line, "expected a declaration");
    std::string decl = rest.substr(0, eq);
    const bool text = decl.rfind("char tras_", 0) == 0;
    if (!text && decl.rfind("double tras_", 0) != 0)
      throw InputError(path, line, "expected 'double tras_NAME' or 'char tras_NAME[]'");
    decl = decl.substr(text ? 10 : 12);
    const auto br = decl.find('[');
    v.name = decl.substr(0, br);
    std::string init = rest.substr(eq + 3);
    const auto semi = init.rfind(';');
    if (semi == std::string::npos) throw InputError(path, v.name, "expected ';'");
    init = init.substr(0, semi);
    if (text) {
      v.is_text = true;
      if (init.size() < 2 || init.front() != '"' || init.back() != '"')
        throw InputError(path, v.name, "expected a string literal");
      for (std::size_t i = 1; i + 1 < init.size(); ++i) {
        if (init[i] == '\\') ++i;
        v.text.push_back(init[i]);
      }
      v.rows = 1, v.cols = static_cast<int>(v.text.size());
    } else if (br == std::string::npos) {
      v.values = {parseNumber(init, path, v.name)};
    } else {
      int r = 0, c = 0;
      if (std::sscanf(decl.c_str() + br, "[%d][%d]", &r, &c) != 2)
        throw InputError(path, v.name, "expected [rows][cols]");
      // {{a, b}, {c, d}} -> rows separated by '|'
      std::string body;
      for (std::size_t i = 1; i + 1 < init.size(); ++i) body.push_back(init[i]);
      std::string flat;
      for (std::size_t i = 0; i < body.size(); ++i) {
        if (body[i] == '{') continue;
        if (body[i] == '}') {
          flat.push_back('|');
          while (i + 1 < body.size() && (body[i + 1] == ',' || body[i + 1] == ' ')) ++i;
          continue;
        }
        flat.push_back(body[i]);
      }
      if (!flat.empty() && flat.back() == '|') flat.pop_back();
      parseMatrix(flat, '|', v, path);
      if (v.rows != r || v.cols != c)
        throw InputError(path, v.name,
                         "declared [" + std::to_string(r) + "][" + std::to_string(c) +
                             "] does not match the initialiser");
    }
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace detail
}  // namespace tras::exporter
