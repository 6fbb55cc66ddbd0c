#include "viGmshMesh.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

namespace vi
{
namespace
{

namespace fs = std::filesystem;

constexpr int GmshTriangle = 2, GmshTetrahedron = 4;

void WriteSurface(const fs::path& file, const TriangleSurface& closed, const std::vector<int>& faceIds)
{
  std::ofstream out(file);
  out << std::setprecision(17);
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << closed.Points.size() << '\n';
  for (std::size_t v = 0; v < closed.Points.size(); ++v)
  {
    const Point3& p = closed.Points[v];
    out << v + 1 << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  out << "$EndNodes\n$Elements\n" << closed.Triangles.size() << '\n';
  for (std::size_t t = 0; t < closed.Triangles.size(); ++t)
  {
    // The label as both the physical and the elementary tag: each label
    // becomes one discrete surface.
    const Triangle& tri = closed.Triangles[t];
    out << t + 1 << ' ' << GmshTriangle << " 2 " << faceIds[t] << ' ' << faceIds[t] << ' ' << tri[0] + 1 << ' '
        << tri[1] + 1 << ' ' << tri[2] + 1 << '\n';
  }
  out << "$EndElements\n";
}

double MeanWallEdge(const TriangleSurface& closed, const std::vector<int>& faceIds)
{
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t t = 0; t < closed.Triangles.size(); ++t)
  {
    if (faceIds[t] == 1)
    {
      const Triangle& tri = closed.Triangles[t];
      for (int e = 0; e < 3; ++e)
      {
        sum += (closed.Points[tri[e]] - closed.Points[tri[(e + 1) % 3]]).norm();
        ++count;
      }
    }
  }
  return count ? sum / static_cast<double>(count) : 0.0;
}

// Merges the surface, closes it into one volume and asks for the sizes.
// The wall's distance field is measured from free points at the wall's
// vertices: Gmsh 4.8 cannot sample a discrete surface itself, and points
// in no volume do not enter its mesh.
void WriteGeo(const fs::path& file, const TriangleSurface& closed, const std::vector<int>& faceIds,
  const GmshOptions& options)
{
  std::ofstream out(file);
  out << std::setprecision(17);
  out << "Merge \"surface.msh\";\n";
  const std::set<int> labels(faceIds.begin(), faceIds.end());
  out << "Surface Loop(1) = {";
  for (auto label = labels.begin(); label != labels.end(); ++label)
  {
    out << (label == labels.begin() ? "" : ", ") << *label;
  }
  out << "};\nVolume(1) = {1};\n";
  for (int label : labels)
  {
    out << "Physical Surface(" << label << ") = {" << label << "};\n";
  }
  out << "Physical Volume(1) = {1};\n";
  double coreSize = 0.0;
  if (options.MaximumVolume > 0.0)
  {
    coreSize = std::cbrt(6.0 * std::sqrt(2.0) * options.MaximumVolume);
    out << "Mesh.MeshSizeMax = " << coreSize << ";\n";
  }
  if (options.WallRefinement > 0.0)
  {
    if (coreSize == 0.0)
    {
      coreSize = MeanWallEdge(closed, faceIds);
    }
    std::vector<char> onWall(closed.Points.size(), 0);
    for (std::size_t t = 0; t < closed.Triangles.size(); ++t)
    {
      for (vtkIdType v : closed.Triangles[t])
      {
        onWall[v] = onWall[v] || faceIds[t] == 1;
      }
    }
    std::size_t points = 0;
    for (std::size_t v = 0; v < closed.Points.size(); ++v)
    {
      if (onWall[v])
      {
        const Point3& p = closed.Points[v];
        out << "Point(" << ++points << ") = {" << p.x() << ", " << p.y() << ", " << p.z() << "};\n";
      }
    }
    out << "Field[1] = Distance;\nField[1].NodesList = {1:" << points << "};\n";
    out << "Field[2] = Threshold;\nField[2].IField = 1;\n";
    out << "Field[2].SizeMin = " << coreSize / options.WallRefinement << ";\n";
    out << "Field[2].SizeMax = " << coreSize << ";\n";
    // Beyond the layer the field says nothing: the core keeps the sizes
    // it would have had without the refinement.
    out << "Field[2].DistMin = 0;\nField[2].DistMax = " << options.WallLayerThickness << ";\n";
    out << "Field[2].StopAtDistMax = 1;\n";
    out << "Background Field = 2;\n";
  }
}

// The sections of a Gmsh 2.2 file we read: $Nodes and $Elements.
bool ReadMesh(const fs::path& file, TetrahedralMesh& mesh)
{
  std::ifstream in(file);
  std::string line;
  std::unordered_map<long, Point3> nodes;
  std::unordered_map<long, vtkIdType> used; // Gmsh's node number -> ours
  const auto ours = [&](long node) -> vtkIdType {
    const auto [it, added] = used.emplace(node, static_cast<vtkIdType>(mesh.Points.size()));
    if (added)
    {
      mesh.Points.push_back(nodes.at(node));
    }
    return it->second;
  };
  bool readNodes = false, readElements = false;
  while (std::getline(in, line))
  {
    if (line.rfind("$Nodes", 0) == 0)
    {
      std::size_t count = 0;
      in >> count;
      for (std::size_t i = 0; i < count && in; ++i)
      {
        long number = 0;
        Point3 p;
        in >> number >> p.x() >> p.y() >> p.z();
        nodes[number] = p;
      }
      readNodes = static_cast<bool>(in);
    }
    else if (line.rfind("$Elements", 0) == 0 && readNodes)
    {
      std::size_t count = 0;
      in >> count;
      std::getline(in, line);
      for (std::size_t i = 0; i < count && std::getline(in, line); ++i)
      {
        std::istringstream row(line);
        long number = 0, nodeCount = 0;
        int type = 0, tagCount = 0, physical = 0;
        row >> number >> type >> tagCount >> physical;
        for (int k = 1; k < tagCount; ++k)
        {
          row >> number;
        }
        if (type != GmshTetrahedron && type != GmshTriangle)
        {
          continue; // points and lines of the model, if any were kept
        }
        nodeCount = type == GmshTetrahedron ? 4 : 3;
        std::array<long, 4> element{};
        for (long k = 0; k < nodeCount; ++k)
        {
          row >> element[k];
        }
        if (!row || nodes.count(element[0]) == 0)
        {
          return false;
        }
        if (type == GmshTetrahedron)
        {
          mesh.Tetrahedra.push_back({ ours(element[0]), ours(element[1]), ours(element[2]), ours(element[3]) });
        }
        else if (type == GmshTriangle)
        {
          mesh.BoundaryFaces.push_back({ ours(element[0]), ours(element[1]), ours(element[2]) });
          mesh.BoundaryFaceIds.push_back(physical);
        }
      }
      readElements = true;
    }
  }
  return readElements && !mesh.Tetrahedra.empty();
}

} // namespace

TetrahedralMesh RunGmsh(const TriangleSurface& closed, const std::vector<int>& faceIds, const GmshOptions& options)
{
  TetrahedralMesh mesh;
  if (faceIds.size() != closed.Triangles.size())
  {
    mesh.Error = "The face labels are not one per triangle; give every triangle of the closed surface a label.";
    return mesh;
  }
  if (options.WallRefinement < 0.0 || (options.WallRefinement > 0.0 && options.WallRefinement < 1.0))
  {
    mesh.Error = "WallRefinement is " + std::to_string(options.WallRefinement) +
      ", which would coarsen the wall or means nothing; set it to 0 (off) or to 1 or more (how many times "
      "shorter the tetrahedra's edges are at the wall).";
    return mesh;
  }
  if (options.WallRefinement > 0.0 && !(options.WallLayerThickness > 0.0))
  {
    mesh.Error = "The wall layer's thickness is not positive; raise WallRefinementThickness above 0.";
    return mesh;
  }
  const fs::path directory = MakeScratchDirectory("vi_gmsh_");
  if (directory.empty())
  {
    mesh.Error = "No scratch directory could be made under " + fs::temp_directory_path().string() +
      " for Gmsh's files; free space there, or set TMPDIR to a writable directory.";
    return mesh;
  }
  WriteSurface(directory / "surface.msh", closed, faceIds);
  WriteGeo(directory / "domain.geo", closed, faceIds, options);
  const int code = RunMesherProgram(options.Executable,
    "-3 -format msh22 '" + (directory / "domain.geo").string() + "' -o '" + (directory / "domain.msh").string() + "'",
    options.TimeLimit, directory / "log.txt");
  if (code == 127)
  {
    mesh.Error = "The Gmsh program '" + options.Executable +
      "' was not found; install it (Debian: gmsh), set GmshExecutable to its path, or set VolumeMesher to TetGen.";
  }
  else if (code == 124)
  {
    mesh.Error = "Gmsh ran longer than " + std::to_string(options.TimeLimit) +
      " s on this surface; raise MaximumTetrahedronVolume, lower WallRefinement or coarsen the surface.";
  }
  else if (code != 0 || !ReadMesh(directory / "domain.msh", mesh))
  {
    mesh.Error = "Gmsh failed on the closed surface (its log is in " + directory.string() +
      "); check that the surface does not intersect itself (vtkSurfaceIntegrity).";
  }
  else if (mesh.BoundaryFaces.size() != closed.Triangles.size())
  {
    mesh.Error = "Gmsh gave " + std::to_string(mesh.BoundaryFaces.size()) + " boundary triangles for the surface's " +
      std::to_string(closed.Triangles.size()) + " (its files are in " + directory.string() +
      "); check that the surface does not intersect itself (vtkSurfaceIntegrity).";
  }
  if (!mesh.Error.empty())
  {
    const std::string error = mesh.Error;
    mesh = TetrahedralMesh();
    mesh.Error = error;
    if (code == 127 || code == 124)
    {
      std::error_code ignored;
      fs::remove_all(directory, ignored);
    }
    return mesh; // a failure's files stay for the user to look at
  }
  OrientTetrahedralMesh(mesh);
  std::error_code ignored;
  fs::remove_all(directory, ignored);
  return mesh;
}

} // namespace vi
