// Mesh files in and out: STL (ASCII, binary), WAMIT GDF, NEMOH, legacy VTK.
#include "solver/geometry/mesh_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "solver/geometry/mesh_check.hpp"
#include "solver/geometry/primitives.hpp"
#include "solver/core/input_error.hpp"

namespace broach {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system temp dir, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    const auto tag = std::to_string(rd()) + "-" + std::to_string(rd());
    path_ = fs::temp_directory_path() / ("broach-mesh-io-" + tag);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The first issue of the InputError that f throws (fails the test if none is thrown).
template <class F>
std::vector<InputIssue> issues_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.issues();
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

double total_area(const Mesh& m) {
  double a = 0;
  for (std::size_t i = 0; i < m.size(); ++i) a += m.area(i);
  return a;
}

// Box 2 x 1 x 0.5 with the hull tag on the sides and a deck tag on top (two components, so
// that the tag round trip is visible).
Mesh tagged_box() {
  Mesh m = primitives::box(2.0, 1.0, 0.5, 0.0, -0.25, 4, 2, 2);
  for (std::size_t i = 0; i < m.size(); ++i) {
    const Eigen::Vector3d n = m.doubled_area_normal(i);
    if (n.z() > 0 && std::abs(n.x()) + std::abs(n.y()) < 1e-12 * n.norm())
      m.components[i] = Component::deck;
  }
  return m;
}

TEST(MeshIo, AsciiStlRoundTripKeepsVerticesExactlyTrianglesAndComponents) {
  TempDir dir;
  const Mesh m = tagged_box();
  write_stl(m, dir.file("box.stl"), /*ascii=*/true);
  ASSERT_EQ(read_text(dir.file("box.stl")).rfind("solid", 0), 0u);
  const MeshFile f = read_stl(dir.file("box.stl"));
  EXPECT_EQ(f.format, MeshFileFormat::stl_ascii);
  ASSERT_EQ(f.mesh.size(), m.size());
  EXPECT_EQ(f.mesh.vertices.size(), m.vertices.size());  // shared vertices restored by merging
  for (std::size_t t = 0; t < m.size(); ++t) {
    for (int k = 0; k < 3; ++k)  // shortest round-trip decimal form: exact
      EXPECT_EQ(f.mesh.vertices[f.mesh.triangles[t][k]], m.vertices[m.triangles[t][k]]);
    EXPECT_EQ(f.mesh.components[t], m.components[t]);
    EXPECT_EQ(f.source_panel[t], static_cast<int>(t) + 1);
  }
  EXPECT_DOUBLE_EQ(signed_volume(f.mesh), 2.0 * 1.0 * 0.5);
  EXPECT_TRUE(check_mesh(f, default_check_options(f)).empty());
}

TEST(MeshIo, BinaryStlRoundTripKeepsGeometryToFloatPrecisionAndComponents) {
  TempDir dir;
  const Mesh m = tagged_box();
  write_stl(m, dir.file("box.stl"));
  EXPECT_EQ(fs::file_size(dir.file("box.stl")), 84 + 50 * m.size());
  const MeshFile f = read_stl(dir.file("box.stl"));
  EXPECT_EQ(f.format, MeshFileFormat::stl_binary);
  ASSERT_EQ(f.mesh.size(), m.size());
  EXPECT_EQ(f.mesh.vertices.size(), m.vertices.size());
  for (std::size_t t = 0; t < m.size(); ++t) {
    for (int k = 0; k < 3; ++k)
      EXPECT_LT((f.mesh.vertices[f.mesh.triangles[t][k]] - m.vertices[m.triangles[t][k]]).norm(),
                1e-7);
    EXPECT_EQ(f.mesh.components[t], m.components[t]);
  }
  EXPECT_NEAR(signed_volume(f.mesh), 1.0, 1e-6);
  EXPECT_NEAR(total_area(f.mesh), total_area(m), 1e-6);
  EXPECT_TRUE(check_mesh(f, default_check_options(f)).empty());
}

TEST(MeshIo, BinaryStlWhoseHeaderBeginsWithSolidIsReadAsBinary) {
  // Many CAD exporters write "solid <name>" into the 80-byte binary header; only the size
  // 84 + 50 n tells the formats apart.
  TempDir dir;
  const Mesh m = primitives::box(1, 1, 1, 0, 0, 1, 1, 1);
  write_stl(m, dir.file("a.stl"));
  std::string bytes = read_text(dir.file("a.stl"));
  const std::string fake = "solid exported by some CAD tool";
  bytes.replace(0, fake.size(), fake);
  write_text(dir.file("b.stl"), bytes);
  const MeshFile f = read_stl(dir.file("b.stl"));
  EXPECT_EQ(f.format, MeshFileFormat::stl_binary);
  EXPECT_EQ(f.mesh.size(), m.size());
  EXPECT_NEAR(signed_volume(f.mesh), 1.0, 1e-6);
  // Not broach's header: the attribute words are not trusted as component tags.
  for (Component c : f.mesh.components) EXPECT_EQ(c, Component::hull);
}

TEST(MeshIo, TruncatedBinaryStlNamesTheFirstIncompleteFacet) {
  TempDir dir;
  const Mesh m = primitives::box(1, 1, 1, 0, 0, 1, 1, 1);  // 12 facets
  write_stl(m, dir.file("a.stl"));
  std::string bytes = read_text(dir.file("a.stl"));
  bytes.resize(84 + 50 * 6 + 20);  // facets 1-6 complete, 7 cut
  write_text(dir.file("cut.stl"), bytes);
  const auto issues = issues_of([&] { read_stl(dir.file("cut.stl")); });
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, dir.file("cut.stl") + " facet 7");
  EXPECT_NE(issues[0].message.find("truncated"), std::string::npos) << issues[0].message;
  EXPECT_NE(issues[0].message.find("12 facets"), std::string::npos) << issues[0].message;
}

