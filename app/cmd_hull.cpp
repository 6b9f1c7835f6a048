// broach hull: particulars and hydrostatics of a case's hull (Table 1) or of a mesh file.
//
//   broach hull CASE.json [--variant NAME|all] [--json] [--export FILE.vtk|FILE.stl]
//               [--panels-along N]
//   broach hull --mesh FILE.stl|FILE.gdf|FILE.dat [--json] [--export FILE.vtk|FILE.stl]
//
// Case mode floats each variant at rest (free trim, upright, displacement = the variant's
// mass) and reports in the hull frame (x forward from the AP, z up from the baseline);
// mesh mode integrates the mesh as it lies below z = 0 in the file's own coordinates.
// docs/cli.md describes every quantity and key.
//
// Nothing is written until everything has been computed and checked: bad input of any
// kind throws InputError (main: one line per issue, exit 2) before any file exists, and
// exported meshes are written to a temporary name and renamed only when all succeeded.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/hull_report.hpp"
#include "app/wetted_export.hpp"
#include "solver/case.hpp"
#include "solver/craft_geometry.hpp"
#include "solver/geometry/hydrostatics.hpp"
#include "solver/bem_case.hpp"
#include "solver/geometry/mesh_check.hpp"
#include "solver/geometry/mesh_quality.hpp"
#include "solver/geometry/mesh_io.hpp"
#include "solver/core/input_error.hpp"
#include "solver/output_file.hpp"

namespace broach::app {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kPanelsAlongMin = 4, kPanelsAlongMax = 2000;  // as /mesh/panels_along
// Sea water (Table 1's displacement is in sea water); mesh mode has no case to read it from.
constexpr double kSeaWater_kg_m3 = 1025.0;

struct HullOptions {
  std::string case_path;
  std::string mesh_path;
  std::string variant;  // empty: the case's default_variant
  std::string export_path;
  std::string export_wetted;  // the wetted surface for other panel codes (wetted_export.hpp)
  std::optional<double> Fr;   // its running attitude; none: at rest
  std::string bem_cache;
  bool json = false;
  bool mesh_quality = false;  // add the panel-quality report (mesh_quality.hpp)
  bool force = false;    // replace existing --export files
  int panels_along = 0;  // 0: the case's own resolution
};

// ---- input checks ----------------------------------------------------------------------

void check_export_path(const std::string& path, InputIssues& issues) {
  if (path.empty()) return;
  const std::string e = lower_extension(path);
  if (e != ".vtk" && e != ".stl")
    issues.add(
        "--export",
        "expected a file name ending in .vtk (legacy VTK, ParaView) or .stl (binary STL), got \"" +
            path + "\"");
  const fs::path dir = fs::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty() && !fs::is_directory(dir, ec))
    issues.add("--export", "directory \"" + dir.string() + "\" does not exist");
}

// "out/hull.vtk" + "skegs+tube" -> "out/hull-skegs+tube.vtk": --variant all writes one
// file per variant.
std::string per_variant_path(const std::string& path, const std::string& variant) {
  const fs::path p(path);
  return (p.parent_path() / (p.stem().string() + "-" + variant + p.extension().string())).string();
}

// ---- case mode ---------------------------------------------------------------------------

struct Floated {
  std::string name;
  CraftModel craft;
  CraftGeometry geom;  // geom.rest is the equilibrium
  std::vector<GZPoint> gz;
};

// Depth of the baseline below the calm water at station x_h (centre plane), m.
double baseline_draft(const Eigen::Isometry3d& X_wh, double x_h) {
  return -(X_wh * Eigen::Vector3d(x_h, 0, 0)).z();
}

Floated float_variant(const Case& c, const Variant& v, const MeshResolution& r) {
  Floated f{v.name, build_craft(c, v, r), {}, {}};
  try {
    f.geom = measure_geometry(c, v, f.craft);
    std::vector<double> heels;
    for (int d = 0; d <= 90; d += 5) heels.push_back(d * kDeg);
    f.gz = gz_curve(f.craft.mesh_h, f.craft.mass_kg, f.craft.G_h, c.environment.rho_kg_m3, heels);
  } catch (const InputError&) {
    throw;  // the rest pose refused, with the case keys named
  } catch (const std::runtime_error& e) {
    // float_at_rest found no equilibrium at some heel: the mass (or its centre) does not
    // suit the hull.
    throw InputError("/mass", "variant \"" + v.name + "\" (" +
                                  std::to_string(f.craft.mass_kg / 1000.0) +
                                  " t) cannot float on this hull: " + e.what());
  }
  return f;
}

