#include "viVolumeMesh.h"

#include <algorithm>
#include <cstdlib>
#include <random>

#include <sys/wait.h> // WEXITSTATUS of std::system's status (POSIX)

namespace vi
{

namespace fs = std::filesystem;

fs::path MakeScratchDirectory(const std::string& prefix)
{
  std::random_device random;
  for (int attempt = 0; attempt < 100; ++attempt)
  {
    const fs::path directory = fs::temp_directory_path() / (prefix + std::to_string(random()));
    std::error_code error;
    if (fs::create_directory(directory, error))
    {
      return directory;
    }
  }
  return {};
}

int RunMesherProgram(
  const std::string& executable, const std::string& arguments, int timeLimit, const fs::path& log)
{
  const std::string command = "timeout " + std::to_string(std::max(1, timeLimit)) + " '" + executable + "' " +
    arguments + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return status >= 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void OrientTetrahedralMesh(TetrahedralMesh& mesh)
{
  const auto point = [&mesh](vtkIdType v) -> const Point3& { return mesh.Points[v]; };
  for (std::array<vtkIdType, 4>& tet : mesh.Tetrahedra)
  {
    const Point3& a = point(tet[0]);
    if ((point(tet[1]) - a).cross(point(tet[2]) - a).dot(point(tet[3]) - a) < 0.0)
    {
      std::swap(tet[1], tet[2]);
    }
  }
  std::vector<std::vector<std::size_t>> tetsOf(mesh.Points.size());
  for (std::size_t t = 0; t < mesh.Tetrahedra.size(); ++t)
  {
    for (vtkIdType v : mesh.Tetrahedra[t])
    {
      tetsOf[v].push_back(t);
    }
  }
  for (Triangle& face : mesh.BoundaryFaces)
  {
    for (std::size_t t : tetsOf[face[0]])
    {
      vtkIdType apex = -1;
      int shared = 0;
      for (vtkIdType v : mesh.Tetrahedra[t])
      {
        if (v == face[0] || v == face[1] || v == face[2])
        {
          ++shared;
        }
        else
        {
          apex = v;
        }
      }
      if (shared == 3)
      {
        const Point3& a = point(face[0]);
        if (TriangleNormal(a, point(face[1]), point(face[2])).dot(point(apex) - a) > 0.0)
        {
          std::swap(face[1], face[2]);
        }
        break;
      }
    }
  }
}

} // namespace vi
