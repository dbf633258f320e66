#include "tuners/nlopt_tuner.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "tuners/detail.hpp"

namespace tras::tuners {

namespace {

struct Algo {
  const char* friendly;
  nlopt_algorithm id;
  bool local;  // a local method (starts at x0 with an initial step)
};

constexpr Algo kAlgos[] = {
    {"direct", NLOPT_GN_DIRECT, false},
    {"direct-l", NLOPT_GN_DIRECT_L, false},
    {"direct-l-rand", NLOPT_GN_DIRECT_L_RAND, false},
    {"crs2", NLOPT_GN_CRS2_LM, false},
    {"isres", NLOPT_GN_ISRES, false},
    {"esch", NLOPT_GN_ESCH, false},
    {"mlsl", NLOPT_G_MLSL_LDS, false},
    {"mlsl-rand", NLOPT_G_MLSL, false},
    {"neldermead", NLOPT_LN_NELDERMEAD, true},
    {"subplex", NLOPT_LN_SBPLX, true},
    {"bobyqa", NLOPT_LN_BOBYQA, true},
    {"cobyla", NLOPT_LN_COBYLA, true},
    {"praxis", NLOPT_LN_PRAXIS, true},
    {"auglag", NLOPT_AUGLAG, false},
};

constexpr struct {
  const char* alias;
  const char* friendly;
} kAliases[] = {{"nelder-mead", "neldermead"}, {"sbplx", "subplex"}, {"directl", "direct-l"}};

bool isMlsl(nlopt_algorithm a) {
  return a == NLOPT_G_MLSL_LDS || a == NLOPT_G_MLSL;
}

/// Algorithms around a local method (MLSL's searches, AUGLAG's subproblems).
bool takesLocal(nlopt_algorithm a) {
  return isMlsl(a) || a == NLOPT_AUGLAG;
}

bool takesConstraints(nlopt_algorithm a) {
  return a == NLOPT_LN_COBYLA || a == NLOPT_GN_ISRES || a == NLOPT_AUGLAG;
}

std::string nloptName(nlopt_algorithm a) {
  return detail::lower(nlopt_algorithm_to_string(a));
}

// Resolves one algorithm name (no "mlsl:" suffix handling); nullptr if unknown.
const Algo* find(std::string n) {
  n = detail::lower(n);
  if (n.rfind("nlopt:", 0) == 0) n = n.substr(6);
  if (n.rfind("nlopt_", 0) == 0) n = n.substr(6);
  for (const auto& a : kAliases)
    if (n == a.alias) n = a.friendly;
  for (const auto& a : kAlgos)
    if (n == a.friendly || n == nloptName(a.id)) return &a;
  return nullptr;
}

std::string validList() {
  std::string s;
  for (const auto& a : kAlgos)
    s += std::string(s.empty() ? "" : ", ") + a.friendly + " (" + nlopt_algorithm_to_string(a.id) +
         ")";
  return s + "; MLSL's and AUGLAG's local method as mlsl:<local>, auglag:<local>";
}

struct Resolved {
  const Algo* algo;
  const Algo* local;  // MLSL only
  std::string name;
};

Resolved resolve(const std::string& name) {
  std::string main = name, sub;
  const auto colon = detail::lower(name).rfind(':');
  if (colon != std::string::npos && detail::lower(name).substr(0, colon) != "nlopt") {
    main = name.substr(0, colon);
    sub = name.substr(colon + 1);
  }
  const Algo* a = find(main);
  if (!a) {
    std::string why = "unknown NLopt algorithm '" + name + "'";
    std::string up = detail::lower(main);
    if (up.rfind("nlopt", 0) == 0) up = up.substr(std::min<std::size_t>(6, up.size()));
    for (auto& c : up) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (static_cast<int>(nlopt_algorithm_from_string(up.c_str())) >= 0)
      why = "NLopt algorithm '" + name + "' is not supported (derivative-free only)";
    throw std::invalid_argument(why + "; valid algorithms: " + validList());
  }
  Resolved r{a, nullptr, a->friendly};
  if (takesLocal(a->id)) {
    r.local = find(sub.empty() ? "subplex" : sub);
    if (!r.local || !r.local->local)
      throw std::invalid_argument("unknown local NLopt algorithm '" + sub + "' for " + a->friendly +
                                  "; valid: neldermead, subplex, bobyqa, cobyla, praxis");
    if (!sub.empty()) r.name += std::string(":") + r.local->friendly;
  } else if (!sub.empty()) {
    throw std::invalid_argument("NLopt algorithm '" + name +
                                "': only mlsl and auglag take a ':<local>'");
  }
  return r;
}

struct OptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};
using OptPtr = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

struct Replay {
  nlopt_opt opt = nullptr;
  const std::vector<Point>* xs = nullptr;
  const std::vector<double>* fs = nullptr;
  const std::vector<double>* vs = nullptr;
  double penalty = 0.0;
  std::size_t next = 0;
  bool stopped = false, diverged = false, has_pending = false;
  Point pending;
};

double replayCallback(unsigned n, const double* x, double* /*grad*/, void* data) {
  auto& r = *static_cast<Replay*>(data);
  if (r.stopped) return r.penalty;
  const std::size_t k = r.next++;
  if (k < r.fs->size()) {
    if (!std::equal(x, x + n, (*r.xs)[k].begin())) {
      r.diverged = r.stopped = true;
      nlopt_force_stop(r.opt);
      return r.penalty;
    }
    return (*r.fs)[k];
  }
  r.pending.assign(x, x + n);
  r.has_pending = r.stopped = true;
  nlopt_force_stop(r.opt);
  return r.penalty;
}

/// The violation told for x: NLopt evaluates the objective first, so x is normally the point
/// the objective callback saw last; the pending point (not yet told) counts as feasible.
double constraintCallback(unsigned n, const double* x, double* /*grad*/, void* data) {
  const auto& r = *static_cast<const Replay*>(data);
  const auto same = [&](std::size_t k) { return std::equal(x, x + n, (*r.xs)[k].begin()); };
  if (r.next > 0 && r.next - 1 < r.vs->size() && same(r.next - 1)) return (*r.vs)[r.next - 1];
  for (std::size_t k = std::min(r.next, r.vs->size()); k-- > 0;)
    if (same(k)) return (*r.vs)[k];
  return 0.0;
}

}  // namespace

