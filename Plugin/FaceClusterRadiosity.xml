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
      <IdTypeVectorProperty name="ClusterCount" command="SetClusterCount" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>
          Number of clusters in the cut labelled by the cell array FaceClusterId (never fewer than the
          mesh has connected pieces). Only the labels depend on it; the hierarchy does not.
        </Documentation>
      </IdTypeVectorProperty>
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
        <Property name="ReuseInputHierarchy"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Radiosity"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
