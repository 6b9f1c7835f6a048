// broach bem: the frequency-domain panel method's hydrodynamic database of a case's hull
// (mean wetted surface at rest, about G) or of a mesh file (its part below z = 0, about
// the file's origin).
//
//   broach bem (CASE [--variant V] [--panels-along N] | --mesh FILE.stl|FILE.gdf|FILE.dat)
//              (--omega LIST | --omega-range FROM,TO,N) [--heading-deg LIST] [--json]
//              [-o DB.h5] [--cache DIR] [--wamit PREFIX [--ulen L]] [--rho R] [--g G]
//              [--lid [--lid-panel-size M]] [-j N]
//
// All input is checked first (every problem one line, exit 2) and nothing is written
// until the database is complete; files are written to a temporary name and renamed.
// docs/cli.md describes every option and key; docs/bem.md the method.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "solver/bem_case.hpp"
#include "solver/geometry/mesh_check.hpp"
#include "solver/geometry/mesh_io.hpp"
#include "solver/geometry/wetted_surface.hpp"
#include "solver/core/input_error.hpp"
#include "solver/radiation/hydro_database.hpp"
#include "solver/radiation/wamit_io.hpp"
#include "sweep/hydro_database_store.hpp"

namespace broach::app {
namespace {

namespace fs = std::filesystem;
using namespace broach::radiation;
using ojson = nlohmann::ordered_json;
constexpr double kDeg = std::numbers::pi / 180.0;

struct BemOptionsCli {
  std::string case_path, mesh_path, variant;
  int panels_along = 0;
  std::vector<double> omega, omega_range, heading_deg{0.0};
  bool json = false, lid = false;
  std::string output, cache_dir, wamit_prefix;
  double ulen = 1.0, lid_panel_size_m = 0.0;
  std::optional<double> rho, g;
  int threads = 1;
};

void check_output_dir(const std::string& path, const std::string& option, InputIssues& issues) {
  if (path.empty()) return;
  const fs::path dir = fs::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty() && !fs::is_directory(dir, ec))
    issues.add(option, "directory \"" + dir.string() + "\" does not exist");
}

std::vector<double> frequencies(const BemOptionsCli& o, InputIssues& issues) {
  std::vector<double> w;
  if (o.omega.empty() == o.omega_range.empty()) {
    issues.add("--omega",
               "give the frequencies with --omega LIST or --omega-range FROM,TO,N (one of them)");
    return w;
  }
  if (!o.omega.empty()) {
    w = o.omega;
  } else if (o.omega_range.size() != 3) {
    issues.add("--omega-range",
               "expected FROM,TO,N, got " + std::to_string(o.omega_range.size()) + " numbers");
    return w;
  } else {
    const double n = o.omega_range[2];
    if (!(n >= 1) || n != std::floor(n) || n > 10000) {
      issues.add("--omega-range",
                 "N must be a whole number in [1, 10000], got " + std::to_string(n));
      return w;
    }
    if (n > 1 && !(o.omega_range[1] > o.omega_range[0]))
      issues.add("--omega-range", "TO must be greater than FROM");
    w = uniform_omegas(o.omega_range[0], o.omega_range[1], static_cast<int>(n));
  }
  const char* opt = o.omega.empty() ? "--omega-range" : "--omega";
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!(w[i] > 0.0) || !std::isfinite(w[i]))
      issues.add(opt, "frequencies must be finite and > 0 rad/s, got " + std::to_string(w[i]));
    else if (i > 0 && !(w[i] > w[i - 1]))
      issues.add(opt, "frequencies must be increasing, got " + std::to_string(w[i]) + " after " +
                          std::to_string(w[i - 1]));
  }
  return w;
}

ojson matrix_json(const Matrix6d& m) {
  ojson a = ojson::array();
  for (int i = 0; i < 6; ++i) {
    ojson row = ojson::array();
    for (int j = 0; j < 6; ++j) row.push_back(m(i, j));
    a.push_back(row);
  }
  return a;
}

