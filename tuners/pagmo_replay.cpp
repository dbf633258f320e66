#include "tuners/pagmo_replay.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include "tuners/detail.hpp"
#include "tuners/pagmo_module.hpp"

namespace tras::tuners::detail {

namespace {

/// The module's entry point, loaded once (pagmo_module.hpp names the places tried).
PagmoRunFn loadModule() {
  static std::mutex mu;
  static PagmoRunFn fn = nullptr;
  const std::lock_guard<std::mutex> lock(mu);
  if (fn) return fn;
  std::vector<std::string> tried;
  if (const char* env = std::getenv("TRAS_PAGMO_MODULE")) tried.emplace_back(env);
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    tried.push_back((exe.parent_path() / TRAS_PAGMO_MODULE_NAME).string());
    tried.push_back((exe.parent_path() / ".." / "lib" / "tras" / TRAS_PAGMO_MODULE_NAME).string());
  }
  tried.emplace_back(TRAS_PAGMO_MODULE_BUILD);
  std::string why;
  for (const std::string& path : tried) {
    if (::access(path.c_str(), R_OK) != 0) continue;
    void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      why += std::string("; ") + ::dlerror();
      continue;
    }
    if (void* sym = ::dlsym(h, kPagmoRunSymbol)) {
      fn = reinterpret_cast<PagmoRunFn>(sym);
      return fn;
    }
    why += "; " + path + ": no " + kPagmoRunSymbol;
  }
  std::string list;
  for (const std::string& t : tried) list += (list.empty() ? "" : ", ") + t;
  throw std::runtime_error("the pagmo tuners' module (" TRAS_PAGMO_MODULE_NAME
                           ") could not be loaded; tried " +
                           list + why);
}

unsigned fold(std::uint64_t s) {
  return static_cast<unsigned>(s ^ (s >> 32));
}

/// Options per algorithm: name → default (validated by OptionReader, ranges where pagmo has
/// them; pagmo checks the rest and its message is passed on).
struct OptionSpec {
  const char* key;
  double fallback, lo, hi;
};
const std::map<std::string, std::vector<OptionSpec>>& optionSpecs() {
  constexpr double inf = 1e300;
  static const std::map<std::string, std::vector<OptionSpec>> specs = {
      {"cmaes",
       {{"sigma0", 0.5, 1e-12, 1},
        {"cc", -1, -1, 1},
        {"cs", -1, -1, 1},
        {"c1", -1, -1, 1},
        {"cmu", -1, -1, 1},
        {"ftol", 1e-6, 0, inf},
        {"xtol", 1e-6, 0, inf}}},
      {"xnes",
       {{"sigma0", -1, -1, 1},
        {"eta_mu", -1, -1, 1},
        {"eta_sigma", -1, -1, 1},
        {"eta_b", -1, -1, 1},
        {"ftol", 1e-6, 0, inf},
        {"xtol", 1e-6, 0, inf}}},
      {"de",
       {{"F", 0.8, 0, 1},
        {"CR", 0.9, 0, 1},
        {"variant", 2, 1, 10},
        {"ftol", 1e-6, 0, inf},
        {"xtol", 1e-6, 0, inf}}},
      {"sade",
       {{"variant", 2, 1, 18},
        {"variant_adptv", 1, 1, 2},
        {"ftol", 1e-6, 0, inf},
        {"xtol", 1e-6, 0, inf}}},
      {"de1220", {{"variant_adptv", 1, 1, 2}, {"ftol", 1e-6, 0, inf}, {"xtol", 1e-6, 0, inf}}},
      {"pso_gen",
       {{"omega", 0.7298, 0, 1},
        {"eta1", 2.05, 0, 4},
        {"eta2", 2.05, 0, 4},
        {"max_vel", 0.5, 0, 1},
        {"variant", 5, 1, 6},
        {"neighb_type", 2, 1, 4},
        {"neighb_param", 4, 1, 1e6}}},
      {"sga",
       {{"cr", 0.9, 0, 1},
        {"eta_c", 1, 1, 100},
        {"m", 0.02, 0, 1},
        {"param_m", 1, 0, 100},
        {"param_s", 2, 1, 1e6}}},
      {"nsga2",
       {{"cr", 0.95, 0, 1}, {"eta_c", 10, 1, 100}, {"m", 0.01, 0, 1}, {"eta_m", 50, 1, 100}}},
      {"moead",
       {{"neighbours", 20, 2, 1e6},
        {"CR", 1, 0, 1},
        {"F", 0.5, 0, 1},
        {"eta_m", 20, 0, 100},
        {"realb", 0.9, 0, 1},
        {"limit", 2, 1, 1e6},
        {"preserve_diversity", 1, 0, 1}}},
  };
  return specs;
}

