#include "FurnaceSphereScene.h"

#include "CubeSphere.h"

namespace fcr
{

SceneMesh MakeFurnaceSphere(double targetFaces, float reflectance, float emission, double radius)
{
  TriangleMesh sphere = MakeCubeSphere(CubeSphereCellsForFaces(targetFaces));
  for (Vector3& p : sphere.Points)
  {
    p *= radius;
  }
  ReverseTriangles(sphere);
  Material material;
  material.Reflectance = { reflectance, reflectance, reflectance };
  material.Emission = { emission, emission, emission };
  SceneMesh scene;
  scene.Append(sphere, material, "sphere");
  return scene;
}

} // namespace fcr
