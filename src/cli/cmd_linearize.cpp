// `tras linearize MODEL_FILE`: A, B, C, D at a trim point (or a given point) by automatic
// differentiation, eigenvalues, and the per-plane 3-state blocks the decoupled design uses.
#include <Eigen/Core>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/format.hpp"
#include "config/model_file.hpp"
#include "control/eig.hpp"
#include "model/linear.hpp"
#include "model/trim.hpp"
#include "util/error.hpp"

namespace tras::cli {
namespace {

struct Options {
  std::string file;
  std::vector<double> at{0.0, 0.0};
  std::vector<double> state, input;
  bool json = false;
};

nlohmann::json eigJson(const Eigen::MatrixXd& A) {
  const Eigen::VectorXcd e = control::eig(A);
  nlohmann::json v = nlohmann::json::array();
  for (int i = 0; i < e.size(); ++i) v.push_back({e[i].real(), e[i].imag()});
  return v;
}

void printEig(const Eigen::MatrixXd& A) {
  const Eigen::VectorXcd e = control::eig(A);
  std::printf("eigenvalues:");
  for (int i = 0; i < e.size(); ++i)
    std::printf(e[i].imag() == 0 ? " %.6g" : " %.6g%+.6gi", e[i].real(), e[i].imag());
  std::printf("\n");
}

int printStateSpace(const model::StateSpace& s, bool json) {
  if (json) {
    nlohmann::json j = {{"name", s.name},       {"A", matrixJson(s.A)},
                        {"B", matrixJson(s.B)}, {"C", matrixJson(s.C)},
                        {"D", matrixJson(s.D)}, {"eigenvalues", eigJson(s.A)}};
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s (printed in the paper, used exactly as printed)\n", s.name.c_str());
  printMatrix("A", s.A), printMatrix("B", s.B), printMatrix("C", s.C), printMatrix("D", s.D);
  printEig(s.A);
  return 0;
}

int linearizeFile(const Options& o) {
  if (o.file == "eq11" || o.file == "eq12" || o.file == "paper-eq11" || o.file == "paper-eq12")
    return printStateSpace(model::printedModelByName(o.file), o.json);
  const config::LoadedModel lm = config::loadModelFile(o.file);
  return std::visit(
      [&](const auto& m) {
        model::State<double> x0;
        model::Input<double> u0;
        std::string point;
        if (!o.state.empty() || !o.input.empty()) {
          if (o.state.size() != 6)
            throw InputError("", "--state", "expected 6 comma-separated state values");
          if (o.input.size() != 2)
            throw InputError("", "--input", "expected 2 comma-separated inputs u_h,u_v");
          x0 = Eigen::Map<const model::State<double>>(o.state.data());
          u0 = Eigen::Map<const model::Input<double>>(o.input.data());
          point = "given point (not necessarily an equilibrium)";
        } else {
          if (o.at.size() != 2)
            throw InputError("", "--at", "expected two angles alpha_h,alpha_v in rad");
          try {
            const model::TrimPoint t = model::trim(m, o.at[0], o.at[1]);
            x0 = t.x;
            u0 = t.u;
          } catch (const ModelError& e) {
            throw InputError(o.file, "--at", e.what());
          }
          std::ostringstream s;
          s << "trim at alpha_h = " << o.at[0] << " rad, alpha_v = " << o.at[1] << " rad";
          point = s.str();
        }
        const model::Linearization L = model::linearize(m, x0, u0);
        const model::Output<double> y0 = m.output(x0);
        const model::StateSpace h = model::planeModel(L, model::Plane::Horizontal);
        const model::StateSpace v = model::planeModel(L, model::Plane::Vertical);
        if (o.json) {
          nlohmann::json j;
          j["model_file"] = o.file;
          j["model"] = lm.kind();
          j["point"] = point;
          j["x0"] = std::vector<double>(x0.data(), x0.data() + 6);
          j["u0"] = std::vector<double>(u0.data(), u0.data() + 2);
          j["y0"] = std::vector<double>(y0.data(), y0.data() + 4);
          j["state"] = {"alpha_h", "S_h", "rotor_h", "alpha_v", "S_v", "rotor_v"};
          j["output"] = {"alpha_h", "alpha_v", "w_h_rpm", "w_v_rpm"};
          j["A"] = matrixJson(L.A), j["B"] = matrixJson(L.B);
          j["C"] = matrixJson(L.C), j["D"] = matrixJson(L.D);
          j["eigenvalues"] = eigJson(L.A);
          for (const auto* p : {&h, &v})
            j["planes"][p->name] = {{"A", matrixJson(p->A)},
                                    {"B", matrixJson(p->B)},
                                    {"C", matrixJson(p->C)},
                                    {"D", matrixJson(p->D)},
                                    {"eigenvalues", eigJson(p->A)}};
          std::cout << j.dump(2) << "\n";
          return 0;
        }
        std::printf("model %s (%s), %s\n", o.file.c_str(), lm.kind(), point.c_str());
        std::printf(
            "x0 = [%g, %g, %g, %g, %g, %g]  (alpha_h, S_h, rotor_h, alpha_v, S_v, "
            "rotor_v)\nu0 = [%.6g, %.6g]\ny0 = [%g rad, %g rad, %.2f rpm, %.2f rpm]\n\n",
            x0[0], x0[1], x0[2], x0[3], x0[4], x0[5], u0[0], u0[1], y0[0], y0[1], y0[2], y0[3]);
        printMatrix("A", L.A), printMatrix("B", L.B), printMatrix("C", L.C), printMatrix("D", L.D);
        printEig(L.A);
        for (const auto* p : {&h, &v}) {
          std::printf("\n%s plane (3 states, output = angle):\n", p->name.c_str());
          printMatrix("A", p->A), printMatrix("B", p->B);
          printEig(p->A);
        }
        return 0;
      },
      lm.model);
}

}  // namespace

void addLinearizeCommand(CLI::App& app, std::function<int()>& run) {
  static Options o;
  auto* c = app.add_subcommand(
      "linearize",
      "Linearise a plant model by automatic differentiation: A, B, C, D at an equilibrium\n"
      "found for the given angles (default 0,0), their eigenvalues and the per-plane blocks.\n"
      "MODEL_FILE may also be eq11 or eq12: the paper's printed linear models, as printed.");
  c->add_option("MODEL_FILE", o.file, "model file, or eq11 / eq12")->required();
  c->add_option("--at", o.at, "trim angles alpha_h,alpha_v in rad (default 0,0)")
      ->delimiter(',')
      ->expected(2);
  c->add_option("--state", o.state, "linearise at this state instead (6 values, no trim)")
      ->delimiter(',');
  c->add_option("--input", o.input, "with --state: the inputs u_h,u_v")->delimiter(',');
  c->add_flag("--json", o.json, "print JSON instead of text");
  c->callback([&run] { run = [] { return linearizeFile(o); }; });
}

}  // namespace tras::cli
