<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CenterlineHemodynamics" class="vtkCenterlineHemodynamics" label="Centerline Hemodynamics">
      <Documentation short_help="Pressure and FFR along the centerline by a steady 1D flow model.">
        Lumen area square to the centerline, Poiseuille's loss, the expansion loss at narrowings (Kt = 1), the
        inflow split between the outlets by Murray's law. Output: the centerline with Area, Flow,
        Pressure and FFR; field data TotalPressureDrop, MinimumFFR and OutletFlowRate per path.
        Parameters in SI; UnitScale says what the surface is in.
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
        <Documentation>Optional centerline, inlet to each outlet; computed when absent.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="InflowRate" command="SetInflowRate" number_of_elements="1" default_values="1e-6">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Flow into the inlet, m^3/s (1e-6 is 1 ml/s).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AorticPressure" command="SetAorticPressure" number_of_elements="1"
                            default_values="13332.24">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Pressure at the inlet, Pa (13332 is 100 mmHg): FFR's reference.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Viscosity" command="SetViscosity" number_of_elements="1" default_values="0.0035">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Dynamic viscosity, Pa s.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Density" command="SetDensity" number_of_elements="1" default_values="1060">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Density, kg/m^3.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UnitScale" command="SetUnitScale" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Length of one millimetre in the surface's unit: 1 for mm, 0.001 for m.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OutletFlowFractions" command="AddOutletFlowFraction"
                            clean_command="RemoveAllOutletFlowFractions" repeat_command="1"
                            number_of_elements_per_command="1" use_index="0" number_of_elements="0">
        <Documentation>Each outlet's share of the inflow, one weight per centerline path; none: Murray's law.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="FlowDomain" class="vtkFlowDomain" label="Flow Domain">
      <Documentation short_help="Cap and label a vessel for a flow solver; optional TetGen or Gmsh volume mesh.">
        Flat caps over every opening (the input's kept), ModelFaceID and CellEntityIds (wall 1, inlet 2,
        outlets from 3), cap centres, normals and areas as field data, optional flow extensions, and on
        the second output a tetrahedral mesh by the TetGen or the Gmsh program (run, never linked) with its
        boundary faces labelled; with Gmsh, optionally finer at the wall.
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
      <OutputPort name="Surface" index="0"/>
      <OutputPort name="VolumeMesh" index="1"/>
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
      <DoubleVectorProperty name="FlowExtensionLength" command="SetFlowExtensionLength" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Straight extensions at each opening, in its radii; 0: none.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GenerateVolumeMesh" command="SetGenerateVolumeMesh" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Mesh the domain (VolumeMesher's program, run, never linked) on the second output.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VolumeMesher" command="SetVolumeMesher" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="TetGen"/>
          <Entry value="1" text="Gmsh"/>
        </EnumerationDomain>
        <Documentation>The volume mesher: TetGen (Debian: tetgen) or Gmsh (Debian: gmsh).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TetGenExecutable" command="SetTetGenExecutable" number_of_elements="1"
                            default_values="tetgen">
        <Documentation>The TetGen program, on PATH or a path.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VolumeMesher" value="0"/>
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio" command="SetRadiusEdgeRatio" number_of_elements="1"
                            default_values="1.414">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>TetGen's bound on the tetrahedra's radius-edge ratio (-q).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VolumeMesher" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumTetrahedronVolume" command="SetMaximumTetrahedronVolume"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest tetrahedron, in the surface's unit cubed (TetGen's -a; Gmsh's largest size is the edge of the regular tetrahedron of it); 0: no bound.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TetGenTimeLimit" command="SetTetGenTimeLimit" number_of_elements="1"
                         default_values="300">
        <Documentation>Seconds TetGen may run.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VolumeMesher" value="0"/>
        </Hints>
      </IntVectorProperty>
      <StringVectorProperty name="GmshExecutable" command="SetGmshExecutable" number_of_elements="1"
                            default_values="gmsh">
        <Documentation>The Gmsh program, on PATH or a path.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VolumeMesher" value="1"/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="GmshTimeLimit" command="SetGmshTimeLimit" number_of_elements="1" default_values="300">
        <Documentation>Seconds Gmsh may run.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VolumeMesher" value="1"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="WallRefinement" command="SetWallRefinement" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Gmsh: how many times shorter the tetrahedra's edges are at the wall than in the core; 0: off, else 1 or more.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VolumeMesher" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WallRefinementThickness" command="SetWallRefinementThickness"
                            number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Gmsh: the distance from the wall, in inlet radii, over which the sizes grow back to the core's.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VolumeMesher" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
