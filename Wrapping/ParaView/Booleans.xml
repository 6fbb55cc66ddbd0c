<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="JoinBranch" class="vtkJoinBranch" label="Join Branch">
      <Documentation short_help="Unite a branch with a vessel surface, exactly and only where they meet.">
        Section 7.1: the main surface's triangles near the branch are cut out, united with the branch
        by an exact boolean (corefinement or a Nef union, CGAL), cleaned at the junction and stitched
        back; nothing outside that patch moves, and both inputs' openings stay as they were.
        Junction cells get InterventionRegion 4.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The main vessel surface.</Documentation>
      </InputProperty>
      <InputProperty name="Branch" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The branch: a tube whose end inside the main vessel is closed, or any surface that overlaps the main one.</Documentation>
      </InputProperty>
      <IntVectorProperty name="BooleanMethod" command="SetBooleanMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nef"/>
          <Entry value="1" text="Corefinement"/>
        </EnumerationDomain>
        <Documentation>The exact boolean on the patch: Corefinement (the default, several times faster) or the paper's Nef union; both give the same union.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="JunctionCleanup" command="SetJunctionCleanup" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Collapse and remesh the junction's slivers.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="JunctionSmoothing" command="SetJunctionSmoothing" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Smooth the junction after the cleanup (moves its vertices off the exact intersection).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PatchRings" command="SetPatchRings" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Rings of main triangles added around those the branch can touch, room for the cleanup.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