TEST(MeshIo, AsciiStlWithBadNumberNamesTheLine) {
  TempDir dir;
  write_text(dir.file("bad.stl"),
             "solid t\n"
             "facet normal 0 0 1\n"
             " outer loop\n"
             "  vertex 0 0 0\n"
             "  vertex 1 0 zero\n"  // line 5
             "  vertex 0 1 0\n"
             " endloop\n"
             "endfacet\n"
             "endsolid t\n");
  const auto issues = issues_of([&] { read_stl(dir.file("bad.stl")); });
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, dir.file("bad.stl") + " line 5");
  EXPECT_NE(issues[0].message.find("'zero'"), std::string::npos) << issues[0].message;
}

TEST(MeshIo, AsciiStlWithMissingKeywordNamesTheLine) {
  TempDir dir;
  write_text(dir.file("bad.stl"),
             "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n"
             "  vertex 0 1 0\n endloop\nendsolid t\n");  // endfacet missing on line 8
  const auto issues = issues_of([&] { read_stl(dir.file("bad.stl")); });
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, dir.file("bad.stl") + " line 8");
  EXPECT_NE(issues[0].message.find("endfacet"), std::string::npos) << issues[0].message;
}

TEST(MeshIo, MissingFileIsAnInputErrorNamingTheFile) {
  TempDir dir;
  for (const std::string name : {"none.stl", "none.gdf"}) {
    const auto issues = issues_of([&] { read_mesh_file(dir.file(name)); });
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].where, dir.file(name));
    EXPECT_NE(issues[0].message.find("no such file"), std::string::npos);
  }
  write_text(dir.file("x.obj"), "v 0 0 0\n");
  EXPECT_THROW(read_mesh_file(dir.file("x.obj")), InputError);
}

