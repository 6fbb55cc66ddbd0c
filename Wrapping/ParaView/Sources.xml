<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="VesselPhantomSource" class="vtkVesselPhantomSource" label="Vessel Phantom Source">
      <Documentation short_help="Synthetic vessel surface triangulated like a segmentation.">
        A union of spheres swept along centerline curves, voxelized, extracted with flying edges,
        smoothed lightly and cut open at its ends; or the same vessel lofted in rings along each
        branch; optionally capped. Output 0 is the surface, output 1 its exact centerline; both
        carry field-data landmarks for placing devices.
      </Documentation>
      <IntVectorProperty name="Model" command="SetModel" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tube"/>
          <Entry value="1" text="ThoracicAneurysm"/>
          <Entry value="2" text="Coarctation"/>
          <Entry value="3" text="AbdominalAneurysm"/>
          <Entry value="4" text="CoronaryStenosis"/>
          <Entry value="5" text="CoronaryTree"/>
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
      <IntVectorProperty name="Triangulation" command="SetTriangulation" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Segmentation"/>
          <Entry value="1" text="Lofted"/>
        </EnumerationDomain>
        <Documentation>Segmentation: as flying edges on a voxelization gives it. Lofted: rings of vertices along
          each branch's centerline (as SimVascular, CRIMSON or NURBS tools make it), branches united.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LoftAspect" command="SetLoftAspect" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0.1" max="20"/>
        <Documentation>Lofted only: ring spacing along the axis over the vertex spacing around a ring.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Capped" command="SetCapped" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Close the openings with flat caps; cell data ModelFaceID is 1 on the wall, 2.. on the caps.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Surface" index="0"/>
      <OutputPort name="Centerline" index="1"/>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
