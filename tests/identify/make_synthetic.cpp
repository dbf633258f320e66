// Writes synthetic identification data (CSV: t, u_h, u_v, alpha_h, alpha_v, w_h_rpm, w_v_rpm)
// from the `inteco` model with the truth of test_dynamic_fit.cpp (see synthetic.hpp).
// Usage: identify_make_synthetic OUT.csv DURATION_S [DELAY_SAMPLES] [--rig]
// --rig: a record resembling a real rig's: delays 1 (u_h) and 2 (u_v) samples, the main rotor
// 55 rpm faster and the tail rotor 2 % slower than their characteristics, the cable spring
// (k_spring 0.004 N m/rad), an unmodelled main rotor-speed damping (a_v 1e-6) and 2.5x the noise;
// k_hv and c_vh stay at the base model's values.
// scenarios/identify/synthetic_40s.csv: identify_make_synthetic
// scenarios/identify/synthetic_40s.csv 40
#include <cstdio>
#include <string>

#include "config/model_file.hpp"
#include "identify/params.hpp"
#include "synthetic.hpp"

int main(int argc, char** argv) {
  using namespace tras;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s OUT.csv DURATION_S [DELAY_SAMPLES]\n", argv[0]);
    return 2;
  }
  const auto lm =
      config::loadModelFile(std::string(TRAS_SOURCE_DIR) + "/scenarios/models/inteco_poly.yaml");
  auto truth = std::get<model::IntecoModel<double>>(lm.model).params();
  const std::pair<const char*, double> factors[] = {
      {"inv_I_h", 1.10}, {"inv_I_v", 0.90}, {"D_h", 1.15}, {"J_v", 0.92},  {"k_fh", 1.20},
      {"k_fv", 0.85},    {"g_c", 1.08},     {"g_s", 0.95}, {"k_hv", 1.20}, {"c_vh", 0.90}};
  for (auto [k, f] : factors) identify::param(truth, identify::paramIndex(k)) *= f;
  identify::test::SynthOptions o;
  o.duration = std::stod(argv[2]);
  if (argc > 3) o.delay = std::stoi(argv[3]);
  const bool rig = argc > 4 && std::string(argv[4]) == "--rig";
  if (rig) {
    const auto base = std::get<model::IntecoModel<double>>(lm.model).params();
    truth.k_hv = base.k_hv, truth.c_vh = base.c_vh;  // the reactions as the base model's
    o.delay_v = 2;
    truth.main = truth.main.mappedSpeed(1.0, 55.0);
    truth.tail = truth.tail.mappedSpeed(0.98, 0.0);
    truth.k_spring = 0.004;
    truth.a_v = 1e-6;
    o.angle_noise *= 2.5, o.rpm_noise *= 2.5;
  }
  const identify::Series s = identify::test::makeSynthetic(truth, o);
  std::FILE* f = std::fopen(argv[1], "w");
  if (!f) return 1;
  std::fprintf(
      f,
      "# synthetic inteco data (tests/identify/make_synthetic.cpp), delay %d/%d samples%s; truth:",
      o.delay, o.delay_v >= 0 ? o.delay_v : o.delay,
      rig ? " (--rig: main speed +55 rpm, tail speed x0.98, k_spring 0.004, a_v 1e-6)" : "");
  for (auto [k, fac] : factors)
    std::fprintf(f, " %s=%.10g", k, identify::param(truth, identify::paramIndex(k)));
  if (rig) std::fprintf(f, " k_spring=0.004 a_v=1e-6 main.speed_offset=55 tail.speed_scale=0.98");
  std::fprintf(f, "\nt,u_h,u_v,alpha_h,alpha_v,w_h_rpm,w_v_rpm\n");
  for (std::size_t k = 0; k < s.size(); ++k)
    std::fprintf(f, "%.2f,%.7g,%.7g,%.7g,%.7g,%.5g,%.5g\n", s.t[k], s.s[0][k], s.s[1][k], s.s[2][k],
                 s.s[3][k], s.s[4][k], s.s[5][k]);
  std::fclose(f);
  std::printf("wrote %s (%zu samples)\n", argv[1], s.size());
  return 0;
}
