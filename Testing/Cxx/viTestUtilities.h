// Helpers shared by the C++ tests.
#ifndef viTestUtilities_h
#define viTestUtilities_h

#include <vtkCommand.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkObject;
class vtkPolyData;

namespace vitest
{

// A surface from Testing/Data (.vtp or .stl).
vtkSmartPointer<vtkPolyData> ReadTestSurface(const std::string& fileName);

struct Phantom
{
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Centerlines;
  double VoxelSize = 0.0;
};
// `voxelFactor` multiplies the model's default voxel size.
Phantom MakePhantom(int model, double voxelFactor = 1.0, int seed = 0, double unitScale = 1.0);

// Records the error and warning messages an algorithm emits, instead of
// printing them.
class MessageCapture : public vtkCommand
{
public:
  static MessageCapture* New() { return new MessageCapture; }
  void Execute(vtkObject*, unsigned long event, void* data) override;
  void Watch(vtkObject* object);
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

} // namespace vitest

#endif