bool whole(const OptionSpec& s) {
  const std::string k = s.key;
  return k == "variant" || k == "variant_adptv" || k == "neighb_type" || k == "neighb_param" ||
         k == "param_s" || k == "neighbours" || k == "limit" || k == "preserve_diversity";
}

}  // namespace

const std::vector<std::string>& pagmoSingleAlgorithms() {
  // Not here: pagmo's gwo, pso, bee_colony, sea, ... read fitness values of a generation while
  // breeding it (the replay check refuses them).
  static const std::vector<std::string> v = {"cmaes",  "xnes",    "de", "sade",
                                             "de1220", "pso_gen", "sga"};
  return v;
}

const std::vector<std::string>& pagmoMultiAlgorithms() {
  static const std::vector<std::string> v = {"nsga2", "moead"};
  return v;
}

double pagmoFitness(double cost, double violation, double penalty) {
  if (!std::isfinite(cost) || !(violation < std::numeric_limits<double>::infinity()))
    return 2 * penalty;
  if (violation > 0) return penalty * (1 + violation / (1 + violation));
  return cost;
}

struct PagmoReplay::Impl : PagmoSetup {
  std::size_t batch = 0;
  unsigned gen = 1;
  PagmoRunFn module = nullptr;

  /// One run from scratch: replays (xs, fs), records up to `want` new points.
  std::vector<Point> run(const std::vector<Point>* xs, const std::vector<std::vector<double>>* fs,
                         std::size_t want, unsigned generations) const {
    std::vector<Point> out;
    module(*this, xs, fs, want, generations, out);
    return out;
  }
};

PagmoReplay::PagmoReplay(const std::string& algorithm, const Box& box, std::size_t objectives,
                         const Settings& settings)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.module = loadModule();
  m.algorithm = algorithm;
  m.lo = box.lower(), m.hi = box.upper();
  m.nobj = objectives;
  const bool multi = algorithm == "nsga2" || algorithm == "moead";
  const auto spec = optionSpecs().find(algorithm);
  if (spec == optionSpecs().end())
    throw std::invalid_argument("unknown pagmo algorithm '" + algorithm + "'");
  const std::string who = "pagmo:" + algorithm;
  if (multi != (objectives > 1))
    throw std::invalid_argument(
        who + (multi ? " is multi-objective (needs 2-3 objectives)" : " is single-objective"));
  OptionReader r(who, settings.options);
  m.pop = r.count("population", multi ? 40 : 20, 4, 100000);
  penalty_ = r.get("penalty", 1e30, 1, 1e300);
  for (const OptionSpec& s : spec->second)
    m.o[s.key] = whole(s) ? static_cast<double>(r.count(s.key, static_cast<std::size_t>(s.fallback),
                                                        static_cast<std::size_t>(s.lo),
                                                        static_cast<std::size_t>(s.hi)))
                          : r.get(s.key, s.fallback, s.lo, s.hi);
  r.finish();
  // MOEA/D's neighbourhood must be smaller than the population: default min(20, population − 1).
  if (algorithm == "moead" && !r.has("neighbours"))
    m.o["neighbours"] = static_cast<double>(std::min<std::size_t>(20, m.pop - 1));
  population_ = m.pop;
  m.batch = algorithm == "moead" ? 1 : m.pop;
  const std::size_t per_gen = m.pop;  // evaluations per generation (MOEA/D too)
  const std::size_t rest = settings.budget > m.pop ? settings.budget - m.pop : 0;
  m.gen = static_cast<unsigned>(std::max<std::size_t>(1, (rest + per_gen - 1) / per_gen));
  m.pop_seed = fold(settings.seed);
  m.algo_seed = fold(settings.seed * 0x9e3779b97f4a7c15ULL + 0x632be59bd9b4e019ULL);
  // Validation: one generation on placeholder values lets pagmo refuse bad settings now.
  try {
    (void)m.run(nullptr, nullptr, 0, 1);
  } catch (const std::exception& e) {
    throw std::invalid_argument(who + ": " + e.what());
  }
}

PagmoReplay::~PagmoReplay() = default;

std::vector<Point> PagmoReplay::next(const std::vector<Point>& xs,
                                     const std::vector<std::vector<double>>& fs) const {
  const Impl& m = *impl_;
  const std::size_t n = xs.size();
  const std::size_t want = n < m.pop ? m.pop - n : m.batch - (n - m.pop) % m.batch;
  return m.run(&xs, &fs, want, m.gen);
}

std::string pagmoStripped(const std::string& name) {
  const std::string n = lower(name);
  return n.rfind("pagmo:", 0) == 0 ? n.substr(6) : n;
}

}  // namespace tras::tuners::detail
