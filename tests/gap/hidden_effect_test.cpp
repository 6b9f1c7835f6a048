// The model-gap workflow on synthetic measurements in which an effect is hidden
// (docs/model-gap.md, "Validation"): the paper's captive tests measured on the model with
// correction terms injected, plus 1 % noise (of each quantity's RMS). For each effect of
// the library, hidden in turn, the workflow must name that effect and no other, recover
// its coefficients within their stated uncertainty, and shrink the gap to the noise level;
// on clean data it names nothing; with two effects hidden it finds both.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "gap/gap_report.hpp"
#include "gap_fixture.hpp"

namespace broach::gap {
namespace {
using testing::knrm_rig;
using testing::synthetic;

constexpr double kNoise = 0.01;
// Recovered coefficients must lie within this many of their stated standard errors
// (3: a 99.7 % interval; the test prints the actual ratio).
constexpr double kWithinStderr = 3.0;

struct Hidden {
  std::vector<std::pair<std::string, double>> params;  // name -> true value ("k": form-factor change)
};

GapResult run_hidden(const Hidden& h, std::uint64_t seed, const GapOptions& opt = {}) {
  std::vector<CorrectionTerm> terms;
  double dk = 0;
  for (const auto& [n, v] : h.params) {
    if (n == "k") dk = v;
    else terms.push_back(parse_term(n, v));
  }
  return run_gap(knrm_rig(), synthetic(terms, dk, kNoise, seed), opt);
}

std::vector<std::string> named(const GapResult& r) {
  std::vector<std::string> n;
  for (const auto& e : r.effects) n.push_back(e.name);
  std::sort(n.begin(), n.end());
  return n;
}

void expect_recovered(const GapResult& r, const Hidden& h) {
  for (const auto& [name, truth] : h.params) {
    bool found = false;
    for (const auto& e : r.effects)
      for (const auto& p : e.parameters)
        if (p.name == name) {
          found = true;
          const double ratio = std::abs(p.value - truth) / p.stderr;
          std::cout << "  " << name << ": true " << truth << ", fitted " << p.value << " +- " << p.stderr
                    << " (error " << ratio << " stderr)\n";
          EXPECT_LT(ratio, kWithinStderr) << name;
          EXPECT_LT(p.stderr, 0.2 * std::abs(truth)) << name << ": estimated, but not usefully";
        }
    EXPECT_TRUE(found) << name << " not fitted";
  }
  std::cout << "  gap " << r.gap_before.g << " -> " << r.gap_after.g << "\n";
  EXPECT_GT(r.gap_before.g, 3.0) << "the hidden effect should open a visible gap";
  EXPECT_LT(r.gap_after.g, 1.5) << "the corrected model should agree within the noise";
}

void expect_only(const GapResult& r, const std::string& effect, const Hidden& h) {
  EXPECT_EQ(named(r), std::vector<std::string>{effect}) << gap_json(r).dump(1);
  expect_recovered(r, h);
}

TEST(HiddenEffect, SwayDampingIsNamedAndRecovered) {
  const Hidden h{{{"Y_v", -0.02}, {"N_v", -0.008}}};
  expect_only(run_hidden(h, 101), "sway-damping", h);
}
TEST(HiddenEffect, YawDampingIsNamedAndRecovered) {
  const Hidden h{{{"Y_r", 0.004}, {"N_r", -0.004}}};
  expect_only(run_hidden(h, 201), "yaw-damping", h);
}
TEST(HiddenEffect, CrossflowQuadraticIsNamedAndRecovered) {
  const Hidden h{{{"Y_vav", -0.1}, {"N_vav", 0.02}}};
  expect_only(run_hidden(h, 301), "crossflow-quadratic", h);
}
TEST(HiddenEffect, HeelCouplingIsNamedAndRecovered) {
  const Hidden h{{{"Y_phi", -0.002}, {"N_phi", 0.001}}};
  expect_only(run_hidden(h, 401), "heel-coupling", h);
}
TEST(HiddenEffect, RollSwayCouplingIsNamedAndRecovered) {
  const Hidden h{{{"K_v", 0.005}}};
  expect_only(run_hidden(h, 501), "roll-sway-coupling", h);
}
TEST(HiddenEffect, AddedMassIsNamedAndRecovered) {
  const Hidden h{{{"Y_vdot", -0.04}, {"N_rdot", -0.004}}};
  expect_only(run_hidden(h, 601), "added-mass", h);
}
TEST(HiddenEffect, FormFactorIsNamedAndRecovered) {
  const Hidden h{{{"k", 0.3}}};
  expect_only(run_hidden(h, 701), "form-factor", h);
}
TEST(HiddenEffect, ResistanceOffsetIsNamedAndRecovered) {
  const Hidden h{{{"X_0", -0.0005}}};
  expect_only(run_hidden(h, 801), "resistance-offset", h);
}

// Noise only: whatever the seed, no effect passes the significance requirement.
TEST(HiddenEffect, CleanDataNamesNothing) {
  for (std::uint64_t seed : {11u, 12u, 13u, 14u, 15u}) {
    const GapResult r = run_hidden({}, seed);
    EXPECT_TRUE(r.effects.empty()) << "seed " << seed << ": " << gap_json(r).dump(1);
    EXPECT_LT(r.gap_before.g, 1.5);
    EXPECT_DOUBLE_EQ(r.gap_after.g, r.gap_before.g);
  }
}

TEST(HiddenEffect, TwoHiddenEffectsAreBothFound) {
  const Hidden h{{{"Y_v", -0.02}, {"N_v", -0.008}, {"Y_phi", -0.002}, {"N_phi", 0.001}}};
  const GapResult r = run_hidden(h, 901);
  EXPECT_EQ(named(r), (std::vector<std::string>{"heel-coupling", "sway-damping"})) << gap_json(r).dump(1);
  expect_recovered(r, h);
}

TEST(HiddenEffect, QuadraticDragAndResistanceOffsetAreBothFound) {
  const Hidden h{{{"Y_vav", -0.05}, {"N_vav", 0.01}, {"X_0", -0.0005}}};
  const GapResult r = run_hidden(h, 903);
  EXPECT_EQ(named(r), (std::vector<std::string>{"crossflow-quadratic", "resistance-offset"})) << gap_json(r).dump(1);
  expect_recovered(r, h);
}

// The paper: coefficients fitted on the steady tests also served the oscillation tests.
// Sway damping fitted on calm water, drift and heel only shrinks the held-out PMM gap.
TEST(HiddenEffect, SwayDampingFittedOnSteadyTestsShrinksTheHeldOutOscillationGap) {
  const Hidden h{{{"Y_v", -0.02}, {"N_v", -0.008}}};
  GapOptions opt;
  opt.holdout = {TestType::sway_oscillation, TestType::yaw_oscillation};
  const GapResult r = run_hidden(h, 1001, opt);
  EXPECT_EQ(named(r), std::vector<std::string>{"sway-damping"});
  std::cout << "  held out: " << r.heldout_before.g << " -> " << r.heldout_after.g << "\n";
  EXPECT_GT(r.heldout_before.g, 3.0);
  EXPECT_LT(r.heldout_after.g, 1.5);
}

}  // namespace
}  // namespace broach::gap