Report case_report(const Case& c, const std::vector<Floated>& fs_, const MeshResolution& r) {
  Report rep;
  const double rho = c.environment.rho_kg_m3;
  const double Lpp = c.hull.Lpp_m;
  for (const auto& f : fs_) rep.columns.push_back(f.name);

  auto row = [&](std::string label, std::string unit, std::string key, int prec, auto&& value,
                 std::string note = "") {
    Row rw{std::move(label), std::move(unit), std::move(key), prec, {}, std::move(note)};
    for (const auto& f : fs_) rw.values.push_back(value(f));
    return rw;
  };
  auto fmt = [](double v, int p) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(p) << v;
    return s.str();
  };
  const double bow_overhang = c.hull.Loa_m - Lpp - c.hull.stern_overhang_m;

  Section parts{"Particulars (Table 1 quantities)", {}};
  parts.rows.push_back(row(
      "Loa", "m", "Loa_m", 3, [](const Floated& f) { return f.craft.particulars.Loa_m; },
      "documented: Lpp + " + fmt(c.hull.stern_overhang_m, 2) +
          " m aft of the transom (jets, platform) + " + fmt(bow_overhang, 2) +
          " m forward (bow fender); not buoyant"));
  parts.rows.push_back(row(
      "Lpp", "m", "Lpp_m", 3, [](const Floated& f) { return f.craft.particulars.Lpp_m; },
      "AP (transom) to FP (stem)"));
  parts.rows.push_back(row(
      "Boa", "m", "Boa_m", 3, [](const Floated& f) { return f.craft.particulars.Boa_m; },
      "over the fender tube, whether or not the variant has it"));
  parts.rows.push_back(row("Hull beam (deck, tube excluded)", "m", "hull_beam_m", 3,
                           [](const Floated& f) { return f.craft.particulars.hull_beam_m; }));
  parts.rows.push_back(row("Beam of this variant's mesh", "m", "mesh_beam_m", 3,
                           [](const Floated& f) { return f.craft.particulars.mesh_beam_m; }));
  parts.rows.push_back(row(
      "T, draft at Lpp/2", "m", "T_m", 3,
      [&](const Floated& f) { return baseline_draft(f.geom.rest.pose.X_wh(), 0.5 * Lpp); },
      "baseline below the waterline"));
  parts.rows.push_back(row(
      "Displacement", "t", "displacement_t", 3,
      [&](const Floated& f) { return rho * f.geom.rest.hs.volume_m3 / 1000.0; },
      "rho = " + fmt(rho, 1) + " kg/m3"));
  parts.rows.push_back(row("LCG from AP", "m", "LCG_from_AP_m", 3,
                           [](const Floated& f) { return f.craft.G_h.x(); }));
  parts.rows.push_back(row(
      "KG", "m", "KG_m", 3, [](const Floated& f) { return f.craft.G_h.z(); },
      "G above the baseline"));
  parts.rows.push_back(row(
      "Wetted surface", "m2", "wetted_surface_m2", 2,
      [](const Floated& f) { return f.geom.rest.hs.wetted_surface_m2; },
      "every wet panel, immersed transom included"));
  parts.rows.push_back(
      row("GM_T", "m", "GM_T_m", 3, [](const Floated& f) { return f.geom.rest.GM_T_m; }));

  Section hyd{"Hydrostatics at equilibrium (upright, free trim)", {}};
  hyd.rows.push_back(row("Volume", "m3", "volume_m3", 3,
                         [](const Floated& f) { return f.geom.rest.hs.volume_m3; }));
  hyd.rows.push_back(row("Displacement", "t", "displacement_t", 3, [&](const Floated& f) {
    return rho * f.geom.rest.hs.volume_m3 / 1000.0;
  }));
  hyd.rows.push_back(
      row("LCB from AP", "m", "LCB_m", 3, [](const Floated& f) { return f.geom.rest.hs.B_h.x(); }));
  hyd.rows.push_back(row("KB (z_B above baseline)", "m", "z_B_m", 3,
                         [](const Floated& f) { return f.geom.rest.hs.B_h.z(); }));
  hyd.rows.push_back(row("Waterplane area", "m2", "waterplane_area_m2", 2,
                         [](const Floated& f) { return f.geom.rest.hs.waterplane_area_m2; }));
  auto centroid_h = [](const Floated& f) {
    const auto& hs = f.geom.rest.hs;
    return Eigen::Vector3d(
        f.geom.rest.pose.X_wh().inverse() *
        Eigen::Vector3d(hs.waterplane_centroid_w.x(), hs.waterplane_centroid_w.y(), 0));
  };
  hyd.rows.push_back(row("LCF (waterplane centroid) from AP", "m", "LCF_m", 3,
                         [&](const Floated& f) { return centroid_h(f).x(); }));
  hyd.rows.push_back(row("Waterplane centroid y (to port)", "m", "waterplane_centroid_y_m", 3,
                         [&](const Floated& f) { return centroid_h(f).y(); }));
  hyd.rows.push_back(row("Wetted surface", "m2", "wetted_surface_m2", 2,
                         [](const Floated& f) { return f.geom.rest.hs.wetted_surface_m2; }));
  hyd.rows.push_back(row("I_T (waterplane, about x through F)", "m4", "I_T_m4", 2,
                         [](const Floated& f) { return f.geom.rest.hs.I_T_m4; }));
  hyd.rows.push_back(row("I_L (waterplane, about y through F)", "m4", "I_L_m4", 1,
                         [](const Floated& f) { return f.geom.rest.hs.I_L_m4; }));
  hyd.rows.push_back(
      row("BM_T", "m", "BM_T_m", 3, [](const Floated& f) { return f.geom.rest.hs.BM_T_m; }));
  hyd.rows.push_back(
      row("BM_L", "m", "BM_L_m", 2, [](const Floated& f) { return f.geom.rest.hs.BM_L_m; }));
  hyd.rows.push_back(row("KM_T", "m", "KM_T_m", 3, [](const Floated& f) {
    return f.geom.rest.hs.B_h.z() + f.geom.rest.hs.BM_T_m;
  }));
  hyd.rows.push_back(
      row("GM_T", "m", "GM_T_m", 3, [](const Floated& f) { return f.geom.rest.GM_T_m; }));
  hyd.rows.push_back(
      row("GM_L", "m", "GM_L_m", 2, [](const Floated& f) { return f.geom.rest.GM_L_m; }));
  hyd.rows.push_back(row(
      "Trim", "deg", "trim_deg", 3,
      [](const Floated& f) { return f.geom.rest.pose.trim_rad / kDeg; }, "positive bow up"));
  hyd.rows.push_back(row(
      "Draft at AP", "m", "draft_AP_m", 3,
      [](const Floated& f) { return baseline_draft(f.geom.rest.pose.X_wh(), 0.0); },
      "baseline below the waterline at the transom"));
  hyd.rows.push_back(
      row("Draft at midship (Lpp/2)", "m", "draft_midship_m", 3,
          [&](const Floated& f) { return baseline_draft(f.geom.rest.pose.X_wh(), 0.5 * Lpp); }));
  hyd.rows.push_back(row(
      "Draft at FP", "m", "draft_FP_m", 3,
      [&](const Floated& f) { return baseline_draft(f.geom.rest.pose.X_wh(), Lpp); },
      "baseline extended to the stem"));
  hyd.rows.push_back(row(
      "Waterline length", "m", "Lwl_m", 3, [](const Floated& f) { return f.geom.Lwl_m; },
      "between wet stations"));
  hyd.rows.push_back(row(
      "Waterline beam", "m", "B_wl_m", 3, [](const Floated& f) { return f.geom.B_wl_m; },
      "hull sections"));
  hyd.rows.push_back(row(
      "Block coefficient", "-", "block_coefficient", 3,
      [](const Floated& f) { return f.geom.block_coefficient; }, "V / (Lwl B_wl T)"));
  hyd.rows.push_back(row("Immersed transom area", "m2", "transom_area_m2", 2,
                         [](const Floated& f) { return f.geom.transom_area_m2; }));
  hyd.rows.push_back(row(
      "TPC", "t/cm", "TPC_t_per_cm", 3,
      [&](const Floated& f) { return tonnes_per_cm(rho, f.geom.rest.hs.waterplane_area_m2); },
      "tonnes per cm of parallel sinkage"));
  hyd.rows.push_back(row(
      "MCT 1 cm", "t m/cm", "MCT_1cm_t_m_per_cm", 3,
      [&](const Floated& f) {
        return moment_to_change_trim_1cm_t_m(rho, f.geom.rest.hs.volume_m3, f.geom.rest.GM_L_m, Lpp);
      },
      "displacement GM_L / (100 Lpp)"));

  Section stab{"Stability (GZ at constant displacement, free trim)", {}};
  stab.rows.push_back(row("Maximum GZ", "m", "GZ_max_m", 3,
                          [](const Floated& f) { return std::max(0.0, gz_maximum(f.gz).GZ_m); }));
  stab.rows.push_back(row(
      "Heel at maximum GZ", "deg", "heel_at_GZ_max_deg", 0,
      [](const Floated& f) { return gz_maximum(f.gz).heel_rad / kDeg; }, "on the 5 deg grid"));
  stab.rows.push_back(row(
      "Area under GZ, 0-30 deg", "m rad", "GZ_area_0_30_m_rad", 4,
      [](const Floated& f) { return gz_area_m_rad(f.gz, 30 * kDeg); }, "trapezoidal, 5 deg steps"));
  stab.rows.push_back(row("Area under GZ, 0-40 deg", "m rad", "GZ_area_0_40_m_rad", 4,
                          [](const Floated& f) { return gz_area_m_rad(f.gz, 40 * kDeg); }));

  rep.sections = {parts, hyd, stab};
  for (const auto& f : fs_) rep.gz.push_back(f.gz);

  const std::string frame =
      "hull frame: x forward from the AP, y to port, z up from the baseline; trim positive bow up";
  rep.header.push_back("broach hull: case " + c.name + " (" + c.source.string() + ")");
  rep.header.push_back("mesh: " + std::to_string(r.panels_along) +
                       " panels along Lpp (panel length " + fmt(Lpp / r.panels_along, 3) +
                       " m); triangles " + [&] {
                         std::string s;
                         for (const auto& f : fs_)
                           s += (s.empty() ? "" : ", ") + std::to_string(f.craft.mesh_h.size());
                         return s;
                       }());
  rep.header.push_back(
      "equilibrium of each variant at its own mass, upright, free trim; water density " +
      fmt(rho, 1) + " kg/m3");
  rep.header.push_back("positions in the " + frame);
  for (const auto& f : fs_) {
    ojson m;
    m["case"] = c.name;
    m["variant"] = f.name;
    m["panels_along"] = r.panels_along;
    m["panels"] = f.craft.mesh_h.size();
    m["rho_kg_m3"] = rho;
    m["frame"] = frame;
    m["mass_t"] = f.craft.mass_kg / 1000.0;
    rep.meta.push_back(std::move(m));
  }
  return rep;
}

