<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
      <DoubleVectorProperty name="DefaultOrigin" command="GetDefaultOrigin" information_only="1" number_of_elements="3"
                            default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where Origin starts: the input's LesionPoint landmark, or the middle of the centerline.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultNormal" command="GetDefaultNormal" information_only="1" number_of_elements="3"
                            default_values="0 0 1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where Normal starts: the centerline's tangent at DefaultOrigin.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultOrigin">
        <Documentation>A point on or inside the vessel where the cut goes. Starts at the input's LesionPoint
          landmark, or the middle of the centerline.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Normal" command="SetNormal" number_of_elements="3" default_values="0 0 1"
                            information_property="DefaultNormal">
        <Documentation>The plane's normal, or where the search for the least-area normal starts. Starts along
          the centerline at Origin.</Documentation>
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
      <DoubleVectorProperty name="DefaultContourPoint" command="GetDefaultContourPoint" information_only="1" number_of_elements="3"
                            default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where ContourPoint starts: the centroid of the input's first cut contour.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContourPoint" command="SetContourPoint" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultContourPoint">
        <Documentation>A point near the contour to morph. Starts at the centroid of the first cut
          contour.</Documentation>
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
    <SourceProxy name="BisectBifurcation" class="vtkBisectBifurcation" label="Bisect Bifurcation">
      <Documentation short_help="Stitch a bifurcated device between a parent's and two children's cut contours.">
        Section 6.1: from the parent's contour, rings that are the union of two overlapping circles
        drawn apart towards the septum, split at their crossings into halves stitched independently;
        at BisectionPosition the septum divides them, and two tubes follow the limbs to the children's
        contours. Watertight with the contours; device cells get InterventionRegion 2.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A surface with three cut contours (CutContour): the parent's and the two children's.</Documentation>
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
        <Documentation>Optional device centerline, a Y of two or three polylines; without it, straight lines along the parent's normal to a branch point, then to each child.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="BisectionPosition" command="SetBisectionPosition" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.05" max="0.95"/>
        <Documentation>Where the septum is, as a fraction of the way from the parent's contour to the children's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MainRadius" command="SetMainRadius" number_of_elements="1" default_values="0">
        <Documentation>The body's radius at the parent's contour; 0: the contour's own.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LimbRadius1" command="SetLimbRadius1" number_of_elements="1" default_values="0">
        <Documentation>The first limb's radius; 0: its contour's own.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LimbRadius2" command="SetLimbRadius2" number_of_elements="1" default_values="0">
        <Documentation>The second limb's radius; 0: its contour's own.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
