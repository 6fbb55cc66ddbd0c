<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
      <DoubleVectorProperty name="DefaultInletPoint" command="GetDefaultInletPoint" information_only="1" number_of_elements="3"
                            default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where InletPoint starts: the centroid of the largest opening.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="InletPoint" command="SetInletPoint" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultInletPoint">
        <Documentation>A point at the inlet. Starts at the centroid of the largest opening.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseInletPoint" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <PropertyGroup label="Inlet" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="InletPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Voxel edge length in input units, used as given; 0 takes the mean edge length, or less for the smallest opening, refined until every outlet is reached.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
