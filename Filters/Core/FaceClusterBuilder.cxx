#include "FaceClusterBuilder.h"

#include "ParallelFor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <thread>

namespace fcr
{
namespace
{
using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Neighbour
{
  Index Node;
  double SharedLength;
  /// Cost of merging with Node, valid while Node is live (a live cluster's moments never
  /// change); NaN when not priced yet.
  double Cost;
};
constexpr double Unpriced = std::numeric_limits<double>::quiet_NaN();

/// A candidate merge in the heap. Entries are never updated: an entry is stale once either
/// end has been merged, and is skipped when popped. 16 bytes, so more of the heap stays in cache
/// (node ids below 2^31, checked by the builder).
struct HeapEntry
{
  double Cost;
  std::int32_t A;
  std::int32_t B;
};
/// A merge cost kept to 30 significant bits. Equal merges of a regular mesh then tie exactly and
/// are ordered by id, whatever rounding the mesh's units (metres or millimetres) brought into
/// their moments; without it the clustering, and so the solution, changed with the unit.
inline double RoundedCost(double cost)
{
  int exponent = 0;
  const double mantissa = std::frexp(cost, &exponent);
  return std::ldexp(std::nearbyint(std::ldexp(mantissa, 30)), exponent - 30);
}

inline bool Before(const HeapEntry& x, const HeapEntry& y)
{
  if (x.Cost != y.Cost)
  {
    return x.Cost < y.Cost;
  }
  return x.A != y.A ? x.A < y.A : x.B < y.B; // deterministic ties
}

/// A 4-ary min-heap: half the depth of a binary heap, and the four children of a node share a
/// cache line, which matters for heaps of tens of millions of entries.
class MergeQueue
{
public:
  void Reserve(std::size_t n) { this->Entries.reserve(n); }
  bool Empty() const { return this->Entries.empty(); }
  const HeapEntry& Top() const { return this->Entries.front(); }

  void Push(const HeapEntry& entry)
  {
    std::size_t i = this->Entries.size();
    this->Entries.push_back(entry);
    while (i > 0)
    {
      const std::size_t parent = (i - 1) / 4;
      if (!Before(entry, this->Entries[parent]))
      {
        break;
      }
      this->Entries[i] = this->Entries[parent];
      i = parent;
    }
    this->Entries[i] = entry;
  }

