// The openings of a vessel surface (inlets and outlets): its boundary loops
// and its caps, together (a part of a capped vessel split by a plane has
// both). Caps are recognized by `ModelFaceID` cell labels (SimVascular's
// convention: the wall is the face with the most cells) or, failing that,
// as flat regions bounded all around by a convex crease. Shared by every
// filter that needs to know where the vessel opens.
#ifndef viOpenings_h
#define viOpenings_h

#include "VirtualInterventionFiltersModule.h"

#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viTriangleSurface.h"

#include <optional>
#include <string>
#include <vector>

class vtkPolyData;

namespace vi
{

struct Opening
{
  // The rim: a boundary loop of the open surface, or the border of a cap.
  BoundaryLoop Rim;
  // Triangles of the cap, when the opening came capped (empty when open).
  std::vector<vtkIdType> CapCells;
  // Unit normal pointing out of the vessel.
  Point3 OutwardNormal = Point3::UnitZ();
};

struct OpeningsResult
{
  std::vector<Opening> Openings;
  bool InwardOriented = false; // the triangles face into the vessel
  std::string Error;
};

// The openings of a triangle surface, largest area first: open rims and
// caps. `modelFaceIds`: a face label per triangle (the ModelFaceID cell
// array), or null; with labels, the caps are the labelled faces, else the
// flat ones.
VIRTUALINTERVENTIONFILTERS_EXPORT OpeningsResult FindOpenings(
  const TriangleSurface& surface, const std::vector<int>* modelFaceIds);

// The volume enclosed by a closed surface, negative when its triangles
// face inward.
VIRTUALINTERVENTIONFILTERS_EXPORT double SignedVolume(const TriangleSurface& closed);

// The surface closed: open rims get a fan of triangles around their
// centroid (a point inserted from the rim's points, new triangles with no
// source), oriented with the surface; caps stay as they are.
VIRTUALINTERVENTIONFILTERS_EXPORT TriangleSurface CloseOpenings(
  const TriangleSurface& surface, const OpeningsResult& openings);

// At the filter boundary: the ModelFaceID cell array of `surface` (a
// triangle surface, as PrepareSurface gives it) as one label per triangle;
// unset when it has none, or not one value per cell.
VIRTUALINTERVENTIONFILTERS_EXPORT std::optional<std::vector<int>> ReadModelFaceIds(vtkPolyData* surface);

} // namespace vi

#endif