// A file written from `m` and read back: the same triangles (each panel a triangle with its
// 4th vertex repeated), the same vertices to the bit, a valid mesh.
void expect_exact_copy(const MeshFile& f, const Mesh& m) {
  EXPECT_EQ(f.panels_in_file, static_cast<int>(m.size()));
  ASSERT_EQ(f.mesh.size(), m.size());
  EXPECT_EQ(f.mesh.vertices.size(), m.vertices.size());
  for (std::size_t t = 0; t < m.size(); ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(f.mesh.vertices[f.mesh.triangles[t][k]], m.vertices[m.triangles[t][k]]);
  EXPECT_DOUBLE_EQ(signed_volume(f.mesh), signed_volume(m));
  EXPECT_TRUE(check_mesh(f, default_check_options(f)).empty());
}

TEST(MeshIo, GdfRoundTripKeepsGeometry) {
  TempDir dir;
  const Mesh m = primitives::sphere(1.5, Eigen::Vector3d(0.5, 0, -0.2), 8, 12);
  write_gdf(m, dir.file("s.gdf"), 2.0, 9.81);
  const MeshFile f = read_gdf(dir.file("s.gdf"));
  EXPECT_EQ(f.format, MeshFileFormat::gdf);
  EXPECT_DOUBLE_EQ(f.gdf_ulen_m, 2.0);
  EXPECT_DOUBLE_EQ(f.gdf_grav_m_s2, 9.81);
  expect_exact_copy(f, m);
}

// GDF text of the wetted part (z in [-T, 0]) of the box [0, L] x [-B/2, B/2], or of its
// half y >= 0 (ISY = 1) or quarter x, y >= 0 (ISX = ISY = 1, box then centred on x = 0),
// as quads anticlockwise seen from the fluid. No lid: open at z = 0 as WAMIT wants.
std::string wetted_box_gdf(double L, double B, double T, bool isx, bool isy) {
  const double x0 = 0.0, x1 = isx ? L / 2 : L;
  const double y0 = isy ? 0.0 : -B / 2, y1 = B / 2;
  using V = Eigen::Vector3d;
  std::vector<std::array<V, 4>> quads;
  quads.push_back({V(x0, y0, -T), V(x0, y1, -T), V(x1, y1, -T), V(x1, y0, -T)});  // bottom, -z
  quads.push_back({V(x0, y1, -T), V(x0, y1, 0), V(x1, y1, 0), V(x1, y1, -T)});    // side y1, +y
  quads.push_back({V(x1, y0, -T), V(x1, y1, -T), V(x1, y1, 0), V(x1, y0, 0)});    // end x1, +x
  if (!isy)
    quads.push_back({V(x0, y0, -T), V(x1, y0, -T), V(x1, y0, 0), V(x0, y0, 0)});  // side y0, -y
  if (!isx)
    quads.push_back({V(x0, y0, -T), V(x0, y0, 0), V(x0, y1, 0), V(x0, y1, -T)});  // end x0, -x
  std::ostringstream s;
  s << "wetted box\n1.0 9.80665  ULEN GRAV\n"
    << int(isx) << " " << int(isy) << "  ISX ISY\n"
    << quads.size() << "\n";
  for (const auto& q : quads) {
    for (const V& p : q) s << p.x() << " " << p.y() << " " << p.z() << "\n";  // 3 per line
  }
  return s.str();
}

TEST(MeshIo, NemohRoundTripKeepsGeometryExactly) {
  TempDir dir;
  const Mesh m = primitives::sphere(1.5, Eigen::Vector3d(0.5, 0, -0.2), 8, 12);
  write_nemoh(m, dir.file("s.dat"));
  const std::string text = read_text(dir.file("s.dat"));
  EXPECT_EQ(text.substr(0, 4), "2 0\n");
  EXPECT_NE(text.find("\n0 0. 0. 0.\n"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 8), "0 0 0 0\n");
  const MeshFile f = read_mesh_file(dir.file("s.dat"));
  EXPECT_EQ(f.format, MeshFileFormat::nemoh);
  EXPECT_FALSE(f.symmetric_y);
  expect_exact_copy(f, m);
}

TEST(MeshIo, NemohHalfMeshWithIsymIsMirroredToTheFullWettedVolume) {
  // The wetted box of the GDF tests as NEMOH's port half (ISYM = 1), quads with node ids
  // that are neither consecutive nor in order: V = L B T once mirrored.
  TempDir dir;
  const double L = 4, B = 2, T = 1;
  write_text(dir.file("h.dat"),
             "2 1\n"
             "10 0 0 -1\n20 0 1 -1\n30 4 1 -1\n40 4 0 -1\n"
             "11 0 1 0\n31 4 1 0\n41 4 0 0\n12 0 0 0\n"
             "0 0.00 0.00 0.00\n"
             "10 20 30 40\n"   // bottom, normal -z
             "20 11 31 30\n"   // side y = B/2, +y
             "40 30 31 41\n"   // end x = L, +x
             "10 12 11 20\n"   // end x = 0, -x
             "0 0 0 0\n");
  const MeshFile f = read_mesh_file(dir.file("h.dat"));
  EXPECT_TRUE(f.symmetric_y);
  EXPECT_EQ(f.panels_in_file, 4);
  EXPECT_NEAR(signed_volume(f.mesh, 0.0), L * B * T, 1e-12);
  const auto issues = check_mesh(f, default_check_options(f));
  for (const auto& i : issues) ADD_FAILURE() << i.where << ": " << i.message;
  EXPECT_EQ(f.source_line[0], 11);  // the first panel line
}

TEST(MeshIo, NemohBadFilesNameTheLineOfEachProblem) {
  TempDir dir;
  struct Bad {
    std::string text, where, says;
  };
  const std::vector<Bad> bad = {
      {"", "line 1", "empty file"},
      {"2 3\n", "line 1", "'2 ISYM'"},
      {"2 0\n1 0 0 0\n2 1 0 x\n0 0 0 0\n1 2 2 2\n", "line 3", "bad number 'x'"},
      {"2 0\n1 0 0 0\n1 1 0 0\n0 0 0 0\n", "line 3", "listed twice (first at line 2)"},
      {"2 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n", "line 4", "must close it"},
      {"2 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n0 0 0 0\n1 2 7 7\n", "line 6", "'7' is not a node id"},
      {"2 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n0 0 0 0\n1 2 3\n", "line 6", "four node ids"},
      {"2 0\n1 0 0 0\n0 0 0 0\n", "line 3", "no panels"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.text);
    write_text(dir.file("b.dat"), b.text);
    const auto issues = issues_of([&] { read_mesh_file(dir.file("b.dat")); });
    ASSERT_FALSE(issues.empty());
    EXPECT_NE(issues[0].where.find(b.where), std::string::npos) << issues[0].where;
    EXPECT_NE(issues[0].message.find(b.says), std::string::npos) << issues[0].message;
  }
}

TEST(MeshIo, GdfQuadsBecomeTwoTrianglesWithOutwardNormals) {
  TempDir dir;
  write_text(dir.file("b.gdf"), wetted_box_gdf(4, 2, 1, false, false));
  const MeshFile f = read_gdf(dir.file("b.gdf"));
  EXPECT_EQ(f.panels_in_file, 5);
  EXPECT_EQ(f.mesh.size(), 10u);
  EXPECT_EQ(f.mesh.vertices.size(), 8u);
  // Volume closed by the waterplane lid: L B T, positive because GDF normals point into
  // the fluid (out of the body), the Mesh convention.
  EXPECT_NEAR(signed_volume(f.mesh, 0.0), 4.0 * 2.0 * 1.0, 1e-12);
  EXPECT_TRUE(check_mesh(f, default_check_options(f)).empty());
  EXPECT_EQ(f.source_panel[9], 5);
  EXPECT_EQ(f.source_line[9], 5 + 4 * 4);  // panel 5 starts on line 21 (3 numbers a line)
}

TEST(MeshIo, GdfWithSymmetryIsMirroredToTheFullMeshVolume) {
  TempDir dir;
  const double L = 4, B = 2, T = 1;
  for (const auto& [isx, isy] : {std::pair{false, true}, std::pair{true, true}}) {
    SCOPED_TRACE(testing::Message() << "ISX " << isx << " ISY " << isy);
    write_text(dir.file("h.gdf"), wetted_box_gdf(L, B, T, isx, isy));
    const MeshFile f = read_gdf(dir.file("h.gdf"));
    EXPECT_EQ(f.symmetric_x, isx);
    EXPECT_EQ(f.symmetric_y, isy);
    // V = L B T of the full box; the halves are merged along the symmetry planes, so the
    // only open edges left are on the waterline.
    EXPECT_NEAR(signed_volume(f.mesh, 0.0), L * B * T, 1e-12);
    const auto issues = check_mesh(f, default_check_options(f));
    for (const auto& i : issues) ADD_FAILURE() << i.where << ": " << i.message;
    // 8 corners, plus the points where the symmetry planes cut the box's edges.
    EXPECT_EQ(f.mesh.vertices.size(), isx ? 17u : 12u);
  }
}

// A Wigley hull's port half as WAMIT users write it: a regular (x, z) grid of quads, ISY
// = 1. At the stem, the stern and the keel a quad has three corners on y = 0; split along
// its other diagonal, one triangle would lie in y = 0 and be mirrored onto itself (an edge
// of four panels). Read, the full hull is a valid mesh of the Wigley volume
// V = 4 L B T / 9 (y = B/2 (1 − (2x/L)²)(1 − (z/T)²)) within its discretisation error
// (2 % at 24 x 8 quads).
TEST(MeshIo, GdfHalfWigleyWithCornerQuadsOnTheSymmetryPlaneIsAValidFullHull) {
  TempDir dir;
  const double L = 4, B = 0.4, T = 0.25;
  const int nx = 24, nz = 8;
  auto y_of = [&](double x, double z) { return 0.5 * B * (1 - 4 * x * x / (L * L)) * (1 - z * z / (T * T)); };
  std::ostringstream g;
  g << "half Wigley\n1 9.81  ULEN GRAV\n0 1  ISX ISY\n" << nx * nz << "  NPAN\n";
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nz; ++j) {
      const double x0 = -L / 2 + L * i / nx, x1 = -L / 2 + L * (i + 1) / nx;
      const double z0 = -T + T * j / nz, z1 = -T + T * (j + 1) / nz;
      // Anticlockwise seen from the water (outward normal +y on the port half).
      for (const auto& [x, z] : {std::pair{x0, z0}, std::pair{x0, z1}, std::pair{x1, z1}, std::pair{x1, z0}})
        g << x << " " << y_of(x, z) << " " << z << " ";
      g << "\n";
    }
  write_text(dir.file("w.gdf"), g.str());
  const MeshFile f = read_gdf(dir.file("w.gdf"));
  const auto issues = check_mesh(f, default_check_options(f));
  for (const auto& i : issues) ADD_FAILURE() << i.where << ": " << i.message;
  EXPECT_NEAR(signed_volume(f.mesh, 0.0), 4 * L * B * T / 9, 0.02 * 4 * L * B * T / 9);
}

