// Gain files (JSON, format "tras-gains", schema_version 1): loading and validation for the rig.
// The schema is documented in src/export/SCHEMA.md. Standard library only. Loading allocates
// (init time); the controller step (dilqrc.hpp, ccpidc.hpp) does not.
//
// parseGainFile() checks, in this order: well-formed strict JSON; format and schema_version;
// the SHA-256 checksum over the canonical serialisation (json.hpp) without the "checksum"
// member; then the content: every required field present with the expected type, unit and
// dimensions; every gain a finite number within both the file's [min, max] and this loader's
// hard bounds; saturation limits inside [−1, 1] with u_min < u_max and the trim input between
// them; one sample time everywhere, equal to the rig's when one is given; the file's safety
// verdict (passed, or forced); stable stored sampled closed loops and observers (|z| < 1,
// unless LoadOptions::accept_unstable); the runtime structs are built and must be valid();
// finally, per DILQRC block, the closed loop of the block's own design model (Ad, Bd, Cd) and
// its observer/controller/integrator update is recomputed from the file's content and must have
// spectral radius < 1 (and < safety.max_spectral_radius unless forced): the stored analysis is
// never trusted. Any failure: a Status naming the field and the reason,
// and nothing is returned or written to the caller's gains (extract() assigns only on success).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/ccpidc.hpp"
#include "runtime/dilqrc.hpp"
#include "runtime/json.hpp"

