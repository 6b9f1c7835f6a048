#include "solver/craft_builder.hpp"
#include "solver/force_sections.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <thread>

#include "solver/bem_case.hpp"
#include "solver/forces/corrections.hpp"
#include "solver/forces/crossflow_drag.hpp"
#include "solver/forces/cummins_radiation.hpp"
#include "solver/forces/froude_krylov.hpp"
#include "solver/forces/manoeuvring.hpp"
#include "solver/forces/roll_damping.hpp"
#include "solver/forces/skeg_lift.hpp"
#include "solver/forces/slender_body_hull.hpp"
#include "solver/forces/radiation_damping.hpp"
#include "solver/forces/resistance.hpp"
#include "solver/forces/waterjet.hpp"
#include "solver/hash.hpp"
#include "solver/geometry/wetted_surface.hpp"
#include "solver/json_reader.hpp"
#include "solver/radiation/frequency_domain.hpp"
#include "solver/radiation/rankine_added_mass.hpp"

namespace broach {
namespace {
constexpr double deg = std::numbers::pi / 180;

// Body-frame 6x6 added mass at G from the mean wetted surface at rest. "mixed": the
// horizontal-plane modes and roll (surge, sway, roll, yaw: low encounter frequency in
// following seas) take the zero-frequency (rigid wall) limit among themselves; every
// term involving heave or pitch (natural frequencies well above sqrt(g/L)) takes the
// infinite-frequency (phi = 0) limit.
// Everything the rest added mass depends on, exactly: the method, the limit, rho, G and
// every wetted panel's corners (the text of each double reads back as that double).
std::string added_mass_key(const Mesh& wet, const Eigen::Vector3d& G_w, double rho, AddedMassLimit limit) {
  std::string text = "broach-rankine-added-mass-1 ";
  text += limit == AddedMassLimit::zero_frequency       ? "zero_frequency"
          : limit == AddedMassLimit::infinite_frequency ? "infinite_frequency"
                                                        : "mixed";
  auto add = [&](double v) {
    text += ' ';
    text += exact_text(v);
  };
  add(rho);
  for (int k = 0; k < 3; ++k) add(G_w[k]);
  for (std::size_t i = 0; i < wet.size(); ++i) {
    if (wet.is_internal(i)) text += " i";
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) add(wet.vertices[wet.triangles[i][c]][k]);
  }
  return hex64(fnv1a64(text));
}

Matrix6d added_mass_limits(const Mesh& wet, const Eigen::Vector3d& G_w, double rho, AddedMassLimit limit,
                           int threads) {
  using radiation::FreeSurfaceImage;
  auto solve = [&](FreeSurfaceImage img) {
    Matrix6d A = radiation::added_mass_z_up_to_body(radiation::rankine_added_mass(wet, G_w, rho, img));
    return Matrix6d(0.5 * (A + A.transpose()));
  };
  if (limit == AddedMassLimit::zero_frequency) return solve(FreeSurfaceImage::rigid_wall);
  if (limit == AddedMassLimit::infinite_frequency) return solve(FreeSurfaceImage::zero_potential);
  // The two limits are independent solves (each single-threaded): side by side when
  // the build may use two threads, bitwise the same either way.
  Matrix6d A0, Ainf;
  if (threads >= 2) {
    std::exception_ptr failed;
    std::thread other([&] {
      try {
        Ainf = solve(FreeSurfaceImage::zero_potential);
      } catch (...) {
        failed = std::current_exception();
      }
    });
    try {
      A0 = solve(FreeSurfaceImage::rigid_wall);
    } catch (...) {
      other.join();
      throw;
    }
    other.join();
    if (failed) std::rethrow_exception(failed);
  } else {
    A0 = solve(FreeSurfaceImage::rigid_wall);
    Ainf = solve(FreeSurfaceImage::zero_potential);
  }
  Matrix6d A = Ainf;
  const int horizontal[] = {0, 1, 3, 5};
  for (int i : horizontal)
    for (int j : horizontal) A(i, j) = A0(i, j);
  return A;
}

Matrix6d added_mass_at_rest(const CraftModel& m, const Equilibrium& rest, double rho,
                            AddedMassLimit limit, int threads, const AddedMassSource& source) {
  const Eigen::Isometry3d X_wh = rest.pose.X_wh();
  const Mesh wet = wetted_mesh(m.mesh_h, X_wh);
  const Eigen::Vector3d G_w = X_wh * m.G_h;
  const auto compute = [&] { return added_mass_limits(wet, G_w, rho, limit, threads); };
  if (!source) return compute();
  return source(added_mass_key(wet, G_w, rho, limit), compute);
}

// The hydrodynamic database of the mean wetted surface at rest, about G, in the BEM mesh
// frame (the water frame w of the rest pose: x fwd, y port, z up), at the configured
// frequencies and headings, with the ω → 0 and ω → ∞ limits of the Rankine solver. The
// surface is the one `broach bem CASE` uses (rest_wetted_surface: made triangle-symmetric
// for the port–starboard solve), so both share a hull key and a cache. From `source` if
// given (a cache), else computed; deterministic for any thread count.
radiation::HydroDatabase rest_database(const Case& c, const CraftModel& m, const Equilibrium& rest,
                                       const CumminsRadiationConfig& cfg, const HydroDatabaseSource& source,
                                       int threads) {
  const CaseWettedSurface wet = rest_wetted_surface(
      m, rest, "case " + c.name + ", variant " + m.variant + ", panel length " + std::to_string(m.panel_length_m) + " m");
  radiation::BemOptions o;
  o.rho = c.environment.rho_kg_m3;
  o.g = c.environment.g_m_s2;
  o.irregular_frequency_lid = cfg.irregular_frequency_lid;
  const std::vector<double> omegas = radiation::uniform_omegas(cfg.omega_from_rad_s, cfg.omega_to_rad_s, cfg.omega_count);
  std::vector<double> headings;
  for (double h : cfg.heading_deg) headings.push_back(h * deg);
  std::sort(headings.begin(), headings.end());
  // The body (its Rankine assembly, seconds on a ship) is made only when the database is
  // computed: a cached database costs the key's hash.
  const auto compute = [&] {
    const radiation::BemBody body(wet.wetted_w, wet.G_w, o);
    return radiation::build_hydro_database(wet.wetted_w, body, omegas, headings, threads, wet.description);
  };
  if (!source) return compute();
  return source(radiation::hull_key(wet.wetted_w, wet.G_w, o), omegas, headings, compute);
}

}  // namespace


