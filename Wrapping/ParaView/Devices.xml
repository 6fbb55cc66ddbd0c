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

    <SourceProxy name="VirtualBifurcatedStentGraft" class="vtkVirtualBifurcatedStentGraft"
                 label="Virtual Bifurcated Stent Graft">
      <Documentation short_help="Put a bifurcated stent graft with a small angle into a vessel (case 2).">
        Splits square to the centerline at ProximalPoint (on the parent, above the bifurcation) and at
        DistalPoint1 and DistalPoint2 (one on each child, either first), removes the diseased part between
        the three cuts, morphs the three ends into circles over TransitionLength and closes the gap with a
        bisected device whose limbs part at BisectionPosition. InterventionRegion: 0 wall, 1 transition,
        2 device.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The vessel surface, open or capped.</Documentation>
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
      <DoubleVectorProperty name="DefaultProximalPoint" command="GetDefaultProximalPoint" information_only="1"
                            number_of_elements="3" default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where ProximalPoint starts: the input's ProximalPoint landmark.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultDistalPoint1" command="GetDefaultDistalPoint1" information_only="1"
                            number_of_elements="3" default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where DistalPoint1 starts: the input's DistalPoint1 landmark.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultDistalPoint2" command="GetDefaultDistalPoint2" information_only="1"
                            number_of_elements="3" default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where DistalPoint2 starts: the input's DistalPoint2 landmark.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProximalPoint" command="SetProximalPoint" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultProximalPoint">
        <Documentation>The cut on the parent, above the aneurysm. Starts at the input's ProximalPoint landmark;
          while all three points are equal they are unset and the filter takes the landmarks.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="ProximalPoint" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="ProximalPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="DistalPoint1" command="SetDistalPoint1" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultDistalPoint1">
        <Documentation>The cut on one child. Starts at the input's DistalPoint1 landmark.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="DistalPoint1" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="DistalPoint1"/>
      </PropertyGroup>
      <DoubleVectorProperty name="DistalPoint2" command="SetDistalPoint2" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultDistalPoint2">
        <Documentation>The cut on the other child. Starts at the input's DistalPoint2 landmark.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="DistalPoint2" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="DistalPoint2"/>
      </PropertyGroup>
      <DoubleVectorProperty name="MainRadius" command="SetMainRadius" number_of_elements="1" default_values="0">
        <Documentation>The main body's radius; 0: the parent's cut contour's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LimbRadius1" command="SetLimbRadius1" number_of_elements="1" default_values="0">
        <Documentation>The radius of the limb to DistalPoint1; 0: its cut contour's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LimbRadius2" command="SetLimbRadius2" number_of_elements="1" default_values="0">
        <Documentation>The radius of the limb to DistalPoint2; 0: its cut contour's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TransitionLength" command="SetTransitionLength" number_of_elements="1" default_values="0">
        <Documentation>Length of each transition along the centerline; 0: one vessel diameter, shortened where the
          next opening or branch leaves less room.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BisectionPosition" command="SetBisectionPosition" number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0.05" max="0.95"/>
        <Documentation>Where the limbs part, as a fraction of the way from the parent's cut to the children's.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="VirtualSideBranchStent" class="vtkVirtualSideBranchStent" label="Virtual Side Branch Stent">
      <Documentation short_help="Put a main stent and a side-branch stent at any angle into a vessel (case 3).">
        Splits square to the centerline at ProximalPoint and DistalPoint (on the main vessel, either order) and at
        SideBranchPoint (on a side branch that leaves between them), removes the diseased part between the three
        cuts (the ostium included), morphs the three ends into circles over TransitionLength, bridges the main gap
        with the main stent, carries the side branch's circle back along its centerline into the main stent and
        unites the two with vtkJoinBranch's local boolean. InterventionRegion: 0 wall, 1 transition, 2 device,
        4 junction.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The vessel surface, open or capped.</Documentation>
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
      <DoubleVectorProperty name="DefaultProximalPoint" command="GetDefaultProximalPoint" information_only="1"
                            number_of_elements="3" default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where ProximalPoint starts: the input's ProximalPoint landmark.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultDistalPoint" command="GetDefaultDistalPoint" information_only="1"
                            number_of_elements="3" default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where DistalPoint starts: the input's DistalPoint landmark.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultSideBranchPoint" command="GetDefaultSideBranchPoint" information_only="1"
                            number_of_elements="3" default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where SideBranchPoint starts: the input's SideBranchPoint landmark.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProximalPoint" command="SetProximalPoint" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultProximalPoint">
        <Documentation>One end of the main stent, on the main vessel. Starts at the input's ProximalPoint landmark;
          while all three points are equal they are unset and the filter takes the landmarks, or places them around
          the centerline's widest side branch.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="ProximalPoint" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="ProximalPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="DistalPoint" command="SetDistalPoint" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultDistalPoint">
        <Documentation>The other end of the main stent, past the side branch's ostium. Starts at the input's
          DistalPoint landmark.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="DistalPoint" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="DistalPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="SideBranchPoint" command="SetSideBranchPoint" number_of_elements="3"
                            default_values="0 0 0" information_property="DefaultSideBranchPoint">
        <Documentation>The cut on the side branch, clear of the main vessel: where the side stent ends. Starts at
          the input's SideBranchPoint landmark.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="SideBranchPoint" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="SideBranchPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="StentRadius" command="SetStentRadius" number_of_elements="1" default_values="0">
        <Documentation>The main stent's radius; 0: each main cut contour's, linear in between.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SideBranchRadius" command="SetSideBranchRadius" number_of_elements="1"
                            default_values="0">
        <Documentation>The side stent's radius; 0: the side branch's cut contour's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TransitionLength" command="SetTransitionLength" number_of_elements="1" default_values="0">
        <Documentation>Length of each transition along the centerline; 0: one vessel diameter, shortened where the
          next opening or branch leaves less room.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BooleanMethod" command="SetBooleanMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nef"/>
          <Entry value="1" text="Corefinement"/>
        </EnumerationDomain>
        <Documentation>The exact boolean that unites the two stents: Corefinement (the default, several times
          faster) or the paper's Nef union; both give the same union.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="JunctionSmoothing" command="SetJunctionSmoothing" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Smooth the junction after its cleanup (moves its vertices off the exact intersection).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
