<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="RadiositySceneSource" class="vtkRadiositySceneSource" label="Radiosity Scene Source">
      <Documentation
        long_help="Ready-made scenes with Reflectance and Emission for face cluster radiosity: the Cornell box, a museum, the furnace sphere, a pebble pile."
        short_help="Scenes to light with face cluster radiosity.">
        Makes a triangle mesh with the cell arrays Reflectance (3 components, each in [0, 1)) and
        Emission (3 components, W per square unit of the scene's length), ready for Face Cluster
        Hierarchy, Vector Radiosity Solve and Radiosity To Points. Faces emit and reflect on the side
        their normal points to. The cell array PartId (QuadId for the Cornell box) tells the part of
        the scene a face belongs to, named in the field array PartNames (QuadNames). Scenes: the
        published Cornell box (millimetres, 9,470 triangles); a museum gallery (metres) with a
        skylight, two hanging lights, a flagstone floor, a polygonised implicit podium and two
        subdivided Stanford bunnies; the furnace sphere (closed, seen from inside, exact answer
        B = e / (1 - rho)); a pile of many separate pebbles on a floor under a light. The same
        properties always give the same mesh.
      </Documentation>
      <IntVectorProperty name="Scene" command="SetScene" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cornell Box"/>
          <Entry value="1" text="Museum"/>
          <Entry value="2" text="Furnace Sphere"/>
          <Entry value="3" text="Pebbles"/>
        </EnumerationDomain>
        <Documentation>
          Which scene to make. Cornell Box: the published data, compiled into the plugin. Museum: a
          12 m x 8 m x 4.5 m gallery whose tessellation follows Target Face Count. Furnace Sphere: a
          closed sphere with uniform emission and reflectance, the test with a known answer. Pebbles:
          many separate closed pebbles piled on a floor.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TargetFaceCount" command="SetTargetFaceCount" number_of_elements="1" default_values="100000">
        <IntRangeDomain name="range" min="10000" max="5000000"/>
        <Documentation>
          About how many triangles the museum, the furnace sphere and the pebble pile get (accepted from
          100 to 50,000,000; the slider spans 10,000 to 5,000,000). Only the tessellation follows it,
          never the layout. Not used by the Cornell box.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Scene" value="0" inverse="1"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="PebbleCount" command="SetPebbleCount" number_of_elements="1" default_values="1000">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>
          Number of pebbles in the pile. They share nine tenths of Target Face Count, each at least
          12 triangles.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Scene" value="3"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>Seed of the pebbles' shapes, places and colours; the same seed gives the same pile.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Scene" value="3"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="FurnaceReflectance" command="SetFurnaceReflectance" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.99"/>
        <Documentation>Grey reflectance of every face of the furnace sphere.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Scene" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FurnaceEmission" command="SetFurnaceEmission" number_of_elements="1" default_values="1.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Emission (W/m^2) of every face of the furnace sphere; the exact radiosity is this over (1 - Furnace Reflectance).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Scene" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Radiosity"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
