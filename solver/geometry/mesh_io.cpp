#include "solver/core/text.hpp"
#include "solver/geometry/mesh_io.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "solver/core/input_error.hpp"

namespace broach {
namespace {

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big,
              "mixed-endian hosts are not supported");

// Written at the start of the header of binary STL files broach writes: it tells the
// reader that the attribute word of each facet holds the Component tag. Other files'
// attribute words (colours in some tools) are ignored.
constexpr std::string_view kBroachStlHeader = "broach binary STL; attribute word = component tag";

std::string read_whole_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path, "is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot be opened for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "read error");
  return std::move(ss).str();
}

// A whitespace-separated token and the (1-based) line it is on.
struct Token {
  std::string_view text;
  int line;
};

std::vector<Token> tokenize(std::string_view s, int first_line = 1) {
  std::vector<Token> out;
  int line = first_line;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == ',') {
      ++i;  // commas: some GDF writers separate numbers with them (Fortran list input)
    } else {
      const std::size_t j = i;
      while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])) && s[i] != ',') ++i;
      out.push_back({s.substr(j, i - j), line});
    }
  }
  return out;
}

// Parses a whole token as a finite double: C locale, optional leading '+', Fortran
// exponent letters D/d accepted ("1.0D+00").
bool parse_double(std::string_view t, double& value) {
  if (t.empty() || t.size() > 64) return false;
  char buf[65];
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    char c = t[i];
    if (c == 'D' || c == 'd') c = 'e';
    buf[n++] = c;
  }
  const std::optional<double> v = parse_finite(std::string_view(buf, n));
  if (v) value = *v;
  return v.has_value();
}

bool parse_int(std::string_view t, long& value) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), value);
  return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size();
}

std::string quoted(std::string_view t) {
  std::string s = "'";
  s.append(t.substr(0, 40));
  if (t.size() > 40) s += "...";
  return s + "'";
}

std::string at_line(const std::string& path, int line) {
  return path + " line " + std::to_string(line);
}

std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

double diagonal_of(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  bool any = false;
  for (const auto& p : pts) {
    if (!p.allFinite()) continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    any = true;
  }
  return any ? (hi - lo).norm() : 0.0;
}

// Maps each point to a representative: the first point (in order) within tol in the
// max-norm, found through a hash grid of cell size tol (the 27 neighbouring cells hold
// every candidate). Taking the lowest-numbered candidate makes the result independent of
// hash iteration order. Returns the map; `unique` receives the representatives.
std::vector<int> merge_map(const std::vector<Eigen::Vector3d>& pts, double tol,
                           std::vector<Eigen::Vector3d>& unique) {
  std::vector<int> map(pts.size());
  unique.clear();
  if (!(tol > 0)) {
    std::map<std::array<double, 3>, int> seen;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto& p = pts[i];
      if (!p.allFinite()) {
        map[i] = static_cast<int>(unique.size());
        unique.push_back(p);
        continue;
      }
      // +0.0 for -0.0, so that mirrored centre-plane points meet.
      const std::array<double, 3> key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
      auto [it, inserted] = seen.emplace(key, static_cast<int>(unique.size()));
      if (inserted) unique.push_back(p);
      map[i] = it->second;
    }
    return map;
  }
  using Key = std::array<std::int64_t, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 1469598103934665603ull;
      for (auto v : k) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<Key, std::vector<int>, KeyHash> cells;
  cells.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    if (!p.allFinite()) {
      map[i] = static_cast<int>(unique.size());
      unique.push_back(p);
      continue;
    }
    const Key k{static_cast<std::int64_t>(std::floor(p.x() / tol)),
                static_cast<std::int64_t>(std::floor(p.y() / tol)),
                static_cast<std::int64_t>(std::floor(p.z() / tol))};
    int best = -1;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == cells.end()) continue;
          for (int r : it->second)
            if ((unique[r] - p).cwiseAbs().maxCoeff() <= tol && (best < 0 || r < best)) best = r;
        }
    if (best < 0) {
      best = static_cast<int>(unique.size());
      unique.push_back(p);
      cells[k].push_back(best);
    }
    map[i] = best;
  }
  return map;
}

