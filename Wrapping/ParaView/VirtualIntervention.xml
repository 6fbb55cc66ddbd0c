<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="VesselPhantomSource" class="vtkVesselPhantomSource" label="Vessel Phantom Source">
      <Documentation short_help="Synthetic vessel surface triangulated like a segmentation.">
        A union of spheres swept along centerline curves, voxelized, extracted with flying edges,
        smoothed lightly and cut open at its ends. Output 0 is the surface, output 1 its exact
        centerline; both carry field-data landmarks for placing devices.
      </Documentation>
      <IntVectorProperty name="Model" command="SetModel" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tube"/>
          <Entry value="1" text="ThoracicAneurysm"/>
          <Entry value="2" text="Coarctation"/>
          <Entry value="3" text="AbdominalAneurysm"/>
          <Entry value="4" text="CoronaryStenosis"/>
        </EnumerationDomain>
        <Documentation>The vessel to generate.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Voxel edge length in output units; 0 picks about a tenth of the radius.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>0: the nominal shape; otherwise a reproducible perturbation.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="UnitScale" command="SetUnitScale" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>One millimetre in output units (0.1 for cm, 0.001 for m).</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Surface" index="0"/>
      <OutputPort name="Centerline" index="1"/>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="SurfaceIntegrity" class="vtkSurfaceIntegrity" label="Surface Integrity">
      <Documentation short_help="Boundary loops, non-manifold edges, self-intersections, degenerate triangles, orientation.">
        Passes the surface through and adds field data that says whether it is fit for volume
        meshing: NumberOfBoundaryLoops, NumberOfNonManifoldEdges, NumberOfSelfIntersections,
        NumberOfDegenerateTriangles, MinimumAngle, IsConsistentlyOriented, NumberOfConnectedComponents.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="VesselCenterline" class="vtkVesselCenterline" label="Vessel Centerline">
      <Documentation short_help="Multi-branch centerlines, inlet to every outlet (VMTK arrays).">
        One polyline per inlet-to-outlet path with MaximumInscribedSphereRadius, Abscissa and
        CenterlineIds, from a surface open at its ends or capped (ModelFaceID or planar caps).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="UseInletPoint" command="SetUseInletPoint" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Take the opening nearest to InletPoint as the inlet (otherwise the largest).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="InletPoint" command="SetInletPoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>A point at the inlet.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseInletPoint" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <PropertyGroup label="Inlet" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="InletPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Voxel edge length in input units; 0 takes the mean edge length.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SplitByPlane" class="vtkSplitByPlane" label="Split By Plane">
      <Documentation short_help="Cut a vessel in two along one plane section, with exact predicates.">
        Cuts the vessel through Origin along the plane section there, and only there. Contour
        vertices are moved onto the plane (no new points, except where a move would fold a
        triangle); every other vertex stays as it was. With OptimizeNormal the plane is first
        tilted to the least section area. Outputs: the part behind the plane, the part in front,
        and the contour; the parts carry vtkOriginalPointIds, vtkOriginalCellIds and CutContour.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The vessel surface.</Documentation>
      </InputProperty>
      <InputProperty name="Centerline" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional centerline: its tangent at Origin starts the normal search.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3" default_values="0 0 0">
        <Documentation>A point on or inside the vessel where the cut goes.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Normal" command="SetNormal" number_of_elements="3" default_values="0 0 1">
        <Documentation>The plane's normal, or where the search for the least-area normal starts.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Plane" panel_widget="InteractivePlane">
        <Property function="Origin" name="Origin"/>
        <Property function="Normal" name="Normal"/>
      </PropertyGroup>
      <IntVectorProperty name="OptimizeNormal" command="SetOptimizeNormal" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Tilt the normal to the plane of least section area.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NormalUsed" command="GetNormalUsed" information_only="1" number_of_elements="3"
                            default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CrossSectionArea" command="GetCrossSectionArea" information_only="1"
                            number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
      </DoubleVectorProperty>
      <OutputPort name="Behind" index="0"/>
      <OutputPort name="Front" index="1"/>
      <OutputPort name="Contour" index="2"/>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="MorphTransition" class="vtkMorphTransition" label="Morph Transition">
      <Documentation short_help="Make a cut contour circular and blend it back into the vessel.">
        The contour marked by CutContour is moved onto a circle and the wall up to a second plane,
        TransitionLength along the centerline, is blended from the circle back to its own shape.
        Transition cells get InterventionRegion 1.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A part of vtkSplitByPlane (one cut contour).</Documentation>
      </InputProperty>
      <InputProperty name="Centerline" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional centerline; computed when absent.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TransitionLength" command="SetTransitionLength" number_of_elements="1" default_values="0">
        <Documentation>Length along the centerline; 0: one vessel diameter.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="0">
        <Documentation>Radius of the circle; 0: the contour's mean radius.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseContourPoint" command="SetUseContourPoint" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Among several cut contours, morph the one nearest to ContourPoint.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ContourPoint" command="SetContourPoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>A point near the contour to morph.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="ContourPoint" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="ContourPoint"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="BridgeTube" class="vtkBridgeTube" label="Bridge Tube">
      <Documentation short_help="Stitch a device tube between two cut contours.">
        Rings along the axis (port 1, or straight), radius and vertex count varying linearly,
        stitched by angular distance; watertight with the contours. Tube cells get
        InterventionRegion 2.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A surface with two cut contours (CutContour).</Documentation>
      </InputProperty>
      <InputProperty name="Axis" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional axis polyline, for example the centerline of the removed segment.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="FirstRadius" command="SetFirstRadius" number_of_elements="1" default_values="0">
        <Documentation>Radius at the first contour; 0: its own.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SecondRadius" command="SetSecondRadius" number_of_elements="1" default_values="0">
        <Documentation>Radius at the second contour; 0: its own.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="VirtualStent" class="vtkVirtualStent" label="Virtual Stent">
      <Documentation short_help="Put a tubular stent or stent graft into a vessel (case 1).">
        Splits at ProximalPoint and DistalPoint, removes the segment between, morphs both sides
        into circles over TransitionLength and bridges them with the device along the centerline.
        The points may be given in either order. InterventionRegion: 0 wall, 1 transition, 2 device.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The vessel surface.</Documentation>
      </InputProperty>
      <InputProperty name="Centerline" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional centerline; computed when absent.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="ProximalPoint" command="SetProximalPoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>One end of the diseased segment.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="ProximalPoint" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="ProximalPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="DistalPoint" command="SetDistalPoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>The other end.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="DistalPoint" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="DistalPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="StentRadius" command="SetStentRadius" number_of_elements="1" default_values="0">
        <Documentation>Device radius; 0: each end keeps its contour's radius.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TransitionLength" command="SetTransitionLength" number_of_elements="1" default_values="0">
        <Documentation>Length of each transition; 0: one vessel diameter.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
