#include "TransportElements.h"

#include "ParallelFor.h"

#include <algorithm>
#include <cmath>

namespace fcr
{

namespace
{

std::uint64_t SplitMix(std::uint64_t& state)
{
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double Uniform(std::uint64_t& state)
{
  return static_cast<double>(SplitMix(state) >> 11) * 0x1.0p-53;
}

double Fraction(double x)
{
  return x - std::floor(x);
}

/// A point of the unit square mapped onto triangle (a, b, c), preserving area measure.
Vector3 PointOnTriangle(const Vector3& a, const Vector3& b, const Vector3& c, double u, double v)
{
  if (u + v > 1.0)
  {
    u = 1.0 - u;
    v = 1.0 - v;
  }
  return a + u * (b - a) + v * (c - a);
}

} // namespace

TransportElements::TransportElements(const TriangleMesh& mesh, const FaceClusterTree& tree,
  const SurfaceMaterials& materials, const LargeVector<double>& faceArea, double minimumArea, bool twoSided, int samplesPerElement, std::uint64_t seed)
  : SamplesPerElement(std::max(1, samplesPerElement))
  , Mesh(mesh)
  , Tree(tree)
  , Materials(materials)
  , NodeRadius(VolumeClusterTree::NodeRadii(mesh, tree))
  , Volumes(tree, NodeRadius)
  , MinimumArea(minimumArea)
  , SampleSeed(seed)
{
  const Index solverCount = static_cast<Index>(this->Volumes.SolverFaces.size());
  this->CumulativeArea.resize(solverCount + 1);
  this->CumulativeReflectedArea.resize(solverCount + 1);
  this->CumulativeEmittingArea.resize(solverCount + 1);
  // Each face's terms first, on all threads: the faces are read in the solver's order, anywhere
  // in the mesh (at 100k faces the serial loop took 2.2 ms). Then the running sums in order.
  ParallelFor(solverCount, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t s = begin; s < end; ++s)
    {
      const Index f = this->Volumes.SolverFaces[s];
      const double area = faceArea[f];
      this->CumulativeArea[s + 1] = area;
      this->CumulativeReflectedArea[s + 1] = area * materials.Reflectance[f];
      this->CumulativeEmittingArea[s + 1] = area * materials.Emission[f];
    }
  });
  this->CumulativeArea[0] = 0.0;
  this->CumulativeReflectedArea[0] = this->CumulativeEmittingArea[0] = Vector3::Zero();
  for (Index s = 0; s < solverCount; ++s)
  {
    this->CumulativeArea[s + 1] += this->CumulativeArea[s];
    this->CumulativeReflectedArea[s + 1] += this->CumulativeReflectedArea[s];
    this->CumulativeEmittingArea[s + 1] += this->CumulativeEmittingArea[s];
  }

  if (twoSided)
  {
    TransportElement both;
    both.Kind = ElementKind::BothSides;
    both.Begin = 0;
    both.End = solverCount;
    both.Area = 2.0 * this->CumulativeArea[solverCount];
    const VolumeClusterTree::Child& top = this->Volumes.Top;
    both.Centroid = top.IsVolume ? this->Volumes.Centroid[top.Id] : tree.Centroid[top.Id];
    both.Radius = top.IsVolume ? this->Volumes.Radius[top.Id] : this->NodeRadius[top.Id];
    this->SetMaterialsFromRange(both);
    this->Append(std::move(both), -1);
  }
  else
  {
    this->AddFromVolumeChild(this->Volumes.Top, -1, 1);
  }
}

Index TransportElements::Append(TransportElement&& element, Index parent)
{
  element.Parent = parent;
  element.Level = parent >= 0 ? static_cast<std::uint16_t>(this->Elements[parent].Level + 1) : 0;
  this->Elements.push_back(std::move(element));
  const Index e = this->Count() - 1;
  std::vector<Vector3> points(this->SamplesPerElement), normals(this->SamplesPerElement);
  std::vector<Index> faces(this->SamplesPerElement), positions(this->SamplesPerElement);
  std::uint64_t state = this->SampleSeed ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(e + 1));
  this->Sample(e, this->SamplesPerElement, SplitMix(state), points.data(), normals.data(), faces.data(), positions.data());
  TransportElement& added = this->Elements[e];
  double emission = 0.0;
  for (int k = 0; k < this->SamplesPerElement; ++k)
  {
    this->Points.push_back(points[k].cast<float>());
    this->Normals.push_back(normals[k].cast<float>());
    this->Faces.push_back(static_cast<std::int32_t>(faces[k]));
    this->Positions.push_back(static_cast<std::int32_t>(positions[k]));
    const Vector3& e = this->Materials.Emission[faces[k]];
    added.EvenEmission = added.EvenEmission && e == this->Materials.Emission[faces[0]];
    emission += e.mean() / this->SamplesPerElement;
  }
  added.SampledEmission = emission;
  return e;
}

