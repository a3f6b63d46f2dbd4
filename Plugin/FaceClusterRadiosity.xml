<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FaceClusterHierarchy" class="vtkFaceClusterHierarchy" label="Face Cluster Hierarchy">
      <Documentation
        long_help="Builds the face cluster hierarchy of a surface mesh: the preprocessing step of face cluster radiosity."
        short_help="Hierarchy of face clusters for radiosity.">
        Groups the faces of a surface into a binary hierarchy of face clusters by greedy merging of
        adjacent clusters (Garland, Willmott and Heckbert 2001), the preprocessing of face cluster
        radiosity (Willmott, Heckbert and Garland 1999). The merge cost weighs planarity, orientation
        and shape. Polygons and strips are triangulated; vertex and line cells are dropped. The output
        carries the hierarchy in field data (arrays FaceClusterHierarchy*) and, for viewing, the cell
        array FaceClusterId: the cluster of every face at a cut with the chosen number of clusters.
        Colour by FaceClusterId to see the clusters.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A surface mesh (vtkPolyData). Apply Extract Surface first to other data sets.</Documentation>
      </InputProperty>
      <IntVectorProperty name="ClusterCount" command="SetClusterCount" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>
          Number of clusters in the cut labelled by the cell array FaceClusterId (never fewer than the
          mesh has connected pieces). Only the labels depend on it; the hierarchy does not.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateClusterIds" command="SetGenerateClusterIds" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Add the cell array FaceClusterId, the cluster of every face at the cut with ClusterCount clusters, for colouring.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReuseInputHierarchy" command="SetReuseInputHierarchy" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          When the input already carries a face cluster hierarchy (a .vtp saved from this filter), check
          that it belongs to the mesh and reuse it instead of building a new one; only FaceClusterId is
          recomputed. A hierarchy that does not match the mesh is refused with an error.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PlanarityWeight" command="SetPlanarityWeight" number_of_elements="1" default_values="1.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of the planarity term: mean squared distance of a merged cluster from its least-squares
          plane, measured where the model fits a unit box.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OrientationWeight" command="SetOrientationWeight" number_of_elements="1" default_values="1.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of the orientation term: area-weighted mean of (1 - n.n_k)^2 of the face normals against
          the fitted plane. It keeps clusters from folding over creases.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShapeWeight" command="SetShapeWeight" number_of_elements="1" default_values="0.02" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of the shape term: growth of the irregularity perimeter^2/(4 pi area), with a bounded bonus
          for rounder merges. It keeps clusters compact where planarity does not decide. Above about 0.086
          times OrientationWeight (less BalanceWeight) it can outbid right-angle creases.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BalanceWeight" command="SetBalanceWeight" number_of_elements="1" default_values="0.005" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of the balance term 1 - min(area)/max(area) of the two merged clusters: against lopsided
          merges that make the tree a chain. Keep it at most SizeWeight.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SizeWeight" command="SetSizeWeight" number_of_elements="1" default_values="0.005" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of the size term log2(merged area / mesh area): every doubling of a cluster costs the same,
          so small clusters join small neighbours first and the tree stays shallow.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoverageWeight" command="SetCoverageWeight" number_of_elements="1" default_values="1.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of the coverage term, the merged area over the mesh's area: clusters that cover much of the
          model cost more, which keeps the clusters of coarse cuts of similar size.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Merge Cost">
        <Property name="PlanarityWeight"/>
        <Property name="OrientationWeight"/>
        <Property name="ShapeWeight"/>
        <Property name="BalanceWeight"/>
        <Property name="SizeWeight"/>
        <Property name="CoverageWeight"/>
      </PropertyGroup>
      <PropertyGroup label="Viewing">
        <Property name="ClusterCount"/>
        <Property name="GenerateClusterIds"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Radiosity"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="VectorRadiositySolve" class="vtkVectorRadiositySolve" label="Vector Radiosity Solve">
      <Documentation
        long_help="Solves for the diffuse interreflection (radiosity) of every face with face cluster radiosity."
        short_help="Face cluster radiosity solve.">
        Computes the radiosity of every face of a mesh prepared by Face Cluster Hierarchy, with the
        hierarchical solver of Willmott, Heckbert and Garland (1999): light travels along links between
        volume clusters, face clusters, faces and sub-faces, each link carrying an irradiance vector so
        that the faces of a curved cluster shade by their own normals. Links whose error is above
        Epsilon times the emitted power are refined. The input needs per-face reflectance (each channel
        in [0, 1)) and emission (radiant exitance, W per unit area), 3 components or 1 for grey. The
        first output is the input with the cell arrays Radiosity and Irradiance (and RadiosityBack,
        IrradianceBack when two-sided) and the solve's statistics as field arrays RadiositySolve*; the
        second, Transport Elements, shows the elements the solution ended on (colour by ElementKind,
        ElementLevel or ElementLinks).
      </Documentation>
      <OutputPort index="0" name="Radiosity"/>
      <OutputPort index="1" name="Transport Elements"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_cell_arrays" attribute_type="cell"/>
        <Documentation>
          The output of Face Cluster Hierarchy: a triangle mesh with the hierarchy in field data and the
          cell arrays of reflectance and emission. A mesh without a hierarchy, or edited since it was
          built, is refused.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="ReflectanceArray" label="Reflectance" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values="0;0;0;1;Reflectance"
        default_values_delimiter=";" animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="input_cell_arrays" none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The cell array of diffuse reflectance: 3 components (red, green, blue) or 1 (grey), each in
          [0, 1). Values of 1 or more, below 0 or NaN are refused with the number of faces that have them.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="EmissionArray" label="Emission" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values="1;0;0;1;Emission"
        default_values_delimiter=";" animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="input_cell_arrays" none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The cell array of emission, the radiant exitance of each face in W per unit area: 3 components
          (red, green, blue) or 1 (grey), at least 0. Negative, NaN or infinite values are refused; when no
          face emits the radiosity is zero (with a warning).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="FaceCluster"/>
          <Entry value="1" text="VolumeCluster"/>
          <Entry value="2" text="Progressive"/>
        </EnumerationDomain>
        <Documentation>
          FaceCluster: face cluster radiosity over the input's hierarchy (the properties below). VolumeCluster:
          hierarchical radiosity with volume clustering (HRVC), the baseline of the face cluster paper: volume
          clusters built directly over the input faces, the light pushed down to every face at each iteration
          (no hierarchy needed; the properties below apply, TransferMode excepted). Progressive:
          progressive shooting radiosity on the input faces with ray-cast form factors, the classic baseline
          to compare with (no hierarchy needed; its cost grows with the square of the face count); it lights
          front sides only, and leaves the Transport Elements output empty.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ProgressiveTolerance" command="SetProgressiveTolerance" number_of_elements="1" default_values="1e-3">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Progressive: shooting stops when the unshot power is below this fraction of the emitted power.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumShots" command="SetMaximumShots" number_of_elements="1" default_values="100000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Progressive: shots at most, 0 for no limit; a solve that reaches it warns and reports the unshot
          fraction (RadiositySolveUnshotFraction).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="2"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="ReceiverSamples" command="SetReceiverSamples" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>
          Progressive: points on each receiving face where its form factor is evaluated (1: the centroid).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="2"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="VisibilityRays" command="SetVisibilityRays" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>
          Progressive: visibility rays from each receiver point to points on the shooting face.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="2"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="Epsilon" command="SetEpsilon" number_of_elements="1" default_values="1e-4">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>
          Largest error a link may carry, as a fraction of the scene's emitted power. Smaller is more
          accurate and slower: more links and finer elements.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SamplesPerLink" command="SetSamplesPerLink" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="1" max="256"/>
        <Documentation>
          Sample point pairs per link for its transport, visibility (one ray each) and error estimate. More
          samples find small occluders and shadow boundaries more reliably, at the cost of more rays.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TwoSided" command="SetTwoSided" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Faces emit and reflect on both sides, each side its own elements, and the output gains the cell
          arrays RadiosityBack and IrradianceBack. Off: faces act only on the side their normal (right-hand
          vertex order) points to.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TransferMode" command="SetTransferMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Vector"/>
          <Entry value="1" text="Scalar"/>
        </EnumerationDomain>
        <Documentation>
          How links carry light. Vector: irradiance and power vectors (the paper's method), so every face
          of a curved cluster receives light by its own orientation. Scalar: all faces of a cluster receive
          the same irradiance whatever their orientation, which looks faceted where clusters are coarse;
          for comparison.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumAreaFraction" command="SetMinimumAreaFraction" number_of_elements="1" default_values="1e-6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Faces and sub-faces no larger than this fraction of the scene's total area are not split. It
          bounds refinement near contacts and corners, where the kernel grows without limit.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations" number_of_elements="1" default_values="200" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>
          Gather and push-pull sweeps at most, over all refinement passes. A solve that reaches it stops
          unconverged (the field array RadiositySolveConverged is then 0).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConvergenceTolerance" command="SetConvergenceTolerance" number_of_elements="1" default_values="1e-5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          The iteration between refinements stops when the scene's total power changes by less than this
          fraction from one sweep to the next.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OccludedEpsilonFactor" command="SetOccludedEpsilonFactor" number_of_elements="1" default_values="0.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Partly occluded links are refined against this fraction of Epsilon, so that shadow boundaries get
          finer elements than open transport.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SteppedRefinement" command="SetSteppedRefinement" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Stepped refinement: Epsilon falls in passes from 1e-2 by a factor 4 down to Epsilon, each followed by
          a gather, so that the finer links are judged by the light the coarser ones moved. At about the same
          time it was the more accurate solve on the bunny box, about as accurate on the museum, and the less
          accurate on several analytic scenes. Off (the default): refine to Epsilon from the first pass. The
          budgets step whatever this says.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FormFactorClosure" command="SetFormFactorClosure" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Form factor closure: each leaf's form factors are brought to sum to 1 where probe rays find it
          enclosed by surfaces that send light (never above 1 elsewhere), the change shared among its links
          by their error bounds. Off only to see what it corrects: closed scenes then lose their energy
          balance, and high reflectance comes out too bright.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Threads for link estimation, gathering and post-processing, at most (they are oneTBB's pool,
          one per core, shared with Embree); 0 uses all. The result is the same for any number of threads.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1999" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Seed of the sample patterns on the elements. The same seed gives the same result bit for bit;
          another seed shows how much the result depends on the sampling.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CacheSetup" command="SetCacheSetup" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep what a solve prepares from the input's geometry alone (its triangles and the checked hierarchy)
          while the input's points, cells and hierarchy arrays are unchanged, so that solving it again with
          another Epsilon or other materials skips that work: at a million triangles about 0.3 to 0.45 s of 1.5 to
          1.8 s, with about 44 MB held (the triangles; the hierarchy is a view of the input's arrays). Off frees
          that memory after each solve. The result is the same either way; RadiositySolveSetupReused says whether
          a solve reused it.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateElementOutput" command="SetGenerateElementOutput" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Fill the Transport Elements output (port 1) with the elements the solution ended on: one cell per
          input face, about 66 MB and 0.1 s at a million triangles. Off leaves it empty; the Radiosity output
          is the same either way.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FastRayScene" command="SetFastRayScene" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          FaceCluster and VolumeCluster: build the ray scene with Embree's fast build (about 0.6 of the build time,
          rays about 10% slower), rebuilt with the default build once the solve has cast four rays per face. Faster
          for coarse solves of large meshes (the bunny box, 96,664 faces, at Epsilon 7e-3: 41 -> 32 ms); slower for
          fine ones (the museum at Epsilon 1e-4: 2% to 5% longer at 100k and 1M triangles). The result is the same
          but for rays grazing an edge.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumElements" command="SetMaximumElements" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Budget: the most transport elements the solve may create, 0 for no limit. With any budget, Epsilon
          falls in passes from 1e-2 (a factor 4 each) down to Epsilon; when the budget is reached refinement
          stops, the solution is finished on the elements there are, and a warning and the statistics
          (RadiositySolveBudgetReached, LinksOverError, EpsilonReached) say how far it got. Never exceeded;
          the result stays deterministic.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumLinks" command="SetMaximumLinks" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Budget: the most links the solution may hold, 0 for no limit (see Maximum Elements). Never exceeded;
          the result stays deterministic.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeLimit" command="SetTimeLimit" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Budget: seconds of refinement, 0 for no limit (see Maximum Elements). The first, coarsest pass always
          finishes, and the setup and post-processing come on top. The result then depends on the machine's speed.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Method">
        <Property name="Method"/>
        <Property name="ProgressiveTolerance"/>
        <Property name="MaximumShots"/>
        <Property name="ReceiverSamples"/>
        <Property name="VisibilityRays"/>
      </PropertyGroup>
      <PropertyGroup label="Materials">
        <Property name="ReflectanceArray"/>
        <Property name="EmissionArray"/>
        <Property name="TwoSided"/>
      </PropertyGroup>
      <PropertyGroup label="Budgets">
        <Property name="MaximumElements"/>
        <Property name="MaximumLinks"/>
        <Property name="TimeLimit"/>
      </PropertyGroup>
      <PropertyGroup label="Accuracy">
        <Property name="Epsilon"/>
        <Property name="SamplesPerLink"/>
        <Property name="TransferMode"/>
        <Property name="MinimumAreaFraction"/>
        <Property name="OccludedEpsilonFactor"/>
        <Property name="SteppedRefinement"/>
        <Property name="FormFactorClosure"/>
      </PropertyGroup>
      <PropertyGroup label="Iteration">
        <Property name="MaximumIterations"/>
        <Property name="ConvergenceTolerance"/>
        <Property name="NumberOfThreads"/>
        <Property name="Seed"/>
        <Property name="CacheSetup"/>
        <Property name="GenerateElementOutput"/>
        <Property name="FastRayScene"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Radiosity"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="RadiosityToPoints" class="vtkRadiosityToPoints" label="Radiosity To Points">
      <Documentation
        long_help="Per-vertex radiosity and display colours from the per-face radiosity of a solve, for smooth shading."
        short_help="Vertex radiosity and colours.">
        The last stage of face cluster radiosity, after Vector Radiosity Solve: averages the cell array
        Radiosity over the faces around every vertex (weighted by corner angle or area) so that the mesh
        can be drawn with smooth interpolation. It never averages across a crease sharper than the
        feature angle, across a material boundary (faces whose reflectance or emission differ), across a
        boundary or non-manifold edge: there the vertex is split, as Generate Surface Normals splits sharp
        edges. The output has the same triangles (polygons are triangulated) with every input array passed
        through, plus the point arrays Radiosity (3 components, the physical values) and RadiosityColor
        (8-bit RGB display colours: exposed, clamped, gamma encoded; colour by it with Map Scalars off),
        and the field array RadiosityToPointsExposure with the exposure used.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_cell_arrays" attribute_type="cell"/>
        <Documentation>
          The first output of Vector Radiosity Solve: a surface mesh with the per-face cell array Radiosity
          (3 components). Without it the filter reports an error and passes the input through.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="RadiosityArray" label="Radiosity" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values="0;0;0;1;Radiosity"
        default_values_delimiter=";" animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="input_cell_arrays">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The cell array of per-face radiosity to average at the vertices: 3 components (red, green, blue)
          or 1 (grey). Radiosity from Vector Radiosity Solve by default; RadiosityBack or Irradiance work too.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Weighting" command="SetWeighting" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Area"/>
          <Entry value="1" text="Angle"/>
        </EnumerationDomain>
        <Documentation>
          How the faces around a vertex are weighed in its average. Angle: by the face's corner angle at the
          vertex, independent of how finely the faces are cut. Area: by the face's area.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>
          Faces whose normals differ by more than this angle, in degrees, are not averaged across: the vertex
          is split there, so corners of rooms and edges of boxes stay sharp.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RefinedMesh" command="SetRefinedMesh" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Output the solution's refined mesh: every face the solver split into sub-faces is replaced by them
          as cells (with their own Radiosity and Irradiance, the face's other cell data and the cell array
          InputFaceId), so a shadow edge inside a big face shows. Off: the input's faces, one value each.
          Needs the SubFace field arrays of Vector Radiosity Solve and its Radiosity as the radiosity array.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Exposure" command="SetExposure" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Factor from radiosity to linear display values for RadiosityColor, before clamping and gamma. 0 is
          automatic: the 99th percentile, by count, of the luminance 0.2126 R + 0.7152 G + 0.0722 B of the
          points of non-emitting faces is mapped to 1. The Radiosity point array is not affected.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Gamma" command="SetGamma" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="sRGB"/>
          <Entry value="1" text="Power"/>
        </EnumerationDomain>
        <Documentation>
          Encoding of the clamped linear display values in RadiosityColor. sRGB: the sRGB transfer curve, for
          ordinary screens. Power: the value to the power 1 / Gamma Value.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GammaValue" command="SetGammaValue" number_of_elements="1" default_values="2.2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Gamma" value="1"/>
        </Hints>
        <Documentation>
          The exponent of the Power gamma: RadiosityColor holds 255 (exposed value)^(1 / Gamma Value). Used only
          when Gamma is Power.
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ReflectanceArrayName" label="Reflectance Array" command="SetReflectanceArrayName"
        number_of_elements="1" default_values="Reflectance" panel_visibility="advanced">
        <Documentation>
          Name of the cell array of reflectance: faces whose values in it differ are never averaged (a material
          boundary). Ignored when the input has no such cell array.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="EmissionArrayName" label="Emission Array" command="SetEmissionArrayName"
        number_of_elements="1" default_values="Emission" panel_visibility="advanced">
        <Documentation>
          Name of the cell array of emission: faces whose values in it differ are never averaged, and points of
          emitting faces are left out of the automatic exposure. Ignored when the input has no such cell array.
        </Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Vertex Values">
        <Property name="RadiosityArray"/>
        <Property name="Weighting"/>
        <Property name="FeatureAngle"/>
        <Property name="RefinedMesh"/>
        <Property name="ReflectanceArrayName"/>
        <Property name="EmissionArrayName"/>
      </PropertyGroup>
      <PropertyGroup label="Display Colours">
        <Property name="Exposure"/>
        <Property name="Gamma"/>
        <Property name="GammaValue"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Radiosity"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="RadiosityReference" class="vtkRadiosityReference" label="Radiosity Reference">
      <Documentation
        long_help="Monte Carlo reference radiosity of every face, with its standard error, to check other results against."
        short_help="Monte Carlo reference radiosity.">
        Estimates the radiosity of every face without bias by tracing paths, so that the result of Vector
        Radiosity Solve (or any other) can be checked face by face. Each path starts at a uniform point of the
        face, bounces in cosine-weighted directions, and at every point it reaches draws one point on the
        emitters (by emitted power) with a shadow ray for the direct light; Russian roulette ends paths
        without bias. The input is any surface mesh with per-face reflectance (each channel in [0, 1)) and
        emission (W per unit area), 3 components or 1 for grey; no hierarchy is needed, polygons are
        triangulated. The output is the mesh with the cell arrays Radiosity and Irradiance (as Vector
        Radiosity Solve names them) and RadiosityStandardError (with the Back arrays when two-sided), and the
        field arrays RadiosityReferencePaths, RadiosityReferenceRays and RadiosityReferenceSeconds. Cost:
        Paths Per Face paths per face; the standard error falls as one over the square root of it.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_cell_arrays" attribute_type="cell"/>
        <Documentation>
          A surface mesh with the cell arrays of reflectance and emission (the input of Face Cluster
          Hierarchy, or the output of Vector Radiosity Solve, whose results are then replaced).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="ReflectanceArray" label="Reflectance" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values="0;0;0;1;Reflectance"
        default_values_delimiter=";" animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="input_cell_arrays" none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The cell array of diffuse reflectance: 3 components (red, green, blue) or 1 (grey), each in
          [0, 1). Values of 1 or more, below 0 or NaN are refused with the number of faces that have them.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="EmissionArray" label="Emission" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values="1;0;0;1;Emission"
        default_values_delimiter=";" animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="input_cell_arrays" none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The cell array of emission, the radiant exitance of each face in W per unit area: 3 components
          (red, green, blue) or 1 (grey), at least 0. Negative, NaN or infinite values are refused; when no
          face emits the radiosity is zero (with a warning).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="PathsPerFace" command="SetPathsPerFace" number_of_elements="1" default_values="256">
        <IntRangeDomain name="range" min="2"/>
        <Documentation>
          Paths started on every face (and on every back side when two-sided). The standard error falls as
          one over its square root; the time grows in proportion to it.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TwoSided" command="SetTwoSided" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Faces emit and reflect on both sides, and the output gains RadiosityBack, IrradianceBack and
          RadiosityBackStandardError. Off: faces act only on the side their normal (right-hand vertex order)
          points to, and a path that meets the back of a face finds black.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RouletteDepth" command="SetRouletteDepth" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Reflections every path takes before Russian roulette may end it. After that a path goes on with
          probability equal to the largest channel of the reflectance it meets, and weighs that much more:
          the mean stays the same, only the spread changes.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumDepth" command="SetMaximumDepth" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Bounces per path at most; 0 for no limit (unbiased). A limit d leaves out the light that arrives
          after more than d reflections, a bias below the largest reflectance to the power d.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Threads tracing paths, at most (they are oneTBB's pool, one per core); 0 uses all. The result is
          the same for any number of threads.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1999" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Seed of the random paths; every face draws from its own stream seeded from the seed and the face,
          so the same seed gives the same result bit for bit, and another seed an independent estimate.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Materials">
        <Property name="ReflectanceArray"/>
        <Property name="EmissionArray"/>
        <Property name="TwoSided"/>
      </PropertyGroup>
      <PropertyGroup label="Paths">
        <Property name="PathsPerFace"/>
        <Property name="RouletteDepth"/>
        <Property name="MaximumDepth"/>
        <Property name="NumberOfThreads"/>
        <Property name="Seed"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Radiosity"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
