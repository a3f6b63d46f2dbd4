#include "VertexRadiosity.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fcr
{
namespace
{
/// Union-find over face corners (3 f + k).
struct Corners
{
  std::vector<Index> Parent;
  explicit Corners(Index count)
    : Parent(count)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), Index(0));
  }
  Index Find(Index c)
  {
    while (this->Parent[c] != c)
    {
      this->Parent[c] = this->Parent[this->Parent[c]];
      c = this->Parent[c];
    }
    return c;
  }
  void Join(Index a, Index b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

struct HalfEdge
{
  Index Low, High; ///< the edge's vertices, Low < High
  Index Face;
  int Corner;      ///< the corner of Face where the half-edge starts
  bool operator<(const HalfEdge& o) const
  {
    return Low != o.Low ? Low < o.Low : (High != o.High ? High < o.High : Face < o.Face);
  }
};

double CornerAngle(const Vector3& at, const Vector3& a, const Vector3& b)
{
  const Vector3 u = a - at, v = b - at;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}
} // namespace

VertexRadiosityResult ComputeVertexRadiosity(const TriangleMesh& mesh, const std::vector<Vector3>& faceRadiosity,
  const std::vector<std::int64_t>& material, const VertexRadiositySettings& settings)
{
  const Index faces = mesh.FaceCount();
  const Index points = static_cast<Index>(mesh.Points.size());
  if (static_cast<Index>(faceRadiosity.size()) != faces)
  {
    throw std::invalid_argument("one radiosity per face is needed");
  }
  if (!material.empty() && static_cast<Index>(material.size()) != faces)
  {
    throw std::invalid_argument("one material per face is needed");
  }
  std::vector<Vector3> normals(faces);
  std::vector<char> degenerate(faces);
  for (Index f = 0; f < faces; ++f)
  {
    const Vector3 n = mesh.DoubleAreaNormal(f);
    const double length = n.norm();
    degenerate[f] = !(length > 0.0) || !std::isfinite(length);
    normals[f] = degenerate[f] ? Vector3::Zero() : Vector3(n / length);
  }

  // Half-edges sorted by edge: the faces around each edge are neighbours in the list.
  std::vector<HalfEdge> halfEdges;
  halfEdges.reserve(3 * faces);
  for (Index f = 0; f < faces; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      const Index a = t[k], b = t[(k + 1) % 3];
      if (a != b)
      {
        halfEdges.push_back({ std::min(a, b), std::max(a, b), f, k });
      }
    }
  }
  std::sort(halfEdges.begin(), halfEdges.end());

  const double cosFeature = std::cos(std::clamp(settings.FeatureAngleDegrees, 0.0, 180.0) * M_PI / 180.0);
  Corners corners(3 * faces);
  for (std::size_t i = 0; i < halfEdges.size();)
  {
    std::size_t j = i + 1;
    while (j < halfEdges.size() && halfEdges[j].Low == halfEdges[i].Low && halfEdges[j].High == halfEdges[i].High)
    {
      ++j;
    }
    if (j - i == 2) // manifold edge; boundary and non-manifold edges separate
    {
      const HalfEdge& e = halfEdges[i];
      const HalfEdge& g = halfEdges[i + 1];
      const Triangle& te = mesh.Triangles[e.Face];
      const Triangle& tg = mesh.Triangles[g.Face];
      // Opposite directions: e goes a -> b, g goes b -> a.
      const bool consistent = te[e.Corner] == tg[(g.Corner + 1) % 3];
      const bool smooth = !degenerate[e.Face] && !degenerate[g.Face] &&
        normals[e.Face].dot(normals[g.Face]) >= cosFeature - 1e-12;
      const bool sameMaterial = material.empty() || material[e.Face] == material[g.Face];
      if (e.Face != g.Face && consistent && smooth && sameMaterial)
      {
        // Corner e.Corner of e (vertex a) meets corner g.Corner + 1 of g (also a), and so on.
        corners.Join(3 * e.Face + e.Corner, 3 * g.Face + (g.Corner + 1) % 3);
        corners.Join(3 * e.Face + (e.Corner + 1) % 3, 3 * g.Face + g.Corner);
      }
    }
    i = j;
  }

  VertexRadiosityResult result;
  result.PointSource.resize(points);
  std::iota(result.PointSource.begin(), result.PointSource.end(), Index(0));
  result.PointFace.assign(points, -1);
  result.Triangles.resize(faces);
  std::vector<Index> pointOfRoot(3 * faces, -1);
  for (Index f = 0; f < faces; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index root = corners.Find(3 * f + k);
      Index& p = pointOfRoot[root];
      if (p < 0)
      {
        const Index source = mesh.Triangles[f][k];
        if (result.PointFace[source] < 0)
        {
          p = source;
        }
        else
        {
          p = static_cast<Index>(result.PointSource.size());
          result.PointSource.push_back(source);
          result.PointFace.push_back(-1);
        }
        result.PointFace[p] = f;
      }
      result.Triangles[f][k] = p;
    }
  }
  const Index outputPoints = static_cast<Index>(result.PointSource.size());
  result.SplitPoints = outputPoints - points;

  std::vector<Vector3> sum(outputPoints, Vector3::Zero()), plain(outputPoints, Vector3::Zero());
  std::vector<double> weight(outputPoints, 0.0), count(outputPoints, 0.0);
  // A point whose faces all have the same value gets that value exactly (no rounding of the mean).
  std::vector<Index> firstFace(outputPoints, -1);
  std::vector<char> uniform(outputPoints, 1);
  for (Index f = 0; f < faces; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    const double area = degenerate[f] ? 0.0 : mesh.Area(f);
    for (int k = 0; k < 3; ++k)
    {
      double w = area;
      if (settings.Weighting == VertexWeighting::Angle)
      {
        w = degenerate[f] ? 0.0
                          : CornerAngle(mesh.Points[t[k]], mesh.Points[t[(k + 1) % 3]], mesh.Points[t[(k + 2) % 3]]);
      }
      const Index p = result.Triangles[f][k];
      if (firstFace[p] < 0)
      {
        firstFace[p] = f;
      }
      else if (faceRadiosity[f] != faceRadiosity[firstFace[p]])
      {
        uniform[p] = 0;
      }
      sum[p] += w * faceRadiosity[f];
      weight[p] += w;
      plain[p] += faceRadiosity[f];
      count[p] += 1.0;
    }
  }
  result.Radiosity.resize(outputPoints);
  for (Index p = 0; p < outputPoints; ++p)
  {
    if (firstFace[p] >= 0 && uniform[p])
    {
      result.Radiosity[p] = faceRadiosity[firstFace[p]];
      continue;
    }
    result.Radiosity[p] = weight[p] > 0.0 ? Vector3(sum[p] / weight[p])
                                          : (count[p] > 0.0 ? Vector3(plain[p] / count[p]) : Vector3::Zero());
  }
  return result;
}