// Raw triangles with one point per corner (as STL stores them) -> shared vertices.
void build_from_corners(MeshFile& f, const std::vector<Eigen::Vector3d>& corners,
                        const std::vector<Component>& comps, double tol_rel) {
  const double tol = tol_rel * diagonal_of(corners);
  const std::vector<int> map = merge_map(corners, tol, f.mesh.vertices);
  f.mesh.triangles.resize(corners.size() / 3);
  for (std::size_t t = 0; t < f.mesh.triangles.size(); ++t)
    f.mesh.triangles[t] = {map[3 * t], map[3 * t + 1], map[3 * t + 2]};
  f.mesh.components = comps;
}

bool component_from_name(std::string_view name, Component& c) {
  const std::string n = lower(name);
  for (Component k :
       {Component::hull, Component::transom, Component::deck, Component::skeg, Component::tube}) {
    if (n == to_string(k)) {
      c = k;
      return true;
    }
  }
  return false;
}

// ---------------------------------------------------------------------------------
// STL

std::uint32_t get_u32(const unsigned char* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}
float get_f32(const unsigned char* p) { return std::bit_cast<float>(get_u32(p)); }
void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}
void put_f32(std::string& out, float f) { put_u32(out, std::bit_cast<std::uint32_t>(f)); }

// Text files have no control bytes other than whitespace; binary float data nearly
// always has some (any zero byte, for a start).
bool looks_like_text(std::string_view s) {
  const std::size_t n = std::min<std::size_t>(s.size(), 4096);
  for (std::size_t i = 0; i < n; ++i) {
    const auto b = static_cast<unsigned char>(s[i]);
    if (b < 9 || (b > 13 && b < 32) || b == 127) return false;
  }
  return true;
}

bool starts_with_solid(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return lower(s.substr(i, 5)) == "solid";
}

void read_stl_binary(MeshFile& f, std::string_view data, const MeshReadOptions& opt) {
  const auto* b = reinterpret_cast<const unsigned char*>(data.data());
  const std::uint32_t n = get_u32(b + 80);
  const bool tagged = data.substr(0, kBroachStlHeader.size()) == kBroachStlHeader;
  std::vector<Eigen::Vector3d> corners;
  std::vector<Component> comps;
  corners.reserve(3 * std::size_t(n));
  comps.reserve(n);
  InputIssues issues;
  for (std::uint32_t t = 0; t < n; ++t) {
    const unsigned char* r = b + 84 + 50 * std::size_t(t);
    bool finite = true;
    for (int v = 0; v < 3; ++v) {
      const unsigned char* q = r + 12 + 12 * v;
      Eigen::Vector3d p(get_f32(q), get_f32(q + 4), get_f32(q + 8));
      finite = finite && p.allFinite();
      corners.push_back(p);
    }
    if (!finite && issues.size() < 20)
      issues.add(f.path + " facet " + std::to_string(t + 1),
                 "non-finite vertex coordinate (NaN or infinity)");
    const unsigned attr = unsigned(r[48]) | (unsigned(r[49]) << 8);
    Component c = opt.component;
    if (tagged && attr <= static_cast<unsigned>(Component::tube)) c = static_cast<Component>(attr);
    comps.push_back(c);
  }
  issues.throw_if_any();
  f.format = MeshFileFormat::stl_binary;
  f.panels_in_file = static_cast<int>(n);
  build_from_corners(f, corners, comps, opt.merge_tolerance_rel);
  f.source_panel.resize(n);
  f.source_line.assign(n, 0);
  for (std::uint32_t t = 0; t < n; ++t) f.source_panel[t] = static_cast<int>(t + 1);
}

