#include "viTestUtilities.h"

#include <vtkVesselPhantomSource.h>

#include <vtkCellArray.h>
#include <vtkObject.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkXMLPolyDataReader.h>

#include <Eigen/Core>

namespace vitest
{

vtkSmartPointer<vtkPolyData> ReadTestSurface(const std::string& fileName)
{
  const std::string path = std::string(VI_TEST_DATA_DIR) + "/" + fileName;
  if (fileName.size() > 4 && fileName.substr(fileName.size() - 4) == ".stl")
  {
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    reader->SetFileName(path.c_str());
    reader->Update();
    return reader->GetOutput();
  }
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

Phantom MakePhantom(int model, double voxelFactor, int seed, double unitScale)
{
  auto source = vtkSmartPointer<vtkVesselPhantomSource>::New();
  source->SetModel(model);
  source->SetSeed(seed);
  source->SetUnitScale(unitScale);
  source->Update();
  source->SetVoxelSize(source->GetVoxelSizeUsed() * voxelFactor);
  source->Update();
  Phantom phantom;
  phantom.Surface = source->GetOutput(0);
  phantom.Centerlines = source->GetOutput(1);
  phantom.VoxelSize = source->GetVoxelSizeUsed();
  return phantom;
}

void MessageCapture::Execute(vtkObject*, unsigned long event, void* data)
{
  const std::string message = data ? static_cast<const char*>(data) : "";
  (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(message);
}

void MessageCapture::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this);
  object->AddObserver(vtkCommand::WarningEvent, this);
}

double MeanEdgeLength(vtkPolyData* surface)
{
  double sum = 0.0;
  vtkIdType count = 0;
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    for (vtkIdType k = 0; k < npts; ++k)
    {
      Eigen::Vector3d a, b;
      surface->GetPoint(pts[k], a.data());
      surface->GetPoint(pts[(k + 1) % npts], b.data());
      sum += (a - b).norm();
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

} // namespace vitest