// ---- mesh mode ---------------------------------------------------------------------------

Report mesh_report(const MeshFile& file) {
  const Hydrostatics hs = hydrostatics(file.mesh, Eigen::Isometry3d::Identity());
  if (!(hs.volume_m3 > 0))
    throw InputError("--mesh", file.path +
                                   " lies wholly above z = 0 (the waterline): no displaced volume; "
                                   "the mesh must be positioned with z up and z = 0 the waterline");
  Report rep;
  rep.columns.push_back(fs::path(file.path).filename().string());
  auto row = [&](std::string label, std::string unit, std::string key, int prec, double v,
                 std::string note = "") {
    return Row{std::move(label), std::move(unit), std::move(key), prec, {v}, std::move(note)};
  };
  const double rho = kSeaWater_kg_m3;
  Section s{"Hydrostatics of the mesh as it lies (below z = 0)", {}};
  s.rows.push_back(row("Volume", "m3", "volume_m3", 4, hs.volume_m3));
  s.rows.push_back(row("Displacement", "t", "displacement_t", 4, rho * hs.volume_m3 / 1000.0,
                       "sea water 1025 kg/m3"));
  s.rows.push_back(row("LCB (x_B)", "m", "LCB_m", 4, hs.B_h.x(), "mesh x coordinate"));
  s.rows.push_back(row("y_B", "m", "y_B_m", 4, hs.B_h.y()));
  s.rows.push_back(row("z_B", "m", "z_B_m", 4, hs.B_h.z(), "mesh z: negative below the waterline"));
  s.rows.push_back(row("Waterplane area", "m2", "waterplane_area_m2", 4, hs.waterplane_area_m2));
  s.rows.push_back(
      row("Waterplane centroid x (LCF)", "m", "LCF_m", 4, hs.waterplane_centroid_w.x()));
  s.rows.push_back(row("Waterplane centroid y", "m", "waterplane_centroid_y_m", 4,
                       hs.waterplane_centroid_w.y()));
  s.rows.push_back(row("Wetted surface", "m2", "wetted_surface_m2", 4, hs.wetted_surface_m2));
  s.rows.push_back(
      row("I_T (waterplane)", "m4", "I_T_m4", 4, hs.I_T_m4, "about the centroid's x axis"));
  s.rows.push_back(
      row("I_L (waterplane)", "m4", "I_L_m4", 4, hs.I_L_m4, "about the centroid's y axis"));
  s.rows.push_back(row("BM_T", "m", "BM_T_m", 4, hs.BM_T_m));
  s.rows.push_back(row("BM_L", "m", "BM_L_m", 4, hs.BM_L_m));
  s.rows.push_back(
      row("z_M_T (transverse metacentre)", "m", "z_M_T_m", 4, hs.B_h.z() + hs.BM_T_m, "mesh z"));
  s.rows.push_back(
      row("z_M_L (longitudinal metacentre)", "m", "z_M_L_m", 4, hs.B_h.z() + hs.BM_L_m, "mesh z"));
  rep.sections.push_back(std::move(s));

  const bool gdf = file.format == MeshFileFormat::gdf, nemoh = file.format == MeshFileFormat::nemoh;
  const std::string frame =
      "mesh coordinates as in the file, z up, z = 0 the waterline; LCB_m and LCF_m are x in "
      "those coordinates";
  rep.header.push_back("broach hull: mesh " + file.path + " (" + (gdf ? "WAMIT GDF" : nemoh ? "NEMOH" : "STL") +
                       ", " + std::to_string(file.panels_in_file) + " panels in the file, " +
                       std::to_string(file.mesh.size()) + " triangles)");
  rep.header.push_back(
      "hydrostatics of the mesh as it lies: no equilibrium is sought; water density 1025 kg/m3");
  rep.header.push_back("positions in " + frame);
  ojson m;
  m["mesh"] = file.path;
  m["format"] = gdf ? "gdf" : nemoh ? "nemoh" : "stl";
  m["panels_in_file"] = file.panels_in_file;
  m["panels"] = file.mesh.size();
  m["rho_kg_m3"] = rho;
  m["frame"] = frame;
  rep.meta.push_back(std::move(m));
  return rep;
}

