#include "FaceClusterTree.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <sstream>

namespace fcr
{

void FaceClusterTree::Resize(Index faceCount, Index nodeCount)
{
  this->FaceCount = faceCount;
  this->Parent.assign(nodeCount, -1);
  this->FirstChild.assign(nodeCount, -1);
  this->SecondChild.assign(nodeCount, -1);
  this->FaceBegin.assign(nodeCount, 0);
  this->FaceEnd.assign(nodeCount, 0);
  this->Area.assign(nodeCount, 0.0);
  this->NormalSum.assign(nodeCount, Vector3::Zero());
  this->Centroid.assign(nodeCount, Vector3::Zero());
  this->Box.assign(nodeCount, OrientedBox());
  this->MergeCost.assign(nodeCount, 0.0);
  this->FaceOrder.assign(faceCount, 0);
  this->Roots.clear();
}

std::vector<Index> FaceClusterTree::Cut(Index clusterCount) const
{
  const Index merges = this->NodeCount() - this->FaceCount;
  const Index applied = std::clamp<Index>(this->FaceCount - clusterCount, 0, merges);
  const Index created = this->FaceCount + applied; // nodes [0, created) exist at this cut
  std::vector<Index> cut;
  for (Index node = 0; node < created; ++node)
  {
    if (this->Parent[node] < 0 || this->Parent[node] >= created)
    {
      cut.push_back(node);
    }
  }
  return cut;
}

std::vector<Index> FaceClusterTree::ClusterIdsAtCut(Index clusterCount) const
{
  const std::vector<Index> cut = this->Cut(clusterCount);
  std::vector<Index> label(cut.size());
  std::iota(label.begin(), label.end(), Index(0));
  std::mt19937_64 generator(20011); // fixed seed: the same colours every run
  std::shuffle(label.begin(), label.end(), generator);
  std::vector<Index> ids(this->FaceCount, -1);
  for (std::size_t c = 0; c < cut.size(); ++c)
  {
    const Index node = cut[c];
    for (Index i = this->FaceBegin[node]; i < this->FaceEnd[node]; ++i)
    {
      ids[this->FaceOrder[i]] = label[c];
    }
  }
  return ids;
}

std::string FaceClusterTree::Validate() const
{
  std::ostringstream problem;
  const Index n = this->NodeCount();
  const Index k = this->FaceCount;
  const auto sized = [n](std::size_t size) { return static_cast<Index>(size) == n; };
  if (k < 0 || n < k || n > 2 * k || !sized(this->FirstChild.size()) || !sized(this->SecondChild.size()) ||
    !sized(this->FaceBegin.size()) || !sized(this->FaceEnd.size()) || !sized(this->Area.size()) ||
    !sized(this->NormalSum.size()) || !sized(this->Centroid.size()) ||
    !(this->Box.empty() || sized(this->Box.size())) || !(this->MergeCost.empty() || sized(this->MergeCost.size())) || static_cast<Index>(this->FaceOrder.size()) != k)
  {
    problem << "array sizes disagree (" << k << " faces, " << n << " nodes)";
    return problem.str();
  }
  // The look-ups below go anywhere in the arrays (a permutation, children, parents): each loop
  // asks for what it will read a few items ahead, so the loads find it in cache.
  constexpr Index Ahead = 16;
  std::vector<char> seen(k, 0);
  for (Index i = 0; i < k; ++i)
  {
    if (i + Ahead < k)
    {
      const Index ahead = this->FaceOrder[i + Ahead];
      if (ahead >= 0 && ahead < k)
      {
        __builtin_prefetch(&seen[ahead]);
      }
    }
    const Index f = this->FaceOrder[i];
    if (f < 0 || f >= k || seen[f])
    {
      return "the face order is not a permutation of the faces";
    }
    seen[f] = 1;
  }
  Index rootCount = 0;
  for (Index node = 0; node < n; ++node)
  {
    if (node + Ahead < n)
    {
      const Index ahead = node + Ahead;
      if (ahead < k)
      {
        const Index begin = this->FaceBegin[ahead];
        if (begin >= 0 && begin < k)
        {
          __builtin_prefetch(&this->FaceOrder[begin]);
        }
      }
      else
      {
        for (const Index c : { this->FirstChild[ahead], this->SecondChild[ahead] })
        {
          if (c >= 0 && c < n)
          {
            __builtin_prefetch(&this->Parent[c]);
          }
        }
      }
    }
    const Index a = this->FirstChild[node];
    const Index b = this->SecondChild[node];
    const Index p = this->Parent[node];
    if (p >= n || (p >= 0 && p <= node) || p < -1)
    {
      problem << "node " << node << " has an invalid parent " << p;
      return problem.str();
    }
    rootCount += p < 0 ? 1 : 0;
    if (this->FaceBegin[node] < 0 || this->FaceEnd[node] > k || this->FaceBegin[node] >= this->FaceEnd[node])
    {
      problem << "node " << node << " has an invalid face range";
      return problem.str();
    }
    if (node < k)
    {
      if (a != -1 || b != -1 || this->FaceEnd[node] - this->FaceBegin[node] != 1 ||
        this->FaceOrder[this->FaceBegin[node]] != node)
      {
        problem << "leaf " << node << " is not face " << node;
        return problem.str();
      }
      continue;
    }
    if (a < 0 || b < 0 || a >= node || b >= node || this->Parent[a] != node || this->Parent[b] != node)
    {
      problem << "node " << node << " and its children disagree";
      return problem.str();
    }
    if (this->FaceBegin[node] != this->FaceBegin[a] || this->FaceEnd[a] != this->FaceBegin[b] ||
      this->FaceEnd[b] != this->FaceEnd[node])
    {
      problem << "node " << node << "'s face range is not its children's";
      return problem.str();
    }
  }
  if (rootCount != static_cast<Index>(this->Roots.size()) || rootCount != 2 * k - n)
  {
    problem << "the forest has " << rootCount << " roots but lists " << this->Roots.size();
    return problem.str();
  }
  for (std::size_t i = 0; i < this->Roots.size(); ++i)
  {
    const Index r = this->Roots[i];
    if (r < 0 || r >= n || this->Parent[r] != -1 || (i > 0 && this->Roots[i - 1] >= r))
    {
      problem << "root " << r << " is not a node without parent, or the roots are not ascending";
      return problem.str();
    }
  }
  return std::string();
}

} // namespace fcr
