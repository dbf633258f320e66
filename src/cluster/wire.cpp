#include "cluster/wire.hpp"

#include <Eigen/Dense>
#include <complex>
#include <stdexcept>

namespace tras::cluster {
namespace {

// Every field of these structs travels below; a new field changes the size and stops the build
// here until it is written and read too (checked where the layout is known: libstdc++, LP64).
#if defined(__GLIBCXX__) && defined(__LP64__)
static_assert(sizeof(control::ObserverSpec) == 80, "ObserverSpec changed: update cluster/wire");
static_assert(sizeof(control::PlaneDesignSpec) == 264, "PlaneDesignSpec changed: cluster/wire");
static_assert(sizeof(engine::PlaneTrim) == 48, "PlaneTrim changed: update cluster/wire");
static_assert(sizeof(engine::PlaneSpec) == 368, "PlaneSpec changed: update cluster/wire");
static_assert(sizeof(control::CoupledDesignSpec) == 240, "CoupledDesignSpec: cluster/wire");
static_assert(sizeof(engine::CoupledTrim) == 48, "CoupledTrim changed: update cluster/wire");
static_assert(sizeof(engine::CoupledSpec) == 336, "CoupledSpec changed: update cluster/wire");
static_assert(sizeof(engine::ControllerSpec) == 608, "ControllerSpec changed: cluster/wire");
static_assert(sizeof(engine::ScenarioScore) == 200, "ScenarioScore changed: cluster/wire");
#endif
static_assert(std::is_trivially_copyable_v<engine::PlaneRuntime>);
static_assert(std::is_trivially_copyable_v<engine::CoupledRuntime>);
static_assert(std::is_trivially_copyable_v<runtime::CcpidcGains>);
static_assert(std::is_trivially_copyable_v<engine::PlaneSummary>);
static_assert(std::is_trivially_copyable_v<engine::RequirementScore>);

template <class M>
void mat(Writer& w, const M& m) {
  w.pod<std::int64_t>(m.rows());
  w.pod<std::int64_t>(m.cols());
  w.raw(m.data(), sizeof(typename M::Scalar) * static_cast<std::size_t>(m.size()));
}
template <class M>
void mat(Reader& r, M& m) {
  const auto rows = r.pod<std::int64_t>(), cols = r.pod<std::int64_t>();
  if (rows < 0 || cols < 0 || rows > 1 << 20 || cols > 1 << 20)
    throw std::runtime_error("cluster message: bad matrix size");
  if constexpr (M::SizeAtCompileTime != Eigen::Dynamic)
    if (rows != M::RowsAtCompileTime || cols != M::ColsAtCompileTime)
      throw std::runtime_error("cluster message: bad fixed matrix size");
  m.resize(rows, cols);
  r.raw(m.data(), sizeof(typename M::Scalar) * static_cast<std::size_t>(m.size()));
}

void write(Writer& w, const control::ObserverSpec& o) {
  w.pod(o.kind), w.pod(o.factor);
  mat(w, o.poles), mat(w, o.Qn), mat(w, o.Rn);
}
void read(Reader& r, control::ObserverSpec& o) {
  o.kind = r.pod<control::ObserverSpec::Kind>(), o.factor = r.pod<double>();
  mat(r, o.poles), mat(r, o.Qn), mat(r, o.Rn);
}

void write(Writer& w, const engine::PlaneSpec& p) {
  w.str(p.key);
  const control::PlaneDesignSpec& d = p.design;
  w.str(d.plane);
  mat(w, d.A), mat(w, d.B), mat(w, d.C), mat(w, d.D), mat(w, d.Q);
  w.pod(d.R), w.pod(d.integral), w.pod(d.q_i);
  write(w, d.observer);
  w.pod(d.Ts);
  mat(w, p.trim.x0), w.pod(p.trim.u0);
  mat(w, p.trim.y0);
  w.pod(p.runtime);
}
void read(Reader& r, engine::PlaneSpec& p) {
  p.key = r.str();
  control::PlaneDesignSpec& d = p.design;
  d.plane = r.str();
  mat(r, d.A), mat(r, d.B), mat(r, d.C), mat(r, d.D), mat(r, d.Q);
  d.R = r.pod<double>(), d.integral = r.pod<control::IntegralWeight>(), d.q_i = r.pod<double>();
  read(r, d.observer);
  d.Ts = r.pod<double>();
  mat(r, p.trim.x0), p.trim.u0 = r.pod<double>();
  mat(r, p.trim.y0);
  p.runtime = r.pod<engine::PlaneRuntime>();
}

void write(Writer& w, const engine::CoupledSpec& c) {
  const control::CoupledDesignSpec& d = c.design;
  mat(w, d.A), mat(w, d.B), mat(w, d.C), mat(w, d.Q), mat(w, d.R);
  w.pod(d.integral), mat(w, d.q_i);
  write(w, d.observer);
  w.pod(d.Ts), w.pod(d.scale);
  mat(w, c.trim.x0);
  mat(w, c.trim.u0);
  mat(w, c.trim.y0);
  w.pod(c.runtime);
}
void read(Reader& r, engine::CoupledSpec& c) {
  control::CoupledDesignSpec& d = c.design;
  mat(r, d.A), mat(r, d.B), mat(r, d.C), mat(r, d.Q), mat(r, d.R);
  d.integral = r.pod<control::IntegralWeight>(), mat(r, d.q_i);
  read(r, d.observer);
  d.Ts = r.pod<double>(), d.scale = r.pod<bool>();
  mat(r, c.trim.x0);
  mat(r, c.trim.u0);
  mat(r, c.trim.y0);
  c.runtime = r.pod<engine::CoupledRuntime>();
}

}  // namespace

void Writer::raw(const void* p, std::size_t n) {
  const char* c = static_cast<const char*>(p);
  buf_.insert(buf_.end(), c, c + n);
}

void Writer::str(const std::string& s) {
  pod<std::uint64_t>(s.size());
  raw(s.data(), s.size());
}

void Reader::raw(void* p, std::size_t n) {
  if (static_cast<std::size_t>(end_ - p_) < n)
    throw std::runtime_error("cluster message: truncated");
  if (n) std::memcpy(p, p_, n);
  p_ += n;
}

std::string Reader::str() {
  const auto n = pod<std::uint64_t>();
  if (n > static_cast<std::uint64_t>(end_ - p_))
    throw std::runtime_error("cluster message: truncated");
  std::string s(p_, n);
  p_ += n;
  return s;
}

void write(Writer& w, const engine::ControllerSpec& c) {
  w.pod(c.kind), w.pod(c.Ts);
  w.pod<std::uint64_t>(c.planes.size());
  for (const auto& p : c.planes) write(w, p);
  w.pod<bool>(c.coupled.has_value());
  if (c.coupled) write(w, *c.coupled);
  w.pod(c.ccpidc);
}

engine::ControllerSpec readControllerSpec(Reader& r) {
  engine::ControllerSpec c;
  c.kind = r.pod<engine::ControllerSpec::Kind>(), c.Ts = r.pod<double>();
  const auto n = r.pod<std::uint64_t>();
  if (n > 16) throw std::runtime_error("cluster message: bad plane count");
  c.planes.resize(n);
  for (auto& p : c.planes) read(r, p);
  if (r.pod<bool>()) read(r, c.coupled.emplace());
  c.ccpidc = r.pod<runtime::CcpidcGains>();
  return c;
}

void write(Writer& w, const engine::ScenarioScore& s) {
  w.pod(s.status);
  w.str(s.failure);
  w.pod(s.horizontal), w.pod(s.vertical), w.pod(s.cost), w.pod(s.requirements);
}

engine::ScenarioScore readScenarioScore(Reader& r) {
  engine::ScenarioScore s;
  s.status = r.pod<engine::CandidateStatus>();
  s.failure = r.str();
  s.horizontal = r.pod<engine::PlaneSummary>(), s.vertical = r.pod<engine::PlaneSummary>();
  s.cost = r.pod<double>(), s.requirements = r.pod<engine::RequirementScore>();
  return s;
}

void write(Writer& w, const engine::BatchSlice& s) {
  w.pod<std::uint64_t>(s.runs.size());
  for (const auto& run : s.runs) write(w, run);
  w.pod<std::uint64_t>(s.loops.size());
  for (const auto& l : s.loops) w.pod(l);
}

engine::BatchSlice readBatchSlice(Reader& r, std::size_t begin, std::size_t end) {
  engine::BatchSlice s;
  s.begin = begin, s.end = end;
  const auto n = r.pod<std::uint64_t>();
  if (n != end - begin) throw std::runtime_error("cluster message: wrong number of runs");
  s.runs.reserve(n);
  for (std::uint64_t k = 0; k < n; ++k) s.runs.push_back(readScenarioScore(r));
  const auto m = r.pod<std::uint64_t>();
  if (m > n) throw std::runtime_error("cluster message: bad loop count");
  for (std::uint64_t k = 0; k < m; ++k) s.loops.push_back(r.pod<engine::RequirementScore>());
  return s;
}

}  // namespace tras::cluster
