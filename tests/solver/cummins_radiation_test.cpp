// The Cummins radiation model (solver/forces/cummins_radiation): the case's choice of
// model, free decay of the KNRM craft against the frequency-domain prediction, and a
// free-sailing run in following seas.
#include "solver/forces/cummins_radiation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <numbers>

#include "knrm_craft.hpp"
#include "solver/core/input_error.hpp"
#include "solver/simulation.hpp"

namespace broach {
namespace {
using Eigen::Vector3d;
constexpr double pi = std::numbers::pi;

// The KNRM case with "radiation" replaced.
Case with_radiation(const nlohmann::json& radiation) { return with_section(testing::knrm_case(), "radiation", radiation); }

// 30 panels along (a 460-panel wetted surface) and 24 frequencies keep the database at a
// few seconds; the decay checks compare against that same database.
const nlohmann::json convolution_json = {{"model", "convolution"},
                                         {"speed_corrections", true},
                                         {"omega_from_rad_s", 0.25},
                                         {"omega_to_rad_s", 6.0},
                                         {"omega_count", 24},
                                         {"heading_deg", {0, 30, 60, 90, 120, 150, 180}}};

BuiltCraft& convolution_craft() {
  static BuiltCraft b = build_craft_model(with_radiation(convolution_json), "bare", testing::cached(30));
  return b;
}

const CumminsRadiation& cummins_of(const Craft& craft) {
  for (const auto& f : craft.forces)
    if (auto* c = dynamic_cast<const CumminsRadiation*>(f.get())) return *c;
  throw std::runtime_error("no cummins_radiation model");
}

// Bad radiation input is reported with its JSON path (exit 2 in main): an unknown model
// name, an unknown key for the convolution model, a memory out of range.
TEST(RadiationModelChoice, BadInputNamesItsJsonPath) {
  auto issues_of = [](const nlohmann::json& r) {
    try {
      build_craft_model(with_radiation(r), "bare", testing::cached(20));
    } catch (const InputError& e) {
      std::string all;
      for (const auto& i : e.issues()) all += i.where + ": " + i.message + "\n";
      return all;
    }
    return std::string("no error");
  };
  EXPECT_NE(issues_of({{"model", "convolutoin"}}).find("/radiation/model"), std::string::npos);
  EXPECT_NE(issues_of({{"model", "convolution"}, {"heave_fraction_of_critical", 0.2}})
                .find("/radiation/heave_fraction_of_critical"),
            std::string::npos);
  EXPECT_NE(issues_of({{"model", "convolution"}, {"memory_s", -1}}).find("/radiation/memory_s"),
            std::string::npos);
}

// "irregular_frequency_lid" reaches the panel method. On a frequency list through the KNRM
// hull's irregular band (3.0–5.4 rad/s, 9 frequencies; 20 panels along, head and following
// seas) the plain method's heave damping jumps between neighbouring frequencies (measured:
// 69 → 31 → 72 kN·s/m at 3.3, 3.6, 3.9 rad/s) where the whole band is irregular, so the
// database's flags (relative to the list's median condition) catch nothing. With the lid,
// heave and roll damping fall monotonically through the band, as wave damping does at short
// waves (measured B33 91 → 35 kN·s/m). The two databases have different hull keys (the lid
// is part of the method, so the cache keeps them apart).
TEST(CumminsLid, CaseLidOptionRemovesTheIrregularFrequenciesFromTheDatabase) {
  auto database = [](bool lid) {
    nlohmann::json r = {{"model", "convolution"},  {"omega_from_rad_s", 3.0},
                        {"omega_to_rad_s", 5.4},   {"omega_count", 9},
                        {"heading_deg", {0, 180}}, {"irregular_frequency_lid", lid}};
    std::pair<std::string, radiation::HydroDatabase> seen;
    BuildOptions o{20, [&](const std::string& key, std::span<const double>, std::span<const double>,
                           const std::function<radiation::HydroDatabase()>& compute) {
                     seen = {key, compute()};
                     return seen.second;
                   }};
    build_craft_model(with_radiation(r), "bare", o);
    return seen;
  };
  const auto [plain_key, plain] = database(false);
  const auto [lid_key, lid] = database(true);
  EXPECT_NE(plain_key, lid_key);
  double worst_jump = 0.0;
  for (std::size_t k = 1; k < lid.omega_rad_s.size(); ++k) {
    EXPECT_LT(lid.damping[k](2, 2), lid.damping[k - 1](2, 2)) << "B33 at " << lid.omega_rad_s[k];
    EXPECT_LT(lid.damping[k](3, 3), lid.damping[k - 1](3, 3)) << "B44 at " << lid.omega_rad_s[k];
    worst_jump = std::max(worst_jump, std::abs(std::log(plain.damping[k](2, 2) / plain.damping[k - 1](2, 2))));
  }
  EXPECT_GT(worst_jump, std::log(1.5));  // the plain method: a jump of more than 50%
}

// A case without "radiation.model" gets the frequency-dependent model (Cummins), and its
// craft is the one of "model": "convolution" written out; "model": "constant" (the Rankine
// added mass and damping as fractions of critical) stays available for comparison: the
// same force models but radiation_damping in the place of cummins_radiation.
TEST(RadiationModelChoice, ConvolutionIsTheDefaultAndConstantAnOption) {
  const auto names = [](const BuiltCraft& b) {
    std::vector<std::string> n;
    for (const auto& f : b.craft.forces) n.emplace_back(f->name());
    return n;
  };
  const Case without = with_section(testing::knrm_case(), "radiation", nlohmann::json::object());
  const BuiltCraft d = build_craft_model(without, "bare", testing::cached(20));
  const BuiltCraft e = build_craft_model(with_radiation({{"model", "convolution"}}), "bare", testing::cached(20));
  EXPECT_EQ(d.craft.body.added_mass_b, e.craft.body.added_mass_b);
  EXPECT_EQ(names(d), names(e));
  EXPECT_NO_THROW(cummins_of(d.craft));
  const BuiltCraft c = build_craft_model(with_radiation({{"model", "constant"}}), "bare", testing::cached(20));
  std::vector<std::string> expected = names(d);
  std::replace(expected.begin(), expected.end(), std::string("cummins_radiation"), std::string("radiation_damping"));
  EXPECT_EQ(names(c), expected);
  EXPECT_NE(c.craft.body.added_mass_b(2, 2), d.craft.body.added_mass_b(2, 2));  // A∞ of the database
}

// Steady harmonic motion through the model's own history (end_step at 0.02-s steps, 40 s):
// the memory force must equal the frequency-domain radiation force less its A∞ part,
//   F = −(A(ω) − A∞) ν̇ − B(ω) ν   (Ogilvie's A and B of the same K),
// for heave alone and for pitch driving heave (the coupling and the frame signs), at zero
// speed; and at U = 5 m/s the pitch moment of the STF terms, u P3 = U (A33(ω) w + B33(ω) ξ),
// ξ = ∫w dt. Tolerance 2% of the amplitude. (The raw database's A35 and A53 differ by up
// to 20% at ω = 4 rad/s on this 30-panels-along mesh.)
TEST(CumminsHarmonicMotion, MemoryForceEqualsFrequencyDomainForceLessInfiniteAddedMass) {
  const CumminsRadiation& cr = cummins_of(convolution_craft().craft);
  const radiation::RetardationFunctions& ret = cr.retardation();
  const double dt = 0.02, w0 = 0.1;
  for (double om : {1.0, 2.5, 4.0}) {
    // The model symmetrises the heave–roll–pitch block (zero-speed reciprocity).
    Matrix6d A = radiation::ogilvie_added_mass(ret, om) - ret.added_mass_infinite;
    Matrix6d B = radiation::ogilvie_damping(ret, om);
    A = (0.5 * (A + A.transpose())).eval();
    B = (0.5 * (B + B.transpose())).eval();
    for (int driven : {2, 4}) {  // heave, pitch (body rows; T signs of mesh 2 and 4 cancel)
      for (double U : {0.0, 5.0}) {
        if (U > 0 && driven == 4) continue;
        auto ws = cr.make_workspace();
        MotionState s;
        ForceInput in;
        in.state = &s;
        Wrench f;
        const int n = static_cast<int>(40 / dt);
        for (int k = 0; k <= n; ++k) {
          in.t_s = k * dt;
          const double v = w0 * std::sin(om * in.t_s);
          s.velocity_b = Vector3d(U, 0, driven == 2 ? v : 0.0);
          s.omega_b = Vector3d(0, driven == 4 ? v : 0.0, 0);
          cr.end_step(in, ws.get());
          if (k == n) f = cr.evaluate(in, ws.get());
        }
        const double t = n * dt, v = w0 * std::sin(om * t), vdot = w0 * om * std::cos(om * t);
        const double fz = -(A(2, driven) * vdot + B(2, driven) * v);
        const double amp = std::hypot(A(2, driven) * om, B(2, driven)) * w0;
        EXPECT_NEAR(f.force_b.z(), fz, 0.02 * amp) << "omega " << om << " driven " << driven;
        if (U > 0) {
          const double xi = -w0 / om * std::cos(om * t);
          const double my = U * ((A(2, 2) + ret.added_mass_infinite(2, 2)) * v + B(2, 2) * xi);
          const double fz_my =
              -(A(4, 2) * vdot + B(4, 2) * v);  // the body-frame convolution's pitch row
          const double amp_my =
              U * std::hypot(ret.added_mass_infinite(2, 2) + A(2, 2), B(2, 2) / om) * w0;
          EXPECT_NEAR(f.moment_b.y(), my + fz_my, 0.02 * amp_my) << "omega " << om;
        }
      }
    }
  }
}

// Free decay of the craft at rest with convolution radiation (hydrostatics + radiation
// only), started with a 2-cm heave, a 1-degree pitch or a 3-degree roll offset. Reference:
// the damped modes of the linear heave–roll–pitch system (M + A(ω), B(ω), C) with A and B
// from the same retardation functions at the mode's own frequency (fixed point). Roll is
// uncoupled: period within 5%, damping ratio within 30% (the log decrement over one period
// of a lightly damped decay, the hull's amplitude nonlinearity). Heave and pitch are
// strongly coupled and damped (ζ ≈ 0.15–0.2 per mode): an offset in one excites both modes
// and the extrema spacing is not one mode's period; they are reported (docs/radiation.md)
// and only checked to decay (ζ > 0.1) with a period between 1.5 and 4 s.
TEST(CumminsFreeDecay, PeriodsAndDampingMatchFrequencyDomainPrediction) {
  const BuiltCraft& b = convolution_craft();
  const Craft& craft = b.craft;
  const CumminsRadiation& cr = cummins_of(craft);
  const radiation::RetardationFunctions& ret = cr.retardation();
  const double rho_g = craft.rho_kg_m3 * craft.g_m_s2;
  const CraftGeometry& g = b.geometry;
  const double xf = g.rest.hs.waterplane_centroid_w.x();
  const double C[3] = {
      rho_g * g.rest.hs.waterplane_area_m2, rho_g * g.volume_m3 * g.rest.GM_T_m,
      rho_g * g.volume_m3 * g.rest.GM_L_m + rho_g * g.rest.hs.waterplane_area_m2 * xf * xf};
  const Matrix6d M_rb = craft.body.rigid_mass();
  const double z_rest = -g.zG_above_water_m, trim_rest = g.rest.pose.trim_rad;
  const int dof6[3] = {2, 3, 4};
  const char* names[3] = {"heave", "roll", "pitch"};
  // Hydrostatics and radiation only, on a craft of their own (the models are shared with
  // the craft of the other tests, read-only).
  AutopilotConfig off;
  off.enabled = false;
  const Craft decay{.body = craft.body,
                    .forces = with_only(craft, {"froude_krylov_hydrostatic", "cummins_radiation"}).forces,
                    .autopilot = off,
                    .rho_kg_m3 = craft.rho_kg_m3,
                    .g_m_s2 = craft.g_m_s2};
  for (int m = 0; m < 3; ++m) {
    double wn = 0, zeta = 0;
    {  // the uncoupled 1-DOF fixed point
      const int i = dof6[m];
      wn = 2.0;
      for (int it = 0; it < 50; ++it)
        wn = std::sqrt(C[m] / (M_rb(i, i) + radiation::ogilvie_added_mass(ret, wn)(i, i)));
      zeta = radiation::ogilvie_damping(ret, wn)(i, i) /
             (2 * (M_rb(i, i) + radiation::ogilvie_added_mass(ret, wn)(i, i)) * wn);
    }
    MotionState s;
    s.position_e = Vector3d(0, 0, z_rest + (m == 0 ? 0.02 : 0.0));
    s.euler_rad = Vector3d(m == 1 ? 3 * pi / 180 : 0.0, trim_rest + (m == 2 ? pi / 180 : 0.0), 0);
    RunConditions cond;
    cond.initial_state = &s;
    RunSettings set;
    set.duration_s = 4 * 2 * pi / wn;
    set.dt_s = 0.02;
    set.ramp_steps = 0;
    const RunResult r = simulate(decay, cond, set);
    ASSERT_EQ(r.status, RunStatus::completed);
    const Channel ch = m == 0 ? Channel::z_e : m == 1 ? Channel::roll : Channel::pitch;
    const double rest = m == 0 ? z_rest : m == 2 ? trim_rest : 0.0;
    // Successive extrema of y - rest: period from their spacing, damping from their decay.
    std::vector<double> te, ye;
    const auto t = r.trace.column(Channel::t), y = r.trace.column(ch);
    const double y0 = std::abs(y[0] - rest);
    for (std::size_t k = 1; k + 1 < y.size(); ++k) {
      const double a = y[k - 1] - rest, c = y[k] - rest, d = y[k + 1] - rest;
      if (std::abs(c) < 0.03 * y0) continue;  // below 3% of the start: coupling and round-off
      if ((c > a && c >= d) || (c < a && c <= d)) {
        te.push_back(t[k]);
        ye.push_back(std::abs(c));
      }
    }
    ASSERT_GE(te.size(), 3u) << names[m];
    const double T = 2 * (te.back() - te.front()) / double(te.size() - 1);
    const double delta = std::log(ye[0] / ye[2]);  // over one period
    const double zeta_sim = delta / std::sqrt(4 * pi * pi + delta * delta);
    std::cout << names[m] << ": predicted T " << 2 * pi / wn << " s, zeta " << zeta
              << "; simulated T " << T << " s, zeta " << zeta_sim << "\n";
    if (m == 1) {  // roll: uncoupled, lightly damped
      EXPECT_NEAR(T * wn / (2 * pi), 1.0, 0.05) << names[m];
      EXPECT_NEAR(zeta_sim / zeta, 1.0, 0.3) << names[m];
    } else {  // heave and pitch: strongly coupled and damped; reported, checked loosely
      EXPECT_GT(zeta_sim, 0.1) << names[m];
      EXPECT_GT(T, 1.5) << names[m];
      EXPECT_LT(T, 4.0) << names[m];
    }
  }
}

// Free sailing at Fr 0.40, H/λ 0.06, λ/L 1.2, heading 0 with convolution radiation: the run
// completes upright and is bitwise reproducible (the history lives in the run's workspace).
TEST(CumminsFreeSailing, FollowingSeasRunCompletesAndIsBitwiseReproducible) {
  BuiltCraft& b = convolution_craft();
  const CalmWaterState cs = testing::calm_state(b, 0.4);
  const RunConditions cond = free_sailing_conditions(b.craft, cs, 0.06, 1.2, 0.0);
  RunSettings set;
  set.duration_s = 40;
  const RunResult r1 = simulate(b.craft, cond, set);
  ASSERT_EQ(r1.status, RunStatus::completed) << r1.message;
  for (std::size_t i = 0; i < r1.trace.rows.size(); ++i)
    ASSERT_LT(std::abs(r1.trace(i, Channel::roll)), 10 * pi / 180);
  const RunResult r2 = simulate(b.craft, cond, set);
  ASSERT_EQ(r1.trace.rows.size(), r2.trace.rows.size());
  EXPECT_EQ(0, std::memcmp(r1.trace.rows.data(), r2.trace.rows.data(),
                           r1.trace.rows.size() * sizeof(r1.trace.rows[0])));
}

}  // namespace
}  // namespace broach