ojson excitation_json(const std::vector<std::vector<Vector6cd>>& x) {
  ojson per_w = ojson::array();
  for (const auto& headings : x) {
    ojson per_h = ojson::array();
    for (const Vector6cd& v : headings) {
      ojson re = ojson::array(), im = ojson::array();
      for (int i = 0; i < 6; ++i) {
        re.push_back(v(i).real());
        im.push_back(v(i).imag());
      }
      per_h.push_back({{"re", re}, {"im", im}});
    }
    per_w.push_back(per_h);
  }
  return per_w;
}

void print_json(const HydroDatabase& db, const std::string& frame, bool symmetric,
                double first_irregular_omega, std::ostream& out) {
  ojson j;
  j["hull_key"] = db.hull_key;
  j["description"] = db.description;
  j["frame"] = frame;
  j["reference_point_m"] = {db.reference_point_m.x(), db.reference_point_m.y(),
                            db.reference_point_m.z()};
  j["rho_kg_m3"] = db.rho_kg_m3;
  j["g_m_s2"] = db.g_m_s2;
  j["panels"] = db.panel_count;
  j["symmetric"] = symmetric;
  // null with the lid (removed): BemBody::first_irregular_omega_estimate
  j["first_irregular_frequency_estimate_rad_s"] =
      std::isfinite(first_irregular_omega) ? ojson(first_irregular_omega) : ojson(nullptr);
  j["omega_rad_s"] = db.omega_rad_s;
  ojson h = ojson::array();
  for (double b : db.heading_rad) h.push_back(b / kDeg);
  j["heading_deg"] = h;
  ojson a = ojson::array(), b = ojson::array();
  for (std::size_t w = 0; w < db.omega_rad_s.size(); ++w) {
    a.push_back(matrix_json(db.added_mass[w]));
    b.push_back(matrix_json(db.damping[w]));
  }
  j["added_mass"] = a;
  j["damping"] = b;
  j["added_mass_zero_frequency"] = matrix_json(db.added_mass_zero);
  j["added_mass_infinite_frequency"] = matrix_json(db.added_mass_infinite);
  j["froude_krylov"] = excitation_json(db.froude_krylov);
  j["diffraction"] = excitation_json(db.diffraction);
  j["reciprocal_condition"] = db.reciprocal_condition;
  j["irregular"] = db.irregular;
  out << j.dump(2) << "\n";
}

void print_text(const HydroDatabase& db, const std::string& frame, bool symmetric,
                std::ostream& out) {
  out << db.description << "\n"
      << db.panel_count << " panels" << (symmetric ? " (port-starboard symmetry used)" : "") << ", "
      << frame << ", about (" << db.reference_point_m.x() << ", " << db.reference_point_m.y()
      << ", " << db.reference_point_m.z() << ") m\nhull_key " << db.hull_key << "\n";
  out << " omega_rad_s       A11       A22       A33       A44       A55       A66"
         "       B11       B22       B33       B44       B55       B66\n";
  auto row = [&](const std::string& label, const Matrix6d& a, const Matrix6d* b) {
    out << std::setw(12) << label;
    for (int i = 0; i < 6; ++i)
      out << std::setw(10) << std::setprecision(4) << std::defaultfloat << a(i, i);
    if (b)
      for (int i = 0; i < 6; ++i) out << std::setw(10) << std::setprecision(4) << (*b)(i, i);
    out << "\n";
  };
  row("0", db.added_mass_zero, nullptr);
  for (std::size_t w = 0; w < db.omega_rad_s.size(); ++w) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(4) << db.omega_rad_s[w];
    row(s.str(), db.added_mass[w], &db.damping[w]);
  }
  row("inf", db.added_mass_infinite, nullptr);
  for (std::size_t w = 0; w < db.irregular.size(); ++w)
    if (db.irregular[w])
      out << "omega " << db.omega_rad_s[w]
          << " rad/s lies at an irregular frequency of the source method"
          << (db.irregular[w] == 1 ? ": interpolated from its neighbours"
                                   : ": flagged, not interpolated (end of list)")
          << " (docs/bem.md)\n";
  out << "(SI: kg, kg m, kg m^2 and kg/s, kg m/s, kg m^2/s; --json for every term and the "
         "excitation)\n";
}