TEST(MeshIo, GdfWithNonNumericValueNamesItsLine) {
  TempDir dir;
  std::string text = wetted_box_gdf(4, 2, 1, false, false);
  // Line 11 is the third vertex of panel 2; spoil its y and also a value on line 15.
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  lines[10] = "0 1.0O -1";  // letter O for zero
  lines[14] = "4 abc 0";
  std::string spoilt;
  for (const auto& l : lines) spoilt += l + "\n";
  write_text(dir.file("bad.gdf"), spoilt);
  const auto issues = issues_of([&] { read_gdf(dir.file("bad.gdf")); });
  ASSERT_EQ(issues.size(), 2u);  // both reported, not only the first
  EXPECT_EQ(issues[0].where, dir.file("bad.gdf") + " line 11");
  EXPECT_NE(issues[0].message.find("'1.0O'"), std::string::npos) << issues[0].message;
  EXPECT_NE(issues[0].message.find("panel 2"), std::string::npos) << issues[0].message;
  EXPECT_EQ(issues[1].where, dir.file("bad.gdf") + " line 15");
}

TEST(MeshIo, GdfShorterThanNpanSaysWhereItEnds) {
  TempDir dir;
  std::string text = wetted_box_gdf(4, 2, 1, false, false);
  text.replace(text.find("\n5\n"), 3, "\n6\n");  // NPAN 6, only 5 panels given
  write_text(dir.file("short.gdf"), text);
  const auto issues = issues_of([&] { read_gdf(dir.file("short.gdf")); });
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, dir.file("short.gdf") + " line 24");
  EXPECT_NE(issues[0].message.find("panel 6 of NPAN = 6"), std::string::npos) << issues[0].message;
}

