<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
      <DoubleVectorProperty name="DefaultProximalPoint" command="GetDefaultProximalPoint" information_only="1" number_of_elements="3"
                            default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where ProximalPoint starts: the input's ProximalPoint landmark, or a third along the centerline.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultDistalPoint" command="GetDefaultDistalPoint" information_only="1" number_of_elements="3"
                            default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where DistalPoint starts: the input's DistalPoint landmark, or two thirds along the centerline.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProximalPoint" command="SetProximalPoint" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultProximalPoint">
        <Documentation>One end of the diseased segment. Starts at the input's ProximalPoint landmark, or a third
          along the centerline; equal points are unset and placed so by the filter.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="ProximalPoint" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="ProximalPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="DistalPoint" command="SetDistalPoint" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultDistalPoint">
        <Documentation>The other end. Starts at the input's DistalPoint landmark, or two thirds along the
          centerline.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="DistalPoint" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="DistalPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="StentRadius" command="SetStentRadius" number_of_elements="1" default_values="0">
        <Documentation>Device radius; 0: each end keeps its contour's radius.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TransitionLength" command="SetTransitionLength" number_of_elements="1" default_values="0">
        <Documentation>Length of each transition along the centerline; 0: one vessel diameter, or, where that
          does not fit between the cut and the next opening or branch, that room less a vessel radius (and at least
          half of it).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
