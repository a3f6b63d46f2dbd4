#include "DualGraph.h"

#include <OpenMesh/Core/Mesh/TriConnectivity.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <unordered_map>
#include <utility>

namespace fcr
{
namespace
{
/// Silences OpenMesh's per-face "complex edge" messages while the mesh is built: we count and
/// report those faces ourselves.
class ScopedOpenMeshErrorsOff
{
public:
  ScopedOpenMeshErrorsOff() : WasEnabled(::omerr().is_enabled()) { ::omerr().disable(); }
  ~ScopedOpenMeshErrorsOff()
  {
    if (this->WasEnabled)
    {
      ::omerr().enable();
    }
  }
  ScopedOpenMeshErrorsOff(const ScopedOpenMeshErrorsOff&) = delete;
  ScopedOpenMeshErrorsOff& operator=(const ScopedOpenMeshErrorsOff&) = delete;

private:
  bool WasEnabled;
};

inline std::uint64_t EdgeKey(Index u, Index v)
{
  if (u > v)
  {
    std::swap(u, v);
  }
  return (static_cast<std::uint64_t>(u) << 32) ^ static_cast<std::uint64_t>(v);
}
} // namespace

DualGraph DualGraph::Build(const TriangleMesh& mesh)
{
  DualGraph graph;
  const Index faceCount = mesh.FaceCount();
  const Index vertexCount = static_cast<Index>(mesh.Points.size());

  ScopedOpenMeshErrorsOff quiet;
  OpenMesh::TriConnectivity connectivity;
  connectivity.reserve(vertexCount, 3 * faceCount / 2 + 3, faceCount);
  for (Index v = 0; v < vertexCount; ++v)
  {
    connectivity.add_vertex();
  }

  HugePageVector<Index> faceOfHandle; // OpenMesh face index -> our face id
  faceOfHandle.reserve(faceCount);
  std::vector<Index> refused;
  for (Index f = 0; f < faceCount; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
    {
      ++graph.Stats.RepeatedVertexFaces;
      continue;
    }
    const auto handle = connectivity.add_face(OpenMesh::VertexHandle(static_cast<int>(t[0])),
      OpenMesh::VertexHandle(static_cast<int>(t[1])), OpenMesh::VertexHandle(static_cast<int>(t[2])));
    if (handle.is_valid())
    {
      faceOfHandle.push_back(f);
    }
    else
    {
      refused.push_back(f);
    }
  }

  auto length = [&mesh](Index u, Index v) { return (mesh.Points[u] - mesh.Points[v]).norm(); };

  HugePageVector<DualEdge> edges;
  edges.reserve(3 * faceCount / 2);
  for (const auto edge : connectivity.edges())
  {
    const auto h0 = edge.h0();
    const auto h1 = edge.h1();
    if (h0.is_boundary() || h1.is_boundary())
    {
      continue;
    }
    edges.push_back({ faceOfHandle[h0.face().idx()], faceOfHandle[h1.face().idx()],
      length(h0.to().idx(), h0.from().idx()) });
  }

  // Refused faces: attach along edges that have a free side in OpenMesh's mesh, or to another
  // refused face across an edge OpenMesh does not have. Each free side is claimed once.
  graph.Stats.RefusedFaces = static_cast<Index>(refused.size());
  std::vector<char> claimed(connectivity.n_edges(), 0);
  std::unordered_map<std::uint64_t, Index> looseEdges;
  for (Index f : refused)
  {
    bool attached = false;
    const Triangle& t = mesh.Triangles[f];
    for (int corner = 0; corner < 3; ++corner)
    {
      const Index u = t[corner];
      const Index v = t[(corner + 1) % 3];
      auto h = connectivity.find_halfedge(
        OpenMesh::VertexHandle(static_cast<int>(u)), OpenMesh::VertexHandle(static_cast<int>(v)));
      if (h.is_valid())
      {
        const auto e = h.edge();
        const auto occupied = h.is_boundary() ? h.opp() : h;
        const bool freeSide = h.is_boundary() != h.opp().is_boundary();
        if (freeSide && !claimed[e.idx()])
        {
          claimed[e.idx()] = 1;
          edges.push_back({ f, faceOfHandle[occupied.face().idx()], length(u, v) });
          attached = true;
        }
        else
        {
          ++graph.Stats.IgnoredNonManifoldIncidences;
        }
        continue;
      }
      const auto inserted = looseEdges.emplace(EdgeKey(u, v), f);
      if (!inserted.second)
      {
        if (inserted.first->second >= 0)
        {
          edges.push_back({ f, inserted.first->second, length(u, v) });
          inserted.first->second = -1; // both sides taken
          attached = true;
        }
        else
        {
          ++graph.Stats.IgnoredNonManifoldIncidences;
        }
      }
    }
    graph.Stats.ReattachedFaces += attached ? 1 : 0;
  }

  // Canonical order, and fuse parallel edges (two faces sharing more than one edge).
  for (DualEdge& e : edges)
  {
    if (e.FaceA > e.FaceB)
    {
      std::swap(e.FaceA, e.FaceB);
    }
  }
  std::sort(edges.begin(), edges.end(), [](const DualEdge& x, const DualEdge& y) {
    return x.FaceA != y.FaceA ? x.FaceA < y.FaceA : x.FaceB < y.FaceB;
  });
  for (const DualEdge& e : edges)
  {
    if (e.FaceA == e.FaceB)
    {
      continue;
    }
    if (!graph.Edges.empty() && graph.Edges.back().FaceA == e.FaceA && graph.Edges.back().FaceB == e.FaceB)
    {
      graph.Edges.back().Length += e.Length;
    }
    else
    {
      graph.Edges.push_back(e);
    }
  }
  return graph;
}

} // namespace fcr