void read_stl_ascii(MeshFile& f, std::string_view data, const MeshReadOptions& opt) {
  const std::vector<Token> tok = tokenize(data);
  InputIssues issues;
  std::vector<Eigen::Vector3d> corners;
  std::vector<Component> comps;
  std::vector<int> panel, line_of;
  Component current = opt.component;
  std::size_t i = 0;
  int facet = 0;
  auto fail = [&](int line, const std::string& msg) {
    issues.add(at_line(f.path, line), msg);
    issues.throw_if_any();
  };
  auto expect = [&](std::string_view word) {
    if (i >= tok.size())
      fail(tok.empty() ? 1 : tok.back().line,
           "file ends where '" + std::string(word) + "' was expected");
    if (lower(tok[i].text) != word)
      fail(tok[i].line, "expected '" + std::string(word) + "', found " + quoted(tok[i].text));
    ++i;
  };
  auto number = [&](const char* what) {
    if (i >= tok.size())
      fail(tok.back().line, std::string("file ends where ") + what + " was expected");
    double v = 0;
    if (!parse_double(tok[i].text, v))
      issues.add(at_line(f.path, tok[i].line),
                 std::string("bad number ") + quoted(tok[i].text) + " (" + what + ")");
    ++i;
    return v;
  };
  auto skip_rest_of_line = [&]() {
    const int l = tok[i - 1].line;
    while (i < tok.size() && tok[i].line == l) ++i;
  };
  while (i < tok.size()) {
    const std::string w = lower(tok[i].text);
    if (w == "solid") {
      ++i;
      current = opt.component;
      if (i < tok.size() && tok[i].line == tok[i - 1].line) {
        Component c;
        if (component_from_name(tok[i].text, c)) current = c;
      }
      skip_rest_of_line();
    } else if (w == "endsolid") {
      ++i;
      skip_rest_of_line();
    } else if (w == "facet") {
      const int facet_line = tok[i].line;
      ++i;
      ++facet;
      expect("normal");
      for (const char* c : {"normal x", "normal y", "normal z"}) number(c);
      expect("outer");
      expect("loop");
      std::vector<Eigen::Vector3d> loop;
      while (i < tok.size() && lower(tok[i].text) == "vertex") {
        ++i;
        Eigen::Vector3d p;
        p.x() = number("vertex x");
        p.y() = number("vertex y");
        p.z() = number("vertex z");
        loop.push_back(p);
      }
      expect("endloop");
      expect("endfacet");
      if (loop.size() < 3) {
        issues.add(at_line(f.path, facet_line), "facet " + std::to_string(facet) + " has " +
                                                    std::to_string(loop.size()) +
                                                    " vertices; a facet needs 3");
        continue;
      }
      for (std::size_t k = 1; k + 1 < loop.size(); ++k) {  // fan a polygon loop
        corners.push_back(loop[0]);
        corners.push_back(loop[k]);
        corners.push_back(loop[k + 1]);
        comps.push_back(current);
        panel.push_back(facet);
        line_of.push_back(facet_line);
      }
    } else {
      fail(tok[i].line, "expected 'facet' or 'endsolid', found " + quoted(tok[i].text));
    }
  }
  if (facet == 0 && issues.empty()) issues.add(f.path, "ASCII STL with no facets");
  issues.throw_if_any();
  f.format = MeshFileFormat::stl_ascii;
  f.panels_in_file = facet;
  build_from_corners(f, corners, comps, opt.merge_tolerance_rel);
  f.source_panel = std::move(panel);
  f.source_line = std::move(line_of);
}

// ---------------------------------------------------------------------------------
// GDF

struct Panel {
  std::array<Eigen::Vector3d, 4> p;
  int number;  // 1-based, as in the file
  int line;
};

// `plane_tol` >= 0: the mesh is mirrored in y = 0 (ISY = 1) and |y| <= plane_tol lies on
// that plane; < 0: no symmetry.
void add_gdf_panel(MeshFile& f, const std::array<int, 4>& q, Component comp, int number, int line,
                   double plane_tol) {
  // Drop repeated consecutive corners (cyclically): a triangle is given as a quad with a
  // repeated vertex, usually the last.
  std::array<int, 4> d{};
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    const int v = q[k];
    if (n > 0 && d[n - 1] == v) continue;
    d[n++] = v;
  }
  while (n > 1 && d[n - 1] == d[0]) --n;
  auto& m = f.mesh;
  auto push = [&](int a, int b, int c) {
    m.triangles.push_back({a, b, c});
    m.components.push_back(comp);
    f.source_panel.push_back(number);
    f.source_line.push_back(line);
  };
  if (n == 4) {
    const auto& P = m.vertices;
    // A quad of a half mesh with three corners on the symmetry plane (a stem or keel
    // corner of a GDF with ISY = 1): split along the diagonal from its one corner off the
    // plane, else one triangle would lie in y = 0 and be mirrored onto itself.
    if (plane_tol >= 0) {
      int on = 0, off = -1;
      for (int k = 0; k < 4; ++k) {
        if (std::abs(P[d[k]].y()) <= plane_tol) ++on;
        else off = k;
      }
      if (on == 3) {
        push(d[off], d[(off + 1) % 4], d[(off + 2) % 4]);
        push(d[off], d[(off + 2) % 4], d[(off + 3) % 4]);
        return;
      }
    }
    // The shorter diagonal gives the better-shaped pair of triangles. For a non-planar
    // quad the two choices differ in geometry by O(warp); neither is "the" panel.
    if ((P[d[0]] - P[d[2]]).squaredNorm() <= (P[d[1]] - P[d[3]]).squaredNorm()) {
      push(d[0], d[1], d[2]);
      push(d[0], d[2], d[3]);
    } else {
      push(d[0], d[1], d[3]);
      push(d[1], d[2], d[3]);
    }
  } else if (n == 3) {
    push(d[0], d[1], d[2]);
  } else {
    push(q[0], q[1], q[2]);  // collapsed panel: kept so that check_mesh names it
  }
}

