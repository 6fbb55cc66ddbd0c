// The openings of a vessel surface (inlets and outlets): its boundary loops
// when it is open, or its caps when it is closed. Caps are recognized by a
// `ModelFaceID` cell array (SimVascular's convention: the wall is the face
// with the most cells) or, failing that, as planar regions. Shared by every
// filter that needs to know where the vessel opens.
#ifndef viOpenings_h
#define viOpenings_h

#include "VirtualInterventionFiltersModule.h"

#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace vi
{

struct Opening
{
  // The rim: a boundary loop of the open surface, or the border of a cap.
  BoundaryLoop Rim;
  // Cells of the cap, when the surface came capped (empty when open).
  std::vector<vtkIdType> CapCells;
  // Unit normal pointing out of the vessel.
  Point3 OutwardNormal = Point3::UnitZ();
};

struct OpeningsResult
{
  std::vector<Opening> Openings;
  bool Capped = false; // the openings are caps of a closed surface
  bool InwardOriented = false; // the triangles face into the vessel
  std::string Error;
};

// The openings of a triangle surface, largest area first.
VIRTUALINTERVENTIONFILTERS_EXPORT OpeningsResult FindOpenings(vtkPolyData* surface);

// The volume enclosed by a closed surface, negative when its triangles
// face inward.
VIRTUALINTERVENTIONFILTERS_EXPORT double SignedVolume(vtkPolyData* closed);

// The surface closed: open rims get a fan of triangles around their
// centroid, oriented with the surface; capped surfaces come back as they are.
VIRTUALINTERVENTIONFILTERS_EXPORT vtkSmartPointer<vtkPolyData> CloseOpenings(
  vtkPolyData* surface, const OpeningsResult& openings);

} // namespace vi

#endif