void run(const BemOptionsCli& o) {
  InputIssues issues;
  if (o.case_path.empty() == o.mesh_path.empty())
    issues.add(
        "broach bem",
        "give a case file (broach bem CASE.json) or a mesh (broach bem --mesh FILE.stl), not both");
  const std::vector<double> omegas = frequencies(o, issues);
  std::vector<double> headings;
  for (double h : o.heading_deg) {
    if (!std::isfinite(h)) issues.add("--heading-deg", "headings must be finite");
    headings.push_back(h * kDeg);
  }
  if (o.threads < 1) issues.add("-j", "threads must be >= 1, got " + std::to_string(o.threads));
  if (!(o.ulen > 0.0))
    issues.add("--ulen", "expected a length > 0 m, got " + std::to_string(o.ulen));
  if (o.rho && !(*o.rho > 0.0))
    issues.add("--rho", "expected a density > 0 kg/m^3, got " + std::to_string(*o.rho));
  if (o.g && !(*o.g > 0.0))
    issues.add("--g", "expected a gravity > 0 m/s^2, got " + std::to_string(*o.g));
  if (!(o.lid_panel_size_m >= 0.0) || !std::isfinite(o.lid_panel_size_m))
    issues.add("--lid-panel-size",
               "expected a size >= 0 m (0: automatic), got " + std::to_string(o.lid_panel_size_m));
  if (o.panels_along != 0 && (o.panels_along < 4 || o.panels_along > 2000))
    issues.add("--panels-along",
               "expected panels along Lpp in [4, 2000], got " + std::to_string(o.panels_along));
  check_output_dir(o.output, "-o", issues);
  check_output_dir(o.wamit_prefix, "--wamit", issues);

  // The wetted surface and its reference point.
  Mesh wetted;
  Eigen::Vector3d x_ref = Eigen::Vector3d::Zero();
  std::string description, frame;
  BemOptions bo;
  if (!o.mesh_path.empty()) {
    try {
      const MeshFile file = read_mesh_file(o.mesh_path);
      for (const auto& i : check_crossings(file)) issues.add(i.where, i.message);
      // A wetted-surface mesh (WAMIT's GDF, every vertex at z <= 0 to round-off) is used
      // as it is, its waterline snapped to z = 0; anything else is cut at z = 0 (a cut
      // would re-triangulate the waterline panels and could break their symmetry).
      const double tol = 1e-9 * bounding_box_diagonal(file.mesh);
      const bool wetted_only =
          std::all_of(file.mesh.vertices.begin(), file.mesh.vertices.end(),
                      [tol](const Eigen::Vector3d& v) { return v.z() <= tol; });
      if (wetted_only) {
        // A closed body below the waterline (its lid in z = 0, as `broach hull` takes it):
        // the lid is left out, the panel method's surface ends at the waterline.
        Mesh open;
        open.vertices = file.mesh.vertices;
        for (auto& v : open.vertices)
          if (v.z() > -tol) v.z() = 0.0;
        std::size_t lid = 0;
        for (std::size_t i = 0; i < file.mesh.size(); ++i) {
          const auto& t = file.mesh.triangles[i];
          if (open.vertices[t[0]].z() == 0.0 && open.vertices[t[1]].z() == 0.0 && open.vertices[t[2]].z() == 0.0) {
            ++lid;
            continue;
          }
          open.add_triangle(t[0], t[1], t[2],
                            i < file.mesh.components.size() ? file.mesh.components[i] : Component::hull,
                            file.mesh.is_internal(i));
        }
        if (lid > 0)
          std::cerr << "broach bem: " << o.mesh_path << ": " << lid
                    << " triangles in z = 0 (the waterplane lid of a closed mesh) left out: the panel "
                       "method's surface ends at the waterline\n";
        wetted = std::move(open);
      } else {
        wetted = wetted_mesh(file.mesh, Eigen::Isometry3d::Identity());
      }
      if (wetted.size() == 0)
        issues.add(
            "--mesh",
            o.mesh_path + " has no panels below the waterline z = 0 (z up, z = 0 the calm water)");
    } catch (const InputError& e) {
      issues.append(e);
    }
    description = "mesh " + o.mesh_path;
    frame = "the mesh file's frame (z up, z = 0 the waterline), about its origin";
  } else if (!o.case_path.empty()) {
    try {
      const Case c = load_case(o.case_path);
      const std::string v = o.variant.empty() ? c.default_variant : o.variant;
      c.variant(v, "--variant");
      issues.throw_if_any();
      const CaseWettedSurface s = case_wetted_surface(c, v, o.panels_along);
      wetted = s.wetted_w;
      x_ref = s.G_w;
      description = s.description;
      bo.rho = c.environment.rho_kg_m3;
      bo.g = c.environment.g_m_s2;
    } catch (const InputError& e) {
      issues.append(e);
    } catch (const std::runtime_error& e) {  // the variant does not float
      issues.add(o.case_path, e.what());
    }
    frame = "water frame at rest (x forward, y to port, z up, z = 0 the calm water), about G";
  }
  if (o.rho) bo.rho = *o.rho;
  if (o.g) bo.g = *o.g;
  bo.irregular_frequency_lid = o.lid;
  bo.lid_panel_size = o.lid_panel_size_m;
  issues.throw_if_any();

  std::optional<BemBody> body;
  try {
    body.emplace(wetted, x_ref, bo);
  } catch (const std::invalid_argument& e) {
    throw InputError(o.mesh_path.empty() ? o.case_path : o.mesh_path, e.what());
  }
  const std::string key = hull_key(*body);

  // An existing -o file must be this hull's database: reused if it also holds these
  // frequencies and headings, replaced if only those differ, refused otherwise.
  std::optional<HydroDatabase> db;
  std::error_code ec;
  if (!o.output.empty() && fs::exists(o.output, ec)) {
    try {
      HydroDatabase old = sweep::read_hydro_database(o.output);
      check_database_matches(old, key, o.output);
      try {
        sweep::check_database_frequencies(old, omegas, headings, o.output);
        db = std::move(old);
        std::cerr << "broach bem: " << o.output << " already holds this database; reused\n";
      } catch (const std::invalid_argument&) {
      }
    } catch (const std::invalid_argument& e) {
      throw InputError("-o", std::string(e.what()) + "; remove it or choose another file");
    }
  }
  auto build = [&] {
    return build_hydro_database(wetted, *body, omegas, headings, o.threads, description);
  };
  if (!db) {
    if (!o.cache_dir.empty()) {
      bool reused = false;
      try {
        db = sweep::cached_hydro_database(o.cache_dir, key, omegas, headings, build, &reused);
      } catch (const std::invalid_argument& e) {
        throw InputError("--cache", e.what());
      }
      if (reused) std::cerr << "broach bem: database read from the cache " << o.cache_dir << "\n";
    } else {
      db = build();
    }
    if (!o.output.empty()) sweep::write_hydro_database(o.output, *db);
  }
  if (!o.wamit_prefix.empty()) write_wamit(*db, o.wamit_prefix, o.ulen);
  // The median-based flags miss irregular frequencies when most of the list lies among them.
  const double w_irr = body->first_irregular_omega_estimate();
  if (!omegas.empty() && omegas.back() > w_irr)
    std::cerr << "broach bem: note: frequencies above " << std::setprecision(3) << w_irr
              << " rad/s lie beyond the estimated first irregular frequency of this hull (a box "
                 "of its waterline and draft); without --lid they may be polluted where not "
                 "flagged (docs/bem.md)\n";
  if (o.json)
    print_json(*db, frame, body->symmetric(), w_irr, std::cout);
  else
    print_text(*db, frame, body->symmetric(), std::cout);
}

}  // namespace

