#include "results/manifest.hpp"

#include <algorithm>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "results/json_util.hpp"
#include "results/names.hpp"
#include "runtime/sha256.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/file.hpp"
#include "util/time.hpp"

#ifndef TRAS_VERSION
#define TRAS_VERSION "0"
#endif

namespace tras::results {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr std::pair<RunKind, const char*> kKinds[] = {
    {RunKind::SimulateOpenLoop, "simulate-open-loop"},
    {RunKind::SimulateClosedLoop, "simulate-closed-loop"},
    {RunKind::Tune, "tune"},
    {RunKind::Analyze, "analyze"},
    {RunKind::Identify, "identify"},
    {RunKind::Compare, "compare"},
    {RunKind::Rig, "rig"},
    {RunKind::Plant, "plant"}};

std::string utcIso() {
  return util::isoUtc();
}

bool isReportOutput(const fs::path& rel) {
  const std::string first = rel.begin()->string();
  return first == file::kReportMd || first == file::kReportHtml || first == file::kDashboardHtml ||
         first == file::kFigures || first == file::kManifest;
}

void listFiles(const fs::path& dir, Manifest& m) {
  m.files.clear(), m.runs.clear();
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const fs::path rel = fs::relative(it->path(), dir, ec);
    // Hidden entries are the run's lock and writers' temporaries, not run files.
    if (it->path().filename().string().front() == '.') {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (isReportOutput(rel)) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_directory()) {
      if (fs::exists(it->path() / file::kManifest)) {
        m.runs.push_back(rel.generic_string());
        it.disable_recursion_pending();
      }
    } else if (it->is_regular_file()) {
      m.files.push_back(rel.generic_string());
    }
  }
  std::sort(m.files.begin(), m.files.end());
  std::sort(m.runs.begin(), m.runs.end());
}

std::string text(const fs::path& file) {
  return util::readFile(file.string());
}

template <class T>
T field(const json& j, const char* key, const std::string& file) {
  if (!j.contains(key)) throw InputError(file, key, "expected this key in the manifest");
  try {
    return j.at(key).get<T>();
  } catch (const json::exception& e) {
    throw InputError(file, key, std::string("expected another type (") + e.what() + ")");
  }
}
}  // namespace

const char* kindName(RunKind k) {
  for (const auto& [kind, name] : kKinds)
    if (kind == k) return name;
  return "";
}

std::optional<RunKind> parseKind(const std::string& name) {
  for (const auto& [kind, n] : kKinds)
    if (name == n) return kind;
  return std::nullopt;
}

InputFile hashInput(const std::string& role, const std::string& path) {
  return {role, path, runtime::sha256_hex(text(path)), ""};
}

std::vector<InputFile> recordInputs(const std::vector<std::pair<std::string, std::string>>& inputs,
                                    const std::filesystem::path& dir) {
  std::vector<InputFile> in;
  for (const auto& [role, path] : inputs) {
    in.push_back(hashInput(role, path));
    in.back().copy = copyInput(path, dir);
  }
  return in;
}

Manifest newManifest(RunKind kind, const std::string& name, std::vector<InputFile> inputs) {
  Manifest m;
  m.format = std::string(kRunFormat);
  m.kind = kind;
  m.tool_version = "tras-workbench " TRAS_VERSION;
  m.created_utc = utcIso();
  m.name = name;
  m.inputs = std::move(inputs);
  return m;
}

void writeManifest(const fs::path& dir, Manifest m) {
  listFiles(dir, m);
  json in = json::array();
  for (const auto& i : m.inputs)
    in.push_back({{"role", i.role}, {"path", i.path}, {"sha256", i.sha256}, {"copy", i.copy}});
  const json j = {{"format", m.format},
                  {"kind", kindName(m.kind)},
                  {"tool_version", m.tool_version},
                  {"created_utc", m.created_utc},
                  {"name", m.name},
                  {"controller_kind", m.controller_kind},
                  {"campaign_copy", m.campaign_copy},
                  {"parts", m.parts},
                  {"inputs", in},
                  {"files", m.files},
                  {"runs", m.runs}};
  const fs::path p = dir / file::kManifest;
  util::writeFileAtomic(p, j.dump(2) + "\n");
}

bool hasManifest(const fs::path& dir) {
  return fs::is_regular_file(dir / file::kManifest);
}

Manifest readManifest(const fs::path& dir) {
  const fs::path p = dir / file::kManifest;
  const std::string f = p.string();
  json j;
  try {
    j = json::parse(text(p));
  } catch (const json::exception& e) {
    throw InputError(f, "", std::string("expected JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(f, "", "expected a JSON object");
  Manifest m;
  m.format = field<std::string>(j, "format", f);
  if (m.format != kRunFormat)
    throw InputError(f, "format", "expected " + std::string(kRunFormat) + ", got " + m.format);
  const std::string kind = field<std::string>(j, "kind", f);
  const auto k = parseKind(kind);
  if (!k) throw InputError(f, "kind", "expected a known run kind, got '" + kind + "'");
  m.kind = *k;
  m.tool_version = field<std::string>(j, "tool_version", f);
  m.created_utc = field<std::string>(j, "created_utc", f);
  m.name = field<std::string>(j, "name", f);
  m.controller_kind = field<std::string>(j, "controller_kind", f);
  m.campaign_copy = field<std::string>(j, "campaign_copy", f);
  m.parts = field<std::vector<std::string>>(j, "parts", f);
  m.files = field<std::vector<std::string>>(j, "files", f);
  m.runs = field<std::vector<std::string>>(j, "runs", f);
  for (const json& i : field<json>(j, "inputs", f))
    m.inputs.push_back({field<std::string>(i, "role", f), field<std::string>(i, "path", f),
                        field<std::string>(i, "sha256", f), field<std::string>(i, "copy", f)});
  return m;
}

void extendManifest(const fs::path& dir, const std::vector<std::string>& parts,
                    const std::vector<InputFile>& inputs) {
  Manifest m = readManifest(dir);
  for (const auto& p : parts)
    if (std::find(m.parts.begin(), m.parts.end(), p) == m.parts.end()) m.parts.push_back(p);
  for (const auto& i : inputs) {
    const bool have = std::any_of(m.inputs.begin(), m.inputs.end(), [&](const InputFile& o) {
      return o.path == i.path && o.role == i.role;
    });
    if (!have) m.inputs.push_back(i);
  }
  writeManifest(dir, m);
}

}  // namespace tras::results