// The panels of a file, then their mirror images: in y = 0 (sym_y), x = 0 (sym_x), both.
// One reflection reverses the vertex order so that normals stay outward; two make a
// rotation, which keeps it. Coincident corners are merged and each panel triangulated.
void add_panels(MeshFile& f, const std::vector<Panel>& panels, bool sym_x, bool sym_y,
                const MeshReadOptions& opt) {
  struct Copy {
    double sx, sy;
  };
  std::vector<Copy> copies{{1, 1}};
  if (sym_y) copies.push_back({1, -1});
  if (sym_x) copies.push_back({-1, 1});
  if (sym_x && sym_y) copies.push_back({-1, -1});
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(4 * panels.size() * copies.size());
  for (const Copy& c : copies) {
    const bool reverse = c.sx * c.sy < 0;
    for (const Panel& pn : panels)
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d& p = pn.p[reverse ? 3 - k : k];
        corners.emplace_back(c.sx * p.x(), c.sy * p.y(), p.z());
      }
  }
  const double merge_tol = opt.merge_tolerance_rel * diagonal_of(corners);
  const std::vector<int> map = merge_map(corners, merge_tol, f.mesh.vertices);
  for (std::size_t j = 0; j < corners.size() / 4; ++j) {
    const Panel& pn = panels[j % panels.size()];
    add_gdf_panel(f, {map[4 * j], map[4 * j + 1], map[4 * j + 2], map[4 * j + 3]}, opt.component,
                  pn.number, pn.line, sym_y ? merge_tol : -1.0);
  }
}

