<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="StrutPatternSource" class="vtkStrutPatternSource" label="Strut Pattern Source">
      <Documentation short_help="A stent's strut pattern as a periodic 2D image.">
        Float scalars StrutIntensity, 1 on the struts and 0 between them, x around the stent and y along
        it, periodic at the image's edges: Diamond (closed cells), ZigzagRings (open cells: every second
        crown bridged to the next ring) or Helix. The second input of Strut Map's pattern port.
      </Documentation>
      <IntVectorProperty name="Pattern" command="SetPattern" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Diamond"/>
          <Entry value="1" text="ZigzagRings"/>
          <Entry value="2" text="Helix"/>
        </EnumerationDomain>
        <Documentation>The kind of pattern.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CellsAround" command="SetCellsAround" number_of_elements="1" default_values="6">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Cells around the stent (image x).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CellsAlong" command="SetCellsAlong" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Cells along the stent (image y).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StrutWidth" command="SetStrutWidth" number_of_elements="1" default_values="12">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>Pixels across a strut; at least 10, as the paper advises.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="2" default_values="480 480">
        <IntRangeDomain name="range" min="2 2"/>
        <Documentation>Image size in pixels, around and along.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="StrutMap" class="vtkStrutMap" label="Strut Map">
      <Documentation short_help="Roll a strut pattern onto the stented wall and press the struts in (section 9).">
        The stented region is the cells with InterventionRegion 2 (Virtual Stent's device), or an abscissa
        range along the first centerline path. Each vertex's cylindrical coordinates about the centerline
        place it in the pattern; triangles on struts are refined by adaptive sqrt(3) subdivision, the struts'
        vertices move towards the centerline by intensity times StrutDepth and are smoothed by implicit
        curvature flow. Everything outside the region stays bit for bit; point data StrutDepth.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The stented surface.</Documentation>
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
      <InputProperty name="Pattern" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The strut pattern: a 2D image, 0 off the struts (Strut Pattern Source makes one).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="StrutDepth" command="SetStrutDepth" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Depth of a strut of intensity 1; 0: 3 % of the region's mean radius.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RefinementSteps" command="SetRefinementSteps" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>sqrt(3) refinement steps along the struts.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumEdgeLength" command="SetMinimumEdgeLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>No triangle is refined into edges shorter than this; 0: one pattern pixel on the wall.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="20"/>
        <Documentation>Implicit curvature-flow steps on the struts' vertices; 0 turns smoothing off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UniformLaplacian" command="SetUniformLaplacian" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>The umbrella operator instead of cotangent weights.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PatternRepeats" command="SetPatternRepeats" number_of_elements="2" default_values="1 1">
        <DoubleRangeDomain name="range" min="0.01 0.01"/>
        <Documentation>How many times the image repeats around and along the stent.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PatternPhase" command="SetPatternPhase" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-360" max="360"/>
        <Documentation>Degrees the pattern is turned by about the centerline.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseAbscissaRange" command="SetUseAbscissaRange" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Take the region from AbscissaRange along the first centerline path instead of InterventionRegion.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AbscissaRange" command="SetAbscissaRange" number_of_elements="2" default_values="0 0">
        <Documentation>From and to, in arc length along the first path.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Virtual Intervention"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
