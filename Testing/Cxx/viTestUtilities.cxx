#include "viTestUtilities.h"

#include <vtkVesselPhantomSource.h>

#include <vtkObject.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkXMLPolyDataReader.h>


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

} // namespace vitest