void read_gdf_text(MeshFile& f, std::string_view data, const MeshReadOptions& opt) {
  // Split off the four header lines.
  std::array<std::string_view, 4> header;
  std::size_t pos = 0;
  for (int l = 0; l < 4; ++l) {
    if (pos >= data.size())
      throw InputError(at_line(f.path, l + 1),
                       "file ends inside the GDF header (title; ULEN GRAV; ISX ISY; NPAN)");
    std::size_t e = data.find('\n', pos);
    if (e == std::string_view::npos) e = data.size();
    header[l] = data.substr(pos, e - pos);
    pos = std::min(data.size(), e + 1);
  }
  InputIssues issues;
  auto header_numbers = [&](int l, int count, const char* names) {
    const auto t = tokenize(header[l], l + 1);
    std::vector<double> v(count, 0.0);
    for (int k = 0; k < count; ++k) {
      if (k >= static_cast<int>(t.size()) || !parse_double(t[k].text, v[k])) {
        issues.add(at_line(f.path, l + 1),
                   std::string("expected ") + names + ", found " +
                       (k < static_cast<int>(t.size()) ? quoted(t[k].text) : "end of line"));
        break;
      }
    }
    return std::make_pair(v, t);
  };
  const auto [ug, ug_tok] = header_numbers(1, 2, "the numbers ULEN GRAV");
  f.gdf_ulen_m = ug[0];
  f.gdf_grav_m_s2 = ug[1];
  const auto [sym, sym_tok] = header_numbers(2, 2, "the integers ISX ISY (0 or 1)");
  for (int k = 0; k < 2; ++k)
    if (sym[k] != 0 && sym[k] != 1 && issues.empty())
      issues.add(at_line(f.path, 3), std::string(k == 0 ? "ISX" : "ISY") +
                                         " must be 0 or 1, found " + quoted(sym_tok[k].text));
  f.symmetric_x = sym[0] == 1;
  f.symmetric_y = sym[1] == 1;
  long npan = 0;
  {
    const auto t = tokenize(header[3], 4);
    if (t.empty() || !parse_int(t[0].text, npan) || npan <= 0) {
      issues.add(at_line(f.path, 4),
                 "expected NPAN, a positive panel count, found " +
                     (t.empty() ? std::string("end of line") : quoted(t[0].text)));
    } else if (long igdef = 0; t.size() > 1 && parse_int(t[1].text, igdef) && igdef != 0) {
      issues.add(at_line(f.path, 4),
                 "IGDEF = " + std::to_string(igdef) +
                     ": only low-order (flat-panel, IGDEF = 0) GDF files can be read");
    }
  }
  issues.throw_if_any();

  const std::vector<Token> tok = tokenize(data.substr(pos), 5);
  const std::size_t need = 12 * static_cast<std::size_t>(std::min(npan, 1L << 40));
  // Counts checked before allocating, so that a mistyped NPAN cannot make us allocate for
  // it; reported after the bad numbers, which come earlier in the file.
  std::optional<InputIssue> count_issue;
  if (tok.size() < need) {
    const int last = tok.empty() ? 4 : tok.back().line;
    count_issue = InputIssue{
        at_line(f.path, last),
        "file ends in panel " + std::to_string(tok.size() / 12 + 1) +
            " of NPAN = " + std::to_string(npan) + ": " + std::to_string(need) +
            " vertex coordinates expected after line 4, found " + std::to_string(tok.size())};
  } else if (tok.size() > need) {
    count_issue = InputIssue{at_line(f.path, tok[need].line),
                             "more numbers than NPAN = " + std::to_string(npan) +
                                 " panels hold, from here on: is NPAN right?"};
  }
  std::vector<Panel> panels(std::min(need, tok.size()) / 12 + 1);
  for (std::size_t k = 0; k < std::min(need, tok.size()); ++k) {
    Panel& pn = panels[k / 12];
    if (k % 12 == 0) {
      pn.number = static_cast<int>(k / 12) + 1;
      pn.line = tok[k].line;
    }
    double v = 0;
    if (!parse_double(tok[k].text, v)) {
      static const char* axis = "xyz";
      issues.add(at_line(f.path, tok[k].line),
                 "bad number " + quoted(tok[k].text) + " (panel " + std::to_string(k / 12 + 1) +
                     ", vertex " + std::to_string(k % 12 / 3 + 1) + ", " + axis[k % 3] + ")");
    }
    pn.p[k % 12 / 3][k % 3] = v;
  }
  if (count_issue) issues.add(count_issue->where, count_issue->message);
  issues.throw_if_any();
  panels.resize(npan);  // every panel complete here

  add_panels(f, panels, f.symmetric_x, f.symmetric_y, opt);
  f.format = MeshFileFormat::gdf;
  f.panels_in_file = static_cast<int>(npan);
}