// ---- export ------------------------------------------------------------------------------

// Writes every mesh to its FILE.partial first and renames them only when all were
// written, so a failure leaves no new file behind (and no half-written one).
void export_meshes(const std::vector<std::pair<const Mesh*, std::string>>& jobs) {
  std::vector<std::unique_ptr<ReplacingFile>> files;
  for (const auto& [mesh, path] : jobs) {
    files.push_back(std::make_unique<ReplacingFile>(path));
    const std::string tmp = files.back()->temp().string();
    if (lower_extension(path) == ".vtk")
      write_vtk(*mesh, tmp, "broach hull " + fs::path(path).stem().string());
    else
      write_stl(*mesh, tmp);
  }
  for (auto& f : files) f->commit();
}

// ---- panel quality ----------------------------------------------------------------------

// The panel-quality rows of one mesh per column (mesh_quality.hpp), JSON keys prefixed by
// `prefix`, and a header line per column naming its worst panels (`describe` names a panel
// as the user knows it).
void add_quality(Report& rep, const std::string& title, const std::string& prefix,
                 const std::vector<MeshQuality>& q,
                 const std::vector<std::function<std::string(std::size_t)>>& describe) {
  std::ostringstream limits;
  limits << " (limits: aspect ratio <= " << kMaxAspectRatio << ", area >= " << kMinPanelArea_m2
         << " m2 and >= " << kMinPanelAreaOfMedian << " of the median)";
  Section s{title + limits.str(), {}};
  auto row = [&](std::string label, std::string unit, std::string key, int prec, auto get) {
    Row r{std::move(label), std::move(unit), prefix + key, prec, {}, ""};
    for (const auto& m : q) r.values.push_back(get(m));
    s.rows.push_back(std::move(r));
  };
  row("Panels", "", "panels", 0, [](const MeshQuality& m) { return static_cast<double>(m.panels); });
  row("Smallest panel area", "mm2", "area_min_mm2", 2, [](const MeshQuality& m) { return m.area_min_m2 * 1e6; });
  row("Median panel area", "m2", "area_median_m2", 4, [](const MeshQuality& m) { return m.area_median_m2; });
  row("Largest panel area", "m2", "area_max_m2", 4, [](const MeshQuality& m) { return m.area_max_m2; });
  row("Aspect ratio, median", "", "aspect_median", 2, [](const MeshQuality& m) { return m.aspect_median; });
  row("Aspect ratio, 99th percentile", "", "aspect_p99", 1, [](const MeshQuality& m) { return m.aspect_p99; });
  row("Aspect ratio, largest", "", "aspect_max", 1, [](const MeshQuality& m) { return m.aspect_max; });
  row("Panels beyond the aspect limit", "", "too_elongated", 0,
      [](const MeshQuality& m) { return static_cast<double>(m.too_elongated); });
  row("Panels below the area limit", "", "too_small", 0,
      [](const MeshQuality& m) { return static_cast<double>(m.too_small); });
  rep.sections.push_back(std::move(s));
  for (std::size_t k = 0; k < q.size(); ++k) {
    if (q[k].worst_aspect.empty()) continue;
    const PanelQuality& w = q[k].worst_aspect.front();
    const PanelQuality& a = q[k].smallest.front();
    std::ostringstream line;
    std::string what = title;
    what[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(what[0])));
    line << std::setprecision(4) << rep.columns[k] << ", " << what << ": most elongated " << describe[k](w.panel)
         << " (aspect ratio " << w.aspect_ratio << ", at " << w.centroid.x() << ", " << w.centroid.y() << ", "
         << w.centroid.z() << " m); smallest " << describe[k](a.panel) << " (" << a.area_m2 << " m2)"
         << (q[k].meets_limits() ? "" : "; BEYOND THE LIMITS");
    rep.header.push_back(line.str());
    if (k < rep.meta.size()) {
      auto listed = [&](const std::vector<PanelQuality>& panels) {
        ojson out = ojson::array();
        for (const auto& p : panels)
          out.push_back({{"panel", describe[k](p.panel)}, {"aspect_ratio", p.aspect_ratio}, {"area_m2", p.area_m2},
                         {"centroid_m", {p.centroid.x(), p.centroid.y(), p.centroid.z()}}});
        return out;
      };
      rep.meta[k][prefix + "worst_panels"] = {{"most_elongated", listed(q[k].worst_aspect)},
                                              {"smallest", listed(q[k].smallest)},
                                              {"meets_limits", q[k].meets_limits()}};
    }
  }
}