void add_bem_command(CLI::App& app) {
  auto o = std::make_shared<BemOptionsCli>();
  auto* cmd = app.add_subcommand(
      "bem",
      "Hydrodynamic database by the frequency-domain panel method: added mass A(w), damping\n"
      "B(w), Froude-Krylov and diffraction forces per heading, and the w -> 0 and w -> inf\n"
      "limits, of a case's hull (mean wetted surface at rest, about G) or of a mesh file\n"
      "(below z = 0, about its origin). docs/bem.md.");
  auto* case_opt =
      cmd->add_option("case", o->case_path, "case JSON (cases/knrm-concept2/case.json)")
          ->type_name("CASE.json");
  auto* mesh_opt =
      cmd->add_option(
             "--mesh", o->mesh_path,
             "FILE.stl|FILE.gdf|FILE.dat (NEMOH) as it lies: z up, z = 0 the waterline; its part below z = 0")
          ->type_name("FILE");
  auto* var_opt =
      cmd->add_option("--variant", o->variant, "variant (default: the case's default_variant)");
  auto* pa_opt = cmd->add_option("--panels-along", o->panels_along,
                                 "mesh resolution, panels along Lpp [4, 2000]");
  mesh_opt->excludes(case_opt);
  mesh_opt->excludes(var_opt);
  mesh_opt->excludes(pa_opt);
  cmd->add_option("--omega", o->omega, "frequencies, rad/s, increasing, comma separated")
      ->delimiter(',');
  cmd->add_option("--omega-range", o->omega_range, "FROM,TO,N: N frequencies from FROM to TO rad/s")
      ->delimiter(',');
  cmd->add_option("--heading-deg", o->heading_deg,
                  "wave headings, deg, comma separated (direction the waves travel, from +x "
                  "towards +y; default 0)")
      ->delimiter(',');
  cmd->add_flag("--json", o->json,
                "JSON on stdout (SI): omega_rad_s, added_mass, damping, froude_krylov, ...");
  cmd->add_option("-o,--output", o->output, "write the database to DB.h5 (HDF5, docs/bem.md)")
      ->type_name("DB.h5");
  cmd->add_option("--cache", o->cache_dir,
                  "database cache directory: reuse DIR/bem-<hull_key>-<frequencies>.h5 if present, "
                  "else compute and "
                  "store it")
      ->type_name("DIR");
  cmd->add_option("--wamit", o->wamit_prefix,
                  "also write PREFIX.1, .3, .3fk, .3sc (WAMIT numeric output)")
      ->type_name("PREFIX");
  cmd->add_option("--ulen", o->ulen, "WAMIT's length scale ULEN for --wamit, m (default 1)");
  cmd->add_option("--rho", o->rho, "water density, kg/m^3 (default: the case's, or 1025)");
  cmd->add_option("--g", o->g, "gravity, m/s^2 (default: the case's, or 9.81)");
  cmd->add_flag("--lid", o->lid,
                "remove the irregular frequencies with an interior waterplane lid (more unknowns: "
                "about twice the LU cost on the hemisphere; docs/bem.md)");
  cmd->add_option("--lid-panel-size", o->lid_panel_size_m,
                  "lid panel size with --lid, m (default 0: the waterline's edge length, the lid "
                  "coarsened to at most half the hull's panels)")
      ->type_name("M");
  cmd->add_option("-j,--jobs", o->threads,
                  "threads (one frequency per task; results identical for any N)");
  cmd->callback([o] { run(*o); });
}

}  // namespace broach::app
