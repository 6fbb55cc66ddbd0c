<ServerManagerConfiguration>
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
  </ProxyGroup>
</ServerManagerConfiguration>
