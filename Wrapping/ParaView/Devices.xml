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

    <SourceProxy name="VirtualBypassGraft" class="vtkVirtualBypassGraft" label="Virtual Bypass Graft">
      <Documentation short_help="Put a bypass graft around a stenosis (case 4).">
        Leaves the vessel as it is, stenosis included, and runs a graft tube of GraftRadius from ProximalPoint to
        DistalPoint (on the wall on either side of the stenosis) along a path that leaves the wall at
        AnastomosisAngle to the vessel's axis and bows Bow away from it, or along the Path polyline; each end is
        immersed ImmersionDepth into the vessel, closed by a disc and united with the vessel by vtkJoinBranch's
        local boolean. InterventionRegion: 0 wall, 3 graft, 4 junction.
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
      <!-- Port 1 is the graft's path. ParaView 5.11 puts a polyline widget
           on an input port only through a proxy list (as its probe line and
           stream tracer seeds do), which keeps the port connected: the first
           entry is a polyline without points, which the filter takes as no
           path. -->
      <InputProperty name="Path" port_index="1" command="SetInputConnection" label="Graft Path">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <ProxyListDomain name="proxy_list">
          <Proxy group="extended_sources" name="VirtualBypassNoPath"/>
          <Proxy group="extended_sources" name="PolyLineSource"/>
        </ProxyListDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>The graft's path: none (the default: the filter makes one from ProximalPoint and DistalPoint),
          or a polyline from one anastomosis to the other, on the wall at both ends and outside the vessel between
          (its points start at the corners of the input's bounds: move them).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="DefaultProximalPoint" command="GetDefaultProximalPoint" information_only="1"
                            number_of_elements="3" default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where ProximalPoint starts: the input's ProximalPoint landmark, or a third of the longest
          branch-free stretch of the vessel's centerline.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultDistalPoint" command="GetDefaultDistalPoint" information_only="1"
                            number_of_elements="3" default_values="0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>Where DistalPoint starts: the input's DistalPoint landmark, or two thirds of the longest
          branch-free stretch.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultGraftRadius" command="GetDefaultGraftRadius" information_only="1"
                            number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>After Apply: the graft's radius used (GraftRadius, or the smaller vessel radius at the
          anastomoses when GraftRadius is 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultBow" command="GetDefaultBow" information_only="1" number_of_elements="1"
                            default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>After Apply: the bowed path's height used (Bow, or the height the filter chose when Bow is
          0; 0 with a Graft Path).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ProximalPoint" command="SetProximalPoint" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultProximalPoint">
        <Documentation>The proximal anastomosis, on the vessel's wall before the stenosis. Starts at
          DefaultProximalPoint; while it equals DistalPoint the two are unset and the filter takes the input's
          ProximalPoint and DistalPoint landmarks, or a third and two thirds of the longest branch-free
          stretch.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="ProximalPoint" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="ProximalPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="DistalPoint" command="SetDistalPoint" number_of_elements="3" default_values="0 0 0"
                            information_property="DefaultDistalPoint">
        <Documentation>The distal anastomosis, on the vessel's wall past the stenosis. Starts at
          DefaultDistalPoint.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="DistalPoint" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="DistalPoint"/>
      </PropertyGroup>
      <DoubleVectorProperty name="GraftRadius" command="SetGraftRadius" number_of_elements="1" default_values="0">
        <Documentation>The graft's radius; 0: the smaller of the vessel's radii at the two anastomoses, or three
          quarters or half of it where no path bends gently enough for a graft that wide.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Bow" command="SetBow" number_of_elements="1" default_values="0">
        <Documentation>How far the path bows away from the vessel between the anastomoses; 0: four graft radii, or
          the nearest height at which the path bends gently enough for the graft between the two anastomoses
          (DefaultBow reports it).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ImmersionDepth" command="SetImmersionDepth" number_of_elements="1" default_values="0">
        <Documentation>How far each end of the graft reaches into the vessel; 0: the vessel's radius at that
          end.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AnastomosisAngle" command="SetAnastomosisAngle" number_of_elements="1"
                            default_values="45">
        <DoubleRangeDomain name="range" min="10" max="90"/>
        <Documentation>Degrees between the graft and the vessel's axis at each end (45, as surgeons sew
          them).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BooleanMethod" command="SetBooleanMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nef"/>
          <Entry value="1" text="Corefinement"/>
        </EnumerationDomain>
        <Documentation>The exact boolean that unites the graft with the vessel: Corefinement (the default, several
          times faster) or the paper's Nef union; both give the same union.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="extended_sources">
    <!-- VirtualBypassGraft's "no path": one polyline of no points. -->
    <SourceProxy name="VirtualBypassNoPath" class="vtkPolyLineSource" label="None (from the points)">
      <Documentation short_help="No graft path: the graft is made from ProximalPoint and DistalPoint."/>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
