// verify(): any exported format checked (JSON by the runtime loader; the others by their
// variables checksum, finiteness, limits, and identity with the .json next to them).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "export/format_detail.hpp"
#include "util/error.hpp"
#include "util/file.hpp"

namespace tras::exporter {
namespace {
namespace fs = std::filesystem;
using runtime::json::formatNumber;
using runtime::json::Value;

const Variable* findVar(const std::vector<Variable>& vs, const std::string& name) {
  for (const Variable& v : vs)
    if (v.name == name) return &v;
  return nullptr;
}

std::string formatOf(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".json") return "json";
  if (ext == ".mat") return "mat";
  if (ext == ".m") return "m";
  if (ext == ".h" || ext == ".hpp") return "h";
  return "";
}

std::string summaryOf(const runtime::GainFile& f) {
  std::ostringstream o;
  char buf[256];
  o << "gain file " << f.name << ": " << f.controller << " (" << f.structure << "), schema "
    << runtime::kGainFormat << "/" << f.schema_version << ", Ts = " << formatNumber(f.Ts)
    << " s, checksum " << f.checksum.substr(0, 16) << "...\n";
  for (const runtime::DilqrcBlock& b : f.blocks) {
    std::snprintf(buf, sizeof buf, "  %-10s nx=%d nu=%d ny=%d  K = [", b.name.c_str(), b.nx, b.nu,
                  b.ny);
    o << buf;
    for (std::size_t i = 0; i < b.K.size(); ++i) o << (i ? " " : "") << formatNumber(b.K[i]);
    o << "]  Ke = [";
    for (std::size_t i = 0; i < b.Ke.size(); ++i) o << (i ? " " : "") << formatNumber(b.Ke[i]);
    o << "]  Kb = " << formatNumber(b.Kb) << "  u in [";
    for (std::size_t i = 0; i < b.u_min.size(); ++i)
      o << (i ? "; " : "") << formatNumber(b.u_min[i]) << ", " << formatNumber(b.u_max[i]);
    o << "]\n";
  }
  if (f.controller == "ccpidc") {
    const runtime::CcpidcGains& c = f.ccpidc;
    const std::pair<const char*, const runtime::PidTerm*> t[4] = {{"h_to_uh", &c.h_to_uh},
                                                                  {"v_to_uv", &c.v_to_uv},
                                                                  {"h_to_uv", &c.h_to_uv},
                                                                  {"v_to_uh", &c.v_to_uh}};
    for (const auto& [n, p] : t) {
      std::snprintf(buf, sizeof buf, "  %-8s kp=%.6g ki=%.6g kd=%.6g tf=%.6g\n", n, p->kp, p->ki,
                    p->kd, p->tf);
      o << buf;
    }
  }
  if (const Value* an = f.document.find("analysis"))
    if (const Value* loops = an->find("loops"))
      for (const Value& l : loops->array) {
        auto g = [&](const char* k) {
          const Value* x = l.find(k);
          if (!x || !x->isNumber()) return std::string("-");
          char b[32];
          std::snprintf(b, sizeof b, "%.4g", x->number);
          return std::string(b);
        };
        const Value* name = l.find("name");  // the loader refuses a loop without one
        o << "  analysis " << (name && name->isString() ? name->string : "?")
          << ": spectral radius " << g("spectral_radius");
        if (l.find("gain_margin_db"))
          o << ", GM " << g("gain_margin_db") << " dB, PM " << g("phase_margin_deg")
            << " deg (sampled loop)\n";
        else
          o << " (MIMO loop: no margins)\n";
      }
  o << "  safety: " << (f.forced ? "FORCED past failed checks" : "checks passed") << "\n";
  return o.str();
}

}  // namespace

std::vector<Variable> readVariables(const std::string& path) {
  const std::string f = formatOf(path);
  if (f == "m") return detail::readM(path);
  if (f == "h") return detail::readH(path);
  if (f == "mat") return detail::readMat(path);
  throw InputError(path, "", "expected a .m, .h or .mat file");
}