BuiltCraft build_craft_model(const Case& c, const std::string& variant_name, const BuildOptions& opt) {
  const Variant& v = c.variant(variant_name);
  InputIssues issues;
  ForceModelSections sections = force_models_of(c);
  const AutopilotConfig& autopilot = sections.autopilot;
  const RadiationSettings& radiation = sections.radiation;
  ResistanceConfig& resistance = sections.resistance;
  const WaterjetConfig& waterjet = sections.waterjet;
  const ManoeuvringConfig& manoeuvring = sections.manoeuvring;
  const CrossflowDragConfig& crossflow = sections.crossflow;
  const SkegLiftConfig& skeg_lift = sections.skeg_lift;
  const RollDampingConfig& roll = sections.roll;
  CorrectionsConfig corrections = sections.corrections;
  corrections = with_file_terms(corrections, c.source.parent_path());
  // A form-factor change from the corrections (the model-gap workflow's "form-factor").
  if (corrections.form_factor_k_delta != 0) {
    resistance.form_factor_k += corrections.form_factor_k_delta;
    if (!(resistance.form_factor_k >= 0 && resistance.form_factor_k <= 1))
      issues.add("/corrections/form_factor_k_delta",
                 "resistance.form_factor_k + form_factor_k_delta = " +
                     std::to_string(resistance.form_factor_k) + ", outside [0, 1]");
    issues.throw_if_any();
  }

  const MeshResolution res = opt.panels_along > 0 ? c.mesh.with_panels_along(opt.panels_along) : c.mesh;
  BuiltCraft out{Craft{}, CraftGeometry{}, build_craft(c, v, res)};
  const CraftModel& m = out.model;
  out.geometry = measure_geometry(c, v, m);
  const CraftGeometry& g = out.geometry;
  const Environment& env = c.environment;

  Craft& craft = out.craft;
  craft.case_name = c.name;
  craft.variant = v.name;
  craft.rho_kg_m3 = env.rho_kg_m3;
  craft.g_m_s2 = env.g_m_s2;
  craft.Lpp_m = c.hull.Lpp_m;
  craft.panel_length_m = m.panel_length_m;
  craft.autopilot = autopilot;

  // Mass properties: hull axes -> body axes (half turn about x: S I S, S = diag(1,-1,-1)).
  const Eigen::Matrix3d S = Eigen::Vector3d(1, -1, -1).asDiagonal();
  craft.body.mass_kg = m.mass_kg;
  craft.body.inertia_G_b = S * m.inertia_G_h * S;
  const int threads =
      opt.threads > 0 ? opt.threads : static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 2u));
  const Matrix6d A_rest =
      added_mass_at_rest(m, g.rest, env.rho_kg_m3, radiation.limit, threads, opt.rest_added_mass);
  craft.body.added_mass_b = A_rest;

  // Force models, in evaluation order (the Froude-Krylov model first: it measures the
  // instantaneous wetted surface for the friction model).
  FroudeKrylovConfig fk;
  fk.rho_kg_m3 = env.rho_kg_m3;
  fk.g_m_s2 = env.g_m_s2;
  craft.forces.push_back(
      std::make_unique<FroudeKrylovHydrostatic>(transformed(m.mesh_h, X_bh(m.G_h)), fk));

  // The bare hull's lateral forces: Clarke's regressions or slender-body theory on the
  // sections of the rest wetted surface (one strip per panel length).
  std::unique_ptr<ForceModel> hull_model;
  if (manoeuvring.source == HullLateralSource::slender_body) {
    const int strips = std::max(20, static_cast<int>(std::lround(g.Lwl_m / m.panel_length_m)));
    const Mesh wet = wetted_mesh(m.mesh_h, g.rest.pose.X_wh());
    const double zG = g.rest.pose.zG_w_m;
    const auto compute = [&] { return measure_slender_body_sections(wet, zG, env.rho_kg_m3, strips); };
    hull_model = std::make_unique<SlenderBodyHull>(
        SlenderBodyHullConfig{manoeuvring.wave_terms},
        opt.slender_sections ? opt.slender_sections(slender_sections_key(wet, zG, env.rho_kg_m3, strips), compute)
                             : compute());
  } else {
    auto clarke = std::make_unique<Manoeuvring>(manoeuvring, g, env);
    craft.body.added_mass_b += clarke->added_mass_b();
    hull_model = std::move(clarke);
  }
  auto correction_model = std::make_unique<Corrections>(corrections, g, env);
  // Acceleration-proportional terms (injected Y_vdot, N_rdot, or the regression's added
  // mass when asked for) belong on the left-hand side with the panel added mass.
  craft.body.added_mass_b += correction_model->added_mass_b();

  const double rho_g = env.rho_kg_m3 * env.g_m_s2;
  const Eigen::Vector3d stiffness(rho_g * g.rest.hs.waterplane_area_m2,
                                  rho_g * g.volume_m3 * g.rest.GM_T_m,
                                  rho_g * g.volume_m3 * g.rest.GM_L_m);
  const Matrix6d M = craft.body.total_mass();
  const Eigen::Vector3d mass_diag(M(2, 2), M(3, 3), M(4, 4));
  if (radiation.convolution) {
    // Cummins: A∞ of heave, roll, pitch on the left-hand side (replacing the Rankine limits
    // of that block), the memory, speed terms and diffraction as a force (cummins_radiation.hpp).
    auto cummins = std::make_unique<CumminsRadiation>(rest_database(c, m, g.rest, radiation.cummins, opt.hydro_database, threads),
                                                      radiation.cummins);
    const int hrp[3] = {2, 3, 4};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        craft.body.added_mass_b(hrp[i], hrp[j]) += cummins->added_mass_infinite_b()(i, j) - A_rest(hrp[i], hrp[j]);
    craft.forces.push_back(std::move(cummins));
  } else {
    craft.forces.push_back(std::make_unique<RadiationDamping>(radiation.damping, stiffness, mass_diag));
  }
  craft.forces.push_back(
      std::make_unique<CalmWaterResistance>(g, env, resistance, waterjet.nozzle_z_above_base_m));
  craft.forces.push_back(std::make_unique<Waterjet>(g, env, waterjet));
  craft.forces.push_back(std::move(hull_model));
  craft.forces.push_back(std::make_unique<CrossflowDrag>(crossflow, g, env));
  if (!g.skegs.empty()) craft.forces.push_back(std::make_unique<SkegLift>(skeg_lift, g, env));
  craft.forces.push_back(std::make_unique<RollDamping>(roll, g, env, M(3, 3)));
  craft.forces.push_back(std::move(correction_model));
  return out;
}

}  // namespace broach