TEST(MeshIo, GdfBadHeaderNamesTheLine) {
  TempDir dir;
  write_text(dir.file("h.gdf"), "title\n1 9.81\n0 2\n1\n0 0 0 1 0 0 1 1 0 0 1 0\n");
  const auto issues = issues_of([&] { read_gdf(dir.file("h.gdf")); });
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, dir.file("h.gdf") + " line 3");
  write_text(dir.file("i.gdf"), "title\n1 9.81\n0 0\n1 1\n0 0 0 1 0 0 1 1 0 0 1 0\n");
  const auto higher = issues_of([&] { read_gdf(dir.file("i.gdf")); });
  ASSERT_EQ(higher.size(), 1u);
  EXPECT_NE(higher[0].message.find("IGDEF"), std::string::npos);
}

TEST(MeshIo, GdfAcceptsFortranExponentsAndCommas) {
  TempDir dir;
  write_text(dir.file("f.gdf"),
             "fortran\n 1.0D+00 9.80665D0\n 0 0\n 1 NPAN\n"
             " 0.0D0, 0.0D0, -1.0D+00,  2.0d0, 0.0, -1.0,  2.0, 1.0E0, -1.0,  0, 1, -1\n");
  const MeshFile f = read_gdf(dir.file("f.gdf"));
  ASSERT_EQ(f.mesh.size(), 2u);
  EXPECT_NEAR(total_area(f.mesh), 2.0, 1e-15);
}

