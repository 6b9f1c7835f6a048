// The correction block (solver/forces/corrections.hpp): terms in the paper's primes,
// names the model-gap workflow injects, the corrections file.
#include "solver/forces/corrections.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "knrm_craft.hpp"
#include "solver/craft_builder.hpp"
#include "solver/forces/resistance.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/json_reader.hpp"

namespace broach {
namespace {

const PrimeBasis kBasis{1025, 18.5, 5.0, SpeedBasis::instantaneous};

struct Eval {
  MotionState s;
  ForceInput in;
  Eval(double u, double v, double r, double phi = 0) {
    s.velocity_b = {u, v, 0};
    s.omega_b = {0, 0, r};
    s.euler_rad = {phi, 0, 0};
    in.state = &s;
  }
};

Wrench apply_terms(const std::vector<CorrectionTerm>& terms, const Eval& e) {
  CorrectionsConfig cfg;
  cfg.terms = terms;
  return Corrections(cfg, kBasis).evaluate(e.in, nullptr);
}

// The defining form: a term Y_v = c gives Y = 1/2 rho U^2 B L c v' with v' = v/U,
// U = sqrt(u^2 + v^2). Tolerance 1e-13 relative (round-off).
TEST(CorrectionTerms, SwayTermReproducesHalfRhoU2BLcVPrime) {
  const double c = -0.0123, u = 10, v = 0.7, U = std::hypot(u, v);
  const Eval e(u, v, 0.05);
  const Wrench w = apply_terms({parse_term("Y_v", c)}, e);
  EXPECT_NEAR(w.force_b.y() / (0.5 * 1025 * U * U * 5.0 * 18.5 * c * (v / U)), 1.0, 1e-13);
  EXPECT_EQ(w.force_b.x(), 0.0);
  EXPECT_EQ(w.moment_b.norm(), 0.0);
}

// Every (force, regressor) pair against the prime form F = scale c f(v', r', phi, u')
// with scale 1/2 rho U^2 (B L | B^2 L | B L^2): the exact, division-free evaluation agrees
// to round-off (1e-12 relative) at a state with all regressors non-zero.
TEST(CorrectionTerms, EveryTermMatchesItsPrimeDefinition) {
  const double u = 8.5, v = -0.9, r = 0.07, phi = 0.12, c = 0.37;
  const double U = std::hypot(u, v), L = 18.5, B = 5.0, q = 0.5 * 1025 * U * U;
  const double vp = v / U, rp = r * L / U, up = u / U - 1;
  const Eval e(u, v, r, phi);
  int checked = 0;
  for (const std::string& name : correction_names()) {
    const CorrectionTerm t = parse_term(name, c);
    if (is_acceleration(t.regressor)) continue;
    const Wrench w = Corrections::term_wrench(t, kBasis, e.in);
    const double f = regressor_value(t.regressor, vp, rp, phi, up);
    double expected = 0, got = 0;
    switch (t.dof) {
      case CorrectionDof::X:
        expected = q * B * L * c * f;
        got = w.force_b.x();
        break;
      case CorrectionDof::Y:
        expected = q * B * L * c * f;
        got = w.force_b.y();
        break;
      case CorrectionDof::K:
        expected = q * B * B * L * c * f;
        got = w.moment_b.x();
        break;
      case CorrectionDof::N:
        expected = q * B * L * L * c * f;
        got = w.moment_b.z();
        break;
    }
    EXPECT_NEAR(got / expected, 1.0, 1e-12) << name;
    ++checked;
  }
  EXPECT_EQ(checked, 44);  // 4 forces x 11 velocity/angle regressors
  // phi|phi| by hand: odd in phi, quadratic in its size (heel-coupling suppression).
  const Eval heeled(u, v, r, -0.2);
  EXPECT_NEAR(Corrections::term_wrench(parse_term("N_phiaphi", c), kBasis, heeled.in).moment_b.z(),
              q * B * L * L * c * (-0.04), 1e-9 * q * B * L * L);
}

// The names of the model-gap effect library (docs/model-gap.md) all parse to the intended
// terms.
TEST(CorrectionNames, ModelGapLibraryNamesParse) {
  struct Named {
    const char* name;
    CorrectionDof dof;
    Regressor reg;
  };
  const Named cases[] = {{"Y_v", CorrectionDof::Y, Regressor::v},
                         {"N_v", CorrectionDof::N, Regressor::v},
                         {"Y_r", CorrectionDof::Y, Regressor::r},
                         {"N_r", CorrectionDof::N, Regressor::r},
                         {"Y_vav", CorrectionDof::Y, Regressor::v_abs_v},
                         {"N_vav", CorrectionDof::N, Regressor::v_abs_v},
                         {"Y_phi", CorrectionDof::Y, Regressor::phi},
                         {"N_phi", CorrectionDof::N, Regressor::phi},
                         {"K_v", CorrectionDof::K, Regressor::v},
                         {"Y_vdot", CorrectionDof::Y, Regressor::vdot},
                         {"N_rdot", CorrectionDof::N, Regressor::rdot},
                         {"X_0", CorrectionDof::X, Regressor::one},
                         {"X_u", CorrectionDof::X, Regressor::u},
                         {"N_vphi", CorrectionDof::N, Regressor::v_phi},
                         {"Y_rar", CorrectionDof::Y, Regressor::r_abs_r},
                         {"N_var", CorrectionDof::N, Regressor::v_abs_r},
                         {"Y_rav", CorrectionDof::Y, Regressor::r_abs_v}};
  for (const auto& c : cases) {
    const CorrectionTerm t = parse_term(c.name, 1.5);
    EXPECT_EQ(t.dof, c.dof) << c.name;
    EXPECT_EQ(t.regressor, c.reg) << c.name;
    EXPECT_EQ(t.coefficient, 1.5);
    EXPECT_EQ(t.name(), c.name);
  }
  EXPECT_EQ(correction_names().size(), 52u);  // 4 forces x 13 regressors
  EXPECT_THROW(parse_term("Y_w", 1), InputError);
  EXPECT_THROW(parse_term("y_v", 1), InputError);
  EXPECT_FALSE(find_term("Z_v", 1));
}

// The case section: both spellings of a term, and every bad entry reported with its
// JSON path (unknown name, unknown regressor, unknown key), all at once.
TEST(CorrectionConfigParse, BothSpellingsAndEveryIssueWithItsPath) {
  const auto j = nlohmann::json::parse(R"({
    "terms": [
      {"name": "Y_v", "value": -0.01},
      {"force": "N", "regressor": "phi", "coefficient": 0.002},
      {"name": "Y_w", "value": 1},
      {"force": "N", "regressor": "w'", "coefficient": 1},
      {"name": "K_v", "value": 0.1, "unit": "N"}
    ],
    "speed": "instantaneous"
  })");
  InputIssues issues;
  JsonReader r(j, "/manoeuvring/corrections", issues);
  const CorrectionsConfig cfg = parse_corrections_config(r);
  ASSERT_EQ(cfg.terms.size(), 3u);
  EXPECT_EQ(cfg.terms[0].name(), "Y_v");
  EXPECT_EQ(cfg.terms[1].name(), "N_phi");
  EXPECT_EQ(cfg.terms[1].coefficient, 0.002);
  EXPECT_EQ(cfg.terms[2].name(), "K_v");
  ASSERT_EQ(issues.size(), 3u);
  try {
    issues.throw_if_any();
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues()[0].where, "/manoeuvring/corrections/terms/2/name");
    EXPECT_EQ(e.issues()[1].where, "/manoeuvring/corrections/terms/3/regressor");
    EXPECT_EQ(e.issues()[2].where, "/manoeuvring/corrections/terms/4/unit");
  }
}

