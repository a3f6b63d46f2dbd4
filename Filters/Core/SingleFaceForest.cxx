#include "SingleFaceForest.h"

#include <numeric>

namespace fcr
{

FaceClusterTree SingleFaceForest(const TriangleMesh& mesh)
{
  const Index k = mesh.FaceCount();
  FaceClusterTree tree;
  tree.Resize(k, k);
  tree.MeshChecksum = MeshChecksum(mesh);
  for (Index f = 0; f < k; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    const Vector3 doubleAreaNormal = mesh.DoubleAreaNormal(f);
    tree.Area[f] = 0.5 * doubleAreaNormal.norm();
    tree.NormalSum[f] = 0.5 * doubleAreaNormal;
    tree.Centroid[f] = (mesh.Points[t[0]] + mesh.Points[t[1]] + mesh.Points[t[2]]) / 3.0;
    tree.FaceBegin[f] = f;
    tree.FaceEnd[f] = f + 1;
  }
  std::iota(tree.FaceOrder.begin(), tree.FaceOrder.end(), Index(0));
  tree.Roots.resize(k);
  std::iota(tree.Roots.begin(), tree.Roots.end(), Index(0));
  return tree;
}

} // namespace fcr
