#include "solver/craft_builder.hpp"
#include "solver/force_registry.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <thread>

#include "solver/hash.hpp"
#include "solver/geometry/wetted_surface.hpp"
#include "solver/core/json_reader.hpp"
#include "solver/radiation/rankine_added_mass.hpp"

namespace broach {
namespace {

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

}  // namespace


BuiltCraft build_craft_model(const Case& c, const std::string& variant_name, const BuildOptions& opt) {
  const Variant& v = c.variant(variant_name);
  InputIssues issues;
  ForceModelSections sections = force_models_of(c);
  sections.corrections = with_file_terms(sections.corrections, c.source.parent_path());
  // A form-factor change from the corrections (the model-gap workflow's "form-factor").
  if (sections.corrections.form_factor_k_delta != 0) {
    ResistanceConfig& resistance = sections.resistance;
    resistance.form_factor_k += sections.corrections.form_factor_k_delta;
    if (!(resistance.form_factor_k >= 0 && resistance.form_factor_k <= 1))
      issues.add("/corrections/form_factor_k_delta",
                 "resistance.form_factor_k + form_factor_k_delta = " +
                     std::to_string(resistance.form_factor_k) + ", outside [0, 1]");
    issues.throw_if_any();
  }

  const MeshResolution res = opt.panels_along > 0 ? c.mesh.with_panels_along(opt.panels_along) : c.mesh;
  CraftModel m = build_craft(c, v, res);
  CraftGeometry g = measure_geometry(c, v, m);
  const Environment& env = c.environment;

  // Mass properties: hull axes -> body axes (half turn about x: S I S, S = diag(1,-1,-1)).
  const Eigen::Matrix3d S = Eigen::Vector3d(1, -1, -1).asDiagonal();
  RigidBody body;
  body.mass_kg = m.mass_kg;
  body.inertia_G_b = S * m.inertia_G_h * S;
  const int threads =
      opt.threads > 0 ? opt.threads : static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 2u));
  ModelContext context{c, sections, m, g, opt, threads};
  context.rest_added_mass_b =
      added_mass_at_rest(m, g.rest, env.rho_kg_m3, sections.radiation.limit, threads, opt.rest_added_mass);
  MadeModels made = make_force_models(context, body);
  body.added_mass_b = made.added_mass_b;
  Craft craft{.case_name = c.name,
              .variant = v.name,
              .body = body,
              .forces = std::move(made.models),
              .autopilot = sections.autopilot,
              .rho_kg_m3 = env.rho_kg_m3,
              .g_m_s2 = env.g_m_s2,
              .Lpp_m = c.hull.Lpp_m,
              .panel_length_m = m.panel_length_m};
  return BuiltCraft{std::move(craft), std::move(g), std::move(m)};
}

}  // namespace broach