// The corrections file written by the model-gap workflow: a round trip keeps every term
// bit for bit, and a bad file names the file and the JSON path.
TEST(CorrectionFile, RoundTripAndBadEntriesNamed) {
  const auto dir = std::filesystem::temp_directory_path() / "broach_corrections_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "corrections.json";
  const std::vector<CorrectionTerm> terms{parse_term("Y_v", -0.0123456789012345),
                                          parse_term("N_phi", 1e-3), parse_term("X_0", -0.002)};
  save_corrections_file(file, {terms, 0.0625}, "test");
  const CorrectionsFile back = load_corrections_file(file);
  ASSERT_EQ(back.terms.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.terms[i].name(), terms[i].name());
    EXPECT_EQ(back.terms[i].coefficient, terms[i].coefficient);
  }
  EXPECT_EQ(back.form_factor_k_delta, 0.0625);
  // The case section naming the file picks its terms and its form-factor change up.
  CorrectionsConfig cfg;
  cfg.terms = {parse_term("K_v", 0.01)};
  cfg.file = "corrections.json";
  cfg.form_factor_k_delta = 0.01;
  const CorrectionsConfig merged = with_file_terms(cfg, dir);
  EXPECT_EQ(merged.terms.size(), 4u);
  EXPECT_DOUBLE_EQ(merged.form_factor_k_delta, 0.0725);

  const auto bad = dir / "bad.json";
  std::ofstream(bad)
      << R"({"terms": [{"name": "Y_v", "value": 1, "stderr": 0.1}, {"name": "N_q", "value": 2}]})";
  try {
    load_corrections_file(bad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].where, bad.string() + ": /terms/1/name");
  }
  std::ofstream(bad) << R"({"terms": [], "form_factor_k_delta": "big"})";
  try {
    load_corrections_file(bad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].where, bad.string() + ": /form_factor_k_delta");
  }
  std::ofstream(bad) << "{ not json";
  EXPECT_THROW(load_corrections_file(bad), InputError);
  std::filesystem::remove_all(dir);
}

