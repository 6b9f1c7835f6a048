// broach calm: the calm-water running equilibrium (paper section 4) at Froude numbers.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "app/commands.hpp"
#include "sweep/scheduler.hpp"
#include "solver/calm_water.hpp"
#include "solver/craft_builder.hpp"
#include "solver/directional_stability.hpp"
#include "solver/forces/resistance.hpp"

namespace broach::app {

void add_calm_command(CLI::App& app) {
  struct Opts {
    std::string case_file;
    std::vector<double> Fr;
    std::string variant = "bare";
    bool json = false;
    bool stability = false;
    std::string bem_cache;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand(
      "calm",
      "Calm-water running equilibrium: sinkage, trim, resistance, thrust and the water-jet\n"
      "setting for each Froude number Fr = U/sqrt(g Lpp) (paper section 4). Every\n"
      "free-sailing run of that Fr starts from this state.");
  cmd->add_option("case", o->case_file, "case JSON file (e.g. cases/knrm-concept2/case.json)")
      ->required();
  cmd->add_option("--Fr", o->Fr, "Froude numbers, comma separated (e.g. 0.3,0.4)")
      ->required()
      ->delimiter(',');
  cmd->add_option("--variant", o->variant, "hull variant (default bare)");
  cmd->add_flag("--json", o->json, "JSON output: a list of {Fr, speed_mps, sinkage_m, trim_deg, ...}");
  cmd->add_flag("--stability", o->stability,
                "also the straight-line stability at each Fr (nozzle at 0): the craft's linear sway-yaw\n"
                "derivatives in the paper's primes, Clarke's criterion C' (> 0 stable) and the centre of\n"
                "lateral pressure x_clp/L from G (forward positive), and a spiral test: the yaw rate\n"
                "100 s after a 1 deg/s kick with the nozzle held at 0 (about 1 s more per Fr)");
  add_bem_cache_option(cmd, o->bem_cache);
  cmd->callback([o] {
    InputIssues issues;
    for (std::size_t i = 0; i < o->Fr.size(); ++i)
      if (!(o->Fr[i] > 0))
        issues.add("--Fr", "Froude number must be > 0, got " + std::to_string(o->Fr[i]));
    issues.throw_if_any();
    const Case c = load_case(o->case_file);
    c.variant(o->variant, "--variant");
    const BuiltCraft b = build_craft_model(c, o->variant, sweep::cached_build_options(0, o->bem_cache));
    const double z_rest = -b.geometry.zG_above_water_m;
    nlohmann::json out = nlohmann::json::array();
    constexpr double deg = 180 / std::numbers::pi;
    if (!o->json)
      std::cout << "case " << c.name << ", variant " << o->variant << "\n"
                << "     Fr  speed_mps  sinkage_m  trim_deg  resistance_N    thrust_N  jet_setting_rev_s\n";
    const auto& resistance = dynamic_cast<const CalmWaterResistance&>(*b.craft.find_model("resistance"));
    std::vector<std::optional<PlaningAttitude>> planing;
    std::vector<DirectionalStability> stab;
    std::vector<SpiralResult> spiral;
    // The spiral test holds the nozzle at 0: the same craft with its autopilot disabled.
    std::optional<BuiltCraft> free_rudder;
    if (o->stability) {
      const Case c_free = with_force_models(c, [](ForceModelSections& f) { f.autopilot.enabled = false; });
      free_rudder.emplace(build_craft_model(c_free, o->variant, sweep::cached_build_options(0, o->bem_cache)));
    }
    for (double Fr : o->Fr) {
      const CalmWaterState s = calm_water_equilibrium(b.craft, Fr, z_rest, b.geometry.rest.pose.trim_rad);
      planing.push_back(resistance.planing_attitude(s.speed_mps));
      if (o->stability) {
        stab.push_back(directional_stability(b.craft, s, b.geometry.B_wl_m));
        spiral.push_back(spiral_test(free_rudder->craft, s, 1.0 / deg));
      }
      if (o->json) {
        out.push_back({{"Fr", Fr},
                       {"speed_mps", s.speed_mps},
                       {"sinkage_m", s.sinkage_m},
                       {"trim_deg", s.trim_rad * deg},
                       {"resistance_N", s.resistance_N},
                       {"thrust_N", s.thrust_N},
                       {"jet_setting", s.jet_setting}});
        if (const auto& p = planing.back())
          out.back()["savitsky"] = {{"trim_deg", p->trim_rad * deg},
                                    {"lambda", p->lambda},
                                    {"keel_draft_transom_m", p->keel_draft_m},
                                    {"resistance_N", p->resistance_N},
                                    {"Cv", p->Cv},
                                    {"in_range", p->in_range()}};
        else
          out.back()["savitsky"] = nullptr;
        if (o->stability) {
          const DirectionalStability& d = stab.back();
          out.back()["stability"] = {{"Yv_prime", d.Yv_p}, {"Yr_prime", d.Yr_p}, {"Nv_prime", d.Nv_p},
                                     {"Nr_prime", d.Nr_p}, {"m_prime", d.m_p},   {"C_prime", d.C_p},
                                     {"x_clp_m", d.x_clp_m}, {"stable", d.stable()},
                                     {"spiral_initial_yaw_rate_deg_s", spiral.back().initial_yaw_rate_rad_s * deg},
                                     {"spiral_final_yaw_rate_deg_s", spiral.back().final_yaw_rate_rad_s * deg}};
        }
      } else {
        std::cout << std::fixed << std::setprecision(3) << std::setw(7) << Fr << std::setw(11)
                  << s.speed_mps << std::setw(11) << std::setprecision(4) << s.sinkage_m
                  << std::setw(10) << std::setprecision(3) << s.trim_rad * deg << std::setw(14)
                  << std::setprecision(1) << s.resistance_N << std::setw(12) << s.thrust_N
                  << std::setw(19) << std::setprecision(3) << s.jet_setting << "\n";
      }
    }
    if (!o->json) {
      std::cout << "Savitsky (1964) planing bottom, for comparison (resistance method: " << resistance.config().method
                << "; chine beam b " << b.geometry.chine_beam_transom_m << " m;\n"
                << "trim of the keel to the water, lambda = wetted length / b; valid for C_V >= 0.6, lambda <= 4,"
                << " trim 2-15 deg)\n"
                << "     Fr     C_V  trim_deg  lambda  keel_draft_m  resistance_N  in_range\n";
      for (std::size_t i = 0; i < planing.size(); ++i) {
        std::cout << std::fixed << std::setprecision(3) << std::setw(7) << o->Fr[i];
        if (const auto& p = planing[i])
          std::cout << std::setw(8) << p->Cv << std::setw(10) << p->trim_rad * deg << std::setw(8) << p->lambda
                    << std::setw(14) << p->keel_draft_m << std::setw(14) << std::setprecision(1) << p->resistance_N
                    << (p->in_range() ? "       yes" : "        no") << "\n";
        else
          std::cout << "  no planing trim between 0.5 and 20 deg\n";
      }
    }
    if (!o->json && o->stability) {
      std::cout << "straight-line stability (nozzle at 0; primes per 1/2 rho U^2 B L, B L^2; C' > 0 stable;\n"
                << "r_end: yaw rate after 100 s from r = 1 deg/s with the nozzle held at 0)\n"
                << "     Fr      Y'v      Y'r      N'v      N'r       m'          C'  x_clp/L  r_end_deg_s\n";
      for (std::size_t i = 0; i < stab.size(); ++i) {
        const DirectionalStability& d = stab[i];
        std::cout << std::fixed << std::setprecision(3) << std::setw(7) << d.Fr << std::setprecision(4)
                  << std::setw(9) << d.Yv_p << std::setw(9) << d.Yr_p << std::setw(9) << d.Nv_p << std::setw(9)
                  << d.Nr_p << std::setw(9) << d.m_p << std::scientific << std::setprecision(2) << std::setw(12)
                  << d.C_p << std::fixed << std::setprecision(3) << std::setw(9) << d.x_clp_m / b.craft.Lpp_m
                  << std::setw(13) << std::setprecision(2) << spiral[i].final_yaw_rate_rad_s * deg
                  << (d.stable() ? "  stable" : "  unstable") << "\n";
      }
    }
    if (o->json) std::cout << out.dump(2) << "\n";
  });
}

}  // namespace broach::app
