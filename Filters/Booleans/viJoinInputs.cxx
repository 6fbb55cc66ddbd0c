#include "viJoinInputs.h"

#include "viConventions.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <map>
#include <set>
#include <string>

namespace vi
{
namespace
{

// The most frequent value of a one-component array (0 when empty).
double MostFrequent(vtkDataArray* values)
{
  std::map<double, vtkIdType> counts;
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    ++counts[values->GetComponent(i, 0)];
  }
  double best = 0.0;
  vtkIdType most = 0;
  for (const auto& count : counts)
  {
    if (count.second > most)
    {
      best = count.first;
      most = count.second;
    }
  }
  return best;
}

// Each named array of either input over both inputs' elements.
void StackArrays(vtkDataSetAttributes* first, vtkIdType firstCount, vtkDataSetAttributes* second,
  vtkIdType secondCount, vtkDataSetAttributes* stacked, bool cells)
{
  std::set<std::string> names;
  for (vtkDataSetAttributes* data : { first, second })
  {
    for (int a = 0; a < data->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = data->GetArray(a);
      if (array && array->GetName())
      {
        names.insert(array->GetName());
      }
    }
  }
  for (const std::string& name : names)
  {
    vtkDataArray* a = first->GetArray(name.c_str());
    vtkDataArray* b = second->GetArray(name.c_str());
    vtkDataArray* model = a ? a : b;
    if (a && b && (a->GetNumberOfComponents() != b->GetNumberOfComponents()))
    {
      continue; // the same name for different things: neither can speak for both
    }
    vtkSmartPointer<vtkDataArray> out = vtk::TakeSmartPointer(model->NewInstance());
    out->SetName(name.c_str());
    out->SetNumberOfComponents(model->GetNumberOfComponents());
    out->SetNumberOfTuples(firstCount + secondCount);
    out->Fill(0.0);
    if (a)
    {
      for (vtkIdType i = 0; i < firstCount; ++i)
      {
        out->SetTuple(i, i, a);
      }
    }
    if (b)
    {
      for (vtkIdType i = 0; i < secondCount; ++i)
      {
        out->SetTuple(firstCount + i, i, b);
      }
    }
    else if (cells && name == ModelFaceIDArray && a->GetNumberOfComponents() == 1)
    {
      const double wall = MostFrequent(a);
      for (vtkIdType i = 0; i < secondCount; ++i)
      {
        out->SetComponent(firstCount + i, 0, wall);
      }
    }
    stacked->AddArray(out);
  }
}

} // namespace

vtkSmartPointer<vtkPolyData> StackJoinInputs(vtkPolyData* main, vtkPolyData* branch)
{
  const vtkIdType mainPoints = main->GetNumberOfPoints();
  const vtkIdType branchPoints = branch->GetNumberOfPoints();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mainPoints + branchPoints);
  for (vtkIdType v = 0; v < mainPoints; ++v)
  {
    points->SetPoint(v, main->GetPoint(v));
  }
  for (vtkIdType v = 0; v < branchPoints; ++v)
  {
    points->SetPoint(mainPoints + v, branch->GetPoint(v));
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateEstimate(main->GetNumberOfPolys() + branch->GetNumberOfPolys(), 3);
  vtkIdType offset = 0;
  for (vtkPolyData* input : { main, branch })
  {
    const vtkIdType shift = offset;
    input->GetPolys()->Visit([&](auto& state) {
      vtkIdType ids[3];
      for (vtkIdType c = 0; c < state.GetNumberOfCells(); ++c)
      {
        const auto range = state.GetCellRange(c);
        for (int k = 0; k < 3; ++k)
        {
          ids[k] = static_cast<vtkIdType>(range[k]) + shift;
        }
        polys->InsertNextCell(3, ids);
      }
    });
    offset += input->GetNumberOfPoints();
  }
  auto stacked = vtkSmartPointer<vtkPolyData>::New();
  stacked->SetPoints(points);
  stacked->SetPolys(polys);
  StackArrays(main->GetPointData(), mainPoints, branch->GetPointData(), branchPoints, stacked->GetPointData(), false);
  StackArrays(main->GetCellData(), main->GetNumberOfCells(), branch->GetCellData(), branch->GetNumberOfCells(),
    stacked->GetCellData(), true);
  return stacked;
}

} // namespace vi