TEST(MeshIo, NonPlanarQuadIsSplitAlongItsShorterDiagonal) {
  TempDir dir;
  // Corners (0,0,0) (3,0,0) (3,1,0.5) (0,1,0): diagonal 0-2 is longer than 1-3? |0-2| =
  // sqrt(9+1+0.25), |1-3| = sqrt(9+1): split along 1-3.
  write_text(dir.file("w.gdf"), "warped\n1 9.81\n0 0\n1\n0 0 0 3 0 0 3 1 0.5 0 1 0\n");
  const MeshFile f = read_gdf(dir.file("w.gdf"));
  ASSERT_EQ(f.mesh.size(), 2u);
  for (const auto& t : f.mesh.triangles) {
    EXPECT_NE(std::find(t.begin(), t.end(), 1), t.end());
    EXPECT_NE(std::find(t.begin(), t.end(), 3), t.end());
  }
}

TEST(MeshIo, VerticesCloseWithinTheRelativeToleranceAreMerged) {
  // Two facets sharing an edge whose ends differ by 1e-9 of the mesh size: one edge.
  TempDir dir;
  write_text(dir.file("m.stl"),
             "solid m\n"
             "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
             "endloop\nendfacet\n"
             "facet normal 0 0 1\nouter loop\nvertex 1.000000001 0 0\nvertex 1 1 0\n"
             "vertex 0 1.000000001 0\nendloop\nendfacet\n"
             "endsolid m\n");
  const MeshFile f = read_stl(dir.file("m.stl"));
  EXPECT_EQ(f.mesh.vertices.size(), 4u);
  EXPECT_EQ(f.mesh.vertices[1], Eigen::Vector3d(1, 0, 0));  // the first one is kept
  MeshReadOptions exact;
  exact.merge_tolerance_rel = 0;
  EXPECT_EQ(read_stl(dir.file("m.stl"), exact).mesh.vertices.size(), 6u);
}

