#pragma once
// Shared fixture of the model-gap tests: one captive rig of the KNRM case (bare variant) on
// a coarse mesh (the physics of the fit does not depend on resolution; both the synthetic
// "measurements" and the workflow use the same rig), and the test plan of the paper's
// experiments with few points.
#include <memory>

#include "gap/model_gap.hpp"
#include "solver/case.hpp"
#include "sweep/hydro_database_store.hpp"
#include "sweep/scheduler.hpp"

namespace broach::gap::testing {

inline constexpr int kPanelsAlong = 20;

inline CaptiveRig& knrm_rig() {
  static std::unique_ptr<CaptiveRig> rig = [] {
    // The rig's tests compare what it measures with a hull model's analytic derivatives:
    // the Clarke regressions (HullDerivatives), whatever the case's default hull model.
    // The hull model's section at its defaults: source clarke1983.
    const Case c = with_force_models(load_case(BROACH_SOURCE_DIR "/cases/knrm-concept2/case.json"),
                                     [](ForceModelSections& f) { f.manoeuvring = ManoeuvringConfig{}; });
    return std::make_unique<CaptiveRig>(c, "bare", sweep::cached_build_options(kPanelsAlong, sweep::default_cache_dir()));
  }();
  return *rig;
}

/// The paper's tests, few points: calm water Fr 0.4-1.0; drift to 10 deg at 25 kn (Fr 0.96)
/// and Fr 0.5; heel to 10 deg at Fr 0.5 and 0.96; PMM at 25 kn, 0.126-0.505 rad/s,
/// 0.750 m and 2.25 deg.
inline std::vector<TestTable> paper_test_plan() {
  std::vector<TestTable> plan;
  auto table = [&](TestType t, std::vector<std::vector<double>> inputs) {
    TestTable tab;
    tab.type = t;
    for (auto& in : inputs) tab.points.push_back({in, {}, {}, 0});
    plan.push_back(tab);
  };
  table(TestType::calm_water, {{0.4}, {0.55}, {0.7}, {0.85}, {1.0}});
  std::vector<std::vector<double>> drift, heel, sway, yaw;
  for (double Fr : {0.5, 0.96})
    for (double b : {-10.0, -6.0, -2.0, 2.0, 6.0, 10.0}) drift.push_back({Fr, b, 0.0});
  for (double Fr : {0.5, 0.96})
    for (double p : {-10.0, -5.0, 5.0, 10.0}) heel.push_back({Fr, p});
  for (double w : {0.126, 0.252, 0.378, 0.505}) sway.push_back({0.96, w, 0.75}), yaw.push_back({0.96, w, 2.25});
  table(TestType::steady_drift, drift);
  table(TestType::heel, heel);
  table(TestType::sway_oscillation, sway);
  table(TestType::yaw_oscillation, yaw);
  return plan;
}

/// Synthetic measurements: the plan measured on the rig with `terms` injected (and the
/// form factor raised by dk), noise `rel` of each quantity's RMS, seeds seed, seed+1, ...
inline std::vector<TestTable> synthetic(const std::vector<CorrectionTerm>& terms, double dk, double rel,
                                        std::uint64_t seed) {
  CaptiveRig& rig = knrm_rig();
  rig.set_extra_terms(terms);
  rig.set_form_factor_delta(dk);
  std::vector<TestTable> out;
  for (const auto& t : paper_test_plan()) {
    TestTable m = rig.measure_table(t);
    if (rel > 0) add_noise(m, rel, seed++);
    out.push_back(m);
  }
  rig.set_extra_terms({});
  rig.set_form_factor_delta(0);
  return out;
}

}  // namespace broach::gap::testing