namespace tras::runtime {

inline constexpr const char* kGainFormat = "tras-gains";
inline constexpr int kGainSchemaVersion = 1;
inline constexpr const char* kChecksumAlgorithm = "sha256-canonical-json-v1";

/// Outcome of a load step: ok, or the field (dotted path) and the reason.
struct Status {
  bool ok = true;
  std::string field, reason;
  std::string message() const {
    return ok ? "ok" : (field.empty() ? reason : field + ": " + reason);
  }
  static Status fail(std::string f, std::string r) { return {false, std::move(f), std::move(r)}; }
};

/// One DILQRC block as stored (row-major matrices); sizes nx, nu, ny.
struct DilqrcBlock {
  std::string name;  ///< "horizontal", "vertical" or "coupled"
  int nx = 0, nu = 0, ny = 0;
  std::vector<double> K, Ke, F, Gu, Gy;  ///< nu×nx, nu×nu, nx×nx, nx×nu, nx×ny
  std::vector<double> u0, y0, x0, u_min, u_max;
  std::vector<int> tracked;
  double Kb = 1.0, Ts = 0.0;
  // clang-format off
  std::vector<double> Ad, Bd, Cd;  ///< design model sampled at Ts: nx_p×nx_p, nx_p×nu, ny×nx_p (row-major)
  // clang-format on
};

/// Spectral radius of the block's linear, unsaturated closed loop on its own design model
/// (Ad, Bd, Cd) with its observer, controller and integrator update (the C runtime's
/// tras_dilqrc_closed_loop; state [x; x_a; x̂], 2 nx + nu). NaN if it cannot be computed.
double closedLoopSpectralRadius(const DilqrcBlock& b);
/// Spectral radius of a row-major n×n matrix (n ≤ 16; the C runtime's eigenvalue routine).
double spectralRadius(const std::vector<double>& a, int n);

/// A validated gain file.
struct GainFile {
  int schema_version = 0;
  std::string name, description;
  std::string controller;  ///< "dilqrc" | "ccpidc"
  std::string structure;   ///< dilqrc: "decoupled" | "coupled"; ccpidc: "cross_coupled"
  double Ts = 0.0;
  std::vector<DilqrcBlock> blocks;  ///< dilqrc: horizontal, vertical; or one "coupled"
  CcpidcGains ccpidc;               ///< ccpidc only
  bool forced = false;              ///< exported with --force past the safety checks
  std::string checksum;             ///< hex SHA-256
  json::Value document;             ///< the whole parsed file (analysis, provenance, ...)
};

struct LoadOptions {
  double expected_Ts = 0.0;  ///< > 0: the file's sample time must equal it (relative 1e-12)
  /// An unstable observer (F) or stored sampled closed loop is refused, even in a file exported
  /// with --force (which only overrides the margin thresholds), unless this is set.
  bool accept_unstable = false;
};

struct LoadResult {
  Status status;
  GainFile file;  ///< meaningful only when status.ok
};

/// Validates gain-file text (see the file comment).
LoadResult parseGainFile(std::string_view text, const LoadOptions& o = {});
/// Reads and validates a file; an unreadable file is a Status naming the path.
LoadResult loadGainFile(const std::string& path, const LoadOptions& o = {});

/// The checksum of a parsed document: SHA-256 (hex) of canonical(doc without "checksum").
std::string gainChecksum(const json::Value& doc);

/// Typed gains of a decoupled DILQRC (NYH/NYV measured outputs per plane).
template <int NYH, int NYV>
struct DecoupledDilqrcGains {
  DilqrcGains<3, 1, NYH> h;
  DilqrcGains<3, 1, NYV> v;
};

/// Copies a block into the runtime struct; sizes must match. Writes `out` only on success.
/// `where` names the block in errors (e.g. "blocks[1]").
template <int NX, int NU, int NY>
Status toGains(const DilqrcBlock& b, DilqrcGains<NX, NU, NY>& out, const std::string& where) {
  if (b.nx != NX || b.nu != NU || b.ny != NY)
    return Status::fail(where + " (" + b.name + ")",
                        "expected nx, nu, ny = " + std::to_string(NX) + ", " + std::to_string(NU) +
                            ", " + std::to_string(NY) + ", got " + std::to_string(b.nx) + ", " +
                            std::to_string(b.nu) + ", " + std::to_string(b.ny));
  DilqrcGains<NX, NU, NY> g;
  for (std::size_t i = 0; i < static_cast<std::size_t>(NU); ++i) {
    for (std::size_t j = 0; j < static_cast<std::size_t>(NX); ++j) g.K[i][j] = b.K[i * NX + j];
    for (std::size_t j = 0; j < static_cast<std::size_t>(NU); ++j) g.Ke[i][j] = b.Ke[i * NU + j];
    g.u0[i] = b.u0[i], g.u_min[i] = b.u_min[i], g.u_max[i] = b.u_max[i];
    g.tracked[i] = b.tracked[i];
  }
  for (std::size_t i = 0; i < static_cast<std::size_t>(NX); ++i) {
    for (std::size_t j = 0; j < static_cast<std::size_t>(NX); ++j) g.F[i][j] = b.F[i * NX + j];
    for (std::size_t j = 0; j < static_cast<std::size_t>(NU); ++j) g.Gu[i][j] = b.Gu[i * NU + j];
    for (std::size_t j = 0; j < static_cast<std::size_t>(NY); ++j) g.Gy[i][j] = b.Gy[i * NY + j];
    g.x0[i] = b.x0[i];
  }
  for (std::size_t j = 0; j < static_cast<std::size_t>(NY); ++j) g.y0[j] = b.y0[j];
  g.Kb = b.Kb;
  g.Ts = b.Ts;
  if (!g.valid() || !Dilqrc<NX, NU, NY>(g).valid())
    return Status::fail(where + " (" + b.name + ")",
                        "gains rejected by the runtime step (DilqrcGains::valid)");
  out = g;
  return {};
}

/// Decoupled DILQRC gains from a loaded file; `out` is written only on success.
template <int NYH, int NYV>
Status extract(const GainFile& f, DecoupledDilqrcGains<NYH, NYV>& out) {
  if (f.controller != "dilqrc" || f.structure != "decoupled" || f.blocks.size() != 2)
    return Status::fail(
        "structure", "expected a decoupled DILQRC file, got " + f.controller + " / " + f.structure);
  DecoupledDilqrcGains<NYH, NYV> g;
  if (Status s = toGains(f.blocks[0], g.h, "blocks[0]"); !s.ok) return s;
  if (Status s = toGains(f.blocks[1], g.v, "blocks[1]"); !s.ok) return s;
  out = g;
  return {};
}

/// Coupled DILQRC gains (NY = 2 or 4); `out` is written only on success.
template <int NY>
Status extract(const GainFile& f, DilqrcGains<6, 2, NY>& out) {
  if (f.controller != "dilqrc" || f.structure != "coupled" || f.blocks.size() != 1)
    return Status::fail(
        "structure", "expected a coupled DILQRC file, got " + f.controller + " / " + f.structure);
  return toGains(f.blocks[0], out, "blocks[0]");
}

/// CCPIDC gains; `out` is written only on success.
Status extract(const GainFile& f, CcpidcGains& out);

/// Loads, validates and extracts in one go: `target` (DecoupledDilqrcGains, DilqrcGains<6,2,NY>
/// or CcpidcGains) is assigned only if every check passes; otherwise it is left untouched.
template <class Target>
Status loadInto(const std::string& path, Target& target, const LoadOptions& o = {}) {
  const LoadResult r = loadGainFile(path, o);
  if (!r.status.ok) return r.status;
  Status s = extract(r.file, target);
  if (!s.ok) s.field = path + ": " + s.field;  // as loadGainFile's own messages
  return s;
}

}  // namespace tras::runtime
