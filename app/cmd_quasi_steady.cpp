// broach quasi-steady: the quasi-steady force analysis of the paper's section 5.2
// (Figures 17 and 18; solver/quasi_steady.hpp, docs/quasi-steady.md).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "app/commands.hpp"
#include "solver/output_file.hpp"
#include "sweep/scheduler.hpp"
#include "solver/core/input_error.hpp"
#include "solver/quasi_steady.hpp"

namespace broach::app {

void add_quasi_steady_command(CLI::App& app) {
  struct Opts {
    std::string case_file, variant = "bare", out, bem_cache;
    double Fr = 0.46, steepness = 0.06, lol = 1.60;
    std::vector<double> headings_deg{20, 40};
    int points = 36;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand(
      "quasi-steady",
      "Quasi-steady analysis (paper section 5.2, Figures 17-18): the craft held at each xi/lambda\n"
      "while travelling with the wave, free to heave, pitch and roll: X_wave and -Delta X, N_wave and\n"
      "-N_steer (nozzle at the autopilot's limit, 23 deg in Table 4), the stable longitudinal\n"
      "equilibrium and whether the steering moment holds the wave moment there. Writes\n"
      "DIR/quasi_steady.csv and DIR/summary.json; draw them with scripts/plot_quasi_steady.py DIR.");
  cmd->add_option("case", o->case_file, "case JSON file")->required();
  cmd->add_option("--Fr", o->Fr, "calm-water Froude number (sets the jet), default 0.46");
  cmd->add_option("--H-over-lambda", o->steepness, "wave steepness, default 0.06");
  cmd->add_option("--lambda-over-L", o->lol, "wave length over Lpp, default 1.60");
  cmd->add_option("--heading-deg", o->headings_deg, "headings chi, deg (comma separated), default 20,40")
      ->delimiter(',');
  cmd->add_option("--points", o->points, "positions xi/lambda = i/points, default 36");
  cmd->add_option("--variant", o->variant, "hull variant (default bare)");
  cmd->add_option("--out", o->out, "output directory")->required();
  add_bem_cache_option(cmd, o->bem_cache);
  cmd->callback([o] {
    InputIssues is;
    if (!(o->Fr > 0)) is.add("--Fr", "Froude number must be > 0, got " + std::to_string(o->Fr));
    if (!(o->steepness > 0 && o->steepness < 0.142))
      is.add("--H-over-lambda", "steepness must be in (0, 0.142), got " + std::to_string(o->steepness));
    if (!(o->lol > 0)) is.add("--lambda-over-L", "wave length ratio must be > 0, got " + std::to_string(o->lol));
    if (o->headings_deg.empty()) is.add("--heading-deg", "at least one heading");
    for (double h : o->headings_deg)
      if (!(std::abs(h) < 90)) is.add("--heading-deg", "|heading| must be < 90 deg, got " + std::to_string(h));
    if (o->points < 4) is.add("--points", "at least 4 positions, got " + std::to_string(o->points));
    is.throw_if_any();
    const Case c = load_case(o->case_file);
    c.variant(o->variant, "--variant");
    const BuiltCraft b = build_craft_model(c, o->variant, sweep::cached_build_options(0, o->bem_cache));
    constexpr double deg = std::numbers::pi / 180;
    QuasiSteadyRequest req;
    req.Fr = o->Fr;
    req.H_over_lambda = o->steepness;
    req.lambda_over_L = o->lol;
    req.points = o->points;
    for (double h : o->headings_deg) req.headings_rad.push_back(h * deg);
    const QuasiSteadyResult r = quasi_steady(b, req);
    std::error_code ec;
    std::filesystem::create_directories(o->out, ec);
    if (ec || !std::filesystem::is_directory(o->out)) throw InputError("--out", "cannot write into " + o->out);
    std::ostringstream csv;
    csv << "heading_deg,xi_over_lambda,X_wave_N,minus_dX_N,N_wave_Nm,minus_N_steer_Nm,z_G_e_m,pitch_deg,roll_deg,converged\n"
        << std::setprecision(10);
    nlohmann::json sum = {{"case", c.name},         {"variant", o->variant},
                          {"Fr", r.Fr},             {"H_over_lambda", o->steepness},
                          {"lambda_over_L", o->lol}, {"calm_speed_mps", r.calm_speed_mps},
                          {"jet_setting", r.jet_setting}, {"celerity_mps", r.celerity_mps},
                          {"delta_max_deg", r.delta_max_rad / deg},
                          {"xi_convention", "position of G ahead of a wave crest over lambda, [0, 1)"}};
    sum["headings"] = nlohmann::json::array();
    std::cout << "case " << c.name << ", Fr " << r.Fr << " (U0 " << r.calm_speed_mps << " m/s, n " << r.jet_setting
              << " rev/s), lambda/L " << o->lol << ", H/lambda " << o->steepness << ", c " << r.celerity_mps << " m/s\n";
    for (const auto& h : r.headings) {
      const double hd = h.heading_rad / deg;
      int unconverged = 0;
      for (const auto& q : h.points) {
        csv << hd << ',' << q.xi_over_lambda << ',' << q.X_wave_N << ',' << q.minus_dX_N << ',' << q.N_wave_Nm << ','
            << q.minus_N_steer_Nm << ',' << q.z_G_e_m << ',' << q.pitch_rad / deg << ',' << q.roll_rad / deg << ','
            << (q.converged ? 1 : 0) << '\n';
        unconverged += !q.converged;
      }
      nlohmann::json hj = {{"heading_deg", hd},           {"speed_mps", h.speed_mps},
                           {"thrust_N", h.thrust_N},      {"resistance_N", h.resistance_N},
                           {"minus_dX_N", h.resistance_N - h.thrust_N}, {"unconverged_points", unconverged}};
      hj["equilibria"] = nlohmann::json::array();
      for (const auto& e : h.equilibria)
        hj["equilibria"].push_back({{"xi_over_lambda", e.xi_over_lambda},
                                    {"stable", e.stable},
                                    {"N_wave_Nm", e.N_wave_Nm},
                                    {"N_steer_max_Nm", e.N_steer_Nm},
                                    {"steering_holds", e.steering_holds}});
      const QuasiSteadyEquilibrium* st = h.stable();
      std::cout << std::fixed << std::setprecision(1) << "heading " << hd << " deg: U " << std::setprecision(3)
                << h.speed_mps << " m/s, -dX " << std::setprecision(0) << h.resistance_N - h.thrust_N << " N";
      if (st) {
        hj["stable_xi_over_lambda"] = st->xi_over_lambda;
        hj["steering_holds"] = st->steering_holds;
        std::cout << ", stable xi/lambda " << std::setprecision(3) << st->xi_over_lambda << ", |N_wave| "
                  << std::setprecision(0) << std::abs(st->N_wave_Nm) << " N m vs |N_steer| " << st->N_steer_Nm
                  << " N m: " << (st->steering_holds ? "steering holds" : "wave moment exceeds steering");
      } else {
        hj["stable_xi_over_lambda"] = nullptr;
        std::cout << ", no longitudinal equilibrium (X_wave never reaches -dX): no surf-riding";
      }
      if (unconverged) std::cout << " (" << unconverged << " unconverged points)";
      std::cout << "\n" << std::defaultfloat;
      sum["headings"].push_back(hj);
    }
    // Each file whole or not at all (output_file.hpp).
    write_file_atomically(std::filesystem::path(o->out) / "quasi_steady.csv", csv.str());
    write_file_atomically(std::filesystem::path(o->out) / "summary.json", sum.dump(2) + "\n");
  });
}

}  // namespace broach::app
