#include "identify/identify_config.hpp"

#include <cmath>
#include <filesystem>
#include <string>

#include "config/node.hpp"
#include "util/error.hpp"
#include "util/format.hpp"

namespace tras::identify {
namespace {
using config::Node;

SignalSource source(const Node& n, bool mat) {
  SignalSource s;
  if (n.isScalar()) {
    (mat ? s.var : s.column) = n.string();
    return s;
  }
  n.allowOnly({"column", "var", "signal", "scale"});
  if (mat) {
    s.var = n["var"].string();
    if (n.has("signal")) {
      s.signal = n["signal"].integer();
      if (s.signal < 1) n["signal"].fail("expected a 1-based signal index");
    }
    if (n.has("column")) {
      s.col = n["column"].integer();
      if (s.col < 1) n["column"].fail("expected a 1-based column index");
    }
  } else {
    s.column = n["column"].string();
  }
  if (n.has("scale")) {
    s.scale = n["scale"].number();
    if (s.scale == 0) n["scale"].fail("expected a non-zero factor");
  }
  return s;
}

DataSpec dataSpec(const Node& n) {
  n.allowOnly({"file", "mapping", "range_s"});
  DataSpec d;
  d.file = config::resolvePath(n.file(), n["file"].string());
  if (!std::filesystem::is_regular_file(d.file))
    n["file"].fail("expected an existing file, '" + d.file + "' not found");
  std::string ext = std::filesystem::path(d.file).extension().string();
  const bool mat = ext == ".mat" || ext == ".MAT";
  if (n.has("mapping")) {
    const Node m = n["mapping"];
    m.allowOnly({"t", "u_h", "u_v", "alpha_h", "alpha_v", "w_h", "w_v"});
    if (m.has("t")) d.mapping.time = source(m["t"], mat);
    for (int i = 0; i < kSignals; ++i)
      if (m.has(signalName(i))) d.mapping.signals[i] = source(m[signalName(i)], mat);
    if (!mat && !d.mapping.time) m.fail("expected 't' (the time column)");
  } else if (mat) {
    n.fail("expected 'mapping' for a .mat file (variables of t, u_h, u_v, alpha_h, ...)");
  } else {
    d.mapping = defaultCsvMapping();
  }
  if (n.has("range_s")) {
    const auto r = n["range_s"].numbers();
    if (r.size() != 2 || !(r[0] < r[1]))
      n["range_s"].fail("expected [from, to] with from < to (s)");
    d.from_s = r[0], d.to_s = r[1];
  }
  return d;
}

}  // namespace

constexpr int kMaxThreads = 256;  // Ceres' worker pool; more only costs memory

IdentifyConfig loadIdentifyConfig(const std::string& file) {
  const Node root = Node::loadFile(file);
  root.expectFormat("tras-identify/1");
  root.allowOnly({"format", "name", "description", "model", "data", "dynamic", "static"});
  const std::string fmt = root["format"].string();
  if (fmt != "tras-identify/1")
    root["format"].fail("expected 'tras-identify/1', got '" + fmt + "'");
  IdentifyConfig c;
  c.file = file;
  c.name = root["name"].string();
  if (c.name.empty() || c.name.find_first_of("/\\ ") != std::string::npos)
    root["name"].fail("expected a non-empty name without spaces or slashes");
  if (root.has("description")) c.description = root["description"].string();
  c.model_file = config::resolvePath(file, root["model"].string());
  if (!std::filesystem::is_regular_file(c.model_file))
    root["model"].fail("expected an existing model file, '" + c.model_file + "' not found");
  c.model = config::loadModelFile(c.model_file);
  if (std::string(c.model.kind()) != "inteco")
    root["model"].fail("expected an 'inteco' model file (identification fits the inteco model)");

  if (root.has("dynamic")) {
    c.dynamic = true;
    const Node dy = root["dynamic"];
    dy.allowOnly({"free", "outputs", "segment_s", "substeps", "delay", "continuity_weight",
                  "max_iterations", "threads", "covariance", "correlation_warning", "k_step",
                  "k_step_stride", "k_step_horizons_s", "lead_in_s", "bootstrap"});
    const Node data = root["data"];
    data.allowOnly({"estimation", "validation", "validation_split", "resample", "Ts"});
    c.estimation = dataSpec(data["estimation"]);
    if (data.has("validation")) c.validation = dataSpec(data["validation"]);
    if (data.has("validation_split")) {
      if (c.validation)
        data["validation_split"].fail("give either 'validation' or 'validation_split', not both");
      c.validation_split = data["validation_split"].number();
      if (!(c.validation_split > 0 && c.validation_split < 0.9))
        data["validation_split"].fail("expected a fraction in (0, 0.9)");
    }
    if (data.has("resample")) c.read.resample = data["resample"].boolean();
    if (data.has("Ts")) {
      c.read.Ts = data["Ts"].number();
      if (!(c.read.Ts > 0)) data["Ts"].fail("expected a positive sample time (s)");
      if (!c.read.resample) data["Ts"].fail("'Ts' only applies with 'resample: true'");
    }
    const Node fr = dy["free"];
    if (!fr.isMap() || fr.size() == 0)
      fr.fail("expected a mapping of parameters to estimate: {key: {min, max}}");
    for (const auto& kv : fr.raw()) {
      const std::string key = kv.first.as<std::string>();
      const int idx = paramIndex(key);
      if (idx < 0) {
        std::string list;
        for (const char* k : kParamKeys) list += (list.empty() ? "" : ", ") + std::string(k);
        throw InputError(file, "dynamic.free." + key,
                         "unknown parameter (expected one of: " + list + ")");
      }
      const Node p = fr[key];
      FreeParam f;
      f.index = idx;
      if (p.isMap()) {
        p.allowOnly({"min", "max"});
        if (p.has("min")) f.lower = p["min"].number();
        if (p.has("max")) f.upper = p["max"].number();
        if (!(f.lower < f.upper)) p.fail("expected min < max");
      } else if (!p.raw().IsNull()) {
        p.fail("expected {min, max} or {} (unbounded)");
      }
      if (idx == kTailScale || idx == kMainScale) {
        if (!p.isMap() || (!p.has("min") && !p.has("max"))) f.lower = 0.5, f.upper = 2.0;
        if (!(f.lower > 0))
          p.fail(
              "expected min > 0 for a speed scale (the map w' = scale w + offset must keep "
              "the speed axis increasing)");
      }
      if (isSpeedMap(idx)) {
        const bool tail = idx == kTailScale || idx == kTailOffset;
        const char* damp = tail ? "a_h" : "a_v";
        if (config::parameterValue(c.model.model, damp) != 0 || fr.has(damp))
          p.fail(std::string("a speed map of the ") + (tail ? "tail" : "main") +
                 " rotor cannot be fitted with rotor-speed damping " + damp +
                 " (non-zero or free): fix " + damp + " = 0 or drop the map");
      }
      const double v0 =
          thetaBase(std::get<model::IntecoModel<double>>(c.model.model).params(), idx);
      if (v0 < f.lower || v0 > f.upper)
        p.fail("the base model's value " + util::messageNumber(v0) + " lies outside [min, max]");
      c.fit.free.push_back(f);
    }
    if (dy.has("outputs")) {
      const Node o = dy["outputs"];
      o.allowOnly({"alpha_h", "alpha_v", "w_h", "w_v"});
      const char* names[] = {"alpha_h", "alpha_v", "w_h", "w_v"};
      for (int j = 0; j < 4; ++j) {
        c.fit.weights[j] = o.has(names[j]) ? o[names[j]].number() : 0.0;
        if (c.fit.weights[j] < 0) o[names[j]].fail("expected a weight >= 0");
      }
    }
    if (dy.has("segment_s")) {
      c.fit.segment_s = dy["segment_s"].number();
      if (!(c.fit.segment_s > 0) || !std::isfinite(c.fit.segment_s))
        dy["segment_s"].fail("expected a positive segment length (s)");
      // The data's own step is known here only when resampling onto a given Ts; otherwise the
      // fit checks it against the data (fitDynamic).
      if (c.read.resample && c.read.Ts > 0 && c.fit.segment_s < 2 * c.read.Ts)
        dy["segment_s"].fail("expected a segment of at least two samples (2 x Ts = " +
                             std::to_string(2 * c.read.Ts) + " s), got " +
                             std::to_string(c.fit.segment_s) + " s");
    }
    if (dy.has("substeps")) {
      c.fit.substeps = dy["substeps"].integer();
      if (c.fit.substeps < 1 || c.fit.substeps > 100) dy["substeps"].fail("expected 1..100");
    }
    if (dy.has("delay")) {
      const Node d = dy["delay"];
      auto range = [](const Node& n) {
        n.allowOnly({"initial", "min", "max"});
        DelayRange r;
        r.initial = n.has("initial") ? n["initial"].integer() : 0;
        r.min = n.has("min") ? n["min"].integer() : r.initial;
        r.max = n.has("max") ? n["max"].integer() : r.initial;
        if (r.min < 0 || r.max < r.min || r.initial < r.min || r.initial > r.max || r.max > 100)
          n.fail("expected 0 <= min <= initial <= max <= 100 (samples)");
        return r;
      };
      if (d.has("u_h") || d.has("u_v")) {
        d.allowOnly({"u_h", "u_v"});
        if (d.has("u_h")) c.fit.delay[0] = range(d["u_h"]);
        if (d.has("u_v")) c.fit.delay[1] = range(d["u_v"]);
      } else {
        c.fit.delay[0] = c.fit.delay[1] = range(d);  // one range, searched per input
      }
    }
    if (dy.has("continuity_weight")) {
      c.fit.continuity_weight = dy["continuity_weight"].number();
      if (!(c.fit.continuity_weight >= 0) || !std::isfinite(c.fit.continuity_weight))
        dy["continuity_weight"].fail("expected a finite weight >= 0");
    }
    if (dy.has("max_iterations")) {
      c.fit.max_iterations = dy["max_iterations"].integer();
      if (c.fit.max_iterations < 1)
        dy["max_iterations"].fail("expected at least 1 solver iteration");
    }
    if (dy.has("threads")) {
      c.fit.threads = dy["threads"].integer();
      if (c.fit.threads < 1 || c.fit.threads > kMaxThreads)
        dy["threads"].fail("expected 1.." + std::to_string(kMaxThreads) + " solver threads");
    }
    if (dy.has("covariance")) c.fit.covariance = dy["covariance"].boolean();
    if (dy.has("correlation_warning")) {
      c.fit.correlation_warn = dy["correlation_warning"].number();
      if (!(c.fit.correlation_warn > 0 && c.fit.correlation_warn < 1))
        dy["correlation_warning"].fail("expected a correlation in (0, 1)");
    }
    if (dy.has("k_step")) {
      c.k_step = dy["k_step"].integer();
      if (c.k_step < 1 || c.k_step > 100000) dy["k_step"].fail("expected 1..100000 samples");
    }
    if (dy.has("k_step_stride")) {
      c.k_step_stride = dy["k_step_stride"].integer();
      if (c.k_step_stride < 1 || c.k_step_stride > 100000)
        dy["k_step_stride"].fail("expected a stride of 1..100000 samples");
    }
    if (dy.has("k_step_horizons_s")) {
      c.horizons_s = dy["k_step_horizons_s"].numbers();
      if (c.horizons_s.empty() || c.horizons_s.size() > 10)
        dy["k_step_horizons_s"].fail("expected 1..10 horizons (s)");
      for (std::size_t i = 0; i < c.horizons_s.size(); ++i)
        if (!(c.horizons_s[i] > 0 && c.horizons_s[i] <= 600))
          dy["k_step_horizons_s"].at(i).fail("expected a horizon in (0, 600] s");
    }
    if (dy.has("lead_in_s")) {
      c.lead_in_s = dy["lead_in_s"].number();
      if (!(c.lead_in_s >= 0 && c.lead_in_s <= 60))
        dy["lead_in_s"].fail("expected a lead-in of 0..60 s (0: the state from the data)");
    }
    if (dy.has("bootstrap")) {
      const Node b = dy["bootstrap"];
      b.allowOnly({"refits", "block_s", "max_iterations", "seed"});
      auto& bo = c.fit.bootstrap;
      bo.refits = b.has("refits") ? b["refits"].integer() : 20;
      if (bo.refits < 0 || bo.refits > 1000) b["refits"].fail("expected 0..1000 re-fits");
      if (bo.refits == 1) b["refits"].fail("expected 0 (none) or at least 2 re-fits (a spread)");
      if (b.has("block_s")) {
        bo.block_s = b["block_s"].number();
        if (!(bo.block_s >= 0 && bo.block_s <= 3600))
          b["block_s"].fail("expected a block length of 0..3600 s (0: one segment per block)");
      }
      if (b.has("max_iterations")) {
        bo.max_iterations = b["max_iterations"].integer();
        if (bo.max_iterations < 1 || bo.max_iterations > 10000)
          b["max_iterations"].fail("expected 1..10000 iterations per re-fit");
      }
      if (b.has("seed")) {
        const int seed = b["seed"].integer();
        if (seed < 0) b["seed"].fail("expected a seed >= 0");
        bo.seed = static_cast<std::uint64_t>(seed);
      }
    }
  } else if (root.has("data")) {
    root["data"].fail("'data' needs a 'dynamic' section (what to estimate)");
  }
  if (root.has("static")) {
    c.has_static = true;
    const Node s = root["static"];
    s.allowOnly({"tail", "main", "paper_model", "degree", "monotone", "loss", "loss_scale",
                 "use_in_model"});
    c.static_tail = config::resolvePath(file, s["tail"].string());
    c.static_main = config::resolvePath(file, s["main"].string());
    for (const auto& [k, p] : {std::pair{"tail", c.static_tail}, std::pair{"main", c.static_main}})
      if (!std::filesystem::is_regular_file(p))
        s[k].fail("expected an existing CSV table, '" + p + "' not found");
    c.static_paper =
        s.has("paper_model")
            ? config::resolvePath(file, s["paper_model"].string())
            : (std::filesystem::path(c.model_file).parent_path() / "paper.yaml").string();
    if (!std::filesystem::is_regular_file(c.static_paper))
      s.fail("expected 'paper_model' (the paper's model file, e.g. ../models/paper.yaml); '" +
             c.static_paper + "' not found");
    if (s.has("degree")) c.static_opt.degree = s["degree"].integer();
    if (c.static_opt.degree < 1 || c.static_opt.degree > 7)
      s["degree"].fail("expected a degree 1..7");
    if (s.has("monotone")) c.static_opt.monotone = s["monotone"].boolean();
    if (s.has("loss")) c.static_opt.loss = s["loss"].choice({"none", "huber", "cauchy", "soft_l1"});
    if (s.has("loss_scale")) {
      c.static_opt.loss_scale = s["loss_scale"].number();
      if (!(c.static_opt.loss_scale > 0) || !std::isfinite(c.static_opt.loss_scale))
        s["loss_scale"].fail("expected a positive residual scale (omit it for 1 % of the range)");
    }
    if (s.has("use_in_model")) c.static_in_model = s["use_in_model"].boolean();
  }
  if (!c.dynamic && !c.has_static) root.fail("expected a 'dynamic' and/or a 'static' section");
  return c;
}

}  // namespace tras::identify
