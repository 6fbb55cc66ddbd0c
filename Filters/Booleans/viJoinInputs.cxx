#include "viJoinInputs.h"

#include "viConventions.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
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
      out->InsertTuples(0, firstCount, 0, a);
    }
    if (b)
    {
      out->InsertTuples(firstCount, secondCount, 0, b);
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
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(mainPoints + branchPoints);
  coordinates->InsertTuples(0, mainPoints, 0, main->GetPoints()->GetData());
  coordinates->InsertTuples(mainPoints, branchPoints, 0, branch->GetPoints()->GetData());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  const vtkIdType cellCount = main->GetNumberOfPolys() + branch->GetNumberOfPolys();
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(cellCount + 1);
  connectivity->SetNumberOfTuples(3 * cellCount);
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* ids = connectivity->GetPointer(0);
  vtkIdType cell = 0;
  vtkIdType shift = 0;
  for (vtkPolyData* input : { main, branch })
  {
    input->GetPolys()->Visit([&](auto& state) {
      for (vtkIdType c = 0; c < state.GetNumberOfCells(); ++c, ++cell)
      {
        const auto range = state.GetCellRange(c);
        offset[cell] = 3 * cell;
        for (int k = 0; k < 3; ++k)
        {
          ids[3 * cell + k] = static_cast<vtkIdType>(range[k]) + shift;
        }
      }
    });
    shift += input->GetNumberOfPoints();
  }
  offset[cellCount] = 3 * cellCount;
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  auto stacked = vtkSmartPointer<vtkPolyData>::New();
  stacked->SetPoints(points);
  stacked->SetPolys(polys);
  StackArrays(main->GetPointData(), mainPoints, branch->GetPointData(), branchPoints, stacked->GetPointData(), false);
  StackArrays(main->GetCellData(), main->GetNumberOfCells(), branch->GetCellData(), branch->GetNumberOfCells(),
    stacked->GetCellData(), true);
  return stacked;
}

} // namespace vi