std::vector<std::string> NloptTuner::algorithms() {
  std::vector<std::string> v;
  for (const auto& a : kAlgos) v.push_back(a.friendly);
  v.push_back("mlsl:<local>");
  v.push_back("auglag:<local>");
  return v;
}

bool NloptTuner::isAlgorithm(const std::string& name) {
  try {
    resolve(name);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

bool NloptTuner::isLocalAlgorithm(const std::string& name) {
  const Algo* a = find(name);
  return a && a->local;
}

NloptTuner::NloptTuner(const std::string& algorithm, const Box& box, const Settings& settings)
    : Tuner(box, settings.budget), seed_(settings.seed) {
  const Resolved r = resolve(algorithm);
  name_ = r.name;
  algorithm_ = r.algo->id;
  local_ = r.local ? static_cast<int>(r.local->id) : -1;
  uses_step_ = r.algo->local || r.local;
  constrained_ = settings.constrained && takesConstraints(r.algo->id);

  detail::OptionReader opt(name_, settings.options);
  const double inf = std::numeric_limits<double>::infinity();
  const double step = opt.get("step", 0.1, 1e-12, 1.0);
  xtol_rel_ = opt.get("xtol_rel", 1e-8, 0.0, inf);
  ftol_rel_ = opt.get("ftol_rel", 0.0, 0.0, inf);
  ftol_abs_ = opt.get("ftol_abs", 0.0, 0.0, inf);
  has_stopval_ = opt.has("stopval");
  stopval_ = opt.get("stopval", -inf);
  population_ = static_cast<unsigned>(opt.count("population", 0, 0, 1000000));
  local_xtol_rel_ = opt.get("local_xtol_rel", 1e-6, 0.0, inf);
  penalty_ = opt.get("penalty", 1e30, -1e300, 1e300);
  x0_ = box.centre();
  if (opt.flag("random_start", false)) {
    // A start drawn from the seed (the seed otherwise only reaches NLopt's own generator, so
    // local methods would start at the centre for every seed). Explicit x0.* still win.
    detail::Rng rng(seed_ ^ 0x5eedu);
    for (std::size_t i = 0; i < box.dim(); ++i)
      x0_[i] = rng.uniform(box.lower()[i], box.upper()[i]);
  }
  for (const auto& [key, v] : opt.prefixed("x0.", "x0.<index|name>")) {
    std::size_t i = box.index(key);
    if (i == box.dim()) {
      const bool digits = !key.empty() && std::all_of(key.begin(), key.end(),
                                                      [](char c) { return c >= '0' && c <= '9'; });
      i = digits && key.size() < 9 ? std::stoul(key) : box.dim();
    }
    if (i >= box.dim())
      opt.fail("x0." + key, "names no parameter (give an index 0.." +
                                std::to_string(box.dim() - 1) + " or a parameter name)");
    if (!(v >= box.lower()[i] && v <= box.upper()[i]))
      opt.fail("x0." + key, "= " + detail::fmt(v) + " lies outside [" +
                                detail::fmt(box.lower()[i]) + ", " + detail::fmt(box.upper()[i]) +
                                "]");
    x0_[i] = v;
  }
  opt.finish();
  step_.resize(box.dim());
  for (std::size_t i = 0; i < box.dim(); ++i) step_[i] = step * box.range(i);
  run();
}

std::vector<Point> NloptTuner::propose(std::size_t /*limit*/) {
  if (finished_) return {};
  return {next_};
}

void NloptTuner::observe(const std::vector<Point>& /*batch*/, const std::vector<double>& costs,
                         const std::vector<double>& violations) {
  xs_.push_back(next_);
  fs_.push_back(std::isfinite(costs.front()) ? costs.front() : penalty_);
  vs_.push_back(std::isfinite(violations.front()) ? violations.front() : std::abs(penalty_));
  if (fs_.size() >= budget()) {
    finished_ = true;
    return;
  }
  run();
}

void NloptTuner::run() {
  const auto n = static_cast<unsigned>(box().dim());
  const auto alg = static_cast<nlopt_algorithm>(algorithm_);
  OptPtr o(nlopt_create(alg, n));
  if (!o) throw std::runtime_error(name_ + ": nlopt_create failed");
  Replay rp;
  rp.opt = o.get();
  rp.xs = &xs_;
  rp.fs = &fs_;
  rp.vs = &vs_;
  rp.penalty = penalty_;
  nlopt_set_lower_bounds(o.get(), box().lower().data());
  nlopt_set_upper_bounds(o.get(), box().upper().data());
  nlopt_set_min_objective(o.get(), replayCallback, &rp);
  if (constrained_) nlopt_add_inequality_constraint(o.get(), constraintCallback, &rp, 0.0);
  nlopt_set_maxeval(o.get(), static_cast<int>(std::min<std::size_t>(budget(), INT_MAX)));
  nlopt_set_xtol_rel(o.get(), xtol_rel_);
  nlopt_set_ftol_rel(o.get(), ftol_rel_);
  nlopt_set_ftol_abs(o.get(), ftol_abs_);
  if (has_stopval_) nlopt_set_stopval(o.get(), stopval_);
  if (population_ > 0) nlopt_set_population(o.get(), population_);
  if (uses_step_) nlopt_set_initial_step(o.get(), step_.data());
  if (local_ >= 0) {
    OptPtr l(nlopt_create(static_cast<nlopt_algorithm>(local_), n));
    if (!l) throw std::runtime_error(name_ + ": nlopt_create failed (local)");
    nlopt_set_xtol_rel(l.get(), local_xtol_rel_);
    nlopt_set_initial_step(l.get(), step_.data());
    nlopt_set_local_optimizer(o.get(), l.get());  // copies
  }
  Point x = x0_;
  double f = 0.0;
  nlopt_srand(static_cast<unsigned long>(seed_));
  const nlopt_result res = nlopt_optimize(o.get(), x.data(), &f);
  result_ = res;
  if (rp.diverged)
    throw std::logic_error(name_ + ": NLopt replay diverged after " + std::to_string(rp.next - 1) +
                           " evaluations (NLopt run not deterministic)");
  if (rp.has_pending) {
    next_ = std::move(rp.pending);
    finished_ = false;
    return;
  }
  finished_ = true;
  if (xs_.empty() && res < 0) {
    const char* msg = nlopt_get_errmsg(o.get());
    throw std::invalid_argument(name_ + ": NLopt refused the problem (" +
                                nlopt_result_to_string(res) + (msg ? std::string(": ") + msg : "") +
                                ")");
  }
}

}  // namespace tras::tuners
