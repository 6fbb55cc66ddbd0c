#include "viTetGenMesh.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace vi
{
namespace
{

namespace fs = std::filesystem;

void WriteSmesh(const fs::path& file, const TriangleSurface& closed, const std::vector<int>& faceIds)
{
  std::ofstream out(file);
  out << std::setprecision(17);
  out << closed.Points.size() << " 3 0 0\n";
  for (std::size_t v = 0; v < closed.Points.size(); ++v)
  {
    const Point3& p = closed.Points[v];
    out << v << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  out << closed.Triangles.size() << " 1\n";
  for (std::size_t t = 0; t < closed.Triangles.size(); ++t)
  {
    const Triangle& tri = closed.Triangles[t];
    out << "3 " << tri[0] << ' ' << tri[1] << ' ' << tri[2] << ' ' << faceIds[t] << '\n';
  }
  out << "0\n0\n"; // no holes, no regions
}

// The lines of a TetGen output file without comments, as streams.
bool ReadTable(const fs::path& file, std::vector<std::istringstream>& rows)
{
  std::ifstream in(file);
  if (!in)
  {
    return false;
  }
  std::string line;
  while (std::getline(in, line))
  {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    if (line.find_first_not_of(" \t\r") != std::string::npos)
    {
      rows.emplace_back(line);
    }
  }
  return !rows.empty();
}

bool ReadMesh(const fs::path& stem, TetrahedralMesh& mesh)
{
  std::vector<std::istringstream> nodes, elements, faces;
  if (!ReadTable(stem.string() + ".node", nodes) || !ReadTable(stem.string() + ".ele", elements) ||
    !ReadTable(stem.string() + ".face", faces))
  {
    return false;
  }
  std::size_t count = 0;
  nodes[0] >> count;
  if (nodes.size() < count + 1)
  {
    return false;
  }
  mesh.Points.resize(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    std::size_t index = 0;
    Point3& p = mesh.Points[i];
    nodes[i + 1] >> index >> p.x() >> p.y() >> p.z();
  }
  elements[0] >> count;
  if (elements.size() < count + 1)
  {
    return false;
  }
  mesh.Tetrahedra.resize(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    std::size_t index = 0;
    std::array<vtkIdType, 4>& tet = mesh.Tetrahedra[i];
    elements[i + 1] >> index >> tet[0] >> tet[1] >> tet[2] >> tet[3];
  }
  faces[0] >> count;
  if (faces.size() < count + 1)
  {
    return false;
  }
  mesh.BoundaryFaces.resize(count);
  mesh.BoundaryFaceIds.resize(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    std::size_t index = 0;
    Triangle& tri = mesh.BoundaryFaces[i];
    faces[i + 1] >> index >> tri[0] >> tri[1] >> tri[2] >> mesh.BoundaryFaceIds[i];
  }
  return true;
}

} // namespace

TetrahedralMesh RunTetGen(const TriangleSurface& closed, const std::vector<int>& faceIds, const TetGenOptions& options)
{
  TetrahedralMesh mesh;
  if (faceIds.size() != closed.Triangles.size())
  {
    mesh.Error = "The face labels are not one per triangle; give every triangle of the closed surface a label.";
    return mesh;
  }
  if (!(options.RadiusEdgeRatio >= 1.0))
  {
    mesh.Error = "The tetrahedra's radius-edge ratio bound is below 1, which TetGen cannot meet; raise it (1.414 "
                 "is TetGen's usual bound).";
    return mesh;
  }
  const fs::path directory = MakeScratchDirectory("vi_tetgen_");
  if (directory.empty())
  {
    mesh.Error = "No scratch directory could be made under " + fs::temp_directory_path().string() +
      " for TetGen's files; free space there, or set TMPDIR to a writable directory.";
    return mesh;
  }
  WriteSmesh(directory / "domain.smesh", closed, faceIds);
  std::ostringstream switches;
  switches << "-pq" << options.RadiusEdgeRatio;
  if (options.MaximumVolume > 0.0)
  {
    switches << "a" << std::setprecision(9) << options.MaximumVolume;
  }
  switches << "zQ"; // zero-based numbering, as written; quiet
  const int code = RunMesherProgram(options.Executable,
    switches.str() + " '" + (directory / "domain.smesh").string() + "'", options.TimeLimit, directory / "log.txt");
  if (code == 127)
  {
    mesh.Error = "The TetGen program '" + options.Executable +
      "' was not found; install it (Debian: tetgen), set TetGenExecutable to its path, or set VolumeMesher "
      "to Gmsh.";
  }
  else if (code == 124)
  {
    mesh.Error = "TetGen ran longer than " + std::to_string(options.TimeLimit) +
      " s on this surface; raise the radius-edge ratio bound or coarsen the surface.";
  }
  else if (code != 0 || !ReadMesh(directory / "domain.1", mesh))
  {
    mesh.Error = "TetGen failed on the closed surface (its log is in " + directory.string() +
      "); check that the surface does not intersect itself (vtkSurfaceIntegrity).";
    mesh.Points.clear();
    mesh.Tetrahedra.clear();
    mesh.BoundaryFaces.clear();
    mesh.BoundaryFaceIds.clear();
    return mesh; // the files stay for the user to look at
  }
  if (mesh.Error.empty())
  {
    OrientTetrahedralMesh(mesh);
  }
  std::error_code ignored;
  fs::remove_all(directory, ignored);
  return mesh;
}

} // namespace vi
