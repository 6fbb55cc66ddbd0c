#include "vtkStrutMap.h"

#include "viCenterlineInput.h"
#include "viConventions.h"
#include "viFilterInput.h"
#include "viStrutMap.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <string>

vtkStandardNewMacro(vtkStrutMap);

class vtkStrutMap::vtkInternals
{
public:
  vi::CenterlineCache Centerlines;
};

namespace
{

// The image's scalars as intensities (see the class documentation), or an
// error sentence.
std::string ReadPattern(vtkImageData* image, vi::StrutPattern& pattern)
{
  if (!image)
  {
    return "No strut pattern on input port 2; connect a 2D vtkImageData (vtkStrutPatternSource makes one).";
  }
  int dimensions[3];
  image->GetDimensions(dimensions);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars && image->GetPointData()->GetNumberOfArrays() > 0)
  {
    scalars = image->GetPointData()->GetArray(0);
  }
  if (!scalars || dimensions[0] < 2 || dimensions[1] < 2 || scalars->GetNumberOfTuples() == 0)
  {
    return "The strut pattern on port 2 is empty; give a 2D image of at least 2 x 2 pixels with scalars.";
  }
  if (dimensions[2] != 1)
  {
    return "The strut pattern on port 2 has " + std::to_string(dimensions[2]) +
      " slices; give a 2D image (one slice), x around the stent and y along it.";
  }
  const double scale = scalars->GetDataType() == VTK_FLOAT || scalars->GetDataType() == VTK_DOUBLE
    ? 1.0
    : 1.0 / scalars->GetDataTypeMax();
  pattern.Width = dimensions[0];
  pattern.Height = dimensions[1];
  pattern.Intensity.resize(static_cast<std::size_t>(pattern.Width) * pattern.Height);
  for (std::size_t k = 0; k < pattern.Intensity.size(); ++k)
  {
    const double value = scalars->GetComponent(static_cast<vtkIdType>(k), 0) * scale;
    if (!std::isfinite(value) || value < 0.0)
    {
      pattern = vi::StrutPattern();
      return "The strut pattern has negative or non-finite values; give 0 off the struts and positive depth "
             "factors on them.";
    }
    pattern.Intensity[k] = value;
  }
  return {};
}

} // namespace

vtkStrutMap::vtkStrutMap()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(3);
}

vtkStrutMap::~vtkStrutMap()
{
  delete this->Internals;
}

void vtkStrutMap::SetPatternConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(2, output);
}

void vtkStrutMap::SetPatternData(vtkDataObject* pattern)
{
  this->SetInputData(2, pattern);
}

int vtkStrutMap::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 2)
  {
    // Optional to the pipeline, so that a missing pattern gets our
    // sentence rather than the executive's.
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkStrutMap::EditSurface(vtkPolyData* triangles, vtkPolyData* centerline, vtkInformationVector* outputVector)
{
  vi::StrutPattern pattern;
  const std::string patternError = ReadPattern(vtkImageData::SafeDownCast(this->GetInputDataObject(2, 0)), pattern);
  if (!patternError.empty())
  {
    vtkErrorMacro(<< patternError);
    return;
  }
  vtkDataArray* region = triangles->GetCellData()->GetArray(vi::InterventionRegionArray);
  if (!this->UseAbscissaRange && !region)
  {
    vtkErrorMacro("The surface has no InterventionRegion cell array to mark the stented region; run vtkVirtualStent "
                  "first, or turn UseAbscissaRange on and set AbscissaRange.");
    return;
  }
  const vi::TriangleSurface surface = vi::ToTriangleSurface(triangles);
  std::vector<char> stented(surface.Triangles.size(), 0);
  bool anyStented = this->UseAbscissaRange;
  for (std::size_t t = 0; region && t < stented.size(); ++t)
  {
    stented[t] = region->GetTuple1(static_cast<vtkIdType>(t)) == vi::RegionValue(vi::Region::Device) ? 1 : 0;
    anyStented = anyStented || stented[t];
  }
  if (!anyStented)
  {
    vtkErrorMacro("The surface has no stented cells (InterventionRegion 2); run vtkVirtualStent first, or turn "
                  "UseAbscissaRange on and set AbscissaRange.");
    return;
  }
  const std::vector<vi::CenterlinePath> paths = this->Internals->Centerlines.PathsOrError(
    this, vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0)), triangles, surface, centerline);
  if (paths.empty())
  {
    return;
  }
  this->UpdateProgress(0.2);

  vi::StrutMapParameters parameters;
  parameters.StrutDepth = this->StrutDepth;
  parameters.RefinementSteps = this->RefinementSteps;
  parameters.MinimumEdgeLength = this->MinimumEdgeLength;
  parameters.SmoothingIterations = this->SmoothingIterations;
  parameters.UniformLaplacian = this->UniformLaplacian;
  parameters.RepeatsAround = this->PatternRepeats[0];
  parameters.RepeatsAlong = this->PatternRepeats[1];
  parameters.Phase = this->PatternPhase;
  parameters.UseAbscissaRange = this->UseAbscissaRange;
  parameters.AbscissaRange[0] = this->AbscissaRange[0];
  parameters.AbscissaRange[1] = this->AbscissaRange[1];
  const vi::StrutMapResult result = vi::MapStruts(
    surface, stented, paths, pattern, parameters, [this](double f) { this->UpdateProgress(0.2 + 0.7 * f); });
  if (!result.Error.empty())
  {
    vtkErrorMacro(<< result.Error);
    return;
  }

  // The region is marked only where no earlier filter said what the cells
  // are (a surface given with UseAbscissaRange).
  std::vector<unsigned char> marks(result.Triangles.size(), 0);
  if (!region)
  {
    for (std::size_t t = 0; t < marks.size(); ++t)
    {
      marks[t] = result.Stented[t] ? vi::RegionValue(vi::Region::Device) : 0;
    }
  }
  vtkSmartPointer<vtkPolyData> output = vi::MakeEditedSurface(triangles, result, marks);
  // The output's points are the result's used ones, in order.
  std::vector<char> used(result.Points.size(), 0);
  for (const vi::Triangle& tri : result.Triangles)
  {
    for (vtkIdType v : tri)
    {
      used[v] = 1;
    }
  }
  auto depth = vtkSmartPointer<vtkDoubleArray>::New();
  depth->SetName("StrutDepth");
  depth->SetNumberOfTuples(output->GetNumberOfPoints());
  vtkIdType id = 0;
  for (std::size_t v = 0; v < used.size(); ++v)
  {
    if (used[v] && id < output->GetNumberOfPoints())
    {
      depth->SetValue(id++, result.Depth[v]);
    }
  }
  output->GetPointData()->AddArray(depth);
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(output);
  this->UpdateProgress(1.0);
}

void vtkStrutMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StrutDepth: " << this->StrutDepth << "\n";
  os << indent << "RefinementSteps: " << this->RefinementSteps << "\n";
  os << indent << "MinimumEdgeLength: " << this->MinimumEdgeLength << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "UniformLaplacian: " << this->UniformLaplacian << "\n";
  os << indent << "PatternRepeats: " << this->PatternRepeats[0] << ", " << this->PatternRepeats[1] << "\n";
  os << indent << "PatternPhase: " << this->PatternPhase << "\n";
  os << indent << "UseAbscissaRange: " << this->UseAbscissaRange << "\n";
  os << indent << "AbscissaRange: " << this->AbscissaRange[0] << ", " << this->AbscissaRange[1] << "\n";
}