void TransportElements::SetMaterialsFromRange(TransportElement& element) const
{
  const double area = this->CumulativeArea[element.End] - this->CumulativeArea[element.Begin];
  if (area > 0.0)
  {
    element.Reflectance =
      (this->CumulativeReflectedArea[element.End] - this->CumulativeReflectedArea[element.Begin]) / area;
    element.Emission = (this->CumulativeEmittingArea[element.End] - this->CumulativeEmittingArea[element.Begin]) / area;
  }
}

Index TransportElements::AddFromVolumeChild(const VolumeClusterTree::Child& child, Index parent, int side)
{
  if (!child.IsVolume)
  {
    return this->AddFromTreeNode(child.Id, child.Begin, child.End, parent, side);
  }
  TransportElement element;
  element.Kind = ElementKind::VolumeCluster;
  element.Side = static_cast<std::int8_t>(side);
  element.Node = child.Id;
  element.Begin = child.Begin;
  element.End = child.End;
  element.Area = this->Volumes.Area[child.Id];
  element.NormalSum = side * this->Volumes.NormalSum[child.Id];
  element.Centroid = this->Volumes.Centroid[child.Id];
  element.Radius = this->Volumes.Radius[child.Id];
  this->SetMaterialsFromRange(element);
  for (Index s = element.Begin; s < element.End; ++s)
  {
    element.PeakEmission =
      std::max(element.PeakEmission, static_cast<float>(this->Materials.Emission[this->Volumes.SolverFaces[s]].mean()));
  }
  return this->Append(std::move(element), parent);
}

Index TransportElements::AddFromTreeNode(Index node, Index begin, Index end, Index parent, int side)
{
  TransportElement element;
  element.Kind = this->Tree.IsLeaf(node) ? ElementKind::Face : ElementKind::FaceCluster;
  element.Side = static_cast<std::int8_t>(side);
  element.Node = node;
  element.Begin = begin;
  element.End = end;
  element.Area = this->Tree.Area[node];
  element.NormalSum = side * this->Tree.NormalSum[node];
  element.Centroid = this->Tree.Centroid[node];
  element.Radius = this->NodeRadius[node];
  if (element.Kind == ElementKind::Face)
  {
    element.Reflectance = this->Materials.Reflectance[node];
    element.Emission = this->Materials.Emission[node];
  }
  else
  {
    this->SetMaterialsFromRange(element);
  }
  return this->Append(std::move(element), parent);
}

Index TransportElements::AddSubFace(Index face, const std::array<Vector3, 3>& corners, Index parent, int side)
{
  TransportElement element;
  element.Kind = ElementKind::SubFace;
  element.Side = static_cast<std::int8_t>(side);
  element.Node = face;
  const TransportElement& owner = this->Elements[parent];
  element.Begin = owner.Begin;
  element.End = owner.End;
  element.SubTriangle = static_cast<Index>(this->SubTriangles.size());
  this->SubTriangles.push_back(corners);
  element.Area = 0.5 * (corners[1] - corners[0]).cross(corners[2] - corners[0]).norm();
  element.NormalSum = side * element.Area * this->FaceNormal(face);
  element.Centroid = (corners[0] + corners[1] + corners[2]) / 3.0;
  for (const Vector3& corner : corners)
  {
    element.Radius = std::max(element.Radius, (corner - element.Centroid).norm());
  }
  element.Reflectance = this->Materials.Reflectance[face];
  element.Emission = this->Materials.Emission[face];
  return this->Append(std::move(element), parent);
}

bool TransportElements::CanSplit(Index e) const
{
  const TransportElement& element = this->Elements[e];
  if (element.IsCluster())
  {
    return true;
  }
  return element.Area > this->MinimumArea;
}

std::array<Vector3, 3> TransportElements::Corners(Index e) const
{
  const TransportElement& element = this->Elements[e];
  if (element.Kind == ElementKind::SubFace)
  {
    return this->SubTriangles[element.SubTriangle];
  }
  const Triangle& t = this->Mesh.Triangles[element.Node];
  return { this->Mesh.Points[t[0]], this->Mesh.Points[t[1]], this->Mesh.Points[t[2]] };
}

