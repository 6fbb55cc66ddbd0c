"""Join a side branch to a vessel with vtkJoinBranch (the paper's section
7.1): a closed cylinder from the Tube phantom's axis at its ProximalPoint
out through the wall, united with the wall where the two meet and nowhere
else. Writes the joined surface and reports its integrity.

    /usr/bin/python3 join_branch.py [output.vtp] [Nef|Corefinement]
"""
import sys

import vtk

import virtualintervention as vi


def branch_cylinder(center, radius, height):
    # vtkCylinderSource gives its caps their own points: triangulated and
    # merged, it is one closed surface.
    cylinder = vtk.vtkCylinderSource()
    cylinder.SetCenter(center)
    cylinder.SetRadius(radius)
    cylinder.SetHeight(height)
    cylinder.SetResolution(24)
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputConnection(cylinder.GetOutputPort())
    clean = vtk.vtkCleanPolyData()
    clean.SetInputConnection(triangles.GetOutputPort())
    clean.Update()
    return clean.GetOutput()


def main():
    output = sys.argv[1] if len(sys.argv) > 1 else "joined.vtp"
    method = sys.argv[2] if len(sys.argv) > 2 else "Corefinement"
    tube = vi.vtkVesselPhantomSource()
    tube.SetModelToTube()
    tube.Update()
    x, y, z = tube.GetOutput().GetFieldData().GetArray("ProximalPoint").GetTuple3(0)
    # The Tube lies in the x-z plane with a radius of 4: the cylinder (along
    # y) runs from the axis to 4 beyond the wall.
    branch = branch_cylinder((x, y + 4.0, z), 1.5, 8.0)

    join = vi.vtkJoinBranch()
    join.SetInputConnection(tube.GetOutputPort())
    join.SetBranchData(branch)
    if method == "Nef":
        join.SetBooleanMethodToNef()
    join.Update()
    joined = join.GetOutput()
    if joined.GetNumberOfCells() == 0:
        sys.exit("the join failed (see the error above)")

    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputData(joined)
    integrity.Update()
    print("%s: %d triangles (%d cut out of the wall and united, %d at the junction), %d openings, "
          "%d self-intersections, %d non-manifold edges, one piece: %s"
          % (join.GetBooleanMethodAsString(), joined.GetNumberOfCells(), join.GetNumberOfPatchTriangles(),
             join.GetNumberOfJunctionTriangles(), integrity.GetNumberOfBoundaryLoops(),
             integrity.GetNumberOfSelfIntersections(), integrity.GetNumberOfNonManifoldEdges(),
             integrity.GetNumberOfConnectedComponents() == 1))

    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetFileName(output)
    writer.SetInputData(joined)
    writer.Write()
    print("wrote", output)


if __name__ == "__main__":
    main()