Verification verify(const std::string& path, double expected_Ts) {
  Verification r;
  r.format = formatOf(path);
  runtime::LoadOptions lo;
  lo.expected_Ts = expected_Ts;
  if (r.format == "json") {
    const runtime::LoadResult lr = runtime::loadGainFile(path, lo);
    if (!lr.status.ok) {
      r.error = lr.status.message();
      return r;
    }
    r.ok = true;
    r.summary = summaryOf(lr.file);
    return r;
  }
  if (r.format.empty()) {
    r.error = path + ": unknown format (expected .json, .mat, .m or .h)";
    return r;
  }
  std::vector<Variable> vars;
  try {
    vars = readVariables(path);
  } catch (const InputError& e) {
    r.error = e.what();
    return r;
  }
  auto refuse = [&](const std::string& why) {
    r.error = path + ": " + why;
    return r;
  };
  const Variable* fmt = findVar(vars, "gain_format");
  if (!fmt || !fmt->is_text) return refuse("gain_format: missing");
  if (fmt->text !=
      std::string(runtime::kGainFormat) + "/" + std::to_string(runtime::kGainSchemaVersion))
    return refuse("gain_format: expected tras-gains/1, got " + fmt->text);
  // The gain variables end with variables_sha256; the design section (.m, .mat) follows it.
  std::size_t vs_at = 0;
  while (vs_at < vars.size() && vars[vs_at].name != "variables_sha256") ++vs_at;
  if (vs_at == vars.size() || !vars[vs_at].is_text) return refuse("variables_sha256: missing");
  const Variable* vs = &vars[vs_at];
  const std::vector<Variable> gain(vars.begin(), vars.begin() + static_cast<long>(vs_at) + 1);
  const std::vector<Variable> design(vars.begin() + static_cast<long>(vs_at) + 1, vars.end());
  const std::string actual = variablesChecksum(gain);
  if (vs->text != actual)
    return refuse("variables_sha256: mismatch: the file says " + vs->text +
                  ", its variables hash to " + actual + " (file modified after export?)");
  for (std::size_t i = 0; i < vars.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (vars[i].name == vars[j].name)
        return refuse(vars[i].name + ": defined twice (the later definition would win)");
  if (findVar(gain, "design_sha256"))
    return refuse("design_sha256: expected after variables_sha256, in the design section");
  // A DILQRC's .m / .mat carries the design of every block (a cut file must not verify).
  if (r.format != "h")
    for (const char* sx : {"", "_h", "_v"})
      if (findVar(gain, std::string("K") + sx) && !findVar(design, std::string("A") + sx))
        return refuse(std::string("design section: missing (no A") + sx +
                      "; a DILQRC .m/.mat ends with the design of every block: a truncated "
                      "file, or one exported by an older tras — export it again)");
  if (!design.empty()) {
    if (r.format == "h") return refuse("unexpected variables after variables_sha256");
    const Variable& ds = design.back();
    if (ds.name != "design_sha256" || !ds.is_text)
      return refuse("design_sha256: expected as the last variable of the design section");
    const std::string dsum = variablesChecksum(design);
    if (ds.text != dsum)
      return refuse("design_sha256: mismatch: the file says " + ds.text +
                    ", its design variables hash to " + dsum + " (file modified after export?)");
  }
  if (r.format == "m") {
    // The code section must be the one the exporter writes for these blocks.
    std::vector<std::string> suffixes;
    for (const Variable& v : design)
      if (v.name == "A" || v.name == "A_h" || v.name == "A_v") suffixes.push_back(v.name.substr(1));
    const std::string text = util::readFile(path, "cannot read file");
    const std::size_t at = text.find(std::string("\n") + detail::kMCodeMarker);
    const std::string code = at == std::string::npos ? "" : text.substr(at + 1);
    if (code != detail::mCode(suffixes))
      return refuse("the code section (from '" + std::string(detail::kMCodeMarker) +
                    "') differs from the one the exporter writes (file modified after export?)");
  }
  for (const Variable& v : vars) {
    if (v.is_text) continue;
    if (static_cast<int>(v.values.size()) != v.rows * v.cols) return refuse(v.name + ": bad size");
    for (double d : v.values)
      if (!std::isfinite(d)) return refuse(v.name + ": expected finite values");
  }
  const Variable* ts = findVar(vars, "Ts");
  if (!ts || ts->is_text || ts->values.size() != 1 || !(ts->values[0] >= 1e-4) ||
      !(ts->values[0] <= 1))
    return refuse("Ts: expected a sample time in [1e-4, 1] s");
  if (expected_Ts > 0 && std::abs(ts->values[0] - expected_Ts) > 1e-12 * expected_Ts)
    return refuse("Ts: the file's sample time differs from the rig's");
  for (const char* sx : {"", "_h", "_v"}) {
    const Variable* lo_ = findVar(vars, std::string("u_min") + sx);
    const Variable* hi_ = findVar(vars, std::string("u_max") + sx);
    if (!lo_ || !hi_) continue;
    for (std::size_t i = 0; i < lo_->values.size() && i < hi_->values.size(); ++i)
      if (!(lo_->values[i] < hi_->values[i]) || lo_->values[i] < -1 || hi_->values[i] > 1)
        return refuse(std::string("u_min") + sx + ": expected -1 <= u_min < u_max <= 1");
  }
  // Stability from the file's own content (the design model it carries), as the JSON loader.
  for (const char* sx : {"", "_h", "_v"}) {
    const std::string x = sx;
    if (!findVar(vars, "K" + x)) continue;
    runtime::DilqrcBlock b;
    b.name = x.empty() ? "coupled" : x == "_h" ? "horizontal" : "vertical";
    for (const char* m : {"K", "Ke", "F", "Gu", "Gy", "Ad", "Bd", "Cd"})
      if (!findVar(vars, m + x) || findVar(vars, m + x)->is_text)
        return refuse(m + x + ": missing (every DILQRC export carries it)");
    const Variable &F = *findVar(vars, "F" + x), &Ke = *findVar(vars, "Ke" + x),
                   &Gy = *findVar(vars, "Gy" + x);
    b.nx = F.rows, b.nu = Ke.rows, b.ny = Gy.cols;
    auto shaped = [&](const char* m, int r, int c) {
      const Variable& v = *findVar(vars, m + x);
      return v.rows == r && v.cols == c ? v.values : std::vector<double>();
    };
    b.K = shaped("K", b.nu, b.nx), b.Ke = shaped("Ke", b.nu, b.nu), b.F = shaped("F", b.nx, b.nx);
    b.Gu = shaped("Gu", b.nx, b.nu), b.Gy = shaped("Gy", b.nx, b.ny);
    b.Ad = shaped("Ad", b.nx, b.nx), b.Bd = shaped("Bd", b.nx, b.nu),
    b.Cd = shaped("Cd", b.ny, b.nx);
    for (int i = 0; i < b.nu; ++i) b.tracked.push_back(i);
    b.Ts = ts->values[0];
    const double rho_f = runtime::spectralRadius(b.F, b.nx);
    if (!(rho_f < 1))
      return refuse("F" + x + ": the observer is unstable (spectral radius " + formatNumber(rho_f) +
                    ")");
    const double rho = runtime::closedLoopSpectralRadius(b);
    if (!(rho < 1))
      return refuse(b.name +
                    ": the closed loop recomputed from the file's design model (Ad, Bd, Cd) " +
                    "and gains is unstable (spectral radius " + formatNumber(rho) + " >= 1)");
  }
  const Variable* gain_name = findVar(vars, "gain_name");
  const Variable* gain_checksum = findVar(vars, "gain_checksum");
  if (!gain_name || !gain_checksum)
    return refuse("gain_name, gain_checksum: expected both (written by every export)");
  std::ostringstream o;
  o << r.format << " gain export " << gain_name->text << ": " << gain.size()
    << " variables, variables_sha256 ok, from gain file " << gain_checksum->text << "\n";
  if (!design.empty())
    o << "  design section: " << design.size() << " variables, design_sha256 ok"
      << (r.format == "m" ? ", code section as exported" : "") << "\n";
  // Cross-check against the JSON next to it, when present.
  const fs::path json = fs::path(path).replace_extension(".json");
  if (fs::exists(json)) {
    const runtime::LoadResult lr = runtime::loadGainFile(json.string(), lo);
    if (!lr.status.ok) return refuse("the gain file next to it is invalid: " + lr.status.message());
    const std::vector<Variable> ref = variables(lr.file, lr.file.checksum);
    if (variablesChecksum(ref) != actual || ref.size() != gain.size())
      return refuse("differs from the gain file " + json.string() + " next to it");
    o << "  identical to " << json.string() << "\n" << summaryOf(lr.file);
  }
  if (const Variable* f = findVar(vars, "gain_forced");
      f && !f->values.empty() && f->values[0] != 0)
    o << "  WARNING: exported with --force past failed safety checks\n";
  r.ok = true;
  r.summary = o.str();
  return r;
}

}  // namespace tras::exporter
