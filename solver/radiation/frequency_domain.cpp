#include "solver/radiation/frequency_domain.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "solver/radiation/green_function.hpp"
#include "solver/radiation/panel_curvature.hpp"
#include "solver/radiation/waterplane_lid.hpp"

namespace broach::radiation {

using cd = std::complex<double>;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::Vector3d;

namespace {

/// The k-th node of the 3-point (degree-2) rule of triangle v, at (2/3) v_k + (1/6) of the
/// other two vertices; each node carries a third of the area.
Vector3d three_point_node(const Vector3d (&v)[3], int k) {
  return (2.0 / 3.0) * v[k] + (1.0 / 6.0) * (v[(k + 1) % 3] + v[(k + 2) % 3]);
}

/// Quadrature points of a triangle: weights sum to its area.
struct TrianglePoints {
  std::array<Vector3d, 3> point;
  std::array<double, 3> weight{};
  int count = 0;
};

/// 1 point (the centroid) or the 3-point rule.
TrianglePoints triangle_points(const SourcePanel& p, int order) {
  TrianglePoints t;
  if (order == 1) {
    t.point[0] = p.centroid;
    t.weight[0] = p.area;
    t.count = 1;
  } else {
    const Vector3d v[3] = {p.vertex[0], p.vertex[1], p.vertex[2]};
    for (int k = 0; k < 3; ++k) {
      t.point[k] = three_point_node(v, k);
      t.weight[k] = p.area / 3.0;
    }
    t.count = 3;
  }
  return t;
}

/// An average over panel p: the 3-point rule on each of its 4^levels midpoint
/// sub-triangles, weights summing to 1.
std::vector<std::pair<Vector3d, double>> panel_average_rule(const SourcePanel& p, int levels) {
  std::vector<std::array<Vector3d, 3>> tri{{p.vertex[0], p.vertex[1], p.vertex[2]}};
  for (int l = 0; l < levels; ++l) {
    std::vector<std::array<Vector3d, 3>> finer;
    finer.reserve(4 * tri.size());
    for (const auto& t : tri) {
      const Vector3d ab = 0.5 * (t[0] + t[1]), bc = 0.5 * (t[1] + t[2]), ca = 0.5 * (t[2] + t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({ab, t[1], bc});
      finer.push_back({ca, bc, t[2]});
      finer.push_back({ab, bc, ca});
    }
    tri.swap(finer);
  }
  std::vector<std::pair<Vector3d, double>> rule;
  const double w = 1.0 / (3.0 * static_cast<double>(tri.size()));
  for (const auto& t : tri)
    for (int k = 0; k < 3; ++k)
      rule.emplace_back(three_point_node({t[0], t[1], t[2]}, k), w);
  return rule;
}

/// True if lid panel `lid` is near body panel `row` (centroids closer than three times
/// the sum of their diameters): there the lid sheet's edge makes the normal velocity vary
/// too fast across `row` for its centroid value (frequency_domain.hpp).
bool near_waterline_edge(const SourcePanel& row, const SourcePanel& lid) {
  return (row.centroid - lid.centroid).norm() < 3.0 * (row.diameter + lid.diameter);
}

/// The wave part over triangle (a, b, c) seen from x, refined near the triangle's image in
/// z = 0 where 2K F has its logarithmic singularity (and ∇ its 1/r one): a triangle larger
/// than half its distance from x's mirror is split into 4, down to 6 levels; the pieces
/// take the 3-point rule.
void wave_adaptive(const Vector3d& a, const Vector3d& b, const Vector3d& c, double area,
                   const Vector3d& x, double K, int depth, cd& pot, Eigen::Vector3cd& grad) {
  const Vector3d centre = (a + b + c) / 3.0;
  const double diam = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  const Vector3d image(centre.x(), centre.y(), -centre.z());
  if (depth < 6 && diam > 0.5 * (x - image).norm()) {
    const Vector3d ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
    const double q = 0.25 * area;
    wave_adaptive(a, ab, ca, q, x, K, depth + 1, pot, grad);
    wave_adaptive(ab, b, bc, q, x, K, depth + 1, pot, grad);
    wave_adaptive(ca, bc, c, q, x, K, depth + 1, pot, grad);
    wave_adaptive(ab, bc, ca, q, x, K, depth + 1, pot, grad);
    return;
  }
  const Vector3d v[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const GreenValue w = free_surface_green_wave_part(x, three_point_node(v, k), K);
    pot += (area / 3.0) * w.value;
    grad += (area / 3.0) * w.gradient;
  }
}

/// Wave-part rule for source panel p seen from x: adaptive (wave_adaptive, "12") within 4
/// diameters of the panel's image, 3 points where the panel is large against the
/// wavelength, else the centroid.
int wave_rule_order(const SourcePanel& p, const Vector3d& x, double K) {
  const Vector3d image(p.centroid.x(), p.centroid.y(), -p.centroid.z());
  const double d2 = (x - image).squaredNorm();
  if (d2 < 16.0 * p.diameter * p.diameter) return 12;
  if (K * p.diameter > 0.3) return 3;
  return 1;
}

/// ∫ 2K F over source panel `src` seen from x (potential and gradient), with the rule of
/// wave_rule_order(); `rules` are src's 1- and 3-point rules.
void wave_influence(const SourcePanel& src, const TrianglePoints (&rules)[2], const Vector3d& x,
                    double K, cd& pot, Eigen::Vector3cd& grad) {
  pot = 0.0;
  grad.setZero();
  const int order = wave_rule_order(src, x, K);
  if (order == 12) {
    wave_adaptive(src.vertex[0], src.vertex[1], src.vertex[2], src.area, x, K, 0, pot, grad);
    return;
  }
  const TrianglePoints& q = rules[order == 1 ? 0 : 1];
  for (int j = 0; j < q.count; ++j) {
    const GreenValue w = free_surface_green_wave_part(x, q.point[j], K);
    pot += q.weight[j] * w.value;
    grad += q.weight[j] * w.gradient;
  }
}

/// The mirror panel in y = 0 of every panel, or an empty vector if one has none (or is
/// its own mirror, a panel across the centre plane). Body panels must mirror onto body
/// panels and lid panels onto lid panels (indices below / above `body_count`).
std::vector<Eigen::Index> find_mirrors(const std::vector<SourcePanel>& panels,
                                       std::size_t body_count, double tol) {
  const std::size_t n = panels.size();
  std::vector<Eigen::Index> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<Eigen::Index>(i);
  auto key = [&](Eigen::Index i) { return panels[i].centroid.x(); };
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index a, Eigen::Index b) { return key(a) < key(b); });
  std::vector<double> xs(n);
  for (std::size_t i = 0; i < n; ++i) xs[i] = key(order[i]);
  auto same_vertices = [&](const SourcePanel& a, const SourcePanel& b) {
    for (const Vector3d& v : a.vertex) {
      const Vector3d m(v.x(), -v.y(), v.z());
      if (std::none_of(b.vertex.begin(), b.vertex.end(),
                       [&](const Vector3d& w) { return (w - m).norm() <= tol; }))
        return false;
    }
    return true;
  };
  std::vector<Eigen::Index> mirror(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3d& c = panels[i].centroid;
    if (std::abs(c.y()) <= tol) return {};  // on the centre plane: its own mirror
    auto it = std::lower_bound(xs.begin(), xs.end(), c.x() - tol);
    for (; it != xs.end() && *it <= c.x() + tol; ++it) {
      const Eigen::Index j = order[it - xs.begin()];
      if (static_cast<std::size_t>(j) == i ||
          (i < body_count) != (static_cast<std::size_t>(j) < body_count))
        continue;
      const Vector3d& d = panels[j].centroid;
      if (std::abs(d.y() + c.y()) <= tol && std::abs(d.z() - c.z()) <= tol &&
          same_vertices(panels[i], panels[j])) {
        mirror[i] = j;
        break;
      }
    }
    if (mirror[i] < 0) return {};
  }
  for (std::size_t i = 0; i < n; ++i)
    if (mirror[mirror[i]] != static_cast<Eigen::Index>(i)) return {};
  return mirror;
}

/// Solves A X = B: LU in single precision (twice as fast as double: two complex floats
/// per SIMD register), then iterative refinement with the residual in double precision
/// (Wilkinson; Moler 1967) until the correction is below 1e-10 of the solution. Each step
/// gains a factor cond(A)·ε_float (≈ 1e-5 for the panel method's second-kind equation),
/// so two steps reach double precision. If it does not converge in 8 steps (A
/// too ill-conditioned, at an irregular frequency), the double-precision LU is used.
/// `rcond`: 1/(‖A‖₁ ‖A⁻¹‖₁) with ‖A⁻¹‖₁ estimated by two steps of inverse iteration from a
/// fixed vector (a lower bound, deterministic; cheap, unlike Eigen's estimator, whose
/// adjoint solves cost as much as a third of the factorisation here).
MatrixXcd solve_refined(const MatrixXcd& A, const MatrixXcd& B, double& rcond) {
  using cf = std::complex<float>;
  thread_local Eigen::PartialPivLU<Eigen::MatrixXcf> lu;  // storage reused (see solve())
  lu.compute(A.cast<cf>());
  auto solve = [&](const MatrixXcd& r) { return MatrixXcd(lu.solve(r.cast<cf>()).cast<cd>()); };
  const Eigen::Index n = A.rows();
  Eigen::VectorXcd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v(i) = cd(1.0, 0.5 * std::sin(static_cast<double>(i)));
  v = solve(v);
  v /= v.cwiseAbs().sum();
  const double inv_norm = solve(v).cwiseAbs().sum();
  rcond = 1.0 / (A.cwiseAbs().colwise().sum().maxCoeff() * inv_norm);
  MatrixXcd X = solve(B);
  for (int it = 0; it < 8; ++it) {
    const MatrixXcd dX = solve(B - A * X);
    X += dX;
    // A correction of relative size δ leaves an error of about cond·ε_float·δ ≈ 1e-5 δ, so
    // once δ ≤ 1e-10 the solution is exact to double round-off.
    if (dX.cwiseAbs().maxCoeff() <= 1e-10 * X.cwiseAbs().maxCoeff()) return X;
  }
  return Eigen::PartialPivLU<MatrixXcd>(A).solve(B);
}

void check_mesh(const Mesh& wetted, const Vector3d& x_r, const BemOptions& o, double length_scale) {
  std::ostringstream e;
  if (!(o.rho > 0.0) || !std::isfinite(o.rho))
    e << "\n  rho: expected a finite density > 0 kg/m^3, got " << o.rho;
  if (!(o.g > 0.0) || !std::isfinite(o.g))
    e << "\n  g: expected a finite gravity > 0 m/s^2, got " << o.g;
  if (!(o.sharp_edge_deg >= 0.0 && o.sharp_edge_deg <= 180.0))
    e << "\n  sharp_edge_deg: expected 0..180, got " << o.sharp_edge_deg;
  if (!(o.lid_panel_size >= 0.0) || !std::isfinite(o.lid_panel_size))
    e << "\n  lid_panel_size: expected a finite size >= 0 m (0: automatic), got " << o.lid_panel_size;
  if (!x_r.allFinite()) e << "\n  reference_point: not finite";
  if (wetted.size() == 0)
    e << "\n  wetted: the mesh has no triangles (no panels below the waterline?)";
  const int nv = static_cast<int>(wetted.vertices.size());
  std::size_t bad = 0, above = 0, lid = 0;
  const double tol = 1e-9 * length_scale;
  for (const auto& t : wetted.triangles) {
    if (std::any_of(t.begin(), t.end(), [nv](int v) { return v < 0 || v >= nv; })) {
      ++bad;
      continue;
    }
    int on = 0;
    for (int v : t) {
      const double z = wetted.vertices[v].z();
      if (z > tol) ++above;
      if (std::abs(z) <= tol) ++on;
    }
    if (on == 3) ++lid;
  }
  if (bad) e << "\n  wetted: " << bad << " triangles index vertices that do not exist";
  if (above)
    e << "\n  wetted: " << above
      << " vertex references lie above z = 0; the mesh must be the mean wetted surface (z up, z = "
         "0 the free surface)";
  if (lid) e << "\n  wetted: " << lid << " triangles lie in z = 0 (a waterplane lid); remove them";
  if (!e.str().empty())
    throw std::invalid_argument("frequency-domain panel method: bad input:" + e.str());
}

}  // namespace