// ---- the command -------------------------------------------------------------------------

void run_mesh(const HullOptions& o) {
  InputIssues issues;
  check_export_path(o.export_path, issues);
  std::optional<MeshFile> file;
  try {
    file = read_mesh_file(o.mesh_path);
    const auto found = check_mesh(*file, default_check_options(*file));
    for (const auto& i : found) issues.add(i.where, i.message);
  } catch (const InputError& e) {
    issues.append(e);
  }
  if (!o.export_path.empty()) refuse_existing(o.export_path, "--export", o.force, issues);
  issues.throw_if_any();
  Report rep = mesh_report(*file);
  if (o.mesh_quality)
    add_quality(rep, "Panel quality of the mesh", "mesh_", {mesh_quality(file->mesh)},
                {[&](std::size_t t) { return file->describe(t); }});
  if (!o.export_path.empty()) {
    export_meshes({{&file->mesh, o.export_path}});
    rep.exported = {o.export_path};
  }
  if (o.json)
    print_json(rep, false, std::cout);
  else
    print_text(rep, std::cout);
}

void run_case(const HullOptions& o) {
  InputIssues issues;
  check_export_path(o.export_path, issues);
  if (o.panels_along != 0 && (o.panels_along < kPanelsAlongMin || o.panels_along > kPanelsAlongMax))
    issues.add("--panels-along",
               "expected panels along Lpp in [" + std::to_string(kPanelsAlongMin) + ", " +
                   std::to_string(kPanelsAlongMax) + "], got " + std::to_string(o.panels_along));
  std::optional<Case> c;
  try {
    c = load_case(o.case_path);
  } catch (const InputError& e) {
    issues.append(e);
  }
  std::vector<const Variant*> variants;
  if (c) {
    try {
      if (o.variant == "all")
        for (const auto& v : c->variants) variants.push_back(&v);
      else
        variants.push_back(
            &c->variant(o.variant.empty() ? c->default_variant : o.variant, "--variant"));
    } catch (const InputError& e) {
      issues.append(e);
    }
  }
  if (!o.export_path.empty())
    for (const Variant* v : variants)
      refuse_existing(o.variant == "all" ? per_variant_path(o.export_path, v->name) : o.export_path,
                      "--export", o.force, issues);
  if (!o.export_wetted.empty()) {
    check_wetted_export_path(o.export_wetted, issues);
    if (o.variant == "all") issues.add("--export-wetted", "one variant at a time (not --variant all)");
    refuse_existing(o.export_wetted, "--export-wetted", o.force, issues);
  }
  if (o.Fr && o.export_wetted.empty()) issues.add("--Fr", "belongs to --export-wetted (the running attitude)");
  if (o.Fr && !(*o.Fr > 0 && *o.Fr <= 3)) issues.add("--Fr", "Froude number in (0, 3], got " + std::to_string(*o.Fr));
  issues.throw_if_any();

  MeshResolution r = o.panels_along ? c->mesh.with_panels_along(o.panels_along) : c->mesh;
  Case at_r = *c;  // measure_geometry lofts the stations at the case's resolution
  at_r.mesh = r;
  std::vector<Floated> floated;
  for (const Variant* v : variants) floated.push_back(float_variant(at_r, *v, r));
  Report rep = case_report(*c, floated, r);
  if (o.mesh_quality) {
    // The closed hull mesh of each variant and the mean wetted surface at rest that the
    // panel method solves on (as broach bem CASE and hull --export-wetted).
    std::vector<MeshQuality> hull, wet;
    std::vector<std::function<std::string(std::size_t)>> name;
    for (std::size_t k = 0; k < floated.size(); ++k) {
      hull.push_back(mesh_quality(floated[k].craft.mesh_h));
      wet.push_back(mesh_quality(rest_wetted_surface(floated[k].craft, floated[k].geom.rest, "").wetted_w));
      name.emplace_back([](std::size_t t) { return "panel " + std::to_string(t); });
    }
    add_quality(rep, "Panel quality of the hull mesh", "hull_mesh_", hull, name);
    add_quality(rep, "Panel quality of the wetted surface at rest", "wetted_surface_", wet, name);
  }

  if (!o.export_path.empty()) {
    std::vector<std::pair<const Mesh*, std::string>> jobs;
    for (const auto& f : floated)
      jobs.emplace_back(&f.craft.mesh_h, o.variant == "all"
                                             ? per_variant_path(o.export_path, f.name)
                                             : o.export_path);
    export_meshes(jobs);
    for (const auto& j : jobs) rep.exported.push_back(j.second);
  }
  if (!o.export_wetted.empty()) {
    const WettedExport w = export_wetted_surface(*c, variants.front()->name, o.panels_along, o.Fr, o.export_wetted,
                                                 o.bem_cache);
    std::ostringstream line;
    line << std::setprecision(6) << "wetted surface (" << w.attitude << "): " << w.panels << " panels in "
         << w.file << ", water frame (x forward, y to port, z up, z = 0 the calm water), G at (" << w.G_w.x()
         << ", " << w.G_w.y() << ", " << w.G_w.z() << ") m";
    rep.header.push_back(line.str());
    if (!rep.meta.empty()) {
      rep.meta.front()["wetted_export"] = {{"file", w.file},        {"attitude", w.attitude}, {"panels", w.panels},
                                           {"G_w_m", {w.G_w.x(), w.G_w.y(), w.G_w.z()}}};
    }
  }
  if (o.json)
    print_json(rep, o.variant == "all", std::cout);
  else
    print_text(rep, std::cout);
}

}  // namespace

