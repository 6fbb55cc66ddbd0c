// The array names and values that the filters hand to each other and that
// users read, defined once. vtkInterventionArrays publishes them to C++,
// Python and ParaView users; the cores and filters use these constants.
#ifndef viConventions_h
#define viConventions_h

namespace vi
{

// Point array (unsigned char, 1 on the contour) that vtkSplitByPlane
// writes on the vertices of the cut and that the morph and the bridge read.
constexpr const char* CutContourArray = "CutContour";
// Cell array (unsigned char) of every output surface: which part of the
// intervention a triangle belongs to.
constexpr const char* InterventionRegionArray = "InterventionRegion";
// Where each output element came from (-1: made by the filter).
constexpr const char* OriginalPointIdsArray = "vtkOriginalPointIds";
constexpr const char* OriginalCellIdsArray = "vtkOriginalCellIds";
// VMTK's centerline arrays: the radius of the largest inscribed sphere,
// the arc length from the path's start, and the path of each polyline.
constexpr const char* MaximumInscribedSphereRadiusArray = "MaximumInscribedSphereRadius";
constexpr const char* AbscissaArray = "Abscissa";
constexpr const char* CenterlineIdsArray = "CenterlineIds";
// SimVascular's face labels of a capped model (the wall is the largest face).
constexpr const char* ModelFaceIDArray = "ModelFaceID";

// The values of InterventionRegionArray.
enum class Region : unsigned char
{
  Untouched = 0, // the patient's wall, bit for bit
  Transition = 1, // wall blended between the patient and a device
  Device = 2,
  Graft = 3,
  Junction = 4
};

constexpr unsigned char RegionValue(Region region)
{
  return static_cast<unsigned char>(region);
}

} // namespace vi

#endif