  void Pop()
  {
    const HeapEntry last = this->Entries.back();
    this->Entries.pop_back();
    const std::size_t n = this->Entries.size();
    if (n == 0)
    {
      return;
    }
    std::size_t i = 0;
    while (true)
    {
      const std::size_t first = 4 * i + 1;
      if (first >= n)
      {
        break;
      }
      std::size_t best = first;
      const std::size_t end = std::min(first + 4, n);
      for (std::size_t c = first + 1; c < end; ++c)
      {
        if (Before(this->Entries[c], this->Entries[best]))
        {
          best = c;
        }
      }
      if (!Before(this->Entries[best], last))
      {
        break;
      }
      this->Entries[i] = this->Entries[best];
      i = best;
    }
    this->Entries[i] = last;
  }

private:
  HugePageVector<HeapEntry> Entries;
};

/// Union-find with path halving: the representative of x's set.
Index FindRepresentative(HugePageVector<Index>& parent, Index x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/// Connected pieces of the dual graph: each becomes one tree.
Index CountComponents(Index faceCount, const HugePageVector<DualEdge>& edges)
{
  HugePageVector<Index> parent(faceCount);
  std::iota(parent.begin(), parent.end(), Index(0));
  auto find = [&parent](Index x) { return FindRepresentative(parent, x); };
  Index components = faceCount;
  for (const DualEdge& e : edges)
  {
    const Index ra = find(e.FaceA);
    const Index rb = find(e.FaceB);
    if (ra != rb)
    {
      parent[std::max(ra, rb)] = std::min(ra, rb);
      --components;
    }
  }
  return components;
}

/// Leaf frame: normal as the third axis, the longest edge as the first.
Eigen::Matrix3d TriangleAxes(const Vector3& a, const Vector3& b, const Vector3& c)
{
  const Vector3 normal = (b - a).cross(c - a);
  if (!(normal.squaredNorm() > 0.0) || !normal.allFinite())
  {
    return Eigen::Matrix3d::Identity();
  }
  Vector3 edge = b - a;
  if ((c - b).squaredNorm() > edge.squaredNorm())
  {
    edge = c - b;
  }
  if ((a - c).squaredNorm() > edge.squaredNorm())
  {
    edge = a - c;
  }
  Eigen::Matrix3d axes;
  axes.col(2) = normal.normalized();
  axes.col(0) = edge.normalized();
  axes.col(1) = axes.col(2).cross(axes.col(0));
  return axes;
}
} // namespace

bool FaceClusterBuilder::Build(const TriangleMesh& mesh, FaceClusterTree& tree, FaceClusterBuildReport& report) const
{
  report = FaceClusterBuildReport();
  tree = FaceClusterTree();
  const Index k = mesh.FaceCount();
  tree.MeshChecksum = fcr::MeshChecksum(mesh);
  if (k == 0)
  {
    return true;
  }

  // Moments are taken where the model fits a unit box, so costs mean the same on every model.
  Vector3 lo = Vector3::Constant(std::numeric_limits<double>::max());
  Vector3 hi = -lo;
  for (const Vector3& p : mesh.Points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vector3 center = 0.5 * (lo + hi);
  const double diagonal = (hi - lo).norm();
  const double scale = diagonal > 0.0 ? 1.0 / diagonal : 1.0;

  // The faces' moments need no connectivity: compute them while OpenMesh builds the dual graph.
  auto start = Clock::now();
  HugePageVector<ClusterMoments> moments(k);
  const unsigned threads = this->Threads;
  std::thread momentsWorker([&]() {
    ParallelFor(k, [&](Index begin, Index end) {
      for (Index f = begin; f < end; ++f)
      {
        const Triangle& t = mesh.Triangles[f];
        moments[f] = ClusterMoments::FromTriangle(
          (mesh.Points[t[0]] - center) * scale, (mesh.Points[t[1]] - center) * scale, (mesh.Points[t[2]] - center) * scale);
      }
    }, threads);
  });
  DualGraph graph;
  try
  {
    graph = DualGraph::Build(mesh);
  }
  catch (...)
  {
    momentsWorker.join();
    throw;
  }
  momentsWorker.join();
  // Shared edge lengths in the moments' unit box too: the shape terms compare them with areas,
  // and in the mesh's own units the clustering would change with them.
  for (DualEdge& e : graph.Edges)
  {
    e.Length *= scale;
  }
  report.Graph = graph.Stats;
  report.Roots = CountComponents(k, graph.Edges);
  report.DualGraphSeconds = SecondsSince(start);
  if (this->Observer && !this->Observer(0.1))
  {
    return false;
  }

  start = Clock::now();
  const Index nodeCount = 2 * k - report.Roots;
  if (nodeCount > std::numeric_limits<std::int32_t>::max())
  {
    throw std::length_error("face clustering supports up to 2^30 faces");
  }
  tree.Resize(k, nodeCount);
  ParallelFor(k, [&](Index begin, Index end) {
    for (Index f = begin; f < end; ++f)
    {
      const Triangle& t = mesh.Triangles[f];
      const Vector3& a = mesh.Points[t[0]];
      const Vector3& b = mesh.Points[t[1]];
      const Vector3& c = mesh.Points[t[2]];
      const Vector3 doubleAreaNormal = (b - a).cross(c - a);
      tree.Area[f] = 0.5 * doubleAreaNormal.norm();
      tree.NormalSum[f] = 0.5 * doubleAreaNormal;
      tree.Centroid[f] = (a + b + c) / 3.0;
      tree.Box[f] = OrientedBox::AroundTriangle(TriangleAxes(a, b, c), a, b, c);
    }
  }, threads);
  report.ZeroAreaFaces = std::count_if(tree.Area.begin(), tree.Area.begin() + k, [](double a) { return !(a > 0.0); });

  // Per live cluster, in a slot: a merged node takes its first child's slot.
  HugePageVector<std::vector<Neighbour>> adjacency(k);
  HugePageVector<Index> slotOf(nodeCount, -1);
  std::iota(slotOf.begin(), slotOf.begin() + k, Index(0));

  double modelArea = 0.0;
  for (const ClusterMoments& m : moments)
  {
    modelArea += m.Area;
  }
  auto price = [this, &moments, modelArea](Index slotX, Index slotY, double shared) {
    const ClusterMoments merged = ClusterMoments::Merge(moments[slotX], moments[slotY], shared);
    const PlaneFit fit = merged.FitPlane(false); // the terms need the normal, not the in-plane axes
    return RoundedCost(this->Cost.Evaluate(MergeCandidate{ moments[slotX], moments[slotY], merged, fit, modelArea }));
  };

  // Every dual edge is priced once, in parallel, for both of its faces' lists.
  HugePageVector<double> edgeCost(graph.Edges.size());
  ParallelFor(static_cast<Index>(graph.Edges.size()), [&](Index begin, Index end) {
    for (Index i = begin; i < end; ++i)
    {
      const DualEdge& e = graph.Edges[i];
      edgeCost[i] = price(e.FaceA, e.FaceB, e.Length);
    }
  }, threads);
  report.CandidatesPriced += static_cast<Index>(graph.Edges.size());
  {
    // One allocation per list: count the degrees first (growing by push_back took three).
    HugePageVector<std::int32_t> degree(k, 0);
    for (const DualEdge& e : graph.Edges)
    {
      ++degree[e.FaceA];
      ++degree[e.FaceB];
    }
    for (Index f = 0; f < k; ++f)
    {
      adjacency[f].reserve(degree[f]);
    }
  }
  for (std::size_t i = 0; i < graph.Edges.size(); ++i)
  {
    const DualEdge& e = graph.Edges[i];
    adjacency[e.FaceA].push_back({ e.FaceB, e.Length, edgeCost[i] });
    adjacency[e.FaceB].push_back({ e.FaceA, e.Length, edgeCost[i] });
  }
  HugePageVector<double>().swap(edgeCost);
  HugePageVector<DualEdge>().swap(graph.Edges);

  // Neighbour lists are not updated when a neighbour merges: their entries may name merged
  // nodes, resolved to the live cluster holding them through `live` (union-find with path
  // halving), and compacted when the list is next read.
  HugePageVector<Index> live(nodeCount);
  std::iota(live.begin(), live.end(), Index(0));
  auto find = [&live](Index x) { return FindRepresentative(live, x); };
  // Resolves a live node's list to live neighbours, fused (shared lengths add), sorted by id.
  // Entries that now name another cluster lose their price.
  auto compact = [&find](std::vector<Neighbour>& list) {
    for (Neighbour& n : list)
    {
      const Index now = find(n.Node);
      if (now != n.Node)
      {
        n.Node = now;
        n.Cost = Unpriced;
      }
    }
    std::sort(list.begin(), list.end(), [](const Neighbour& x, const Neighbour& y) { return x.Node < y.Node; });
    std::size_t out = 0;
    for (std::size_t i = 0; i < list.size(); ++i)
    {
      if (out > 0 && list[out - 1].Node == list[i].Node)
      {
        list[out - 1].SharedLength += list[i].SharedLength;
        list[out - 1].Cost = Unpriced;
      }
      else
      {
        list[out++] = list[i];
      }
    }
    list.resize(out);
  };

  // The heap holds one entry per live cluster: its cheapest merge. The entry of x goes stale
  // when its partner merges elsewhere; popped then, x's cheapest merge is priced anew. The
  // global order stays exactly greedy: a merge that involves a new cluster c is covered by c's
  // own entry, and x's other candidates cost at least its stale key.
  MergeQueue heap;
  heap.Reserve(2 * static_cast<std::size_t>(k) + 16);
  auto pushCheapest = [&](Index node) {
    const Index slot = slotOf[node];
    // The neighbours' moments lie anywhere in memory: ask for all of them before pricing, so
    // the cache misses overlap instead of queueing.
    for (const Neighbour& n : adjacency[slot])
    {
      if (std::isnan(n.Cost))
      {
        __builtin_prefetch(&moments[slotOf[n.Node]]);
      }
    }
    bool found = false;
    HeapEntry best{ 0.0, 0, 0 };
    for (Neighbour& n : adjacency[slot])
    {
      if (std::isnan(n.Cost))
      {
        n.Cost = price(slot, slotOf[n.Node], n.SharedLength);
        ++report.CandidatesPriced;
      }
      const HeapEntry candidate{ n.Cost, static_cast<std::int32_t>(node), static_cast<std::int32_t>(n.Node) };
      if (!found || Before(candidate, best))
      {
        best = candidate;
        found = true;
      }
    }
    if (found)
    {
      heap.Push(best);
    }
  };
  for (Index f = 0; f < k; ++f)
  {
    pushCheapest(f);
  }

  report.LeafSeconds = SecondsSince(start);
  start = Clock::now();
  const Index totalMerges = nodeCount - k;
  Index next = k;
  std::vector<Neighbour> merged;
  while (!heap.Empty())
  {
    const HeapEntry top = heap.Top();
    heap.Pop();
    const Index a = top.A;
    const Index b = top.B;
    if (tree.Parent[a] != -1)
    {
      continue; // the owner merged already
    }
    if (tree.Parent[b] != -1)
    {
      ++report.StaleCandidates;
      compact(adjacency[slotOf[a]]);
      pushCheapest(a);
      continue;
    }
    const Index node = next++;
    const Index sa = slotOf[a];
    const Index sb = slotOf[b];

    // The merged cluster's neighbours: both lists resolved, without a and b, fused.
    merged.clear();
    merged.insert(merged.end(), adjacency[sa].begin(), adjacency[sa].end());
    merged.insert(merged.end(), adjacency[sb].begin(), adjacency[sb].end());
    compact(merged);
    double shared = 0.0;
    for (const Neighbour& n : adjacency[sa])
    {
      shared += find(n.Node) == b ? n.SharedLength : 0.0;
    }
    merged.erase(std::remove_if(merged.begin(), merged.end(),
                   [a, b](const Neighbour& n) { return n.Node == a || n.Node == b; }),
      merged.end());
    for (Neighbour& n : merged)
    {
      n.Cost = Unpriced; // priced against the new cluster
    }

    const ClusterMoments combined = ClusterMoments::Merge(moments[sa], moments[sb], shared);
    const PlaneFit fit = combined.FitPlane();
    tree.Parent[a] = node;
    tree.Parent[b] = node;
    tree.FirstChild[node] = a;
    tree.SecondChild[node] = b;
    tree.MergeCost[node] = top.Cost;
    tree.Area[node] = tree.Area[a] + tree.Area[b];
    tree.NormalSum[node] = tree.NormalSum[a] + tree.NormalSum[b];
    tree.Centroid[node] = tree.Area[node] > 0.0
      ? Vector3((tree.Area[a] * tree.Centroid[a] + tree.Area[b] * tree.Centroid[b]) / tree.Area[node])
      : Vector3(0.5 * (tree.Centroid[a] + tree.Centroid[b]));
    tree.Box[node] = OrientedBox::AroundBoxes(fit.Axes, tree.Box[a], tree.Box[b]);

    moments[sa] = combined;
    slotOf[node] = sa;
    slotOf[a] = slotOf[b] = -1;
    live[a] = live[b] = node;
    std::vector<Neighbour>().swap(adjacency[sb]);
    adjacency[sa].swap(merged);
    pushCheapest(node);

    const Index done = node - k + 1;
    if (this->Observer && (done & 16383) == 0 && !this->Observer(0.1 + 0.85 * double(done) / double(totalMerges)))
    {
      tree = FaceClusterTree();
      return false;
    }
  }
  report.Merges = next - k;
  report.ContractionSeconds = SecondsSince(start);

  // Lay the faces out depth first so every node owns one contiguous range.
  start = Clock::now();
  for (Index node = 0; node < nodeCount; ++node)
  {
    if (tree.Parent[node] == -1)
    {
      tree.Roots.push_back(node);
    }
  }
  Index position = 0;
  std::vector<Index> stack;
  for (const Index root : tree.Roots)
  {
    stack.push_back(root);
    while (!stack.empty())
    {
      const Index node = stack.back();
      stack.pop_back();
      if (tree.IsLeaf(node))
      {
        tree.FaceOrder[position] = node;
        tree.FaceBegin[node] = position;
        tree.FaceEnd[node] = ++position;
      }
      else
      {
        stack.push_back(tree.SecondChild[node]);
        stack.push_back(tree.FirstChild[node]);
      }
    }
  }
  for (Index node = k; node < nodeCount; ++node)
  {
    tree.FaceBegin[node] = tree.FaceBegin[tree.FirstChild[node]];
    tree.FaceEnd[node] = tree.FaceEnd[tree.SecondChild[node]];
  }
  report.LayoutSeconds = SecondsSince(start);
  if (this->Observer)
  {
    this->Observer(1.0);
  }
  return true;
}

} // namespace fcr