void add_hull_command(CLI::App& app) {
  auto o = std::make_shared<HullOptions>();
  auto* cmd = app.add_subcommand("hull",
                                 "Hull particulars and hydrostatics at equilibrium (a case's "
                                 "variants), or of a mesh file as it lies");
  auto* case_opt =
      cmd->add_option("case", o->case_path, "case JSON (cases/knrm-concept2/case.json)")
          ->type_name("CASE.json");
  auto* mesh_opt =
      cmd->add_option("--mesh", o->mesh_path,
                      "hydrostatics of FILE.stl|FILE.gdf|FILE.dat (NEMOH) as it lies: z up, z = 0 the waterline, "
                      "results in the file's coordinates")
          ->type_name("FILE");
  auto* var_opt = cmd->add_option("--variant", o->variant,
                                  "variant name, or \"all\" side by side (default: the case's "
                                  "default_variant)");
  cmd->add_flag("--json", o->json, "JSON on stdout instead of the text tables");
  cmd->add_flag("--mesh-quality", o->mesh_quality,
                "add the panel quality (area range, aspect ratio, the worst panels, the count beyond the limits "
                "of docs/bem.md) of the mesh file, or of each variant's hull mesh and wetted surface at rest");
  cmd->add_option("--export", o->export_path,
                  "write the mesh to FILE.vtk (legacy VTK) or FILE.stl (binary); with --variant "
                  "all one file per "
                  "variant, FILE-<variant>.ext");
  auto* wet_opt = cmd->add_option(
      "--export-wetted", o->export_wetted,
      "write the mean wetted surface the panel method uses (as broach bem CASE) to FILE.stl, FILE.gdf (WAMIT, "
      "ISY = 1), FILE.dat (NEMOH, ISYM = 1) or FILE.vtk, in the water frame (x forward, y to port, z up, z = 0 the calm water): at rest, "
      "or at the calm-water running attitude with --Fr; for other panel codes (docs/bem.md)");
  cmd->add_option("--Fr", o->Fr, "with --export-wetted: the running attitude (sinkage, trim) of this Froude number");
  add_bem_cache_option(cmd, o->bem_cache);
  cmd->add_flag("--force", o->force, "replace --export / --export-wetted files that exist (kept otherwise)");
  auto* pa_opt =
      cmd->add_option("--panels-along", o->panels_along,
                      "panels along Lpp, [4, 2000] (the other counts scale in proportion)");
  mesh_opt->excludes(case_opt);
  mesh_opt->excludes(var_opt);
  mesh_opt->excludes(pa_opt);
  mesh_opt->excludes(wet_opt);
  cmd->callback([o] {
    if (o->mesh_path.empty() && o->case_path.empty())
      throw InputError(
          "broach hull",
          "give a case file (broach hull CASE.json) or a mesh (broach hull --mesh FILE.stl)");
    if (!o->mesh_path.empty())
      run_mesh(*o);
    else
      run_case(*o);
  });
}

}  // namespace broach::app