// Minimal legacy-VTK reader for the test: the counts and the data that follow them.
TEST(MeshIo, VtkOutputCanBeReadBack) {
  TempDir dir;
  const Mesh m = tagged_box();
  write_vtk(m, dir.file("box.vtk"), "tagged box");
  std::istringstream in(read_text(dir.file("box.vtk")));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "# vtk DataFile Version 3.0");
  std::getline(in, line);
  EXPECT_EQ(line, "tagged box");
  std::getline(in, line);
  EXPECT_EQ(line, "ASCII");
  std::getline(in, line);
  EXPECT_EQ(line, "DATASET POLYDATA");
  std::string word, type;
  std::size_t n_points = 0, n_polys = 0, n_ints = 0, n_cells = 0;
  in >> word >> n_points >> type;
  EXPECT_EQ(word, "POINTS");
  ASSERT_EQ(n_points, m.vertices.size());
  std::vector<Eigen::Vector3d> pts(n_points);
  for (auto& p : pts) in >> p.x() >> p.y() >> p.z();
  in >> word >> n_polys >> n_ints;
  EXPECT_EQ(word, "POLYGONS");
  ASSERT_EQ(n_polys, m.size());
  EXPECT_EQ(n_ints, 4 * m.size());
  for (std::size_t t = 0; t < n_polys; ++t) {
    int k, a, b, c;
    in >> k >> a >> b >> c;
    EXPECT_EQ(k, 3);
    EXPECT_EQ(pts[a], m.vertices[m.triangles[t][0]]);
    EXPECT_EQ(pts[b], m.vertices[m.triangles[t][1]]);
    EXPECT_EQ(pts[c], m.vertices[m.triangles[t][2]]);
  }
  in >> word >> n_cells;
  EXPECT_EQ(word, "CELL_DATA");
  EXPECT_EQ(n_cells, m.size());
  std::string scalars, name, lut, def;
  in >> scalars >> name >> type >> n_ints >> lut >> def;
  EXPECT_EQ(name, "component");
  for (std::size_t t = 0; t < n_cells; ++t) {
    int c;
    in >> c;
    EXPECT_EQ(c, static_cast<int>(m.components[t]));
  }
  in >> scalars >> name;
  EXPECT_EQ(name, "internal");
  EXPECT_FALSE(in.fail());
}

TEST(MeshIo, FilesCutAtAnyByteAreReadOrRejectedWithAnInputError) {
  // Never a crash or another exception type, wherever a file is cut.
  TempDir dir;
  const Mesh m = primitives::box(1, 1, 1, 0, 0, 1, 1, 1);
  write_stl(m, dir.file("a.stl"), /*ascii=*/true);
  write_stl(m, dir.file("b.stl"));
  write_gdf(m, dir.file("c.gdf"));
  write_nemoh(m, dir.file("d.dat"));
  for (const std::string name : {"a.stl", "b.stl", "c.gdf", "d.dat"}) {
    const std::string full = read_text(dir.file(name));
    const std::string cut = dir.file("cut" + name.substr(name.size() - 4));
    for (std::size_t n = 0; n < full.size(); n += 7) {
      write_text(cut, full.substr(0, n));
      try {
        read_mesh_file(cut);
      } catch (const InputError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << name << " cut at " << n << ": " << e.what();
      }
    }
  }
}

TEST(MeshIo, ReadingTwoShellsKeepsThemApart) {
  // A box and a sphere written to one STL come back as two closed outward shells.
  TempDir dir;
  Mesh m = primitives::box(2, 1, 1, 0, 0, 2, 1, 1);
  m.append(primitives::sphere(0.4, Eigen::Vector3d(1, 2, 0.5), 6, 10));
  write_stl(m, dir.file("two.stl"));
  const MeshFile f = read_stl(dir.file("two.stl"));
  EXPECT_EQ(f.mesh.vertices.size(), m.vertices.size());
  EXPECT_NEAR(signed_volume(f.mesh), signed_volume(m), 1e-6);
  const auto issues = check_mesh(f, default_check_options(f));
  EXPECT_TRUE(issues.empty()) << (issues.empty() ? "" : issues[0].where + ": " + issues[0].message);
}

}  // namespace
}  // namespace broach