double AutomaticExposure(const std::vector<Vector3>& radiosity, const std::vector<char>& emitting, double percentile)
{
  const bool useMarks = !emitting.empty() &&
    std::any_of(emitting.begin(), emitting.end(), [](char e) { return e == 0; });
  std::vector<double> luminance;
  luminance.reserve(radiosity.size());
  for (std::size_t i = 0; i < radiosity.size(); ++i)
  {
    if (useMarks && emitting[i])
    {
      continue;
    }
    const double l = Luminance(radiosity[i]);
    if (std::isfinite(l))
    {
      luminance.push_back(l);
    }
  }
  if (luminance.empty())
  {
    return 1.0;
  }
  std::sort(luminance.begin(), luminance.end());
  // As numpy.searchsorted(cumulative counts, percentile / 100 * n): the first i with i + 1 >= that.
  const double target = percentile / 100.0 * static_cast<double>(luminance.size());
  std::size_t at = target <= 1.0 ? 0 : static_cast<std::size_t>(std::ceil(target)) - 1;
  at = std::min(at, luminance.size() - 1);
  const double level = luminance[at];
  return level > 0.0 ? 1.0 / level : 1.0;
}

std::array<std::uint8_t, 3> DisplayColour(const Vector3& radiosity, double exposure, GammaMode mode, double gammaValue)
{
  std::array<std::uint8_t, 3> colour;
  for (int c = 0; c < 3; ++c)
  {
    double linear = radiosity[c] * exposure;
    linear = std::isnan(linear) ? 0.0 : std::clamp(linear, 0.0, 1.0);
    double encoded;
    if (mode == GammaMode::SRGB)
    {
      encoded = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    }
    else
    {
      encoded = std::pow(linear, 1.0 / (gammaValue > 0.0 ? gammaValue : 1.0));
    }
    colour[c] = static_cast<std::uint8_t>(std::clamp(std::nearbyint(255.0 * encoded), 0.0, 255.0));
  }
  return colour;
}

} // namespace fcr