int TransportElements::Open(Index e)
{
  if (this->Elements[e].ChildCount > 0 || !this->CanSplit(e))
  {
    return this->Elements[e].ChildCount;
  }
  const TransportElement element = this->Elements[e]; // a copy: appending may move nothing, but be plain
  const Index first = this->Count();
  int count = 0;
  switch (element.Kind)
  {
    case ElementKind::BothSides:
      this->AddFromVolumeChild(this->Volumes.Top, e, 1);
      this->AddFromVolumeChild(this->Volumes.Top, e, -1);
      count = 2;
      break;
    case ElementKind::VolumeCluster:
      this->AddFromVolumeChild(this->Volumes.FirstChild[element.Node], e, element.Side);
      this->AddFromVolumeChild(this->Volumes.SecondChild[element.Node], e, element.Side);
      count = 2;
      break;
    case ElementKind::FaceCluster:
      for (const Index child : { this->Tree.FirstChild[element.Node], this->Tree.SecondChild[element.Node] })
      {
        const Index begin = element.Begin + (this->Tree.FaceBegin[child] - this->Tree.FaceBegin[element.Node]);
        const Index end = begin + (this->Tree.FaceEnd[child] - this->Tree.FaceBegin[child]);
        this->AddFromTreeNode(child, begin, end, e, element.Side);
      }
      count = 2;
      break;
    case ElementKind::Face:
    case ElementKind::SubFace:
    {
      const std::array<Vector3, 3> c = this->Corners(e);
      const Vector3 ab = 0.5 * (c[0] + c[1]), bc = 0.5 * (c[1] + c[2]), ca = 0.5 * (c[2] + c[0]);
      this->AddSubFace(element.Node, { c[0], ab, ca }, e, element.Side);
      this->AddSubFace(element.Node, { ab, c[1], bc }, e, element.Side);
      this->AddSubFace(element.Node, { ca, bc, c[2] }, e, element.Side);
      this->AddSubFace(element.Node, { ab, bc, ca }, e, element.Side);
      count = 4;
      break;
    }
  }
  this->Elements[e].FirstChild = first;
  this->Elements[e].ChildCount = count;
  return count;
}

std::array<std::array<float, 3>, 3> TransportElements::Barycentric(Index e) const
{
  using Corners3 = std::array<std::array<float, 3>, 3>;
  const TransportElement& element = this->Elements[e];
  if (element.Kind != ElementKind::SubFace)
  {
    return Corners3{ { { 1.0f, 0.0f, 0.0f }, { 0.0f, 1.0f, 0.0f }, { 0.0f, 0.0f, 1.0f } } };
  }
  // The child's corners from its parent's, in the order Open makes them.
  const Corners3 c = this->Barycentric(element.Parent);
  auto mid = [](const std::array<float, 3>& a, const std::array<float, 3>& b) {
    return std::array<float, 3>{ 0.5f * (a[0] + b[0]), 0.5f * (a[1] + b[1]), 0.5f * (a[2] + b[2]) };
  };
  const std::array<float, 3> ab = mid(c[0], c[1]), bc = mid(c[1], c[2]), ca = mid(c[2], c[0]);
  switch (e - this->Elements[element.Parent].FirstChild)
  {
    case 0: return Corners3{ c[0], ab, ca };
    case 1: return Corners3{ ab, c[1], bc };
    case 2: return Corners3{ ca, bc, c[2] };
    default: return Corners3{ ab, bc, ca };
  }
}

void TransportElements::Sample(
  Index e, int count, std::uint64_t seed, Vector3* points, Vector3* normals, Index* faces, Index* positions) const
{
  // Rank-1 lattice of the R2 sequence (plastic constant), shifted by a random offset:
  // stratified like a grid for any count, and decorrelated between links.
  constexpr double alpha1 = 0.7548776662466927, alpha2 = 0.5698402909980532;
  std::uint64_t state = seed;
  const double shift1 = Uniform(state), shift2 = Uniform(state);
  const TransportElement& element = this->Elements[e];
  if (!element.IsCluster())
  {
    const std::array<Vector3, 3> c = this->Corners(e);
    const Vector3 normal = element.Side * this->FaceNormal(element.Node);
    for (int k = 0; k < count; ++k)
    {
      points[k] = PointOnTriangle(c[0], c[1], c[2], Fraction(0.5 + k * alpha1 + shift1), Fraction(0.5 + k * alpha2 + shift2));
      normals[k] = normal;
      if (faces)
      {
        faces[k] = element.Node;
      }
      if (positions)
      {
        positions[k] = element.Begin;
      }
    }
    return;
  }
  const double* cumulative = this->CumulativeArea.data();
  const double lo = cumulative[element.Begin], hi = cumulative[element.End];
  for (int k = 0; k < count; ++k)
  {
    const double target = lo + Fraction(0.5 + k * alpha1 + shift1) * (hi - lo);
    // The last solver position s in [Begin, End) with cumulative[s] <= target.
    const double* found = std::upper_bound(cumulative + element.Begin + 1, cumulative + element.End, target);
    const Index s = static_cast<Index>(found - cumulative) - 1;
    const double faceArea = cumulative[s + 1] - cumulative[s];
    const double u = faceArea > 0.0 ? std::clamp((target - cumulative[s]) / faceArea, 0.0, 1.0) : 0.5;
    const Index face = this->Volumes.SolverFaces[s];
    const Triangle& t = this->Mesh.Triangles[face];
    points[k] = PointOnTriangle(this->Mesh.Points[t[0]], this->Mesh.Points[t[1]], this->Mesh.Points[t[2]], u,
      Fraction(0.5 + k * alpha2 + shift2));
    normals[k] = element.Side * this->FaceNormal(face);
    if (faces)
    {
      faces[k] = face;
    }
    if (positions)
    {
      positions[k] = s;
    }
  }
}

} // namespace fcr