// NEMOH's mesh file (the "Mesh.dat" its mesher writes and its solver reads): a header
// "2 ISYM", node lines "id x y z" closed by a line starting with 0, then panel lines of
// four node ids (a triangle repeats one) closed by a line starting with 0 (or the end of
// the file). ISYM = 1: the file holds the y >= 0 half, mirrored in y = 0 here.
void read_nemoh_text(MeshFile& f, std::string_view data, const MeshReadOptions& opt) {
  const std::vector<Token> tok = tokenize(data);
  std::vector<std::pair<std::size_t, std::size_t>> lines;  // token ranges of non-empty lines
  for (std::size_t i = 0; i < tok.size(); ++i) {
    if (i == 0 || tok[i].line != tok[i - 1].line) lines.push_back({i, i});
    lines.back().second = i + 1;
  }
  if (lines.empty()) throw InputError(at_line(f.path, 1), "empty file: expected the NEMOH header '2 ISYM'");
  InputIssues issues;
  constexpr std::size_t kMaxIssues = 50;  // a file of another format is not listed line by line
  {
    const auto [b, e] = lines[0];
    long two = 0, isym = -1;
    if (e - b < 2 || !parse_int(tok[b].text, two) || !parse_int(tok[b + 1].text, isym) || (isym != 0 && isym != 1))
      throw InputError(at_line(f.path, tok[b].line),
                       "expected the NEMOH header '2 ISYM' (ISYM 0, or 1 for a mesh symmetric in y = 0), found " +
                           quoted(tok[b].text));
    f.symmetric_y = isym == 1;
  }
  std::vector<Eigen::Vector3d> nodes;
  std::map<long, std::pair<std::size_t, int>> node_of;  // id -> (index, line)
  std::size_t li = 1;
  bool nodes_closed = false;
  for (; li < lines.size() && issues.size() < kMaxIssues; ++li) {
    const auto [b, e] = lines[li];
    const int line = tok[b].line;
    long id = 0;
    if (!parse_int(tok[b].text, id) || id < 0) {
      issues.add(at_line(f.path, line), "expected a node line 'id x y z' (id a positive integer), found " +
                                            quoted(tok[b].text));
      continue;
    }
    if (id == 0) {
      nodes_closed = true;
      ++li;
      break;
    }
    if (e - b != 4) {
      issues.add(at_line(f.path, line), "node " + std::to_string(id) + ": expected 'id x y z', found " +
                                            std::to_string(e - b) + " fields");
      continue;
    }
    Eigen::Vector3d p;
    bool ok = true;
    for (int k = 0; k < 3; ++k)
      if (!parse_double(tok[b + 1 + k].text, p[k])) {
        issues.add(at_line(f.path, line), "node " + std::to_string(id) + ": bad number " +
                                              quoted(tok[b + 1 + k].text) + " (" + "xyz"[k] + ")");
        ok = false;
      }
    const auto [it, fresh] = node_of.emplace(id, std::make_pair(nodes.size(), line));
    if (!fresh)
      issues.add(at_line(f.path, line), "node " + std::to_string(id) + " is listed twice (first at line " +
                                            std::to_string(it->second.second) + ")");
    nodes.push_back(ok ? p : Eigen::Vector3d::Zero());
  }
  if (!nodes_closed && issues.empty())
    issues.add(at_line(f.path, tok.back().line),
               "the file ends in the node list: a line '0 0. 0. 0.' must close it, then the panels follow");
  std::vector<Panel> panels;
  for (; nodes_closed && li < lines.size() && issues.size() < kMaxIssues; ++li) {
    const auto [b, e] = lines[li];
    const int line = tok[b].line;
    long first = -1;
    if (parse_int(tok[b].text, first) && first == 0) break;
    Panel pn{};
    pn.number = static_cast<int>(panels.size()) + 1;
    pn.line = line;
    if (e - b != 4) {
      issues.add(at_line(f.path, line), "panel " + std::to_string(pn.number) +
                                            ": expected four node ids (a triangle repeats one), found " +
                                            std::to_string(e - b) + " fields");
      continue;
    }
    for (int k = 0; k < 4; ++k) {
      long id = 0;
      const auto n = parse_int(tok[b + k].text, id) ? node_of.find(id) : node_of.end();
      if (n == node_of.end())
        issues.add(at_line(f.path, line), "panel " + std::to_string(pn.number) + ": " + quoted(tok[b + k].text) +
                                              " is not a node id of the node list");
      else
        pn.p[k] = nodes[n->second.first];
    }
    panels.push_back(pn);
  }
  if (issues.empty() && panels.empty())
    issues.add(at_line(f.path, tok.back().line), "no panels after the node list");
  issues.throw_if_any();
  add_panels(f, panels, false, f.symmetric_y, opt);
  f.format = MeshFileFormat::nemoh;
  f.panels_in_file = static_cast<int>(panels.size());
}

// A mesh file read whole and parsed by `parse` (one of the text formats).
MeshFile read_text_mesh(const std::string& path, const MeshReadOptions& options,
                        void (*parse)(MeshFile&, std::string_view, const MeshReadOptions&)) {
  MeshFile f;
  f.path = path;
  const std::string data = read_whole_file(path);
  parse(f, data, options);
  return f;
}

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// The triangles a writer keeps: all, or those with y > 0 (their centroid) for a file that
// holds the port half of a mesh symmetric in y = 0.
std::vector<std::size_t> half_or_all(const Mesh& mesh, bool y_symmetric_half) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& tri = mesh.triangles[i];
    const double yc = mesh.vertices[tri[0]].y() + mesh.vertices[tri[1]].y() + mesh.vertices[tri[2]].y();
    if (!y_symmetric_half || yc > 0) kept.push_back(i);
  }
  return kept;
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot be opened for writing");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace

std::string MeshFile::describe(std::size_t t) const {
  if (t >= source_panel.size()) return path + " triangle " + std::to_string(t);
  const bool stl = format == MeshFileFormat::stl_ascii || format == MeshFileFormat::stl_binary;
  std::string s = path + (stl ? " facet " : " panel ") + std::to_string(source_panel[t]) + " of " +
                  std::to_string(panels_in_file);
  if (t < source_line.size() && source_line[t] > 0)
    s += " (line " + std::to_string(source_line[t]) + ")";
  return s;
}