std::vector<SourcePanel> bem_body_panels(const Mesh& wetted) {
  Vector3d lo = Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& v : wetted.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double length_scale = wetted.vertices.empty() ? 0.0 : (hi - lo).norm();
  const double min_area = 1e-14 * length_scale * length_scale;
  std::vector<SourcePanel> panels;
  for (std::size_t i = 0; i < wetted.size(); ++i) {
    if (wetted.is_internal(i) || wetted.area(i) <= min_area) continue;
    const auto& t = wetted.triangles[i];
    panels.push_back(make_source_panel(wetted.vertices[t[0]], wetted.vertices[t[1]], wetted.vertices[t[2]]));
  }
  return panels;
}

BemBody::BemBody(const Mesh& wetted, const Vector3d& reference_point, const BemOptions& options)
    : options_(options), reference_point_(reference_point) {
  Vector3d lo = Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& v : wetted.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  length_scale_ = wetted.vertices.empty() ? 0.0 : (hi - lo).norm();
  check_mesh(wetted, reference_point, options, length_scale_);

  panels_ = bem_body_panels(wetted);
  body_count_ = panels_.size();
  if (body_count_ == 0)
    throw std::invalid_argument(
        "frequency-domain panel method: bad input:\n  wetted: no panel of non-zero area below the "
        "waterline");

  curvature_ =
      options.self_curvature_correction
          ? panel_mean_curvature(panels_, panel_corner_ids(panels_), true, 1e-9 * length_scale_,
                                 options.sharp_edge_deg * std::numbers::pi / 180.0)
          : std::vector<double>(panels_.size(), 0.0);
  {  // the irregular-frequency estimate (see the header): box of the waterline and draft
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0, draft = 0.0;
    for (const SourcePanel& p : panels_)
      for (const Vector3d& v : p.vertex) {
        draft = std::max(draft, -v.z());
        if (std::abs(v.z()) > 1e-9 * length_scale_) continue;
        x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x()), y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y());
      }
    first_irregular_omega_ = std::numeric_limits<double>::infinity();
    if (!options.irregular_frequency_lid && x1 > x0 && y1 > y0 && draft > 0.0) {
      const double L = x1 - x0, B = y1 - y0;
      const double k = std::numbers::pi * std::sqrt(1.0 / (L * L) + 1.0 / (B * B));
      first_irregular_omega_ = std::sqrt(options.g * k / std::tanh(k * draft));
    }
  }
  if (options.irregular_frequency_lid) {
    const auto lid = waterplane_lid(panels_, 1e-9 * length_scale_, options.lid_panel_size,
                                    std::max<std::size_t>(1, body_count_ / 2));
    panels_.insert(panels_.end(), lid.begin(), lid.end());
  }
  const Eigen::Index nb = static_cast<Eigen::Index>(body_count_);
  const Eigen::Index n = static_cast<Eigen::Index>(panels_.size());

  // The unknowns: the port half if the mesh is y-symmetric, else every panel.
  if (options.use_symmetry)
    mirror_ = find_mirrors(panels_, body_count_, options.symmetry_tolerance * length_scale_);
  for (int pass = 0; pass < 2; ++pass)  // body panels, then lid panels
    for (Eigen::Index k = pass == 0 ? 0 : nb; k < (pass == 0 ? nb : n); ++k)
      if (mirror_.empty() || panels_[k].centroid.y() > 0.0) {
        rep_.push_back(k);
        if (pass == 0) ++rep_body_;
      }
  const Eigen::Index m_all = static_cast<Eigen::Index>(rep_.size());
  const int parities = symmetric() ? 2 : 1;

  // Rankine parts: direct 1/r and the rigid-wall image 1/r' (both ω-independent), for the
  // body rows against every panel, then folded onto the unknowns (source k and its mirror
  // with sign ±). Lid rows: ∂/∂z of 1/r + 1/r' vanishes on z = 0 except on the lid
  // panel's own sheet, whose two halves (source and coincident image) give +2π each
  // from below.
  for (int p = 0; p < parities; ++p) {
    rankine_k_[p] = MatrixXd::Zero(m_all, m_all);
    rankine_p_[p] = MatrixXd::Zero(rep_body_, m_all);
    for (Eigen::Index ii = rep_body_; ii < m_all; ++ii)
      rankine_k_[p](ii, ii) = 4.0 * std::numbers::pi;
  }
  std::vector<Eigen::Index> column_of(n, -1);  // panel -> unknown (its own or its mirror's)
  std::vector<double> column_sign(n, 1.0);
  for (Eigen::Index kk = 0; kk < m_all; ++kk) {
    column_of[rep_[kk]] = kk;
    if (symmetric()) {
      column_of[mirror_[rep_[kk]]] = kk;
      column_sign[mirror_[rep_[kk]]] = -1.0;
    }
  }
  const Vector3d m(1.0, 1.0, -1.0);
  edge_rule_.assign(rep_body_, {});
  for (Eigen::Index ii = 0; ii < rep_body_; ++ii) {
    const Eigen::Index i = rep_[ii];
    const Vector3d& x = panels_[i].centroid;
    const Vector3d& nx = panels_[i].normal;
    std::vector<std::pair<Vector3d, double>> fine_rule;  // the 192-point average, if needed
    for (Eigen::Index k = 0; k < n; ++k) {
      const SourcePanel& src = panels_[k];
      const SourceInfluence d = i == k ? source_influence_exact(src, x) : source_influence(src, x);
      const SourceInfluence im = source_influence(src, m.cwiseProduct(x));
      const double pot = d.potential + im.potential;
      const double direct =
          i == k ? -2.0 * std::numbers::pi - 0.5 * curvature_[i] * d.potential : nx.dot(d.velocity);
      double vel = direct + nx.dot(m.cwiseProduct(im.velocity));
      if (k >= nb && near_waterline_edge(panels_[i], src)) {  // a lid panel: panel average
        if (edge_rule_[ii].empty()) {
          edge_rule_[ii] = panel_average_rule(panels_[i], 1);
          fine_rule = panel_average_rule(panels_[i], 3);
        }
        vel = 0.0;
        for (const auto& [q, w] : fine_rule) {
          const SourceInfluence dq = source_influence(src, q);
          const SourceInfluence iq = source_influence(src, m.cwiseProduct(q));
          vel += w * nx.dot(dq.velocity + m.cwiseProduct(iq.velocity));
        }
      }
      const Eigen::Index kk = column_of[k];
      for (int p = 0; p < parities; ++p) {
        const double s = p == 0 ? 1.0 : column_sign[k];
        rankine_k_[p](ii, kk) += s * vel;
        rankine_p_[p](ii, kk) += s * pot;
      }
    }
  }
  normals_.resize(nb, 6);
  area_.resize(nb);
  for (Eigen::Index i = 0; i < nb; ++i) {
    const Vector3d& nn = panels_[i].normal;
    normals_.block<1, 3>(i, 0) = nn.transpose();
    normals_.block<1, 3>(i, 3) = (panels_[i].centroid - reference_point_).cross(nn).transpose();
    area_(i) = panels_[i].area;
  }
}