// The form-factor effect of the model-gap workflow travels in the corrections file as
// form_factor_k_delta and reaches the resistance model of every run: k of (1 + k) R_F is
// the case's k plus the delta, exactly; a delta that takes k out of [0, 1] is refused,
// naming its path.
TEST(CorrectionFile, FormFactorChangeReachesTheResistanceModel) {
  const auto dir = std::filesystem::temp_directory_path() / "broach_corrections_ff_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ifstream in(std::string(BROACH_SOURCE_DIR) + "/cases/knrm-concept2/case.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["corrections"]["file"] = "fitted.json";
  const double k0 = j["resistance"].value("form_factor_k", 0.0);
  std::ofstream(dir / "case.json") << j.dump(2);
  const auto k_of = [](const BuiltCraft& b) {
    for (const auto& f : b.craft.forces)
      if (f->name() == "resistance") return dynamic_cast<const CalmWaterResistance&>(*f).config().form_factor_k;
    return -1.0;
  };
  save_corrections_file(dir / "fitted.json", {{parse_term("X_0", -1e-3)}, 0.125});
  const Case c = load_case(dir / "case.json");
  EXPECT_EQ(k_of(build_craft_model(c, "bare", testing::cached(12))), k0 + 0.125);

  save_corrections_file(dir / "fitted.json", {{}, -0.5 - k0});
  try {
    build_craft_model(c, "bare", testing::cached(12));
    FAIL() << "a negative form factor was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].where, "/corrections/form_factor_k_delta");
  }
  std::filesystem::remove_all(dir);
}

// Acceleration terms become added mass: Y_vdot = c means Y = 1/2 rho U^2 B L c vdot'
// = 1/2 rho B L^2 c vdot, i.e. A(v, v) = -1/2 rho B L^2 c on the left-hand side;
// N_rdot: A(r, r) = -1/2 rho B L^4 c; K_vdot: A(p, v) = -1/2 rho B^2 L^2 c. They add no
// force. Tolerance 1e-12 relative.
TEST(CorrectionAddedMass, AccelerationTermsBecomeAddedMass) {
  CorrectionsConfig cfg;
  cfg.terms = {parse_term("Y_vdot", -0.02), parse_term("N_rdot", -0.001),
               parse_term("K_vdot", 0.003), parse_term("Y_vdot", -0.01)};  // duplicates add up
  const Corrections m(cfg, kBasis);
  const double L = 18.5, B = 5.0, h = 0.5 * 1025;
  EXPECT_NEAR(m.added_mass_b()(1, 1) / (h * B * L * L * 0.03), 1.0, 1e-12);
  EXPECT_NEAR(m.added_mass_b()(5, 5) / (h * B * L * L * L * L * 0.001), 1.0, 1e-12);
  EXPECT_NEAR(m.added_mass_b()(3, 1) / (-h * B * B * L * L * 0.003), 1.0, 1e-12);
  EXPECT_TRUE(m.force_terms().empty());
  EXPECT_EQ(m.evaluate(Eval(10, 1, 0.1).in, nullptr).vector().norm(), 0.0);
}

// U -> 0: at rest every term gives exactly zero; creeping, forces stay finite and small.
// In straight steady running (v = r = phi = 0, u = U) every term but the constants
// (X_0, Y_0, K_0, N_0: offsets by design) vanishes.
TEST(CorrectionStraightRunning, TermsVanishAtRestAndInStraightRunning) {
  std::vector<CorrectionTerm> all, non_constant;
  for (const std::string& name : correction_names()) {
    all.push_back(parse_term(name, 0.5));
    if (all.back().regressor != Regressor::one) non_constant.push_back(all.back());
  }
  EXPECT_EQ(apply_terms(all, Eval(0, 0, 0)).vector().norm(), 0.0);
  const Wrench creep = apply_terms(all, Eval(0, 1e-5, 1e-6, 0.1));
  EXPECT_TRUE(creep.vector().allFinite());
  EXPECT_LT(creep.vector().norm(), 1e-3);
  EXPECT_EQ(apply_terms(non_constant, Eval(12, 0, 0)).vector().norm(), 0.0);
}

// Reference-speed basis: U is the run's reference speed, so u' = u/U0 - 1 measures the
// surge perturbation (X_u = c gives X = 1/2 rho U0^2 B L c (u/U0 - 1)).
TEST(CorrectionTerms, ReferenceSpeedBasisUsesU0) {
  CorrectionsConfig cfg;
  cfg.speed = SpeedBasis::reference;
  cfg.terms = {parse_term("X_u", -0.05)};
  Eval e(11, 0, 0);
  e.in.reference_speed_mps = 10;
  const double X = Corrections(cfg, kBasis).evaluate(e.in, nullptr).force_b.x();
  EXPECT_NEAR(X / (0.5 * 1025 * 100 * 5.0 * 18.5 * -0.05 * 0.1), 1.0, 1e-12);
}

}  // namespace
}  // namespace broach