MeshFile read_stl(const std::string& path, const MeshReadOptions& options) {
  MeshFile f;
  f.path = path;
  const std::string data = read_whole_file(path);
  if (data.size() >= 84) {
    const auto n = get_u32(reinterpret_cast<const unsigned char*>(data.data()) + 80);
    const std::uint64_t expected = 84 + 50 * std::uint64_t(n);
    if (data.size() == expected) {
      read_stl_binary(f, data, options);
      return f;
    }
    if (!(starts_with_solid(data) && looks_like_text(data))) {
      if (data.size() < expected) {
        const std::uint64_t first_bad = (data.size() - 84) / 50 + 1;
        throw InputError(path + " facet " + std::to_string(first_bad),
                         "binary STL truncated: the header declares " + std::to_string(n) +
                             " facets (" + std::to_string(expected) + " bytes) but the file has " +
                             std::to_string(data.size()) + " bytes; facet " +
                             std::to_string(first_bad) + " is the first incomplete one");
      }
      throw InputError(path, "binary STL of " + std::to_string(data.size()) +
                                 " bytes, but its header declares " + std::to_string(n) +
                                 " facets, which take " + std::to_string(expected) +
                                 " bytes: not a valid STL file");
    }
  } else if (!starts_with_solid(data)) {
    throw InputError(path, "only " + std::to_string(data.size()) +
                               " bytes: too short for a binary STL (84-byte header) and not "
                               "ASCII STL (which starts with 'solid')");
  }
  read_stl_ascii(f, data, options);
  return f;
}

MeshFile read_gdf(const std::string& path, const MeshReadOptions& options) {
  return read_text_mesh(path, options, read_gdf_text);
}

std::string lower_extension(const std::string& path) {
  return lower(std::filesystem::path(path).extension().string());
}

MeshFile read_nemoh(const std::string& path, const MeshReadOptions& options) {
  return read_text_mesh(path, options, read_nemoh_text);
}

MeshFile read_mesh_file(const std::string& path, const MeshReadOptions& options) {
  const std::string ext = lower_extension(path);
  if (ext == ".stl") return read_stl(path, options);
  if (ext == ".gdf") return read_gdf(path, options);
  if (ext == ".dat") return read_nemoh(path, options);
  throw InputError(path, "unknown mesh format '" + ext + "': expected .stl, .gdf or .dat (NEMOH)");
}

void write_vtk(const Mesh& mesh, const std::string& path, const std::string& title) {
  std::string s;
  s.reserve(64 * (mesh.vertices.size() + mesh.triangles.size()));
  s += "# vtk DataFile Version 3.0\n";
  std::string t = title.substr(0, 255);  // the title line is at most 256 characters
  std::replace(t.begin(), t.end(), '\n', ' ');
  s += t + "\nASCII\nDATASET POLYDATA\n";
  s += "POINTS " + std::to_string(mesh.vertices.size()) + " double\n";
  for (const auto& p : mesh.vertices)
    s += shortest(p.x()) + ' ' + shortest(p.y()) + ' ' + shortest(p.z()) + '\n';
  const std::size_t n = mesh.triangles.size();
  s += "POLYGONS " + std::to_string(n) + ' ' + std::to_string(4 * n) + '\n';
  for (const auto& tri : mesh.triangles)
    s += "3 " + std::to_string(tri[0]) + ' ' + std::to_string(tri[1]) + ' ' +
         std::to_string(tri[2]) + '\n';
  s += "CELL_DATA " + std::to_string(n) + '\n';
  s += "SCALARS component int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) {
    const Component c = i < mesh.components.size() ? mesh.components[i] : Component::hull;
    s += std::to_string(static_cast<int>(c)) + '\n';
  }
  s += "SCALARS internal int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) s += mesh.is_internal(i) ? "1\n" : "0\n";
  write_file(path, s);
}

void write_gdf(const Mesh& mesh, const std::string& path, double ulen_m, double grav_m_s2,
               const std::string& title, bool y_symmetric_half) {
  std::string t = title;
  std::replace(t.begin(), t.end(), '\n', ' ');
  const std::vector<std::size_t> kept = half_or_all(mesh, y_symmetric_half);
  std::string s = t + '\n' + shortest(ulen_m) + ' ' + shortest(grav_m_s2) + "  ULEN GRAV\n" +
                  (y_symmetric_half ? "0 1" : "0 0") + "  ISX ISY\n" + std::to_string(kept.size()) + "  NPAN\n";
  for (std::size_t i : kept) {
    for (int k : {0, 1, 2, 2}) {
      const auto& p = mesh.vertices[mesh.triangles[i][k]];
      s += shortest(p.x()) + ' ' + shortest(p.y()) + ' ' + shortest(p.z()) + ' ';
    }
    s.back() = '\n';
  }
  write_file(path, s);
}