FrequencyResult BemBody::solve(double omega, std::span<const double> headings,
                               bool keep_source_strengths) const {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw std::invalid_argument(
        "frequency-domain panel method: bad input:\n  omega: expected a finite frequency > 0 "
        "rad/s, got " +
        std::to_string(omega));
  const double K = omega * omega / options_.g;
  const Eigen::Index nb = static_cast<Eigen::Index>(body_count_);
  const Eigen::Index m_all = static_cast<Eigen::Index>(rep_.size());
  const bool sym = symmetric();
  const int parities = sym ? 2 : 1;

  // System matrices per parity: rows the unknowns' normal velocity (body) or ∂φ/∂z
  // approached from below (lid, must vanish); P the potential at the body unknowns.
  // Symmetric: column kk is source rep_[kk] plus (parity 0) or minus (parity 1) its mirror.
  // Per-thread buffers kept from one solve to the next: for a hull they are tens of MB,
  // and fresh allocations cost a page fault per 4 kB touched (a tenth of a solve). Every
  // entry is overwritten, so results do not depend on the buffers' history.
  thread_local MatrixXcd A[2], P[2];
  for (int p = 0; p < parities; ++p) {
    A[p] = rankine_k_[p].cast<cd>();
    P[p] = rankine_p_[p].cast<cd>();
  }
  const Vector3d lid_normal(0.0, 0.0, 1.0);
  for (Eigen::Index kk = 0; kk < m_all; ++kk) {
    const SourcePanel& src = panels_[rep_[kk]];
    const TrianglePoints rules[2] = {triangle_points(src, 1), triangle_points(src, 3)};
    SourcePanel msrc;
    TrianglePoints mrules[2];
    if (sym) {
      msrc = panels_[mirror_[rep_[kk]]];
      mrules[0] = triangle_points(msrc, 1);
      mrules[1] = triangle_points(msrc, 3);
    }
    for (Eigen::Index ii = 0; ii < m_all; ++ii) {
      const Eigen::Index i = rep_[ii];
      const Vector3d& x = panels_[i].centroid;
      const Vector3d& nx = ii < rep_body_ ? panels_[i].normal : lid_normal;
      // The normal velocity of the wave part of `s` at row ii: at the centroid, or averaged
      // over the row's panel for a lid panel at the waterline (see the Rankine parts).
      auto wave_row = [&](const SourcePanel& s, const TrianglePoints (&r)[2], cd& pot) {
        Eigen::Vector3cd grad;
        wave_influence(s, r, x, K, pot, grad);
        if (ii >= rep_body_ || edge_rule_[ii].empty() || rep_[kk] < nb ||
            !near_waterline_edge(panels_[i], s))
          return cd(nx.x() * grad.x() + nx.y() * grad.y() + nx.z() * grad.z());
        cd v = 0.0, unused;
        for (const auto& [q, w] : edge_rule_[ii]) {
          wave_influence(s, r, q, K, unused, grad);
          v += w * (nx.x() * grad.x() + nx.y() * grad.y() + nx.z() * grad.z());
        }
        return v;
      };
      cd pot;
      const cd vel = wave_row(src, rules, pot);
      if (!sym) {
        A[0](ii, kk) += vel;
        if (ii < rep_body_) P[0](ii, kk) += pot;
        continue;
      }
      cd mpot;
      const cd mvel = wave_row(msrc, mrules, mpot);
      A[0](ii, kk) += vel + mvel;
      A[1](ii, kk) += vel - mvel;
      if (ii < rep_body_) {
        P[0](ii, kk) += pot + mpot;
        P[1](ii, kk) += pot - mpot;
      }
    }
  }

  // Incident wave at the body centroids.
  const Eigen::Index nh = static_cast<Eigen::Index>(headings.size());
  MatrixXcd phi_incident(nb, nh);
  MatrixXcd dphi_incident(nb, nh);
  for (Eigen::Index h = 0; h < nh; ++h) {
    const double cb = std::cos(headings[h]), sb = std::sin(headings[h]);
    for (Eigen::Index i = 0; i < nb; ++i) {
      const Vector3d& c = panels_[i].centroid;
      const Vector3d& nn = panels_[i].normal;
      const cd phase = std::exp(cd(0.0, -K * (c.x() * cb + c.y() * sb)));
      const cd phi = cd(0.0, options_.g / omega) * std::exp(K * c.z()) * phase;
      phi_incident(i, h) = phi;
      dphi_incident(i, h) = phi * cd(K * nn.z(), -K * (cb * nn.x() + sb * nn.y()));
    }
  }

  // Right-hand sides per parity: the radiation modes of that parity (all 6 without
  // symmetry; 1, 3, 5 symmetric and 2, 4, 6 antisymmetric), then the diffraction problem
  // per heading, b = −∂φ_I/∂n (split into (b_i ± b_m(i))/2). Lid rows: 0.
  std::vector<int> modes[2];
  for (int j = 0; j < 6; ++j) modes[sym ? j % 2 : 0].push_back(j);
  MatrixXcd phi = MatrixXcd::Zero(nb, 6 + nh);  // potentials at every body centroid
  MatrixXcd sigma;                                 // every panel's source strength, if kept
  if (keep_source_strengths)
    sigma = MatrixXcd::Zero(static_cast<Eigen::Index>(panels_.size()), 6 + nh);
  double rcond = std::numeric_limits<double>::infinity();
  for (int p = 0; p < parities; ++p) {
    const Eigen::Index nm = static_cast<Eigen::Index>(modes[p].size());
    MatrixXcd rhs = MatrixXcd::Zero(m_all, nm + nh);
    for (Eigen::Index ii = 0; ii < rep_body_; ++ii) {
      const Eigen::Index i = rep_[ii];
      for (Eigen::Index c = 0; c < nm; ++c) rhs(ii, c) = normals_(i, modes[p][c]);
      for (Eigen::Index h = 0; h < nh; ++h) {
        const cd b = -dphi_incident(i, h);
        rhs(ii, nm + h) =
            sym ? 0.5 * (b + (p == 0 ? 1.0 : -1.0) * -dphi_incident(mirror_[i], h)) : b;
      }
    }
    double rc = 0.0;
    const MatrixXcd x = solve_refined(A[p], rhs, rc);  // m_all x (nm + nh)
    const MatrixXcd part = P[p] * x;                   // rep_body_ x (nm + nh)
    rcond = std::min(rcond, rc);
    const double s = p == 0 ? 1.0 : -1.0;  // the mirror's value: ±
    if (keep_source_strengths) {
      for (Eigen::Index kk = 0; kk < m_all; ++kk) {
        const Eigen::Index k = rep_[kk];
        for (Eigen::Index c = 0; c < nm + nh; ++c) {
          const Eigen::Index col = c < nm ? modes[p][c] : 6 + (c - nm);
          sigma(k, col) += x(kk, c);
          if (sym) sigma(mirror_[k], col) += s * x(kk, c);
        }
      }
    }
    for (Eigen::Index ii = 0; ii < rep_body_; ++ii) {
      const Eigen::Index i = rep_[ii];
      for (Eigen::Index c = 0; c < nm; ++c) {
        phi(i, modes[p][c]) = part(ii, c);
        if (sym) phi(mirror_[i], modes[p][c]) = s * part(ii, c);
      }
      for (Eigen::Index h = 0; h < nh; ++h) {
        phi(i, 6 + h) += part(ii, nm + h);
        if (sym) phi(mirror_[i], 6 + h) += s * part(ii, nm + h);
      }
    }
  }

  FrequencyResult r;
  r.omega = omega;
  r.wave_number = K;
  const double rho = options_.rho;
  // A − iB/ω = −ρ Σ n_i φ_j area.
  const MatrixXcd na = (normals_.array().colwise() * area_.array()).matrix().cast<cd>();
  const MatrixXcd f = -rho * (na.transpose() * phi.leftCols(6));
  r.added_mass = f.real();
  r.damping = -omega * f.imag();
  r.radiation_potential = phi.leftCols(6);
  r.reciprocal_condition = rcond;
  r.source_strength = std::move(sigma);
  const cd iwr(0.0, omega * rho);
  for (Eigen::Index h = 0; h < nh; ++h) {
    r.heading_rad.push_back(headings[h]);
    r.froude_krylov.push_back(iwr * (na.transpose() * phi_incident.col(h)));
    r.diffraction.push_back(iwr * (na.transpose() * phi.col(6 + h)));
    // Haskind: X^D_i = −iωρ Σ φ_i ∂φ_I/∂n area.
    const Eigen::VectorXcd w = (dphi_incident.col(h).array() * area_.array().cast<cd>()).matrix();
    r.diffraction_haskind.push_back(-iwr * (phi.leftCols(6).transpose() * w));
  }
  return r;
}

std::vector<cd> BemBody::kochin_function(const Eigen::VectorXcd& sigma, double K,
                                         std::span<const double> theta) const {
  if (sigma.size() != static_cast<Eigen::Index>(panels_.size()))
    throw std::invalid_argument("kochin_function: expected " + std::to_string(panels_.size()) +
                                " source strengths, got " + std::to_string(sigma.size()));
  // Per quadrature point: weight σ_k w e^{Kζ} and horizontal position.
  std::vector<cd> weight;
  std::vector<Eigen::Vector2d> at;
  for (std::size_t k = 0; k < panels_.size(); ++k) {
    const TrianglePoints t = triangle_points(panels_[k], 3);
    for (int q = 0; q < t.count; ++q) {
      weight.push_back(sigma(static_cast<Eigen::Index>(k)) * t.weight[q] *
                       std::exp(K * t.point[q].z()));
      at.emplace_back(t.point[q].x(), t.point[q].y());
    }
  }
  std::vector<cd> h(theta.size());
  for (std::size_t j = 0; j < theta.size(); ++j) {
    const double c = std::cos(theta[j]), s = std::sin(theta[j]);
    cd sum = 0.0;
    for (std::size_t q = 0; q < weight.size(); ++q)
      sum += weight[q] * std::polar(1.0, K * (at[q].x() * c + at[q].y() * s));
    h[j] = sum;
  }
  return h;
}

std::vector<FrequencyResult> solve_frequencies(const BemBody& body, std::span<const double> omegas,
                                               std::span<const double> headings, int threads) {
  std::vector<FrequencyResult> out(omegas.size());
  const int nt = std::max(1, std::min<int>(threads, static_cast<int>(omegas.size())));
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(omegas.size());
  auto work = [&] {
    for (std::size_t i = next++; i < omegas.size(); i = next++) {
      try {
        out[i] = body.solve(omegas[i], headings);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < nt; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace broach::radiation