void write_nemoh(const Mesh& mesh, const std::string& path, bool y_symmetric_half) {
  const std::vector<std::size_t> kept = half_or_all(mesh, y_symmetric_half);
  std::vector<int> number(mesh.vertices.size(), 0);  // 1-based in the file; 0: not written
  std::string nodes, faces;
  int next = 0;
  for (std::size_t i : kept) {
    const auto& t = mesh.triangles[i];
    for (int v : t)
      if (number[v] == 0) {
        number[v] = ++next;
        const auto& p = mesh.vertices[v];
        nodes += std::to_string(next) + ' ' + shortest(p.x()) + ' ' + shortest(p.y()) + ' ' + shortest(p.z()) + '\n';
      }
    faces += std::to_string(number[t[0]]) + ' ' + std::to_string(number[t[1]]) + ' ' + std::to_string(number[t[2]]) +
             ' ' + std::to_string(number[t[2]]) + '\n';
  }
  write_file(path, std::string(y_symmetric_half ? "2 1\n" : "2 0\n") + nodes + "0 0. 0. 0.\n" + faces + "0 0 0 0\n");
}

void write_stl(const Mesh& mesh, const std::string& path, bool ascii) {
  auto unit_normal = [&](std::size_t i) {
    const Eigen::Vector3d nn = mesh.doubled_area_normal(i);
    const double len = nn.norm();
    return len > 0 ? Eigen::Vector3d(nn / len) : Eigen::Vector3d::Zero();
  };
  auto comp = [&](std::size_t i) {
    return i < mesh.components.size() ? mesh.components[i] : Component::hull;
  };
  std::string s;
  if (ascii) {
    // One solid block per run of triangles with the same component: the order of the
    // triangles is kept, and read_stl() restores the tags from the block names.
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      if (i == 0 || comp(i) != comp(i - 1)) {
        if (i > 0) s += std::string("endsolid ") + to_string(comp(i - 1)) + '\n';
        s += std::string("solid ") + to_string(comp(i)) + '\n';
      }
      const Eigen::Vector3d nn = unit_normal(i);
      s += "facet normal " + shortest(nn.x()) + ' ' + shortest(nn.y()) + ' ' + shortest(nn.z()) +
           "\n outer loop\n";
      for (int v : mesh.triangles[i]) {
        const auto& p = mesh.vertices[v];
        s += "  vertex " + shortest(p.x()) + ' ' + shortest(p.y()) + ' ' + shortest(p.z()) + '\n';
      }
      s += " endloop\nendfacet\n";
    }
    if (mesh.triangles.empty()) s += "solid hull\n";
    s += std::string("endsolid ") +
         to_string(mesh.triangles.empty() ? Component::hull : comp(mesh.triangles.size() - 1)) +
         '\n';
  } else {
    if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max())
      throw std::runtime_error(path + ": too many triangles for binary STL");
    s.reserve(84 + 50 * mesh.triangles.size());
    s.append(kBroachStlHeader);
    s.resize(80, ' ');
    put_u32(s, static_cast<std::uint32_t>(mesh.triangles.size()));
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const Eigen::Vector3d nn = unit_normal(i);
      for (int k = 0; k < 3; ++k) put_f32(s, static_cast<float>(nn[k]));
      for (int v : mesh.triangles[i])
        for (int k = 0; k < 3; ++k) put_f32(s, static_cast<float>(mesh.vertices[v][k]));
      const auto a = static_cast<std::uint16_t>(comp(i));
      s.push_back(static_cast<char>(a & 0xff));
      s.push_back(static_cast<char>(a >> 8));
    }
  }
  write_file(path, s);
}

Mesh merge_coincident_vertices(const Mesh& mesh, double tol_abs) {
  Mesh out = mesh;
  const std::vector<int> map = merge_map(mesh.vertices, tol_abs, out.vertices);
  for (auto& t : out.triangles)
    for (int& v : t)
      if (v >= 0 && v < static_cast<int>(map.size())) v = map[v];
  return out;
}

double bounding_box_diagonal(const Mesh& mesh) { return diagonal_of(mesh.vertices); }

}  // namespace broach
